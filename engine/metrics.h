// The numbers an analyst asks of a run (stopping distance, peak pressure, skid cycles, the
// gear load's dominant frequency, the energy balance), declared in the case as metrics of its
// signals and computed on every accepted step, so that they do not depend on the recording.
//
//   {"id": "DIST", "name": "stopping distance", "signal": "XF", "take": "final", "unit": "ft"}
//   "signal" is a signal's name, "t", or an expression of signals ("FF*VF").
//   takes: initial, final, max, min, mean (time average), integral, rising_count (crossings of
//   "level" upward), rising_rate (their mean frequency), dominant_frequency (of the recorded
//   signal, its mean and cubic trend removed, at or above "level" Hz; "bands" name the modes it may
//   find), expr (an expression of earlier metrics' ids), equivalent_fraction (the constant
//   fraction eta of the deceleration "signal" that, added to the deceleration "other", stops
//   from the run's first to its last "speed" in the distance of the earlier metric "target":
//   the integral of v dv/(other + eta*signal) over the run's speeds, solved for eta).
//   "while": an expression of signals; the metric accumulates only while it holds.
//   "report_if" (an expression of this and earlier metrics) and "report": a line the summary
//   says when it holds. "stop_only": a metric of a stop, withheld when the run ends without
//   meeting its stop condition; "not_stopped_say": said after its value in the summary's
//   "did not stop" line.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/expression_program.h"
#include "engine/json_file.h"
#include "engine/model.h"

namespace skidflow {

struct FrequencyBand {
  std::string name;
  double from = 0.0, to = 0.0;  // Hz
};

struct MetricSpec {
  std::string id, name, signal, take, expr, when, unit_text;
  std::string other, speed, target;  // equivalent_fraction
  std::string report_if, report;
  bool stop_only = false;
  std::string not_stopped_say;
  std::vector<FrequencyBand> bands;  // dominant_frequency
  double level = 0.0;
  Location where;
};

// Reads a "metrics" value: an inline array, or a path (relative to the case) to a JSON file
// holding the array. Problems are added to `diagnostics`.
std::vector<MetricSpec> ParseMetrics(const Json& value, const Location& where, const std::string& case_path,
                                     Diagnostics& diagnostics);

struct MetricValue {
  std::string id, name;
  double value;  // in `unit`
  Unit unit;
  std::string note;  // the spec's report when its report_if holds; the band a frequency lies in
  bool stop_only = false;
  std::string not_stopped_say;
};

class Metrics {
 public:
  // Resolves signals, units and expressions against the model; throws InputError.
  Metrics(const Model& model, const std::vector<MetricSpec>& specs, const std::vector<std::string>& recorded);
  ~Metrics();
  // Called at the start and after every accepted step with the signals at t.
  void Update(double t, const double* y);
  // Finishes the run: (t_end, y_end) are the time and signals at its end; `rows` is the
  // recording (time first, then the recorded signals in the order given to the constructor),
  // for dominant frequencies.
  std::vector<MetricValue> Finish(double t_end, const double* y_end, const std::vector<std::vector<double>>& rows);
  bool empty() const { return items_.empty(); }

 private:
  struct Item;
  void CompileFraction(Item& item, const Dimension& signal_dimension, const Model& model, Diagnostics& d) const;
  void CompileReport(Item& item, Diagnostics& d) const;
  std::vector<std::unique_ptr<Item>> items_;
};

}  // namespace skidflow
