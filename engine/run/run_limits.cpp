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

}  // namespace skidflow
