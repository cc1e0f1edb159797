// Watching a run as it goes (issue 22): a monitor the Simulation calls after every accepted
// step, which may show progress (diagram_run's progress line) and may end the run early
// (Ctrl-C), its recording so far kept.
#pragma once

namespace skidflow {

// Where a run is, for a progress line.
struct RunProgress {
  double t = 0.0, t_start = 0.0, t_end = 0.0;  // simulated time, s
  double wall_seconds = 0.0;                   // since the run's start
  long steps = 0;                              // accepted steps
  long mode_changes = 0;
};

class RunMonitor {
 public:
  virtual ~RunMonitor() = default;
  // After every accepted step (and once at the end, `finished`); false ends the run there, its
  // recording kept and marked partial (RunResult::interrupted). Called from the run's thread.
  virtual bool Continue(const RunProgress& progress, bool finished) = 0;
};

}  // namespace skidflow
