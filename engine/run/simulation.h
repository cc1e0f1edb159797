// Running a linked model: steps the solver, lets modes switch between steps, lands on
// breakpoints, records the chosen signals at an interval independent of the step, and stops
// at the end time or where the stop condition first holds (located by bisection on the
// step's interpolant).
//
// A Simulation runs a const Model in a RunState of its own, so that several simulations (one
// per thread) may run one linked model at once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/spec/case.h"
#include "engine/expr/expression_program.h"
#include "engine/model/model.h"
#include "engine/solvers/stepper.h"
#include "engine/run/metrics.h"
#include "engine/run/run_limits.h"
#include "engine/run/run_monitor.h"
#include "engine/run/trim.h"

namespace skidflow {

struct Recording {
  std::vector<std::string> names;  // "t", then the signals
  std::vector<Unit> units;         // the units values are written in
  std::vector<std::vector<double>> rows;  // each: time, then values in `units`
};

struct RunResult {
  Recording recording;
  double t_final = 0.0;
  std::string stop_reason;
  StepperStats stats;
  long output_evaluations = 0;  // evaluations made for recording and locating the stop
  long mode_changes = 0;        // accepted steps after which some block switched mode
  bool interrupted = false;     // ended early by the run's monitor (Ctrl-C): what was recorded so far
  double wall_seconds = 0.0;  // the run itself, after any native code was built
  std::string evaluation;     // "interpreted", "native (compiled now)" or "native (cached)"
  double native_build_seconds = 0.0;
  int trim_iterations = 0;  // Newton iterations of the starting equilibrium (0: none asked)
  std::vector<double> final_state;
  std::vector<double> final_signals;  // internal units, every slot
  std::vector<MetricValue> metrics;
};

// Whether the run ended because its case's stop condition held (not at t_end).
inline bool MetStopCondition(const RunResult& result) {
  return result.stop_reason.rfind("stop condition", 0) == 0;
}

class Simulation {
 public:
  // Checks the settings (CheckRunSettings), compiles the stop condition and resolves the
  // recorded signals; throws InputError.
  Simulation(const Model& model, const RunSettings& run, const RecordSettings& record,
             const std::vector<MetricSpec>& metrics = {});
  // Runs from a fresh run state of the model (Model::NewRunState).
  RunResult Run();
  // The columns of the recording: the time and each recorded signal.
  std::size_t recorded_columns() const { return record_slots_.size() + 1; }
  // Called after every accepted step (engine/run/run_monitor.h); nullptr for none. Not owned.
  void set_monitor(RunMonitor* monitor) { monitor_ = monitor; }
  // The chatter guard's bound, mode changes per simulated second (engine/run/run_limits.h:
  // kMaxModeRate unless set); 0 for no guard.
  void set_max_mode_rate(double rate) { max_mode_rate_ = rate; }
  // Runs from state.initial (which Model::SetInitialValues may have set for this run alone).
  // Leaves in `state` the run's end (time, states, signals, modes, counters), and in
  // state.initial the state it started from after the trim. Evaluates natively if the run
  // settings ask it, through the model's evaluator (UseNativeEvaluation: the first run to
  // ask makes it), else block by block.
  RunResult Run(RunState& state);

 private:
  class System;
  void Record(double t, const double* y, Recording& recording) const;
  void Check(RunState& state, double t, const double* x, const double* f) const;
  // The stop condition on the signals y at time t.
  bool StopHolds(const double* y, double t) const;
  // Hermite cubic through (t0, x0, f0) and (t1, x1, f1) at t.
  void Interpolate(double t, double t0, double t1, double* out) const;

  const Model& model_;
  RunSettings run_;
  RecordSettings record_;
  std::vector<int> record_slots_;
  std::vector<Unit> record_units_;  // each recorded signal's: its declared unit unless asked
  bool has_stop_ = false;
  bool stop_uses_time_ = false;  // it names t, bound to the slot after the signals
  ExpressionProgram stop_;
  struct TrimStage : TrimProblem {
    std::vector<std::pair<int, ExpressionProgram>> guesses;  // state index, starting value
  };
  std::vector<TrimStage> trim_;  // solved in order
  std::unique_ptr<Metrics> metrics_;
  RunMonitor* monitor_ = nullptr;
  double max_mode_rate_ = kMaxModeRate;
  std::vector<double> x0_, f0_, x1_, f1_, scratch_x_, scratch_f_;
};

}  // namespace skidflow
