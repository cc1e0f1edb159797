// Linearizing the default F-111 flywheel case about the state its stop reaches at 5 s, and
// its modes (issue: compatibility analysis; target under 50 ms). Run: build/bench_linearize
// The run to the operating point is set-up, outside the clock.
#include <benchmark/benchmark.h>

#include <string>

#include "engine/model/linker.h"
#include "engine/run/linearize.h"
#include "engine/run/modal_analysis.h"
#include "engine/run/simulation.h"
#include "engine/spec/case.h"
#include "engine/spec/loader.h"

using namespace skidflow;

namespace {

void BM_LinearizeF111(benchmark::State& state) {
  Case c = LoadCase(std::string(SKIDFLOW_SOURCE_DIR) + "/cases/f111/modulated.json");
  Model model = Link(c);
  RunSettings run = c.run;
  run.t_end = 5.0;
  run.stop.clear();
  RecordSettings record;
  record.signals = {"VF"};
  RunState reached_state = model.NewRunState(run.t_start);
  RunResult reached = Simulation(model, run, record).Run(reached_state);
  const bool with_modes = state.range(0) == 1;
  for (auto _ : state) {
    LinearModel lin = Linearize(model, reached_state, reached.t_final, reached.final_state, {"PB"}, {"TBT"});
    if (with_modes) benchmark::DoNotOptimize(Modes(lin));
    benchmark::DoNotOptimize(lin.A.data());
  }
  state.counters["states"] = model.num_states();
}
BENCHMARK(BM_LinearizeF111)->ArgName("modes")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
