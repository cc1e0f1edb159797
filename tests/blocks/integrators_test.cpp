// integrator, limited integrator and lag.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("an integrator's initial value may be an expression of parameters", "[blocks]") {
  // XP0 = SB1/2 with SB1 = 1.55 in^3 / 13.3 in^2.
  std::string json = DiagramJson(R"(
    {"id": "v", "type": "constant", "out": "XPD", "unit": "in/s", "value": 0},
    {"id": "x", "type": "integrator", "out": "XP", "unit": "in", "in": "XPD", "initial": "VD/ABP/2"})",
    R"("VD": {"value": 1.55, "unit": "in^3", "source": "1.16"}, "ABP": {"value": 13.3, "unit": "in^2", "source": "1.12"})");
  Model m = LinkDiagramText(json);
  std::vector<double> x(1);
  m.InitialState(x.data());
  CHECK_THAT(x[0], WithinRel(1.55 / 13.3 / 2, 1e-14));
}

TEST_CASE("a limited integrator clamps at its limits and releases", "[blocks]") {
  // The input is +1 until t = 2, then -1. From 0, the state would reach 2 at t = 2 but is
  // held at the upper limit 1 from t = 1; it then falls at once (no wind-up) to reach the
  // lower limit -0.5 at t = 3.5 and stays there.
  std::string json = DiagramJson(R"(
    {"id": "u", "type": "step", "out": "U", "unit": "1/s", "time": 2, "before": 1, "after": -1},
    {"id": "x", "type": "limited_integrator", "out": "X", "unit": "1", "in": "U", "lower": -0.5, "upper": 1})");
  RunSettings run;
  run.solver = "rk4";
  run.dt = 0.01;
  run.t_end = 5.0;
  RecordSettings record;
  record.signals = {"X"};
  record.interval = 0.5;
  RunResult r = RunDiagramText(json, run, record);
  std::vector<double> x = Column(r, "X");
  CHECK_THAT(x[1], WithinAbs(0.5, 1e-12));   // t = 0.5, free
  CHECK_THAT(x[2], WithinAbs(1.0, 1e-12));   // t = 1.0, at the limit
  CHECK_THAT(x[4], WithinAbs(1.0, 1e-12));   // t = 2.0, still held
  CHECK_THAT(x[5], WithinAbs(0.5, 1e-9));    // t = 2.5, released at once
  CHECK_THAT(x[7], WithinAbs(-0.5, 1e-9));   // t = 3.5, at the lower limit
  CHECK_THAT(x[10], WithinAbs(-0.5, 1e-12)); // t = 5.0, held
}

TEST_CASE("a limited integrator rejects limits and initial values that do not fit", "[blocks][bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "x", "type": "limited_integrator", "out": "X", "unit": "1", "in": "U",
      "lower": 1, "upper": 0}, {"id": "u", "type": "constant", "out": "U", "unit": "1/s", "value": 0})")),
             Contains("the upper limit must be above the lower limit"));
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "x", "type": "limited_integrator", "out": "X", "unit": "1", "in": "U",
      "lower": 0, "upper": 1, "initial": 2}, {"id": "u", "type": "constant", "out": "U", "unit": "1/s", "value": 0})")),
             Contains("the initial value lies outside [lower, upper]"));
}

TEST_CASE("a first-order lag reaches 63.2 % of a step at t = tau", "[blocks]") {
  // y = 1 - exp(-t/tau): at t = tau, 1 - 1/e = 0.63212.
  std::string json = DiagramJson(R"(
    {"id": "u", "type": "constant", "out": "U", "unit": "psi", "value": 1},
    {"id": "l", "type": "lag", "out": "Y", "unit": "psi", "in": "U", "tau": 0.2})");
  RunSettings run;
  run.rtol = 1e-10;
  run.atol = 1e-12;
  run.t_end = 0.2;
  RunResult r = RunDiagramText(json, run);
  CHECK_THAT(FinalValue(r, "Y"), WithinRel(1.0 - std::exp(-1.0), 1e-8));
}
