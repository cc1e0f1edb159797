#include "engine/run/simulation.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>

#include "engine/core/error.h"
#include "engine/expr/compile.h"
#include "engine/model/jacobian_pattern.h"
#include "engine/run/mode_settling.h"
#include "engine/run/native_evaluation.h"
#include "engine/run/recorded_units.h"
#include "engine/run/run_limits.h"
#include "engine/run/state_tolerances.h"
#include "engine/run/trim.h"
#include "engine/solvers/registry.h"
#include "engine/spec/run_options.h"

namespace skidflow {

namespace {
// IEEE 754 binary64: the exponent field, its lowest bit, the bit above it.
constexpr std::uint64_t kExponentBits = 0x7ff0000000000000ULL, kExponentOne = 1ULL << 52, kTopBit = 1ULL << 63;
}  // namespace

class Simulation::System : public OdeSystem {
 public:
  System(const Model& model, RunState& state)
      : model_(model), state_(state) {}
  int size() const override { return model_.num_states(); }
  // Built when a solver first asks (only CVODE does): an explicit method never pays for it.
  const JacobianPattern* pattern() const override {
    if (!pattern_) pattern_ = FindJacobianPattern(model_);
    return &*pattern_;
  }
  int num_roots() const override { return model_.num_roots(); }
  // Evaluates the model for the switching functions, and keeps the point: CVODE asks for
  // them at the end of each step, and the simulation then asks for the derivative there.
  // Switching functions of the states alone (limited integrators) need no evaluation: CVODE
  // also asks for them at the points of its root search, where no derivative follows.
  bool roots_evaluate() const override { return model_.roots_read_signals(); }
  void Roots(double t, const double* x, double* g) override {
    if (!model_.roots_read_signals()) {
      model_.Roots(state_, t, x, g);
      return;
    }
    const auto n = static_cast<std::size_t>(model_.num_states());
    scratch_.resize(n + 1);
    Derivative(t, x, scratch_.data());
    model_.Roots(state_, t, x, g);
    root_t_ = t;
    root_x_.assign(x, x + n);
    root_point_valid_ = true;
  }
  // Checks every evaluation, stages included, so that a NaN is traced to the block and the
  // stage where it first appears rather than to the state it later spoils.
  void Derivative(double t, const double* x, double* xdot) override {
    const int n = model_.num_states();
    if (RootPointIs(t, x)) {  // CVODE's last switching functions were at this very point
      std::copy(scratch_.begin(), scratch_.begin() + n, xdot);
      root_point_valid_ = false;
      return;
    }
    root_point_valid_ = false;
    model_.Evaluate(state_, t, x, xdot);
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(xdot[i])) {
        std::string why = model_.DiagnoseNonFinite(state_, t, x);
        throw SimulationError(t, why.empty() ? "a derivative became non-finite" : why);
      }
  }

 private:
  const Model& model_;
  RunState& state_;
  mutable std::optional<JacobianPattern> pattern_;
  bool RootPointIs(double t, const double* x) const {
    return root_point_valid_ && t == root_t_ && std::equal(root_x_.begin(), root_x_.end(), x);
  }
  std::vector<double> scratch_;  // the derivative at the last switching-function point
  std::vector<double> root_x_;
  double root_t_ = 0.0;
  bool root_point_valid_ = false;  // and the run's signals are still those of that point
};

Simulation::Simulation(const Model& model, const RunSettings& run, const RecordSettings& record,
                       const std::vector<MetricSpec>& metrics)
    : model_(model), run_(run), record_(record) {
  CheckRunSettings(run_, record_);  // the settings the stepper gets are the table's, checked
  Diagnostics d;
  if (record_.signals.empty()) {
    record_slots_ = DefaultRecordedSlots(model_);
    for (int slot : record_slots_) record_units_.push_back(model_.signals()[slot].unit);
  } else {
    for (std::size_t i = 0; i < record_.signals.size(); ++i) {
      const RecordedSignalText asked = SplitRecordedSignal(record_.signals[i]);  // "VF:kt"
      int slot = model_.FindSignal(asked.name);
      Location at = record_.where;
      at.pointer += "/signals/" + std::to_string(i);
      if (i < record_.signal_where.size() && !(record_.signal_where[i].file.empty() && record_.signal_where[i].pointer.empty()))
        at = record_.signal_where[i];  // a --record argument
      if (slot < 0) {
        d.Add(at, "no signal '" + asked.name + "' to record" + model_.SignalHint(asked.name));
        continue;
      }
      try {
        record_units_.push_back(RecordingUnit(asked.name, model_.signals()[slot].unit, asked.unit));
        record_slots_.push_back(slot);
      } catch (const std::invalid_argument& e) {
        d.Add(at, e.what());
      }
    }
  }
  if (!run_.stop.empty()) {
    CompileRules rules;
    // t, the time, unless the case has a signal of that name (issue 22: "t >= 30[s]").
    rules.resolve = [&](const std::string& name) {
      std::optional<Expression::Binding> b = model_.BindSignal(name);
      if (b || name != "t") return b;
      stop_uses_time_ = true;
      return std::optional<Expression::Binding>(Expression::Binding{true, 0.0, model_.num_signals(), Dimension::Time()});
    };
    rules.dimensions = CompileRules::Dimensions::kExpect;  // dimensionless
    CompiledExpression c = CompileExpression(run_.stop, rules);
    for (const std::string& n : c.unknown)
      d.Add(run_.stop_where, "the stop condition names '" + n + "', which is no signal of the case" + model_.SignalHint(n));
    if (c.failure == CompiledExpression::Failure::kMismatch)
      d.Add(run_.stop_where, "the stop condition '" + run_.stop + "' has dimension " + c.dimension.dimension.ToString() +
                                 "; it must be a comparison such as VF <= 1[ft/s]");
    else if (!c.problem.empty())
      d.Add(run_.stop_where, c.problem);
    if (c.ok()) {
      stop_ = std::move(c.program);
      has_stop_ = true;
    }
  }
  run_.state_atol = StateTolerances(model_, run_, d);
  d.ThrowIfAny();
  Diagnostics guesses;
  for (const RunSettings::TrimStage& stage : run_.trim) {
    trim_.push_back(TrimStage{ResolveTrim(model_, stage.vary, stage.zero, stage.where), {}});
    for (const auto& [state, text] : stage.guess) {
      Location at = stage.where;
      at.pointer += "/guess/" + state;
      std::vector<int> one = ResolveTrim(model_, {state}, {state}, at).vary;
      CompileRules rules;
      rules.resolve = [&](const std::string& name) { return model_.BindSignal(name); };
      rules.dimensions = CompileRules::Dimensions::kExpect;
      rules.expected = model_.signals()[model_.FindSignal(state)].unit.dimension;
      rules.expected_is = state + " is " + rules.expected.ToString();
      CompiledExpression c = CompileExpression(text, rules);
      for (const std::string& n : c.unknown)
        guesses.Add(at, "the guess names '" + n + "', which is no signal of the case" + model_.SignalHint(n));
      if (!c.problem.empty()) guesses.Add(at, c.problem);
      if (c.ok()) trim_.back().guesses.emplace_back(one.front(), std::move(c.program));
    }
  }
  guesses.ThrowIfAny();
  if (!metrics.empty()) {
    std::vector<std::string> recorded;
    for (int slot : record_slots_) recorded.push_back(model_.signals()[slot].name);
    metrics_ = std::make_unique<Metrics>(model_, metrics, recorded);
  }
}

bool Simulation::StopHolds(const double* y, double t) const {
  if (!has_stop_) return false;
  if (!stop_uses_time_) return stop_.Evaluate(y) != 0.0;
  std::vector<double> with_time(y, y + model_.num_signals());
  with_time.push_back(t);
  return stop_.Evaluate(with_time.data()) != 0.0;
}

void Simulation::Record(double t, const double* y, Recording& recording) const {
  std::vector<double> row;
  row.reserve(record_slots_.size() + 1);
  row.push_back(t);
  for (std::size_t k = 0; k < record_slots_.size(); ++k) row.push_back(record_units_[k].FromInternal(y[record_slots_[k]]));
  recording.rows.push_back(std::move(row));
}

void Simulation::Check(RunState& state, double t, const double* x, const double* f) const {
  // A value is non-finite when its 11 exponent bits are all ones: adding one to the exponent
  // field then carries into the top bit, which no finite value reaches. And, add and or on
  // integers: one pass the compiler vectorizes, with no branch per value.
  auto non_finite = [](const double* v, int count) {
    std::uint64_t carried = 0;
    for (int i = 0; i < count; ++i)
      carried |= (std::bit_cast<std::uint64_t>(v[i]) & kExponentBits) + kExponentOne;
    return (carried & kTopBit) != 0;
  };
  const int n = model_.num_states();
  if (!non_finite(x, n) && !non_finite(f, n) && !non_finite(state.y.data(), model_.num_signals())) return;
  std::string why = model_.DiagnoseNonFinite(state, t, x);
  throw SimulationError(t, why.empty() ? "a value became non-finite" : why);
}

void Simulation::Interpolate(double t, double t0, double t1, double* out) const {
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  for (std::size_t i = 0; i < x0_.size(); ++i)
    out[i] = h00 * x0_[i] + h10 * h * f0_[i] + h01 * x1_[i] + h11 * h * f1_[i];
}

RunResult Simulation::Run() {
  RunState state = model_.NewRunState(run_.t_start);
  return Run(state);
}

RunResult Simulation::Run(RunState& state) {
  RunResult result;
  result.evaluation = "interpreted";
  state.evaluator.reset();
  if (run_.evaluation == "native" && model_.blocks().size() > kMaxNativeBlocks) {
    result.evaluation = "interpreted (native evaluation compiles at most " +
                        std::to_string(kMaxNativeBlocks) + " blocks; this model has " +
                        std::to_string(model_.blocks().size()) + ")";
  } else if (run_.evaluation == "native") {
    // The model's, made now by the first run that asks (the others wait for it).
    auto build_start = std::chrono::steady_clock::now();
    try {
      state.evaluator = UseNativeEvaluation(model_);
    } catch (const std::runtime_error& e) {
      throw InputError({Problem{run_.evaluation_where, e.what()}});
    }
    result.native_build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
    result.evaluation = state.evaluator->made_now() ? "native (compiled now)" : "native (cached)";
  }
  auto wall_start = std::chrono::steady_clock::now();
  Recording& rec = result.recording;
  rec.names.push_back("t");
  rec.units.push_back(ParseUnit("s"));
  for (std::size_t k = 0; k < record_slots_.size(); ++k) {
    rec.names.push_back(model_.signals()[record_slots_[k]].name);
    rec.units.push_back(record_units_[k]);
  }
  const int n = model_.num_states();
  System system(model_, state);
  std::unique_ptr<Stepper> stepper = MakeStepper(run_, n);

  model_.Start(state, run_.t_start);
  double& t = state.t;
  std::vector<double>& x = state.x;
  std::vector<double> f(n);
  x0_.resize(n); f0_.resize(n); x1_.resize(n); f1_.resize(n); scratch_x_.resize(n); scratch_f_.resize(n);
  std::vector<double> y1(state.y.size());  // the signals and the run's numbers
  for (const TrimStage& stage : trim_) {
    if (!stage.guesses.empty()) {
      model_.Evaluate(state, t, x.data(), f.data());
      std::vector<double> values;
      for (const auto& [index, program] : stage.guesses) values.push_back(program.Evaluate(state.y.data()));
      for (std::size_t i = 0; i < values.size(); ++i) x[static_cast<std::size_t>(stage.guesses[i].first)] = values[i];
    }
    result.trim_iterations += Trim(model_, state, stage, t, x);
  }
  state.initial = x;
  model_.Evaluate(state, t, x.data(), f.data());
  ModeSettler modes(model_);
  modes.Settle(state, t, x.data(), f.data());
  Check(state, t, x.data(), f.data());
  Record(t, state.y.data(), rec);
  if (metrics_) metrics_->Update(t, state.y.data());
  const double interval = record_.interval;
  long next_record = 1;
  ChatterGuard chatter(model_, max_mode_rate_);
  RunProgress progress{t, run_.t_start, run_.t_end, 0.0, 0, 0};
  auto watch = [&](bool finished) {  // the monitor, if any: false ends the run
    if (monitor_ == nullptr) return true;
    progress.t = t;
    progress.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    progress.steps = stepper->stats().steps;
    progress.mode_changes = result.mode_changes;
    return monitor_->Continue(progress, finished);
  };
  result.stop_reason = "end time";
  if (StopHolds(state.y.data(), t)) {
    result.stop_reason = "stop condition '" + run_.stop + "' holds at the start";
    result.t_final = t;
  }
  while (result.stop_reason == "end time" && t < run_.t_end) {
    double t_limit = std::min(run_.t_end, model_.NextBreakpoint(state, t));
    x0_ = x;
    f0_ = f;
    const double t0 = t;
    try {
      stepper->Step(system, t, x, f, t_limit);
    } catch (const SimulationError& e) {
      // A step that could not be taken (the step size fell, a NaN in a stage, the solver's
      // own failure) names the states driving it, from the last accepted point.
      throw SimulationError(e.time(), e.detail() + "; the states changing fastest at t = " + FormatNumber(t0, 8) +
                                          " s: " + model_.FastestStates(x0_.data(), f0_.data(), run_.rtol, run_.atol, 3));
    }
    Check(state, t, x.data(), f.data());
    x1_ = x;
    f1_ = f;
    // The signals at the step's end are kept aside only when an evaluation inside the step
    // (the stop's bisection, a recorded instant) is about to overwrite them.
    bool kept = false;
    auto keep_step_end = [&] {
      if (!kept) std::copy(state.y.begin(), state.y.end(), y1.begin());
      kept = true;
    };
    double t_end_of_step = t;
    bool stopping = StopHolds(state.y.data(), t);
    if (stopping) {
      // Bisect on the interpolant for the first instant the condition holds.
      double lo = t0, hi = t;
      for (int k = 0; k < 60 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++k) {
        double mid = 0.5 * (lo + hi);
        keep_step_end();
        Interpolate(mid, t0, t, scratch_x_.data());
        model_.Evaluate(state, mid, scratch_x_.data(), scratch_f_.data());
        ++result.output_evaluations;
        (StopHolds(state.y.data(), mid) ? hi : lo) = mid;
      }
      t_end_of_step = hi;
      result.stop_reason = "stop condition '" + run_.stop + "'";
    }
    // Recorded points inside the step, from the interpolant.
    while (interval > 0.0) {
      double tr = run_.t_start + static_cast<double>(next_record) * interval;
      if (tr >= t_end_of_step - 1e-9 * interval) break;  // at the step's end: recorded below
      keep_step_end();
      Interpolate(tr, t0, t, scratch_x_.data());
      model_.Evaluate(state, tr, scratch_x_.data(), scratch_f_.data());
      ++result.output_evaluations;
      Record(tr, state.y.data(), rec);
      ++next_record;
    }
    if (stopping) {
      Interpolate(t_end_of_step, t0, t, x.data());
      model_.Evaluate(state, t_end_of_step, x.data(), f.data());
      ++result.output_evaluations;
      t = t_end_of_step;
      Record(t, state.y.data(), rec);
      if (metrics_) metrics_->Update(t, state.y.data());
      result.t_final = t;
      break;
    }
    // Modes switch before the step's end is recorded, so a recorded instant shows the values
    // that hold from it on (a step source shows its new value at its switching time).
    if (kept) std::copy(y1.begin(), y1.end(), state.y.begin());
    if (modes.Settle(state, t, x.data(), f.data())) {
      ++result.mode_changes;
      if (chatter.active()) chatter.Note(t, modes.before(), state.modes);
      stepper->Restart();
      Check(state, t, x.data(), f.data());
    }
    bool on_record_time = interval > 0.0 &&
        std::abs(run_.t_start + static_cast<double>(next_record) * interval - t) <= 1e-9 * interval;
    if (interval == 0.0 || on_record_time || t >= run_.t_end) {
      Record(t, state.y.data(), rec);
      if (on_record_time) ++next_record;
    }
    if (metrics_) metrics_->Update(t, state.y.data());
    result.t_final = t;
    if (!watch(false)) {
      // Ended from outside (Ctrl-C): the step's end is the last row (recorded above when it fell
      // on the interval; else recorded now, so the recording reaches where the run got to).
      if (rec.rows.empty() || rec.rows.back()[0] != t) Record(t, state.y.data(), rec);
      result.interrupted = true;
      result.stop_reason = "interrupted at t = " + FormatNumber(t, 8) + " s";
      break;
    }
  }
  if (!result.interrupted) watch(true);
  result.stats = stepper->stats();
  if (metrics_) result.metrics = metrics_->Finish(t, state.y.data(), rec.rows);
  result.final_state = x;
  result.final_signals.assign(state.y.begin(), state.y.begin() + model_.num_signals());
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace skidflow
