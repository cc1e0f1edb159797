#include "engine/solvers/cvode/small_lu_solver.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <utility>

namespace skidflow {

namespace {

// Threshold partial pivoting's u: a pivot may be as small as this fraction of its column's
// largest entry below it (Duff, Erisman and Reid §5.4: 0.1 keeps the growth of the factors
// bounded while leaving the row order alone in most refactorizations).
constexpr double kPivotThreshold = 0.1;

}  // namespace

SmallLu::SmallLu(int size)
    : n_(size), a_(static_cast<std::size_t>(size) * size), order_(size),
      position_(size), work_(size) {}

bool SmallLu::SamePattern(const sunindextype* start, const sunindextype* row) const {
  if (pattern_start_.empty()) return false;
  for (int j = 0; j <= n_; ++j)
    if (pattern_start_[j] != start[j]) return false;
  for (sunindextype e = 0; e < pattern_start_[n_]; ++e)
    if (pattern_row_[e] != row[e]) return false;
  return true;
}

void SmallLu::Scatter(const sunindextype* start, const sunindextype* row, const double* value, bool permuted) {
  if (permuted) {  // along the structure, which holds the pattern: only its entries are read
    for (int k = 0; k < n_; ++k) {
      At(k, k) = 0.0;
      for (int e = l_start_[k]; e < l_start_[k + 1]; ++e)
        At(l_row_[e], k) = 0.0;
      for (int e = ut_start_[k]; e < ut_start_[k + 1]; ++e)
        At(ut_row_[e], k) = 0.0;
    }
  } else {
    std::fill(a_.begin(), a_.end(), 0.0);
  }
  for (int j = 0; j < n_; ++j)
    for (sunindextype e = start[j]; e < start[j + 1]; ++e) {
      const int i = static_cast<int>(row[e]);
      At(permuted ? position_[i] : i, j) = value[e];
    }
}

int SmallLu::Factor(const sunindextype* start, const sunindextype* row, const double* value) {
  if (!SamePattern(start, row)) {
    pattern_start_.assign(start, start + n_ + 1);
    pattern_row_.assign(row, row + start[n_]);
    have_structure_ = false;
  }
  if (have_structure_) {
    Scatter(start, row, value, true);
    if (RefactorAlongStructure()) {
      GatherFactors();
      return -1;
    }
  }
  Scatter(start, row, value, false);
  ++full_factorizations_;
  const int zero_pivot = FactorWithPartialPivoting();
  have_structure_ = zero_pivot < 0;
  if (have_structure_) {
    FindStructure();
    GatherFactors();
  }
  return zero_pivot;
}

int SmallLu::FactorWithPartialPivoting() {
  const int n = n_;
  for (int r = 0; r < n; ++r) order_[r] = r;
  for (int k = 0; k < n; ++k) {
    int p = k;
    double largest = std::abs(At(k, k));
    for (int i = k + 1; i < n; ++i)
      if (std::abs(At(i, k)) > largest) {
        largest = std::abs(At(i, k));
        p = i;
      }
    if (largest == 0.0) return k;
    if (p != k) {
      for (int j = 0; j < n; ++j) std::swap(At(k, j), At(p, j));
      std::swap(order_[k], order_[p]);
    }
    const double inverse = 1.0 / At(k, k);
    for (int i = k + 1; i < n; ++i) At(i, k) *= inverse;
    for (int j = k + 1; j < n; ++j) {
      const double u = At(k, j);
      if (u == 0.0) continue;  // most of a sparse matrix: the column stays as it is
      for (int i = k + 1; i < n; ++i) At(i, j) -= At(i, k) * u;
    }
  }
  for (int r = 0; r < n; ++r) position_[order_[r]] = r;
  return -1;
}

// Symbolic elimination of the pattern in the row order found: entry (i, j) of the factors
// can be nonzero where P*A has one, or where some step k < i, j has (i, k) and (k, j).
void SmallLu::FindStructure() {
  const int n = n_;
  std::vector<char> s(static_cast<std::size_t>(n) * n, 0);
  auto at = [&](int i, int j) -> char& { return s[static_cast<std::size_t>(j) * n + i]; };
  for (int j = 0; j < n; ++j)
    for (sunindextype e = pattern_start_[j]; e < pattern_start_[j + 1]; ++e)
      at(position_[pattern_row_[e]], j) = 1;
  l_start_.assign(1, 0); u_start_.assign(1, 0);
  l_row_.clear(); u_column_.clear();
  for (int k = 0; k < n; ++k) {
    for (int i = k + 1; i < n; ++i)
      if (at(i, k)) l_row_.push_back(i);
    for (int j = k + 1; j < n; ++j)
      if (at(k, j)) u_column_.push_back(j);
    for (std::size_t a = l_start_.back(); a < l_row_.size(); ++a)
      for (std::size_t b = u_start_.back(); b < u_column_.size(); ++b)
        at(l_row_[a], u_column_[b]) = 1;
    l_start_.push_back(static_cast<int>(l_row_.size()));
    u_start_.push_back(static_cast<int>(u_column_.size()));
  }
  ut_start_.assign(1, 0);
  ut_row_.clear();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < j; ++i)
      if (at(i, j)) ut_row_.push_back(i);
    ut_start_.push_back(static_cast<int>(ut_row_.size()));
  }
}

bool SmallLu::RefactorAlongStructure() {
  for (int k = 0; k < n_; ++k) {
    const int l0 = l_start_[k], l1 = l_start_[k + 1];
    const double pivot = At(k, k);
    double largest = 0.0;
    for (int e = l0; e < l1; ++e) largest = std::max(largest, std::abs(At(l_row_[e], k)));
    if (!(std::abs(pivot) >= kPivotThreshold * largest) || pivot == 0.0) return false;
    const double inverse = 1.0 / pivot;
    for (int e = l0; e < l1; ++e) At(l_row_[e], k) *= inverse;
    for (int f = u_start_[k]; f < u_start_[k + 1]; ++f) {
      const int j = u_column_[f];
      const double u = At(k, j);
      if (u == 0.0) continue;
      for (int e = l0; e < l1; ++e) {
        const int i = l_row_[e];
        At(i, j) -= At(i, k) * u;
      }
    }
  }
  return true;
}

void SmallLu::GatherFactors() {
  l_value_.resize(l_row_.size());
  ut_value_.resize(ut_row_.size());
  inverse_diagonal_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    for (int e = l_start_[k]; e < l_start_[k + 1]; ++e)
      l_value_[e] = At(l_row_[e], k);
    for (int e = ut_start_[k]; e < ut_start_[k + 1]; ++e)
      ut_value_[e] = At(ut_row_[e], k);
    inverse_diagonal_[k] = 1.0 / At(k, k);
  }
}

void SmallLu::Solve(double* b) {
  const int n = n_;
  double* y = work_.data();
  const int* order = order_.data();
  const int *l_start = l_start_.data(), *l_row = l_row_.data(), *ut_start = ut_start_.data(), *ut_row = ut_row_.data();
  const double *l_value = l_value_.data(), *ut_value = ut_value_.data(), *inverse_diagonal = inverse_diagonal_.data();
  for (int r = 0; r < n; ++r) y[r] = b[order[r]];
  for (int k = 0; k < n; ++k) {  // L y = P b, L unit lower
    const double v = y[k];
    for (int e = l_start[k]; e < l_start[k + 1]; ++e) y[l_row[e]] -= l_value[e] * v;
  }
  for (int k = n - 1; k >= 0; --k) {  // U x = y
    const double v = y[k] *= inverse_diagonal[k];
    for (int e = ut_start[k]; e < ut_start[k + 1]; ++e) y[ut_row[e]] -= ut_value[e] * v;
  }
  std::copy_n(y, n, b);
}

namespace {

struct Content {
  explicit Content(int size) : lu(size) {}
  SmallLu lu;
  sunindextype last_flag = SUNLS_SUCCESS;
};

Content& Of(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }

SUNLinearSolver_Type Type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID Id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int Initialize(SUNLinearSolver s) {
  Of(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int Setup(SUNLinearSolver s, SUNMatrix a) {
  Content& c = Of(s);
  const int n = c.lu.size();
  if (SUNMatGetID(a) != SUNMATRIX_SPARSE || SM_SPARSETYPE_S(a) != CSC_MAT || SM_COLUMNS_S(a) != n ||
      SM_ROWS_S(a) != n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const int zero_pivot = c.lu.Factor(SM_INDEXPTRS_S(a), SM_INDEXVALS_S(a), SM_DATA_S(a));
  // Singular: the positive flag is recoverable, CVODE retries with a smaller step (as with KLU).
  if (zero_pivot >= 0) {
    c.last_flag = zero_pivot + 1;
    return SUNLS_LUFACT_FAIL;
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int Solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = Of(s);
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  if (xd != bd) std::copy_n(bd, c.lu.size(), xd);
  c.lu.Solve(xd);
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype LastFlag(SUNLinearSolver s) { return Of(s).last_flag; }

int Free(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver NewSmallLuSolver(SUNContext context, int size) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->content = new (std::nothrow) Content(size);
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  s->ops->gettype = Type;
  s->ops->getid = Id;
  s->ops->initialize = Initialize;
  s->ops->setup = Setup;
  s->ops->solve = Solve;
  s->ops->lastflag = LastFlag;
  s->ops->free = Free;
  return s;
}

}  // namespace skidflow
