// Limits on what one run may cost, checked before it starts: the size of its recording, the
// steps of a fixed-step run, and the model size above which native evaluation is not worth
// its compilation; and, while it runs, the chatter guard.
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/model.h"
#include "engine/spec/case.h"

namespace skidflow {

// The most values (rows times columns) a recording may hold unless the user allows more:
// 2e7 doubles are 160 MB in memory and about 300 MB of CSV. The F-111 stop records 1.7e5
// (9,850 rows of 17 columns).
inline constexpr double kMaxRecordedValues = 2e7;

// Above this many blocks a model is evaluated interpreted even if native evaluation is asked
// for: g++ -O2 took 321 s and 1.3 GB on a 100,000-block chain (issue 23); the F-111 system,
// 139 blocks, compiles in 0.4 s.
inline constexpr std::size_t kMaxNativeBlocks = 5000;

// The most steps a fixed-step run (rk4) may take unless the user allows more: about 20 minutes
// of the F-111 flywheel system interpreted (12 us a step here: 20,000 steps of rk4 at dt 1e-5
// in 0.25 s). The repository's rk4 case, brake_line_c, takes 25,000.
inline constexpr double kMaxFixedSteps = 1e8;

// Why a fixed-step run would take more than `max_steps` steps, or "" (also for a solver whose
// step is not fixed).
std::string FixedStepWorkProblem(const RunSettings& run, double max_steps);

// The most simulated time a variable-step run (dopri5, cvode) may cover unless the user allows
// more: its steps cannot be counted before it runs, so its span is bounded instead. One hour,
// 24 times the longest run of the repository (the touchdown study's 150 s; an aircraft stop
// lasts under 100 s); the F-111 flywheel stop takes about 9,850 steps in 60 s.
inline constexpr double kMaxVariableStepSpan = 3600.0;  // s

// Why a variable-step run (dopri5, cvode) would cost too much to start, or "" (also for rk4):
// it would take at least (t_end - t_start)/max_step steps, more than `max_steps`, or it covers
// more than `max_span` seconds of simulated time.
std::string VariableStepWorkProblem(const RunSettings& run, double max_steps, double max_span);

// The rows a run records at most: one per interval, or, recording every step, one per step
// where the step is fixed (rk4's dt) or bounded (max_step); -1 if there is no bound to tell.
double EstimatedRecordedRows(const RunSettings& run, const RecordSettings& record);

// Why recording `columns` signals (with the time) would exceed `max_values`, or "".
std::string RecordingSizeProblem(const RunSettings& run, const RecordSettings& record,
                                 std::size_t columns, double max_values);

// The chatter guard: a run whose mode changes (accepted steps after which some block
// switched) exceed `max_rate` per simulated second, counted over the last kChatterWindow of
// simulated time and at least kChatterMinimum of them, is stopped with a SimulationError naming
// the time, the rate and the blocks that switched most. A bound of 0 turns it off.
inline constexpr double kChatterWindow = 0.1;  // s of simulated time
inline constexpr long kChatterMinimum = 50;
// The default bound: over a hundred times an antiskid's own switching. On-off cycling at 1-4 Hz
// (domain notes, electrical on-off) switches at most 8 times a second; the F-111 stops switch
// at most 59 times in 15 s (on-off mechanical, dry).
inline constexpr double kMaxModeRate = 1000.0;  // per simulated second

class ChatterGuard {
 public:
  ChatterGuard(const Model& model, double max_rate);
  bool active() const { return max_rate_ > 0.0 && !blocks_.empty(); }
  // After UpdateModes switched something at time t: `before` and `after` are the mode arrays.
  // Throws SimulationError when the rate is exceeded.
  void Note(double t, const std::vector<double>& before, const std::vector<double>& after);

 private:
  double max_rate_;
  std::vector<const Block*> blocks_;          // the blocks with modes
  std::deque<std::pair<double, std::vector<int>>> window_;  // time, the blocks (indices) that switched
};

}  // namespace skidflow
