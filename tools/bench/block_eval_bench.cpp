// Cost of one derivative evaluation per block, on generated diagrams of N coupled
// mass-spring-damper stages (3 blocks each: one function, two integrators), and of each
// primitive block type alone. Run: build/bench_blocks [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/spec/loader.h"
#include "engine/model/linker.h"

using namespace skidflow;

namespace {

std::string WriteDiagram(const std::string& name, const std::string& blocks, const std::string& inputs = "") {
  std::filesystem::path p = std::filesystem::temp_directory_path() / ("skidflow_bench_" + name + ".json");
  std::ofstream(p) << R"({"name": "bench", "title": "benchmark", "source": "generated",
    "interface": {"inputs": [)" + inputs + R"(]},
    "parameters": {"M": {"value": 0.358, "unit": "lbf*s^2/in", "source": "bench"},
                   "C": {"value": 6.2e5, "unit": "lbf/in", "source": "bench"},
                   "D": {"value": 4.71, "unit": "lbf*s/in", "source": "bench"}},
    "blocks": [)" + blocks + "]}";
  return p.string();
}

// Stage i is pushed by the spring of stage i-1: XDDi = (C*(X{i-1} - Xi) - D*XDi)/M.
std::string ChainBlocks(int stages) {
  std::string blocks;
  for (int i = 0; i < stages; ++i) {
    std::string s = std::to_string(i), prev = i == 0 ? "0[in]" : "X" + std::to_string(i - 1);
    if (i) blocks += ",";
    blocks += R"({"id": "a)" + s + R"(", "type": "function", "out": "XDD)" + s + R"(", "unit": "in/s^2",
      "expr": "(C*()" + prev + " - X" + s + ") - D*XD" + s + R"()/M"},
      {"id": "v)" + s + R"(", "type": "integrator", "out": "XD)" + s + R"(", "unit": "in/s", "in": "XDD)" + s + R"("},
      {"id": "x)" + s + R"(", "type": "integrator", "out": "X)" + s + R"(", "unit": "in", "in": "XD)" + s + R"(", "initial": 0.001})";
  }
  return blocks;
}

void BM_ChainEvaluation(benchmark::State& state) {
  const int stages = static_cast<int>(state.range(0));
  Model model = Link(SingleDiagramCase(WriteDiagram("chain" + std::to_string(stages), ChainBlocks(stages))));
  RunState run = model.NewRunState();
  std::vector<double> x = run.x, xdot(model.num_states());
  double t = 0.0;
  for (auto _ : state) {
    model.Evaluate(run, t, x.data(), xdot.data());
    benchmark::DoNotOptimize(xdot.data());
    t += 1e-9;
  }
  const double blocks = static_cast<double>(model.blocks().size());
  state.counters["blocks"] = blocks;
  state.counters["ns_per_block"] = benchmark::Counter(blocks * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ChainEvaluation)->Arg(10)->Arg(40)->Arg(200);

// One block of each type, 64 copies, fed by an external input.
void BM_BlockType(benchmark::State& state, const std::string& type, const std::string& body) {
  std::string blocks;
  for (int i = 0; i < 64; ++i) {
    if (i) blocks += ",";
    blocks += R"({"id": "b)" + std::to_string(i) + R"(", "type": ")" + type + R"(", "out": "Y)" + std::to_string(i) + "\", " + body + "}";
  }
  Model model = Link(SingleDiagramCase(WriteDiagram(type, blocks, R"({"name": "U", "unit": "in"})")),
                     LinkOptions{true, {}});
  std::vector<double> x(model.num_states() + 1), xdot(model.num_states() + 1);
  RunState run = model.NewRunState();
  run.y[model.FindSignal("U")] = 0.3;
  for (auto _ : state) {
    model.Evaluate(run, 0.0, x.data(), xdot.data());
    benchmark::DoNotOptimize(run.y.data());
  }
  state.counters["ns_per_block"] = benchmark::Counter(64.0 * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_BlockType, function_short, "function", R"("unit": "lbf", "expr": "C*U")");
BENCHMARK_CAPTURE(BM_BlockType, function_long, "function",
                  R"("unit": "lbf", "expr": "U > 0 ? C*(U - 0.1[in]) + D*abs(U)/1[s] : 0")");
BENCHMARK_CAPTURE(BM_BlockType, integrator, "integrator", R"("unit": "in*s", "in": "U")");
BENCHMARK_CAPTURE(BM_BlockType, lookup_1d, "lookup_1d",
                  R"("unit": "lbf", "in": "U", "ends": "clamp", "x": {"unit": "in", "values": [0, 0.1, 0.2, 0.4, 0.8, 1.6]},
                     "y": {"unit": "lbf", "values": [0, 1, 3, 7, 15, 31]})");
BENCHMARK_CAPTURE(BM_BlockType, limiter, "limiter", R"("unit": "in", "in": "U", "lower": 0, "upper": 0.2)");

}  // namespace

BENCHMARK_MAIN();
