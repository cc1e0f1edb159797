// Switching at one instant (engine/run/mode_settling.h): a switch that carries a jump to
// another switching block's input switches that block at the same instant, not a step later
// (issue 18: the left and right solenoids of the 6-degree F-111 switched 2.4e-6 s apart after
// latches 5e-11 s apart, the step after the latch deciding when each followed).
#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;

namespace {
// A latch set at T = 0.5 s drives a current of 100 (a step at the latch's instant), which
// pulls in a solenoid at 50: by hand both switch at 0.5 s, and the solenoid's integral Y is
// t - 0.5 s after it.
const std::string kLatchAndSolenoid = DiagramJson(R"json(
  {"id": "c", "type": "clock", "out": "T", "unit": "s"},
  {"id": "latch", "type": "relay", "out": "REL", "unit": "1", "in": "T", "on_above": 0.5, "off_below": 0.4, "on_value": 1, "off_value": 0},
  {"id": "current", "type": "function", "out": "IV", "unit": "1", "expr": "REL*100"},
  {"id": "solenoid", "type": "relay", "out": "SOL", "unit": "1", "in": "IV", "on_above": 50, "off_below": 10, "on_value": 1, "off_value": 0},
  {"id": "y", "type": "integrator", "out": "Y", "unit": "s", "in": "SOL", "initial": 0})json");

// The first recorded time at which `column` is 1.
double FirstOn(const Recording& r, std::size_t column) {
  for (const std::vector<double>& row : r.rows)
    if (row[column] == 1.0) return row[0];
  return -1.0;
}
}  // namespace

TEST_CASE("a switch that steps another switching block's input switches it at the same instant", "[simulation][modes]") {
  Model m = LinkDiagramText(kLatchAndSolenoid);
  for (const std::string solver : {"cvode", "rk4"}) {
    RunSettings run;
    run.solver = solver;
    run.dt = 0.01;
    run.t_end = 2.0;
    RecordSettings record;
    record.signals = {"REL", "SOL", "Y"};
    RunResult r = Simulation(m, run, record).Run();
    INFO(solver << ": latch on at " << FirstOn(r.recording, 1) << " s, solenoid at " << FirstOn(r.recording, 2) << " s");
    // The solenoid pulls in at the latch's instant, not at the end of the step after it.
    CHECK(FirstOn(r.recording, 2) == FirstOn(r.recording, 1));
    // CVODE locates the latch's root at 0.5 s; rk4 steps onto it (0.5 is a multiple of dt,
    // up to the rounding of fifty summed steps).
    CHECK_THAT(FirstOn(r.recording, 1), WithinAbs(0.5, 1e-9));
    CHECK_THAT(r.recording.rows.back()[3], WithinAbs(2.0 - 0.5, 1e-9));
  }
}
