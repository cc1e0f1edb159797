// Switching functions beyond 'p < q ? a : b': sign, abs, min, max, clamp, comparisons joined
// by && and ||, and a relay without hysteresis, each switching where the hand calculation
// says, under every solver. The integrands are piecewise linear in t (or piecewise constant),
// so each piece is integrated exactly by rk4 and dopri5 once the step ends on the switch:
// without the location, rk4's fixed 0.3 s steps straddle every switch (none lies on the grid).
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;

namespace {

RunSettings Solver(const std::string& solver, double t_end) {
  RunSettings run;
  run.solver = solver;
  if (solver == "rk4") {
    run.dt = 0.3;
  } else {
    run.rtol = 1e-9;
    run.atol = 1e-12;
  }
  run.t_end = t_end;
  return run;
}

// Z = integral of R from 0, R = expr of the clock T, switching.
std::string Integrand(const std::string& expr) {
  return DiagramJson(R"json(
    {"id": "t", "type": "clock", "out": "T", "unit": "s"},
    {"id": "r", "type": "function", "out": "R", "unit": "1", "expr": ")json" + expr + R"json(", "switching": true},
    {"id": "z", "type": "integrator", "out": "Z", "unit": "s", "in": "R", "initial": 0})json");
}

RunResult RunEveryStep(const std::string& json, const RunSettings& run) {
  RecordSettings every_step;
  every_step.signals = {"R", "Z"};
  every_step.interval = 0.0;
  return RunDiagramText(json, run, every_step);
}

// The time of the first accepted step's end at which R has this value.
double FirstTime(const RunResult& r, double value) {
  const std::vector<double> v = Column(r, "R");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == value) return r.recording.rows[i][0];
  return -1.0;
}

double Tolerance(const std::string& solver) { return solver == "cvode" ? 1e-6 : 1e-9; }

}  // namespace

TEST_CASE("sign in a switching function changes where its argument does", "[blocks][switching]") {
  // sign(cos(t)) is +1 until pi/2, then -1: Z(2.5) = pi/2 - (2.5 - pi/2) = pi - 2.5. (cos, not sin:
  // sin(0) = 0 would start the sign at 0, and a function zero at the start has no crossing there.)
  for (const std::string solver : {"rk4", "dopri5", "cvode"}) {
    INFO(solver);
    RunResult r = RunEveryStep(Integrand("sign(cos(T*1[1/s]))"), Solver(solver, 2.5));
    CHECK_THAT(FirstTime(r, -1.0), WithinAbs(M_PI / 2.0, Tolerance(solver)));
    CHECK_THAT(FinalValue(r, "Z"), WithinAbs(M_PI - 2.5, Tolerance(solver)));
    CHECK(r.mode_changes == 1);
  }
}

TEST_CASE("abs, min, max and clamp in a switching function kink where their arguments cross", "[blocks][switching]") {
  struct Case {
    std::string expr;
    double t_end, integral;
    long changes;
  };
  // By hand: the integral of |t - 1| over [0, 2] is 1/2 + 1/2; of min(t, 1) 1/2 + 1; of
  // max(t, 1) 1 + 3/2; of clamp(t, 1, 2) over [0, 3] 1 + 3/2 + 2; of min(t, 2 - t, 0.5) over
  // [0, 2] (kinks at 0.5 and 1.5) 1/8 + 1/2 + 1/8.
  const std::vector<Case> cases = {
      {"abs(T - 1[s])*1[1/s]", 2.0, 1.0, 1},
      {"min(T, 1[s])*1[1/s]", 2.0, 1.5, 1},
      {"max(T, 1[s])*1[1/s]", 2.0, 2.5, 1},
      {"clamp(T, 1[s], 2[s])*1[1/s]", 3.0, 4.5, 2},
      {"min(T, 2[s] - T, 0.5[s])*1[1/s]", 2.0, 0.75, 3},
  };
  for (const Case& c : cases)
    for (const std::string solver : {"rk4", "dopri5", "cvode"}) {
      INFO(c.expr << " under " << solver);
      RunResult r = RunEveryStep(Integrand(c.expr), Solver(solver, c.t_end));
      CHECK_THAT(FinalValue(r, "Z"), WithinAbs(c.integral, Tolerance(solver)));
      CHECK(r.mode_changes == c.changes);
    }
}

TEST_CASE("comparisons joined by && in a switching function switch at each threshold", "[blocks][switching]") {
  // R = 1 between t = 1.5 and t = 2.5 only: Z(3) = 1.
  for (const std::string solver : {"rk4", "dopri5", "cvode"}) {
    INFO(solver);
    RunResult r = RunEveryStep(Integrand("T > 1.5[s] && T < 2.5[s] ? 1 : 0"), Solver(solver, 3.0));
    CHECK_THAT(FirstTime(r, 1.0), WithinAbs(1.5, Tolerance(solver)));
    CHECK_THAT(FinalValue(r, "Z"), WithinAbs(1.0, Tolerance(solver)));
    CHECK(r.mode_changes == 2);
  }
}

TEST_CASE("a relay without hysteresis is a comparator located by every solver", "[blocks][switching]") {
  // On while sin(t) >= 1/2, from pi/6 to 5 pi/6: Z(pi) = 2 pi/3.
  std::string json = DiagramJson(R"json(
    {"id": "t", "type": "clock", "out": "T", "unit": "s"},
    {"id": "s", "type": "function", "out": "S", "unit": "1", "expr": "sin(T*1[1/s])"},
    {"id": "r", "type": "relay", "out": "R", "unit": "1", "in": "S", "on_above": 0.5, "off_below": 0.5,
     "on_value": 1, "off_value": 0},
    {"id": "z", "type": "integrator", "out": "Z", "unit": "s", "in": "R", "initial": 0})json");
  for (const std::string solver : {"rk4", "dopri5", "cvode"}) {
    INFO(solver);
    RunResult r = RunEveryStep(json, Solver(solver, M_PI));
    CHECK_THAT(FirstTime(r, 1.0), WithinAbs(M_PI / 6.0, Tolerance(solver)));
    CHECK_THAT(FinalValue(r, "Z"), WithinAbs(2.0 * M_PI / 3.0, Tolerance(solver)));
    CHECK(r.mode_changes == 2);
  }
}
