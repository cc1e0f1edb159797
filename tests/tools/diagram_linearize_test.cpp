// diagram_linearize, as a user runs it.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <numbers>

#include "engine/core/json_file.h"
#include "tests/test_support.h"

using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
const std::string kLinearize = SKIDFLOW_DIAGRAM_LINEARIZE;
const std::string kExample = SourcePath("cases/examples/spring_mass_damper.json");
}  // namespace

TEST_CASE("diagram_linearize lists the example's mode and writes its Bode table and matrices", "[cli][linearize]") {
  std::string bode = WriteTemp("bode.csv", ""), json = WriteTemp("lin.json", "");
  CommandResult r = RunCommand(kLinearize + " " + kExample + " --input F --output X --frequencies 10 100 --bode " +
                               bode + " --json " + json);
  REQUIRE(r.status == 0);
  // The example's natural frequency sqrt(C/M)/(2 pi) = sqrt(6.2e5/0.358)/(2 pi) = 209.4 Hz,
  // damping ratio 0.05 (diagrams/examples/spring_mass_damper.json).
  CHECK_THAT(r.out, Contains("2 states, 1 inputs, 1 outputs") && Contains("209.4 Hz  zeta 0.05  mass: "));
  std::ifstream in(bode);
  std::string header, row;
  std::getline(in, header);
  CHECK(header == "frequency [Hz],X/F magnitude [in/lbf],X/F phase [deg]");
  std::getline(in, row);
  // At 10 Hz: |1/(C - M w^2 + j D w)| with D = 2*0.05*sqrt(C*M).
  const double w = 2 * std::numbers::pi * 10, c = 6.2e5, m = 0.358, d = 0.1 * std::sqrt(c * m);
  CHECK_THAT(std::stod(row.substr(row.find(',') + 1)), WithinRel(1 / std::hypot(c - m * w * w, d * w), 1e-8));
  std::ifstream j(json);
  skidflow::Json lin = skidflow::Json::parse(j);
  CHECK(lin.at("A").size() == 2);
  CHECK(lin.at("B").at(0).size() == 1);
  CHECK(lin.at("outputs").at(0).at("name") == "X");
}

TEST_CASE("diagram_linearize refuses an operating time before the start and unknown signals", "[cli][linearize][bad-input]") {
  CommandResult before = RunCommand(kLinearize + " " + kExample + " --at -1");
  CHECK(before.status == 1);
  CHECK_THAT(before.err, Contains("--at: expected a time after the case's start 0 s, got -1"));
  CommandResult unknown = RunCommand(kLinearize + " " + kExample + " --input FF");
  CHECK(unknown.status == 1);
  CHECK_THAT(unknown.err, Contains("--input FF: no signal 'FF' in the case"));
}
