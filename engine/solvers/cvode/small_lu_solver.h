// A SUNDIALS direct linear solver for CVODE's Newton matrix I - gamma*J kept as a sparse
// (CSC) SUNMatrix, factored by Gaussian elimination in a dense work array: the first time
// with partial pivoting (LAPACK's dgetf2), which fixes a row order and, from the matrix's
// pattern, the structure of L and U; afterwards along that structure only, in that row order,
// as long as every pivot passes the threshold test |pivot| >= 0.1 * |largest in its column
// of L| (threshold partial pivoting, Duff, Erisman and Reid, "Direct Methods for Sparse
// Matrices", 1986, §5.4); a pivot that fails it, or a new pattern, brings back the full
// partial pivoting. Solve is the row permutation and the two triangular solves along the
// structure.
//
// Why by hand. KLU (SuiteSparse): at 37 states (F-111 flywheel, 141 nonzeros, L and U about
// 160 off the diagonal) its per-solve bookkeeping (permutations, row scaling, block-
// triangular structure) cost about 3,600 instructions a solve and its refactorization about
// 13,000 (callgrind), many times the arithmetic. Eigen's PartialPivLU, dense and blocked for
// large matrices, made the default stop slower than KLU (0.17 s against 0.126 s). The
// structure lists grow with the fill, the dense work array as n^2: large models keep KLU
// (engine/cvode_stepper.cpp chooses).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_types.h>

#include <vector>

namespace skidflow {

// LU = P*A of a square sparse matrix given in compressed sparse columns.
class SmallLu {
 public:
  explicit SmallLu(int size);
  int size() const { return n_; }
  // Factors the matrix whose column j holds rows row[start[j]..start[j+1]) with those values.
  // Returns -1, or the (0-based) elimination step of an exactly zero pivot: singular.
  int Factor(const sunindextype* start, const sunindextype* row, const double* value);
  // Solves A x = b in place (b in, x out).
  void Solve(double* b);
  long full_factorizations() const { return full_factorizations_; }

 private:
  double& At(int i, int j) { return a_[static_cast<std::size_t>(j) * n_ + i]; }
  bool SamePattern(const sunindextype* start, const sunindextype* row) const;
  void Scatter(const sunindextype* start, const sunindextype* row, const double* value, bool permuted);
  int FactorWithPartialPivoting();  // on the scattered matrix; sets the row order
  void FindStructure();             // of L and U, from the pattern and the row order
  bool RefactorAlongStructure();    // false: a pivot failed the threshold test
  void GatherFactors();             // the values along the structure, for Solve

  int n_;
  std::vector<double> a_;  // column-major n x n: the matrix, then its factors
  std::vector<sunindextype> pattern_start_, pattern_row_;
  bool have_structure_ = false;
  std::vector<int> order_;     // row r of P*A is row order_[r] of A
  std::vector<int> position_;  // and row i of A is row position_[i] of P*A
  // L's rows below the diagonal in column k: l_row_[l_start_[k] .. l_start_[k+1]); U's columns
  // right of the diagonal in row k: u_column_[...] by u_start_; U's rows above the diagonal in
  // column k (for the back solve): ut_row_[...] by ut_start_.
  std::vector<int> l_start_, l_row_, u_start_, u_column_, ut_start_, ut_row_;
  std::vector<double> l_value_, ut_value_, inverse_diagonal_;  // gathered along l_row_, ut_row_
  std::vector<double> work_;
  long full_factorizations_ = 0;
};

// Returns nullptr if it cannot allocate. Free with SUNLinSolFree.
SUNLinearSolver NewSmallLuSolver(SUNContext context, int size);

}  // namespace skidflow
