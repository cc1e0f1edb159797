// Running a study: its cases loaded once, every factor checked against them before anything
// runs, then one row per design point (engine/study/design.h), on threads.
//
// Per-run values. A parameter is folded into the linked model's blocks at link time, so a run
// with its own parameter values is linked anew (Link with the run's overrides, exactly what
// diagram_run --set does, hence the same bits); the native library is not compiled again,
// since its source holds the model's structure and every number comes from its constant array
// (engine/run/native_evaluation.h): every run after the first of a case finds it in the cache.
// A scale factor multiplies a lookup block's table values (a copy of its diagram for the run).
// A run option ("run.t_end") is applied as diagram_run's flag is (ApplyCommandLineOptions,
// engine/spec/run_options.h): the same check, so an explicit value is used or refused.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/spec/case.h"
#include "engine/study/design.h"
#include "engine/study/study_spec.h"

namespace skidflow {

struct MetricColumn {
  std::string id, name, unit;  // unit: the spec's ("" where it takes the signal's)
};

struct StudyRow {
  std::size_t index = 0;
  std::vector<std::optional<FactorValue>> inputs;  // as the design point
  // "stopped"; "did not stop" (its stop's metrics withheld); "ended" (a case without a stop
  // condition); "failed", with the error's message.
  std::string status;
  std::string message;
  std::vector<std::optional<double>> metrics;  // per metric column; nothing if withheld or absent
  double wall_seconds = 0.0;
};

class Study {
 public:
  // Loads the case(s) and checks every factor against each: a parameter's name, unit and
  // values (by linking the case at each listed value, a range's ends, a distribution's
  // centre), a scale factor's lookup blocks. Then builds each case's native code once.
  // Throws InputError listing every problem, each at its pointer in the study file.
  explicit Study(StudySpec spec);
  ~Study();

  const StudySpec& spec() const { return spec_; }
  const std::vector<RunPoint>& points() const { return points_; }
  const std::vector<MetricColumn>& metrics() const { return metrics_; }
  // What the run options change besides themselves, found by the check (a case's dt not carried
  // over to another solver), once each with the case: for the user, before the runs.
  const std::vector<std::string>& notes() const { return notes_; }
  // Every input file -> its text's fingerprint: the study file and each file its cases read
  // (Case::file_hashes: the case, the cases it extends, its metrics file, the diagrams).
  std::map<std::string, std::string> FileHashes() const;
  // Runs one point; a failure (an input the linker refuses, a solver error) is a row.
  StudyRow Run(const RunPoint& point) const;
  // Runs the points numbered `which` on `jobs` threads; `done` is called with each row (one
  // call at a time, in the order they finish). Once `stop` holds, no more runs start; those
  // going finish.
  void RunAll(const std::vector<std::size_t>& which, int jobs, const std::function<void(const StudyRow&)>& done,
              const std::atomic<bool>& stop) const;
  // The same for the points `next` hands out (called by one thread at a time, after that
  // thread's last row went to `done`) until it gives none: e.g. the runs MPI's rank 0 deals.
  void RunAll(const std::function<std::optional<std::size_t>()>& next, int jobs,
              const std::function<void(const StudyRow&)>& done, const std::atomic<bool>& stop) const;

 private:
  struct Prepared;  // a case with its file, the runs' base
  const Prepared& CaseOf(const RunPoint& point) const;
  Case RunCase(const RunPoint& point, std::vector<ValueOverride>& overrides) const;
  void Check();
  void CheckRunOptions(Diagnostics& d);

  StudySpec spec_;
  std::vector<RunPoint> points_;
  std::vector<std::unique_ptr<Prepared>> cases_;
  std::vector<MetricColumn> metrics_;
  std::vector<std::string> notes_;
};

}  // namespace skidflow
