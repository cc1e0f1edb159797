// The hand-written twin of the brake on line option c computes what the diagrams compute, so
// the engine-overhead benchmark compares the same work.
#include <catch2/catch.hpp>

#include "engine/solvers/rk4.h"
#include "tests/test_support.h"
#include "tools/bench/twin_brake_line.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinRel;

TEST_CASE("the hand-written twin and the diagrams give the same brake and line trajectory", "[twin]") {
  Case c = LoadCase(SourcePath("cases/examples/brake_line_c.json"));
  Model model = Link(c);
  RunResult engine = Simulation(model, c.run, c.record).Run();

  bench::BrakeLineTwin twin(1500, 0.01, 100);
  std::vector<double> x(bench::BrakeLineTwin::kStates), f(x.size());
  twin.InitialState(x.data());
  Rk4Stepper stepper(c.run.dt, twin.size());
  double t = 0.0;
  twin.Derivative(t, x.data(), f.data());
  while (t < c.run.t_end) stepper.Step(twin, t, x, f, c.run.t_end);
  // Same equations, same RK4 step: agreement to rounding (the stiff hydraulics amplify the
  // order-of-operations differences of two codes a little).
  CHECK_THAT(x[5], WithinRel(FinalValue(engine, "PB"), 1e-7));
  CHECK_THAT(x[3], WithinRel(FinalValue(engine, "PCV"), 1e-7));
  CHECK_THAT(x[1], WithinRel(FinalValue(engine, "XP"), 1e-7));
  CHECK_THAT(x[6], WithinRel(FinalValue(engine, "VIN"), 1e-7));
}
