#include "engine/run/run_limits.h"

#include "engine/core/error.h"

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

}  // namespace skidflow
