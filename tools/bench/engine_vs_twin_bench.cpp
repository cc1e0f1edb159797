// Engine overhead and end-to-end speed. Run: build/bench_engine
//  - one derivative evaluation of the brake on line option c: the engine's linked diagrams,
//    interpreted and native (engine/run/native_evaluation.h), against the hand-written twin
//    (tools/bench/twin_brake_line.h), same state, same work;
//  - a 0.05 s fixed-step RK4 run of the three, same step;
//  - one derivative evaluation of the whole default F-111 flywheel case, both ways;
//  - the default F-111 stop end to end, both ways, with its real-time factor, steps and
//    evaluations (the native code is built before the clock starts, as in diagram_run).
#include <benchmark/benchmark.h>
#include <ctime>

#include <string>
#include <vector>

#include "engine/spec/loader.h"
#include "engine/model/linker.h"
#include "engine/run/native_evaluation.h"
#include "engine/solvers/rk4.h"
#include "engine/run/simulation.h"
#include "tools/bench/twin_brake_line.h"

using namespace skidflow;

namespace {

const std::string kRoot = SKIDFLOW_SOURCE_DIR;

class ModelSystem : public OdeSystem {
 public:
  ModelSystem(const Model& m, RunState& run) : m_(m), run_(run) {}
  int size() const override { return m_.num_states(); }
  void Derivative(double t, const double* x, double* xdot) override { m_.Evaluate(run_, t, x, xdot); }

 private:
  const Model& m_;
  RunState& run_;
};

// state.range(0): 1 for native evaluation, 0 for interpreted.
void UseEvaluation(Model& model, const benchmark::State& state) {
  if (state.range(0) == 1) UseNativeEvaluation(model);
}

// One derivative evaluation of a case's linked model at its initial state, repeated.
void DerivativeOfCase(benchmark::State& state, const std::string& case_file, double t) {
  Case c = LoadCase(kRoot + case_file);
  Model model = Link(c);
  UseEvaluation(model, state);
  RunState run = model.NewRunState(0.0);
  std::vector<double> x = run.x, xdot(model.num_states());
  for (auto _ : state) {
    model.Evaluate(run, t, x.data(), xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
  state.counters["blocks"] = static_cast<double>(model.blocks().size());
  state.counters["states"] = model.num_states();
}

void BM_EngineDerivative_BrakeLine(benchmark::State& state) {
  DerivativeOfCase(state, "/cases/examples/brake_line_c.json", 0.01);
}
BENCHMARK(BM_EngineDerivative_BrakeLine)->ArgName("native")->Arg(0)->Arg(1);

void BM_TwinDerivative_BrakeLine(benchmark::State& state) {
  bench::BrakeLineTwin twin(1500, 0.01, 100);
  std::vector<double> x(bench::BrakeLineTwin::kStates), xdot(bench::BrakeLineTwin::kStates);
  twin.InitialState(x.data());
  for (auto _ : state) {
    twin.Derivative(0.01, x.data(), xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
}
BENCHMARK(BM_TwinDerivative_BrakeLine);

void Rk4Run(OdeSystem& system, std::vector<double>& x, double t_end, double dt) {
  Rk4Stepper stepper(dt, system.size());
  std::vector<double> f(x.size());
  double t = 0.0;
  system.Derivative(t, x.data(), f.data());
  while (t < t_end) stepper.Step(system, t, x, f, t_end);
}

void BM_EngineRk4Run_BrakeLine(benchmark::State& state) {
  Case c = LoadCase(kRoot + "/cases/examples/brake_line_c.json");
  Model model = Link(c);
  UseEvaluation(model, state);
  RunState run = model.NewRunState(0.0);
  ModelSystem system(model, run);
  for (auto _ : state) {
    model.Start(run, 0.0);
    std::vector<double> x = run.x;
    Rk4Run(system, x, 0.05, 2e-6);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_EngineRk4Run_BrakeLine)->Unit(benchmark::kMillisecond)->ArgName("native")->Arg(0)->Arg(1);

void BM_TwinRk4Run_BrakeLine(benchmark::State& state) {
  bench::BrakeLineTwin twin(1500, 0.01, 100);
  for (auto _ : state) {
    std::vector<double> x(bench::BrakeLineTwin::kStates);
    twin.InitialState(x.data());
    Rk4Run(twin, x, 0.05, 2e-6);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_TwinRk4Run_BrakeLine)->Unit(benchmark::kMillisecond);

void BM_F111Derivative(benchmark::State& state) {
  DerivativeOfCase(state, "/cases/f111/modulated.json", 0.0);
}
BENCHMARK(BM_F111Derivative)->ArgName("native")->Arg(0)->Arg(1);

// Runs a case's stop once per iteration and reports the last run: its real-time factor, steps,
// rejected steps, derivative evaluations and stopping distance (metric DIST). The real-time
// factor is given on the run's wall time and on its processor time (std::clock, the run
// alone): on a machine shared with other jobs the wall time counts their time too, the
// processor time much less.
void RunStop(benchmark::State& state, const Case& c) {
  RunResult last;
  double cpu_seconds = 0;
  for (auto _ : state) {
    Model model = Link(c);
    Simulation simulation(model, c.run, c.record, c.metrics);
    const std::clock_t start = std::clock();
    last = simulation.Run();
    cpu_seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  }
  state.counters["real_time_factor"] = last.t_final / last.wall_seconds;
  state.counters["cpu_real_time_factor"] = last.t_final / cpu_seconds;
  state.counters["simulated_s"] = last.t_final;
  state.counters["steps"] = static_cast<double>(last.stats.steps);
  state.counters["rejected"] = static_cast<double>(last.stats.rejected);
  state.counters["evaluations"] = static_cast<double>(last.stats.evaluations);
  for (const MetricValue& m : last.metrics)
    if (m.id == "DIST") state.counters["distance_ft"] = m.value;
}

// The flywheel system's default stop and the 3-degree system's (issue 17's target: 100 times
// real time), interpreted and native.
void BM_F111Stop(benchmark::State& state, const char* case_path) {
  Case c = LoadCase(kRoot + case_path);
  c.run.evaluation = state.range(0) == 1 ? "native" : "interpreted";
  RunStop(state, c);
}
BENCHMARK_CAPTURE(BM_F111Stop, flywheel, "/cases/f111/modulated.json")
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ArgName("native")->Arg(0)->Arg(1);
BENCHMARK_CAPTURE(BM_F111Stop, 3dof, "/cases/f111_3dof/modulated.json")
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ArgName("native")->Arg(0)->Arg(1);
// The 6-degree system's symmetric dry stop, two braked channels (issue 18's target: 50 times).
BENCHMARK_CAPTURE(BM_F111Stop, 6dof, "/cases/f111_6dof/modulated.json")
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ArgName("native")->Arg(0)->Arg(1);

// The default stop (native) across the tolerances at which its distance is converged (rtol
// 3e-7 to 1e-6, atol rtol/10; the case's notes), and with the two solver choices the speed
// came from switched back one at a time: KLU for the Newton matrix, SUNDIALS' own error
// weights. The stick-slip of the brake piston makes the step count vary with any of these by
// some 20 %, so each row's steps are reported beside its time.
void BM_F111StopVariant(benchmark::State& state) {
  Case c = LoadCase(kRoot + "/cases/f111/modulated.json");
  c.run.evaluation = "native";
  c.run.rtol = static_cast<double>(state.range(0)) * 1e-8;
  c.run.atol = c.run.rtol / 10;
  c.run.linear_solver = state.range(1) == 1 ? "klu" : "small_lu";
  c.run.rtol_relative_to = state.range(2) == 1 ? "current" : "largest";
  RunStop(state, c);
}
BENCHMARK(BM_F111StopVariant)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)
    ->ArgNames({"rtol_e8", "klu", "current_weights"})
    ->Args({30, 0, 0})->Args({50, 0, 0})->Args({100, 0, 0})->Args({50, 1, 0})->Args({50, 0, 1})->Args({50, 1, 1});

}  // namespace

BENCHMARK_MAIN();
