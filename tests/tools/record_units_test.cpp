// Units per recorded signal (issue 22): "VF:kt" in a case's record and in --record.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/test_support.h"

using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {
const std::string kRun = SKIDFLOW_DIAGRAM_RUN;
const std::string kExample = SourcePath("cases/examples/spring_mass_damper.json");

struct Csv {
  std::string header;
  std::vector<std::vector<double>> rows;
};

Csv ReadCsv(const std::string& path) {
  std::ifstream in(path);
  Csv csv;
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

// The example's case with its record's signals replaced, written to the tests' temporary
// folder with its diagrams' paths made absolute.
std::string ExampleWithSignals(const std::string& name, const std::string& signals) {
  std::ifstream in(kExample);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "\"signals\": [\"F\", \"X\", \"XD\", \"mass.XDD\"]";
  text.replace(text.find(from), from.size(), "\"signals\": [" + signals + "]");
  for (std::size_t at; (at = text.find("../../diagrams/")) != std::string::npos;)
    text.replace(at, 15, SourcePath("diagrams") + "/");
  return WriteTemp(name + ".json", text);
}
}  // namespace

TEST_CASE("diagram_run --record SIGNAL:UNIT writes the column in that unit, the header saying it", "[cli][units]") {
  std::string plain = WriteTemp("plain.csv", ""), feet = WriteTemp("feet.csv", "");
  REQUIRE(RunCommand(kRun + " " + kExample + " --csv-digits 17 --out " + plain).status == 0);
  CommandResult r = RunCommand(kRun + " " + kExample + " --csv-digits 17 --record X:ft --record XD:ft/s --out " + feet);
  REQUIRE(r.status == 0);
  Csv a = ReadCsv(plain), b = ReadCsv(feet);
  // The other columns keep their declared units and their bits; the order is the case's.
  CHECK(a.header == "t [s],F [lbf],X [in],XD [in/s],mass.XDD [in/s^2]");
  CHECK(b.header == "t [s],F [lbf],X [ft],XD [ft/s],mass.XDD [in/s^2]");
  REQUIRE(a.rows.size() == b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    CHECK(b.rows[i][0] == a.rows[i][0]);
    CHECK(b.rows[i][1] == a.rows[i][1]);
    CHECK(b.rows[i][4] == a.rows[i][4]);
    // 1 ft = 12 in exactly; x/12 is one rounding from x, so back within an ulp or two.
    CHECK(b.rows[i][2] * 12.0 == Approx(a.rows[i][2]).epsilon(1e-15).margin(1e-300));
    CHECK(b.rows[i][3] * 12.0 == Approx(a.rows[i][3]).epsilon(1e-15).margin(1e-300));
  }
}

TEST_CASE("diagram_run --record adds a signal the case does not record, in the unit given", "[cli][units]") {
  std::string csv = WriteTemp("added.csv", "");
  CommandResult r = RunCommand(kRun + " " + kExample + " --record source.FR:kN --record X:mm --out " + csv);
  REQUIRE(r.status == 0);
  Csv out = ReadCsv(csv);
  CHECK(out.header == "t [s],F [lbf],X [mm],XD [in/s],mass.XDD [in/s^2],source.FR [kN]");
  // FR ramps 0 to FMAX = 1000 lbf over TRAMP = 0.01 s (diagrams/examples/force_ramp.json):
  // at the case's end, 0.05 s, it is 1000 lbf = 4.4482216152605 kN (lbf's definition).
  CHECK(out.rows.back()[5] == Approx(4.4482216152605).epsilon(1e-9));
}

TEST_CASE("a case's record may give units: \"X:ft\"", "[cli][units]") {
  std::string csv = WriteTemp("case_units.csv", "");
  std::string the_case = ExampleWithSignals("record_units_test", "\"F:N\", \"X:ft\", \"XD\"");
  CommandResult r = RunCommand(kRun + " " + the_case + " --out " + csv);
  REQUIRE(r.status == 0);
  CHECK(ReadCsv(csv).header == "t [s],F [N],X [ft],XD [in/s]");
}

TEST_CASE("a bad recorded unit is refused at the case's JSON pointer or the argument, with every problem",
          "[cli][units][bad-input]") {
  std::string the_case = ExampleWithSignals("record_units_bad_test", "\"F:N\", \"X:psi\", \"XD:ft/sec\"");
  CommandResult r = RunCommand(kRun + " " + the_case + " --record mass.XDD:fot/s^2 --record Y:ft");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Contains("4 problems in the input"));
  CHECK_THAT(r.err, Contains("record_units_bad_test.json: /record/signals/1: 'X' is in in (in), 'psi' is lbf/in^2"));
  CHECK_THAT(r.err, Contains("record_units_bad_test.json: /record/signals/2: the unit for XD: bad unit 'ft/sec'") &&
                        Contains("unknown unit 'sec'"));
  CHECK_THAT(r.err, Contains("--record mass.XDD:fot/s^2: the unit for mass.XDD: bad unit 'fot/s^2'") &&
                        Contains("unknown unit 'fot' (did you mean 'ft'"));
  CHECK_THAT(r.err, Contains("--record Y:ft: no signal 'Y' to record"));
}

TEST_CASE("docs/units.md is the unit table the program reads", "[cli][units][docs]") {
  std::ifstream in(SourcePath("docs/units.md"));
  std::stringstream text;
  text << in.rdbuf();
  // Regenerate with: build/diagram_run --units --markdown > docs/units.md
  CommandResult r = RunCommand(kRun + " --units --markdown");
  REQUIRE(r.status == 0);
  CHECK(text.str() == r.out);
  // 1 kt = 1852 m/h = 1852/0.0254/3600 in/s (the international knot and inch).
  CHECK_THAT(r.out, Contains("| `kt` | 20.253718285214347 | in/s |"));
}
