// A study's file and its check against the case (engine/study/study_spec.h, study.h): every
// problem is reported before anything runs, at its JSON pointer in the study file.
#include <catch2/catch.hpp>

#include "engine/study/design.h"
#include "engine/study/study.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {

std::string StudyFile(const std::string& factors, const std::string& extra = "") {
  return WriteTemp("study.json", "{\"name\": \"s\", \"case\": \"" + SourcePath("cases/f111/modulated.json") + "\"" +
                                     extra + ", \"factors\": {" + factors + "}}");
}

std::string StudyErrorOf(const std::string& path) {
  try {
    Study study(LoadStudy(path));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a range with units gives its count of values, both ends exact", "[study][spec]") {
  const StudySpec s = LoadStudy(StudyFile(R"("airplane.VF0": {"from": "100 kt", "to": "160 kt", "count": 7})"));
  REQUIRE(s.factors.size() == 2);  // the case, then the factor
  const Factor& f = s.factors[1];
  REQUIRE(f.values.size() == 7);
  CHECK(f.values[0] == FactorValue{100, "kt", ""});
  CHECK(f.values[1] == FactorValue{110, "kt", ""});
  CHECK(f.values[6] == FactorValue{160, "kt", ""});
  CHECK(f.unit == "kt");
}

TEST_CASE("a full factorial design has every combination, the first factor slowest", "[study][spec]") {
  const StudySpec s = LoadStudy(StudyFile(R"("runway.SURFACE": ["dry", "wet"], "airplane.VF0": [100, 120, 140])"));
  const std::vector<RunPoint> points = DesignPoints(s);
  REQUIRE(points.size() == 6);
  CHECK(points[0].values[1]->name == "dry");
  CHECK(points[2].values[2]->number == 140);
  CHECK(points[3].values[1]->name == "wet");
  CHECK(points[5].index == 5);
}

TEST_CASE("one factor at a time: the base run, then each factor alone", "[study][spec]") {
  const StudySpec s = LoadStudy(StudyFile(R"("runway.SURFACE": ["wet", "snow"], "airplane.VF0": [100, 120, 140], "runway.PTIRE": "140 psi")",
                                          R"(, "design": "one_at_a_time")"));
  const std::vector<RunPoint> points = DesignPoints(s);
  REQUIRE(points.size() == 1 + 2 + 3);
  CHECK(!points[0].values[1].has_value());      // the case's own surface
  CHECK(points[0].values[3]->number == 140);    // a fixed factor is always set
  CHECK(points[1].values[1]->name == "wet");
  CHECK(!points[1].values[2].has_value());
  CHECK(points[5].values[2]->number == 140);
}

TEST_CASE("a study's names, units and values are checked against the case before anything runs", "[study][spec]") {
  SECTION("an unknown parameter, a wrong unit and a surface that is no choice, all at once") {
    const std::string message = StudyErrorOf(StudyFile(
        R"("airplane.NOPE": [1, 2], "airplane.VF0": {"from": "100 psi", "to": "120 psi", "count": 2}, "runway.SURFACE": ["dry", "sand"])"));
    CHECK_THAT(message, Contains("/factors/airplane.NOPE"));
    CHECK_THAT(message, Contains("/factors/airplane.VF0"));
    CHECK_THAT(message, Contains("/factors/runway.SURFACE"));
    CHECK_THAT(message, Contains("'sand' is not one of its choices"));
  }
  SECTION("a scale factor's table must be a lookup block of the case") {
    const std::string message = StudyErrorOf(StudyFile(
        R"("F": {"scale": ["runway.9.99", "nowhere.9.1", "runway.9.5"], "values": [1]})"));
    CHECK_THAT(message, Contains("/factors/F/scale/0: 'runway.9.99' is no block of"));
    CHECK_THAT(message, Contains("/factors/F/scale/1: 'nowhere.9.1' is no block of"));
    CHECK_THAT(message, Contains("(no such instance)"));
    CHECK_THAT(message, Contains("/factors/F/scale/2: 'runway.9.5' is a function block, not a lookup table"));
  }
  SECTION("the shape of the file") {
    const std::string message = StudyErrorOf(StudyFile(
        R"("a.B": {"from": "100 kt", "to": "160 ft", "count": 1}, "a.C": {"distribution": "normal", "mean": 1, "std": 1}, "a.D": {"distribution": "weibull"})",
        R"(, "design": "grid", "color": 1)"));
    CHECK_THAT(message, Contains("/factors/a.B/count: expected a whole number from 2 to 100000"));
    CHECK_THAT(message, Contains("/design: unknown design 'grid'"));
    CHECK_THAT(message, Contains("/color: unknown key 'color'"));
    CHECK_THAT(message, Contains("/factors/a.C: a distribution needs \"design\": \"monte_carlo\""));
    CHECK_THAT(message, Contains("/factors/a.D/distribution: unknown distribution 'weibull'"));
  }
  SECTION("a range's ends in units of two dimensions") {
    CHECK_THAT(StudyErrorOf(StudyFile(R"("airplane.VF0": {"from": "100 kt", "to": "160 ft", "count": 3})")),
               Contains("/factors/airplane.VF0/to: '160 ft' is not in the dimension of '100 kt'"));
  }
  SECTION("a Monte Carlo study needs its samples and seed, and no grid") {
    const std::string message = StudyErrorOf(StudyFile(R"("airplane.VF0": [100, 120])", R"(, "design": "monte_carlo")"));
    CHECK_THAT(message, Contains("a Monte Carlo study needs 'samples'"));
    CHECK_THAT(message, Contains("a Monte Carlo study needs 'seed'"));
    CHECK_THAT(message, Contains("/factors/airplane.VF0: a Monte Carlo study's factor is a distribution or one fixed value"));
  }
}

TEST_CASE("a study's run options are checked as diagram_run's flags are, each at its pointer", "[study][spec]") {
  SECTION("a value the table refuses, a unit that is no time, a misspelt parameter: all at once") {
    const std::string message = StudyErrorOf(StudyFile(
        R"("run.rtol": [1e-6, 0], "run.t_end": "150 ft", "run.solver": "fast", "airplane.VFO": 1)"));
    CHECK_THAT(message, Contains("/factors/run.rtol: expected a positive number, got 0"));
    CHECK_THAT(message, Contains("/factors/run.t_end: '150 ft': run.t_end is a time"));
    CHECK_THAT(message, Contains("/factors/run.solver: expected rk4, dopri5 or cvode, got fast"));
    CHECK_THAT(message, Contains("/factors/airplane.VFO"));
  }
  SECTION("a key under run. that is no run option") {
    CHECK_THAT(StudyErrorOf(StudyFile(R"("run.t_ends": 150)")),
               Contains("/factors/run.t_ends: 'run.t_ends' is no run option (run's: run.solver, run.t_start, run.t_end"));
  }
  SECTION("a value the case's solver does not read is refused, not dropped") {
    // The F-111 case runs cvode; rk4 reads no rtol (engine/spec/run_options.cpp's table).
    const std::string message = StudyErrorOf(StudyFile(R"("run.solver": "rk4", "run.dt": 1e-4, "run.rtol": 1e-7)"));
    CHECK_THAT(message, Contains("/factors/run.rtol: the rk4 solver does not read rtol"));
    CHECK_THAT(message, Contains("(case "));
  }
  SECTION("the options together: the end time after the start") {
    CHECK_THAT(StudyErrorOf(StudyFile(R"("run.t_end": "-1 s")")),
               Contains("/factors/run.t_end: the end time must be after the start time"));
  }
  SECTION("a run option is no distribution") {
    CHECK_THAT(StudyErrorOf(StudyFile(R"("run.rtol": {"distribution": "uniform", "from": 1e-7, "to": 1e-6})",
                                      R"(, "design": "monte_carlo", "samples": 2, "seed": 1)")),
               Contains("/factors/run.rtol: a run option is a fixed value or a grid, not a distribution"));
  }
  SECTION("a time in another unit is read in seconds") {
    const Study study(LoadStudy(StudyFile(R"("run.t_end": ["2.5 min", 100])")));
    CHECK(study.points().size() == 2);
  }
}

TEST_CASE("the shipped studies pass their checks against their cases", "[study][spec][slow]") {
  // 4 controllers x 5 surfaces x 7 touchdown speeds; 1000 Monte Carlo samples of one case.
  CHECK(Study(LoadStudy(SourcePath("studies/f111_touchdown_speed.json"))).points().size() == 4 * 5 * 7);
  CHECK(Study(LoadStudy(SourcePath("studies/f111_wet_monte_carlo.json"))).points().size() == 1000);
  CHECK(Study(LoadStudy(SourcePath("tools/bench/study_grid_50.json"))).points().size() == 50);
  CHECK(Study(LoadStudy(SourcePath("tools/bench/study_dry_monte_carlo.json"))).points().size() == 1000);
}
