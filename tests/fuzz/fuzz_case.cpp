// libFuzzer target: the whole case pipeline on any bytes, as diagram_run meets them: a case
// (its modules' paths relative to the repository's cases/ folder, so the seeds link the real
// diagrams) or a diagram alone, parsed, linked, and run briefly. Input errors (InputError),
// run-time errors (SimulationError) and the limits' refusals are answers; anything else (a
// crash, a sanitizer report, another exception, a hang) is a finding.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/model/linker.h"
#include "engine/run/run_limits.h"
#include "engine/run/simulation.h"
#include "engine/spec/case.h"
#include "engine/spec/diagram.h"
#include "engine/spec/loader.h"
#include "engine/spec/loader_cache.h"

using namespace skidflow;

namespace {

// A short run, interpreted: the fuzzer looks for crashes, not for long simulations, and a
// native build would spend seconds in the compiler per input. 1 ms still takes every block
// through trim, the first steps and the metrics; the run's length adds nothing a crash needs.
void RunBriefly(Case& c) {
  c.run.evaluation = "interpreted";
  c.run.t_end = std::min(c.run.t_end, c.run.t_start + 0.001);
  if (c.run.solver == "rk4") c.run.dt = std::max(c.run.dt, 1e-4);
  c.run.max_step = 0.0;
  Model model = Link(c);
  Simulation simulation(model, c.run, c.record, c.metrics);
  if (!RecordingSizeProblem(c.run, c.record, simulation.recorded_columns(), 1e5).empty()) return;
  (void)simulation.Run();
}

// The loader reads a case from its file, and its modules, metrics and base case relative to
// it: the input is written at ROOT/cases/f111/input.json, where ROOT/diagrams and
// ROOT/cases/diagrams link to the repository's diagrams (the seeds' "../../diagrams/..." and
// "../diagrams/..."), ROOT/cases/metrics to its metrics and ROOT/cases/f111/base.json to the
// flywheel system's base (what "extends": "base.json" names).
std::string InputPath() {
  namespace fs = std::filesystem;
  const fs::path source = SKIDFLOW_SOURCE_DIR, root = "/tmp/skidflow-fuzz-" + std::to_string(getpid());
  std::error_code ec;
  fs::create_directories(root / "cases" / "f111", ec);
  fs::create_directory_symlink(source / "diagrams", root / "diagrams", ec);
  fs::create_directory_symlink(source / "diagrams", root / "cases" / "diagrams", ec);
  fs::create_directory_symlink(source / "cases" / "metrics", root / "cases" / "metrics", ec);
  fs::create_symlink(source / "cases" / "f111" / "base.json", root / "cases" / "f111" / "base.json", ec);
  return (root / "cases" / "f111" / "input.json").string();
}

}  // namespace

// The input is parsed first, and written for the loader only if it is JSON (most mutations
// are not); the loader then reads it and every file it names through one cache kept for the
// whole run, so that the repository's diagrams are parsed once, not once per input, and the
// input itself once (the cache takes this parse of it).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = InputPath();
  static LoaderCache cache;
  try {
    const std::string text(reinterpret_cast<const char*>(data), size);
    Json json = ParseJsonText(text, path);
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(size));
    const bool diagram = IsDiagramJson(json);
    cache.Keep(path, text, std::move(json));
    struct Drop {
      ~Drop() { cache.Forget(path); }
    } drop_the_input_after_loading;
    Case c = diagram ? SingleDiagramCase(path, &cache) : LoadCase(path, &cache);
    RunBriefly(c);
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  }
  return 0;
}
