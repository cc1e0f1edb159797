// libFuzzer target: the whole case pipeline on any bytes, as diagram_run meets them: a case
// (its modules' paths relative to the repository's cases/ folder, so the seeds link the real
// diagrams) or a diagram alone, parsed, linked, and run briefly. Input errors (InputError),
// run-time errors (SimulationError) and the limits' refusals are answers; anything else (a
// crash, a sanitizer report, another exception, a hang) is a finding.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "engine/model/linker.h"
#include "engine/run/run_limits.h"
#include "engine/run/simulation.h"
#include "engine/spec/case.h"
#include "engine/spec/diagram.h"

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string case_path = std::string(SKIDFLOW_SOURCE_DIR) + "/cases/fuzz_input.json";
  try {
    Json json = ParseJsonText(text, case_path);
    if (IsDiagramJson(json)) {
      // The linker reads a diagram from its file.
      static const std::string diagram_path = "/tmp/skidflow-fuzz-" + std::to_string(getpid()) + ".json";
      std::ofstream(diagram_path, std::ios::binary | std::ios::trunc) << text;
      Case c = SingleDiagramCase(diagram_path);
      c.run.t_end = 0.001;
      RunBriefly(c);
    } else {
      Case c = ParseCase(json, case_path);
      RunBriefly(c);
    }
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  }
  return 0;
}
