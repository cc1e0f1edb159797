#include "engine/run/run_limits.h"

#include <algorithm>

#include "engine/core/error.h"
#include "engine/run/mode_settling.h"

namespace skidflow {

double EstimatedRecordedRows(const RunSettings& run, const RecordSettings& record) {
  const double span = run.t_end - run.t_start;
  double step = record.interval;
  if (step <= 0.0) step = run.solver == "rk4" ? run.dt : run.max_step;
  if (!(step > 0.0)) return -1.0;
  return span / step + 1.0;
}

std::string RecordingSizeProblem(const RunSettings& run, const RecordSettings& record,
                                 std::size_t columns, double max_values) {
  const double rows = EstimatedRecordedRows(run, record);
  const double values = rows * static_cast<double>(columns);
  if (rows < 0.0 || values <= max_values) return "";
  return "the recording would hold about " + FormatNumber(values, 3) + " values (" +
         FormatNumber(rows, 3) + " rows of " + std::to_string(columns) + " columns, from t_end " +
         FormatNumber(run.t_end) + " s at " +
         (record.interval > 0.0 ? "the interval " + FormatNumber(record.interval) + " s"
                                : "every step") +
         "), more than the " + FormatNumber(max_values, 3) +
         " allowed: record fewer signals or at a longer interval, or allow more with --max-recorded-values";
}

std::string FixedStepWorkProblem(const RunSettings& run, double max_steps) {
  if (run.solver != "rk4" || !(run.dt > 0.0)) return "";
  const double steps = (run.t_end - run.t_start) / run.dt;
  if (steps <= max_steps) return "";
  return "rk4 would take about " + FormatNumber(steps, 3) + " steps (from t_start " + FormatNumber(run.t_start) +
         " s to t_end " + FormatNumber(run.t_end) + " s at dt " + FormatNumber(run.dt) + " s), more than the " +
         FormatNumber(max_steps, 3) + " allowed: take a longer dt or a shorter run, or allow more with --max-fixed-steps";
}

std::string VariableStepWorkProblem(const RunSettings& run, double max_steps, double max_span) {
  if (run.solver == "rk4") return "";
  const double span = run.t_end - run.t_start;
  const std::string from = "from t_start " + FormatNumber(run.t_start) + " s to t_end " + FormatNumber(run.t_end) + " s";
  if (run.max_step > 0.0 && span / run.max_step > max_steps)
    return run.solver + " would take at least " + FormatNumber(span / run.max_step, 3) + " steps (" + from +
           " at max_step " + FormatNumber(run.max_step) + " s), more than the " + FormatNumber(max_steps, 3) +
           " allowed: take a longer max_step or a shorter run, or allow more with --max-fixed-steps";
  if (span > max_span)
    return run.solver + " would simulate " + FormatNumber(span, 3) + " s (" + from + "), more than the " +
           FormatNumber(max_span) + " s allowed for a variable-step run, whose steps cannot be counted before it "
           "runs: take a shorter t_end, or allow more with --max-span (or bound the wall-clock time with --max-wall)";
  return "";
}

ChatterGuard::ChatterGuard(const Model& model, double max_rate) : max_rate_(max_rate) {
  for (const auto& b : model.blocks())
    if (b->num_modes() > 0) blocks_.push_back(b.get());
}

void ChatterGuard::Note(double t, const std::vector<double>& before, const std::vector<double>& after) {
  std::vector<int> switched;
  for (std::size_t k = 0; k < blocks_.size(); ++k)
    if (ModesDiffer(*blocks_[k], before, after)) switched.push_back(static_cast<int>(k));
  window_.emplace_back(t, std::move(switched));
  while (!window_.empty() && window_.front().first < t - kChatterWindow) window_.pop_front();
  const long changes = static_cast<long>(window_.size());
  const double span = std::min(kChatterWindow, t - window_.front().first);
  if (changes < kChatterMinimum || static_cast<double>(changes) <= max_rate_ * kChatterWindow) return;
  // The blocks that switched most in the window, at most three.
  std::vector<long> counts(blocks_.size(), 0);
  for (const auto& [when, which] : window_)
    for (int k : which) ++counts[static_cast<std::size_t>(k)];
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < counts.size(); ++k)
    if (counts[k] > 0) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return counts[a] > counts[b]; });
  std::string which;
  for (std::size_t i = 0; i < order.size() && i < 3; ++i)
    which += std::string(i ? "; " : "") + Model::Describe(*blocks_[order[i]]) + " " + std::to_string(counts[order[i]]) + " times";
  if (which.empty()) which = "no block's mode (a state reset by a limit)";
  throw SimulationError(
      t, "chatter: " + std::to_string(changes) + " mode changes in the last " + FormatNumber(span, 3) +
             " s of simulated time, above the bound of " + FormatNumber(max_rate_) + " per simulated second (" +
             FormatNumber(max_rate_ * kChatterWindow) + " in " + FormatNumber(kChatterWindow) + " s); switching: " + which +
             ". A switching block without hysteresis, or a tolerance too loose to resolve its switching: tighten "
             "rtol, or raise the bound with --max-mode-rate (0: no guard)");
}

}  // namespace skidflow
