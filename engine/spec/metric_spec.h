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

#include <string>
#include <vector>

#include "engine/core/json_file.h"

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

// Reads a case's "metrics" array (a metrics file named by the case is read, and put in its
// place, by the loader: engine/spec/loader.h). Problems are added to `diagnostics`.
std::vector<MetricSpec> ParseMetrics(const Json& list, const Location& where, Diagnostics& diagnostics);

}  // namespace skidflow
