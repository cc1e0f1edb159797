// The numbers an analyst asks of a run (stopping distance, peak pressure, skid cycles, the
// gear load's dominant frequency, the energy balance), declared in the case as metrics of its
// signals and computed on every accepted step, so that they do not depend on the recording.
//
//   {"id": "DIST", "name": "stopping distance", "signal": "XF", "take": "final", "unit": "ft"}
//   "signal" is a signal's name, "t", or an expression of signals ("FF*VF").
//   takes: initial, final, max, min, mean (time average), integral, rising_count (crossings of
//   "level" upward), rising_rate (their mean frequency), dominant_frequency (of the recorded
//   signal, its mean and trend removed, at or above "level" Hz), expr (an expression of earlier metrics' ids).
//   "while": an expression of signals; the metric accumulates only while it holds.
#pragma once

#include <string>
#include <vector>

#include "engine/core/json_file.h"

namespace skidflow {

struct MetricSpec {
  std::string id, name, signal, take, expr, when, unit_text;
  double level = 0.0;
  Location where;
};

// Reads a case's "metrics" array (a metrics file named by the case is read, and put in its
// place, by the loader: engine/spec/loader.h). Problems are added to `diagnostics`.
std::vector<MetricSpec> ParseMetrics(const Json& list, const Location& where, Diagnostics& diagnostics);

}  // namespace skidflow
