// The limited integrator's limit, located by every solver: a body decelerating under a
// constant force and a linear drag, its speed limited at 0, reaches the limit at the instant
// the analytic solution gives, and no block it feeds sees a value beyond the limit, in any
// stage.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;

namespace {

// V' = -A - C*V from V0 = 10, A = 2/s, C = 0.5/s: V(t) = (V0 + A/C) exp(-C t) - A/C = 14 exp(-t/2) - 4,
// zero at t* = 2 ln(14/4) = 2 ln 3.5. The distance X = integral of V is 28 (1 - exp(-t*/2)) - 4 t*
// = 20 - 4 t* once stopped. RS = sqrt(V) is NaN for any V below 0, which the simulation checks in
// every evaluation, stages included, and stops on.
const double kLimitTime = 2.0 * std::log(3.5);
const double kStoppedDistance = 20.0 - 4.0 * kLimitTime;

std::string BodyDiagram(const std::string& force_after) {
  return DiagramJson(R"json(
    {"id": "f", "type": "step", "out": "F", "unit": "1/s", "time": 4, "before": -2, "after": )json" + force_after + R"json(},
    {"id": "a", "type": "function", "out": "VD", "unit": "1/s", "expr": "F - 0.5[1/s]*V"},
    {"id": "v", "type": "limited_integrator", "out": "V", "unit": "1", "in": "VD", "lower": 0, "initial": 10},
    {"id": "x", "type": "integrator", "out": "X", "unit": "s", "in": "V", "initial": 0},
    {"id": "r", "type": "function", "out": "RS", "unit": "1", "expr": "sqrt(V)"})json");
}

RunSettings Solver(const std::string& solver) {
  RunSettings run;
  run.solver = solver;
  if (solver == "rk4") {
    run.dt = 0.1;  // t* = 2.5055 lies inside the step from 2.5 to 2.6
  } else {
    run.rtol = 1e-9;
    run.atol = 1e-12;
  }
  run.t_end = 3.5;
  return run;
}

// The time of the first accepted step's end (every one is recorded) at which V is on its limit.
double FirstTimeOnLimit(const RunResult& r) {
  const std::vector<double> v = Column(r, "V");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == 0.0) return r.recording.rows[i][0];
  return -1.0;
}

}  // namespace

TEST_CASE("every solver ends a step where a limited integrator reaches its limit", "[blocks][switching]") {
  for (const std::string solver : {"rk4", "dopri5", "cvode"}) {
    INFO(solver);
    RecordSettings every_step;
    every_step.signals = {"V", "X", "RS"};
    every_step.interval = 0.0;
    RunResult r = RunDiagramText(BodyDiagram("-2"), Solver(solver), every_step);
    // The root is located on the step's interpolant: rk4's cubic Hermite at dt = 0.1 is within
    // about 1e-7 s (h^4/384 of V'''' over |V'| = 2), the adaptive solvers' within their tolerance.
    CHECK_THAT(FirstTimeOnLimit(r), WithinAbs(kLimitTime, 1e-6));
    CHECK(r.mode_changes == 1);  // taken once, held to the end (the input pushes outward)
    // rk4: its local error on exp(-t/2), (h/2)^5/120 = 2.6e-9 of the state 14 per step over 25 steps,
    // is about 1e-6; the adaptive solvers are at rtol 1e-9.
    CHECK_THAT(FinalValue(r, "X"), WithinAbs(kStoppedDistance, solver == "rk4" ? 1e-5 : 1e-6));
    for (double v : Column(r, "V")) CHECK(v >= 0.0);
  }
}

TEST_CASE("a limited integrator let go by its input leaves the limit at once", "[blocks][switching]") {
  // At t = 4 the force turns to +2/s: V' = 2 - V/2 from V = 0, V(t) = 4 (1 - exp(-(t - 4)/2)),
  // V(6) = 4 (1 - 1/e).
  for (const std::string solver : {"rk4", "dopri5", "cvode"}) {
    INFO(solver);
    RunSettings run = Solver(solver);
    run.t_end = 6.0;
    RecordSettings record;
    record.signals = {"V"};
    record.interval = 0.5;
    RunResult r = RunDiagramText(BodyDiagram("2"), run, record);
    CHECK_THAT(FinalValue(r, "V"), WithinAbs(4.0 * (1.0 - std::exp(-1.0)), 1e-6));
    CHECK(Column(r, "V")[7] == 0.0);  // t = 3.5, held
  }
}
