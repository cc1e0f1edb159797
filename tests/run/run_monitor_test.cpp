// Watching a run (issue 22): the chatter guard, and a monitor that ends a run early.
#include <catch2/catch.hpp>

#include "engine/run/run_limits.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {

// A sliding-mode loop: X' = U, U = -1 once X >= 1e-4 and +1 once X <= -1e-4 (a relay with a
// hysteresis of 2e-4). From X = 0, U = +1, X reaches 1e-4 at t = 1e-4 s, then crosses the
// band (2e-4) at a rate of 1 every 2e-4 s: 5000 mode changes per simulated second.
const std::string kChatter = DiagramJson(R"(
  {"id": "R.1", "type": "relay", "out": "U", "unit": "1/s", "in": "X", "on_above": 1e-4, "off_below": -1e-4,
   "on_value": -1, "off_value": 1},
  {"id": "R.2", "type": "integrator", "out": "X", "unit": "1", "in": "U"})");

RunSettings Rk4(double t_end) {
  RunSettings run;
  run.solver = "rk4";
  run.dt = 1e-5;
  run.t_end = t_end;
  return run;
}

class StopAfter : public RunMonitor {
 public:
  explicit StopAfter(long steps) : steps_(steps) {}
  bool Continue(const RunProgress& p, bool finished) override {
    last = p;
    finished_calls += finished ? 1 : 0;
    return p.steps < steps_;
  }
  RunProgress last;
  int finished_calls = 0;

 private:
  long steps_;
};

}  // namespace

TEST_CASE("the chatter guard stops a run switching faster than its bound and names the block", "[run][chatter]") {
  Model m = LinkDiagramText(kChatter);
  Simulation sim(m, Rk4(1.0), RecordSettings{});
  try {
    sim.Run();
    FAIL("the chattering run was not stopped");
  } catch (const SimulationError& e) {
    // The default bound, 1000 per second, allows 100 changes in the 0.1 s window: the 101st,
    // at about t = 1e-4 + 100 * 2e-4 = 0.0201 s, trips it. A switch comes at the first step at
    // or past its threshold, so each change is up to two steps of 1e-5 s late (the overshoot
    // past the last threshold, and the rounding of the summed steps).
    CHECK(e.time() >= 0.0201 - 1e-9);
    CHECK(e.time() <= 0.0201 + 101 * 2e-5);
    CHECK_THAT(e.what(), Contains("chatter: 101 mode changes in the last") &&
                             Contains("above the bound of 1000 per simulated second (100 in 0.1 s)") &&
                             Contains("block R.1") && Contains("[relay -> U] 101 times") &&
                             Contains("--max-mode-rate"));
  }
}

TEST_CASE("the chatter guard lets a run switching below its bound finish, and 0 turns it off", "[run][chatter]") {
  Model m = LinkDiagramText(kChatter);
  Simulation below(m, Rk4(0.3), RecordSettings{});
  below.set_max_mode_rate(6000.0);  // above the loop's 5000 per second
  RunResult r = below.Run();
  CHECK(r.t_final == Approx(0.3));
  // About 0.3 * 5000 = 1500 changes, fewer as each is up to two steps late (20 to 22 steps a
  // crossing): 0.3 / 2.2e-4 = 1363 at the fewest.
  CHECK(r.mode_changes >= 1363);
  CHECK(r.mode_changes <= 1501);
  Simulation off(m, Rk4(0.3), RecordSettings{});
  off.set_max_mode_rate(0.0);
  CHECK(off.Run().mode_changes == r.mode_changes);
}

TEST_CASE("a monitor that says stop ends the run, the recording so far kept and marked", "[run][monitor]") {
  Model m = LinkDiagramText(kChatter);
  RecordSettings record;
  record.signals = {"X"};
  Simulation sim(m, Rk4(1.0), record);
  sim.set_max_mode_rate(0.0);
  StopAfter monitor(10);
  sim.set_monitor(&monitor);
  RunResult r = sim.Run();
  CHECK(r.interrupted);
  CHECK_THAT(r.stop_reason, Contains("interrupted at t = 0.0001 s"));
  CHECK(r.t_final == Approx(10 * 1e-5));
  // Every step recorded: the start and ten steps, the last at the time the run ended.
  REQUIRE(r.recording.rows.size() == 11);
  CHECK(r.recording.rows.back()[0] == r.t_final);
  CHECK(monitor.last.steps == 10);
  CHECK(monitor.finished_calls == 0);
  // Run to its end, the monitor is told once that it finished.
  StopAfter never(1 << 30);
  Simulation whole(m, Rk4(0.001), record);
  whole.set_monitor(&never);
  whole.set_max_mode_rate(0.0);
  CHECK_FALSE(whole.Run().interrupted);
  CHECK(never.finished_calls == 1);
  CHECK(never.last.t == Approx(0.001));
}
