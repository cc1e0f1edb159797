// The metrics of a run, computed on every accepted step from the specs the case declares
// (engine/spec/metric_spec.h: ids, takes, signals, "while"), so that they do not depend on the
// recording.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/expr/expression_program.h"
#include "engine/model/model.h"
#include "engine/spec/metric_spec.h"

namespace skidflow {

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
