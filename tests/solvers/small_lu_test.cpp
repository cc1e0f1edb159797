// The small sparse LU (engine/solvers/cvode/small_lu_solver.h): hand-solved systems, pivoting where the
// diagonal is zero, the return to full partial pivoting when the kept row order would take a
// small pivot, singular matrices, and random sparse systems against Eigen's dense
// partial-pivoting LU as the independent reference.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <nvector/nvector_serial.h>
#include <random>
#include <sunmatrix/sunmatrix_sparse.h>
#include <vector>

#include "engine/solvers/cvode/small_lu_solver.h"

using namespace skidflow;

namespace {

// A matrix in compressed sparse columns, built from a dense one (its exact zeros left out
// unless `keep` marks them as part of the pattern).
struct Csc {
  std::vector<sunindextype> start{0}, row;
  std::vector<double> value;
};

Csc FromDense(const Eigen::MatrixXd& a, const Eigen::MatrixXi& keep = Eigen::MatrixXi()) {
  Csc c;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      if (a(i, j) != 0.0 || (keep.size() > 0 && keep(i, j) != 0)) {
        c.row.push_back(i);
        c.value.push_back(a(i, j));
      }
    c.start.push_back(static_cast<sunindextype>(c.row.size()));
  }
  return c;
}

std::vector<double> SolveWith(SmallLu& lu, const Csc& a, std::vector<double> b) {
  REQUIRE(lu.Factor(a.start.data(), a.row.data(), a.value.data()) == -1);
  lu.Solve(b.data());
  return b;
}

}  // namespace

TEST_CASE("small LU: hand-solved systems, and a zero diagonal that needs a row exchange", "[lu]") {
  // Tridiagonal [[4,1,0],[1,4,1],[0,1,4]] x = [5,6,5]: x = [1,1,1] by inspection.
  Eigen::MatrixXd a(3, 3);
  a << 4, 1, 0, 1, 4, 1, 0, 1, 4;
  SmallLu lu(3);
  std::vector<double> x = SolveWith(lu, FromDense(a), {5, 6, 5});
  for (double v : x) CHECK(v == Approx(1.0).epsilon(1e-15));
  // [[0,2],[3,1]] x = [4,5]: the first pivot must come from row 2; x = [1, 2].
  Eigen::MatrixXd p(2, 2);
  p << 0, 2, 3, 1;
  SmallLu lu2(2);
  x = SolveWith(lu2, FromDense(p), {4, 5});
  CHECK(x[0] == Approx(1.0).epsilon(1e-15));
  CHECK(x[1] == Approx(2.0).epsilon(1e-15));
}

TEST_CASE("small LU: the kept row order is used while its pivots pass the threshold, and replaced when one fails", "[lu]") {
  // Pattern: full 2x2. First [[1,0.5],[0.5,1]]: no exchange. Then [[1,0.5],[0.5,1]] scaled
  // rows (same order passes: |1| >= 0.1*|0.5|). Then [[0.01,1],[1,1]]: keeping row 1 first
  // would take pivot 0.01 < 0.1*1, so the rows are exchanged again. x = A^-1 b by Cramer's rule.
  Eigen::MatrixXi full = Eigen::MatrixXi::Ones(2, 2);
  SmallLu lu(2);
  Eigen::MatrixXd a(2, 2);
  a << 1, 0.5, 0.5, 1;
  std::vector<double> x = SolveWith(lu, FromDense(a, full), {1.5, 1.5});
  CHECK(x[0] == Approx(1.0));
  CHECK(x[1] == Approx(1.0));
  CHECK(lu.full_factorizations() == 1);
  a << 2, 1, 1, 3;  // det 5: x = [(3*3 - 1*4)/5, (2*4 - 1*3)/5] for b = [3, 4]
  x = SolveWith(lu, FromDense(a, full), {3, 4});
  CHECK(x[0] == Approx(1.0));
  CHECK(x[1] == Approx(1.0));
  CHECK(lu.full_factorizations() == 1);  // refactored along the kept structure
  a << 0.01, 1, 1, 1;  // det -0.99: x = [(1*1 - 1*2)/-0.99, (0.01*2 - 1*1)/-0.99] for b = [1, 2]
  x = SolveWith(lu, FromDense(a, full), {1, 2});
  CHECK(x[0] == Approx(1.0 / 0.99));
  CHECK(x[1] == Approx(0.98 / 0.99));
  CHECK(lu.full_factorizations() == 2);
}

TEST_CASE("small LU: a singular matrix gives the step of its zero pivot", "[lu]") {
  Eigen::MatrixXd a(3, 3);
  a << 1, 2, 3, 2, 4, 6, 0, 0, 1;  // row 2 = 2 * row 1
  SmallLu lu(3);
  Csc c = FromDense(a);
  CHECK(lu.Factor(c.start.data(), c.row.data(), c.value.data()) == 1);
}

// Backward error ||A x - b|| / (||A|| ||x|| + ||b||) at the level of rounding (a stable LU with
// partial pivoting has it of order n*eps, Higham, "Accuracy and Stability of Numerical
// Algorithms", §9.3); and, where the matrix is well conditioned, the same x as Eigen's.
TEST_CASE("small LU: random sparse systems solve as Eigen's dense LU solves them", "[lu]") {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 5 + trial;
    // A Newton-matrix-like pattern: the diagonal, plus about 3 entries a column; values that
    // sometimes make the diagonal small, so that rows are exchanged.
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j) {
      a(j, j) = trial % 3 == 0 ? 1e-3 * uniform(random) : 1.0 + uniform(random);
      for (int k = 0; k < 3; ++k) a(static_cast<int>(random() % static_cast<unsigned>(n)), j) += 2.0 * uniform(random);
    }
    if (Eigen::FullPivLU<Eigen::MatrixXd>(a).rank() < n) continue;
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b(i) = uniform(random);
    const Eigen::VectorXd reference = a.partialPivLu().solve(b);
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
    const double condition = sigma(0) / sigma(n - 1);
    SmallLu lu(n);
    Csc c = FromDense(a);
    for (int repeat = 0; repeat < 2; ++repeat) {  // the second along the kept structure
      std::vector<double> xs = SolveWith(lu, c, std::vector<double>(b.data(), b.data() + n));
      const Eigen::Map<const Eigen::VectorXd> x(xs.data(), n);
      const double backward = (a * x - b).lpNorm<Eigen::Infinity>() /
          (a.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>());
      INFO("n " << n << ", trial " << trial << ", repeat " << repeat << ", condition " << condition);
      CHECK(backward <= 100 * n * 2.2e-16);
      if (condition < 1e8)
        CHECK((x - reference).lpNorm<Eigen::Infinity>() <= 1e-14 * condition * reference.lpNorm<Eigen::Infinity>());
    }
  }
}

TEST_CASE("small LU through SUNDIALS' linear solver interface", "[lu][sundials]") {
  SUNContext context = nullptr;
  REQUIRE(SUNContext_Create(nullptr, &context) == 0);
  SUNMatrix m = SUNSparseMatrix(3, 3, 7, CSC_MAT, context);
  Eigen::MatrixXd a(3, 3);
  a << 4, 1, 0, 1, 4, 1, 0, 1, 4;
  Csc c = FromDense(a);
  for (int j = 0; j <= 3; ++j) SM_INDEXPTRS_S(m)[j] = c.start[static_cast<std::size_t>(j)];
  for (std::size_t e = 0; e < c.row.size(); ++e) {
    SM_INDEXVALS_S(m)[e] = c.row[e];
    SM_DATA_S(m)[e] = c.value[e];
  }
  SUNLinearSolver s = NewSmallLuSolver(context, 3);
  REQUIRE(s);
  N_Vector x = N_VNew_Serial(3, context), b = N_VNew_Serial(3, context);
  NV_DATA_S(b)[0] = 5; NV_DATA_S(b)[1] = 6; NV_DATA_S(b)[2] = 5;
  CHECK(SUNLinSolGetType(s) == SUNLINEARSOLVER_DIRECT);
  REQUIRE(SUNLinSolInitialize(s) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSetup(s, m) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSolve(s, m, x, b, 0.0) == SUNLS_SUCCESS);
  for (int i = 0; i < 3; ++i) CHECK(NV_DATA_S(x)[i] == Approx(1.0).epsilon(1e-15));
  // Singular: a recoverable failure, as KLU reports it.
  SM_DATA_S(m)[0] = 0.25;  // (0,0): det of [[0.25,1,0],[1,4,1],[0,1,4]] = 0.25*15 - 4 = -0.25, not singular
  REQUIRE(SUNLinSolSetup(s, m) == SUNLS_SUCCESS);
  for (std::size_t e = 0; e < c.row.size(); ++e) SM_DATA_S(m)[e] = 0.0;
  CHECK(SUNLinSolSetup(s, m) == SUNLS_LUFACT_FAIL);
  CHECK(SUNLinSolLastFlag(s) == 1);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNLinSolFree(s);
  SUNMatDestroy(m);
  SUNContext_Free(&context);
}
