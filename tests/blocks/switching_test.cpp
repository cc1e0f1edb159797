// Mode changes located by root-finding (CVODE with the blocks' switching functions): a
// switching function block and a relay switch at the instant their condition changes, not at
// the end of the step that crosses it, so integrals across the jump match the hand values.
#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;

namespace {

RunSettings CvodeWithoutStepLimit(double t_end) {
  RunSettings run;
  run.solver = "cvode";
  run.rtol = 1e-8;
  run.atol = 1e-10;
  run.t_end = t_end;  // and no max_step: a step may span the jump
  return run;
}

}  // namespace

TEST_CASE("a switching function block changes branch where its condition changes", "[blocks][switching]") {
  // Z' = (T < 1 ? 0 : 10) from Z(0) = 0: Z(2) = 10 by hand.
  std::string json = DiagramJson(R"(
    {"id": "t", "type": "clock", "out": "T", "unit": "s"},
    {"id": "r", "type": "function", "out": "R", "unit": "1/s", "expr": "T < 1[s] ? 0 : 10[1/s]", "switching": true},
    {"id": "z", "type": "integrator", "out": "Z", "unit": "1", "in": "R", "initial": 0})");
  RunResult r = RunDiagramText(json, CvodeWithoutStepLimit(2.0));
  CHECK(FinalValue(r, "Z") == Approx(10.0).epsilon(1e-6));
  CHECK(r.mode_changes == 1);
}

TEST_CASE("a relay switches where its input crosses the threshold", "[blocks][switching]") {
  // The relay turns on when T reaches 0.5 s; Z' = R (1/s when on): Z(1) = 0.5 by hand.
  std::string json = DiagramJson(R"(
    {"id": "t", "type": "clock", "out": "T", "unit": "s"},
    {"id": "r", "type": "relay", "out": "R", "unit": "1/s", "in": "T", "on_above": 0.5, "off_below": 0.25,
     "on_value": 1, "off_value": 0},
    {"id": "z", "type": "integrator", "out": "Z", "unit": "1", "in": "R", "initial": 0})");
  RunResult r = RunDiagramText(json, CvodeWithoutStepLimit(1.0));
  CHECK(FinalValue(r, "Z") == Approx(0.5).epsilon(1e-6));
  CHECK(r.mode_changes == 1);
  CHECK(r.stats.root_returns == 1);  // the one crossing, located by CVODE's root-finder
}

TEST_CASE("a switching block needs a comparison choosing between two branches", "[blocks][switching][bad-input]") {
  const std::string input = R"({"name": "U", "unit": "1"})";
  auto block = [](const std::string& expr, const std::string& switching) {
    return R"({"id": "r", "type": "function", "out": "R", "unit": "1", "expr": ")" + expr +
           R"(", "switching": )" + switching + "}";
  };
  std::string not_conditional = LinkErrorOf(DiagramJson(block("2*U", "true"), "", input));
  CHECK_THAT(not_conditional, Catch::Contains("/blocks/0/switching"));
  CHECK_THAT(not_conditional, Catch::Contains("'p < q ? a : b'"));
  std::string equality = LinkErrorOf(DiagramJson(block("U == 0 ? 1 : 2", "true"), "", input));
  CHECK_THAT(equality, Catch::Contains("/blocks/0/switching"));
  std::string not_boolean = LinkErrorOf(DiagramJson(block("U < 0 ? 1 : 2", "\"yes\""), "", input));
  CHECK_THAT(not_boolean, Catch::Contains("/blocks/0/switching"));
  CHECK_THAT(not_boolean, Catch::Contains("expected true or false"));
}
