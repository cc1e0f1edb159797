// The factorization of CVODE's Newton matrix I - gamma*J: this project's small LU
// (engine/solvers/cvode/small_lu_solver.h) against KLU, both through SUNDIALS' linear-solver interface as
// CVODE calls them. Run: build/bench_linear
//
// The matrix: the F-111 flywheel model's Jacobian (difference quotients at its initial state,
// 37 states, 141 nonzeros) with gamma = 1e-4 s (a BDF step of about 0.1 ms), repeated
// `copies` times along the diagonal and chained by one entry from each copy to the next, so
// that the sizes are those of models with one to eight such gears. One iteration is what
// CVODE does between two Jacobians in the default stop: one factorization and eight solves
// (41,606 Newton iterations to 5,097 factorizations). The crossover in size is the basis of
// kSmallLuLimit (engine/solvers/cvode/cvode_stepper.h).
#include <benchmark/benchmark.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/spec/loader.h"
#include "engine/model/jacobian_pattern.h"
#include "engine/model/linker.h"
#include "engine/model/model.h"
#include "engine/solvers/cvode/small_lu_solver.h"

using namespace skidflow;

namespace {

struct Triplet {
  int row, column;
  double value;
};

struct Block {
  int size = 0;
  std::vector<Triplet> entries;
};

// I - gamma*J of the F-111 model at its initial state, as (row, column, value) on the
// pattern read off the diagrams.
Block F111NewtonMatrix() {
  Case c = LoadCase(std::string(SKIDFLOW_SOURCE_DIR) + "/cases/f111/modulated.json");
  Model model = Link(c);
  const JacobianPattern pattern = FindJacobianPattern(model);
  const int n = model.num_states();
  RunState run = model.NewRunState();
  std::vector<double> x = run.x, f(n), fp(n);
  model.Evaluate(run, 0.0, x.data(), f.data());
  Block out{n, {}};
  const double gamma = 1e-4;
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x;
    const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
    xp[j] += h;
    model.Evaluate(run, 0.0, xp.data(), fp.data());
    for (int i : pattern.rows_of_column[j]) out.entries.push_back({i, j, (i == j ? 1.0 : 0.0) - gamma * (fp[i] - f[i]) / h});
  }
  return out;
}

SUNMatrix Replicated(SUNContext context, int copies, int& n) {
  static const Block one = F111NewtonMatrix();  // linked once for all the benchmarks
  const int block_size = one.size;
  n = block_size * copies;
  std::vector<std::vector<std::pair<int, double>>> columns(n);
  for (int c = 0; c < copies; ++c) {
    for (const Triplet& t : one.entries) columns[c * block_size + t.column].push_back({c * block_size + t.row, t.value});
    if (c + 1 < copies) columns[c * block_size].push_back({(c + 1) * block_size, 1e-3});  // the chain
  }
  long nonzeros = 0;
  for (auto& col : columns) {
    std::sort(col.begin(), col.end());
    nonzeros += static_cast<long>(col.size());
  }
  SUNMatrix m = SUNSparseMatrix(n, n, nonzeros, CSC_MAT, context);
  sunindextype k = 0;
  for (int j = 0; j < n; ++j) {
    SM_INDEXPTRS_S(m)[j] = k;
    for (const auto& [i, v] : columns[j]) {
      SM_INDEXVALS_S(m)[k] = i;
      SM_DATA_S(m)[k++] = v;
    }
  }
  SM_INDEXPTRS_S(m)[n] = k;
  return m;
}

// state.range(0): copies of the F-111 matrix; state.range(1): 0 small LU, 1 KLU.
void BM_NewtonMatrix(benchmark::State& state) {
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  int n = 0;
  SUNMatrix a = Replicated(context, static_cast<int>(state.range(0)), n);
  N_Vector x = N_VNew_Serial(n, context), b = N_VNew_Serial(n, context);
  for (int i = 0; i < n; ++i) NV_Ith_S(b, i) = std::sin(1.0 + i);
  SUNLinearSolver s = state.range(1) == 1 ? SUNLinSol_KLU(x, a, context) : NewSmallLuSolver(context, n);
  SUNLinSolInitialize(s);
  SUNLinSolSetup(s, a);  // the first factorization chooses the row order (and KLU's symbolic)
  for (auto _ : state) {
    SUNLinSolSetup(s, a);
    for (int k = 0; k < 8; ++k) SUNLinSolSolve(s, a, x, b, 0.0);
    benchmark::DoNotOptimize(NV_DATA_S(x)[0]);
  }
  state.counters["states"] = n;
  state.counters["nonzeros"] = static_cast<double>(SM_INDEXPTRS_S(a)[n]);
  SUNLinSolFree(s);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNMatDestroy(a);
  SUNContext_Free(&context);
}
BENCHMARK(BM_NewtonMatrix)->ArgNames({"copies", "klu"})->ArgsProduct({{1, 2, 3, 4, 8}, {0, 1}});

}  // namespace

BENCHMARK_MAIN();
