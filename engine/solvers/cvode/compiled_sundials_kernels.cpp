#include "engine/solvers/cvode/compiled_sundials_kernels.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace skidflow {

namespace {

using Real = sunrealtype;

// The element-wise kernels CVODE calls most (its predictor alone makes q(q+1)/2 linear sums
// a step) in two versions, AVX2 and the baseline x86-64, chosen at load time (GCC's function
// multiversioning): four doubles an instruction where the machine has them, and the same
// binary everywhere. Without FMA in either, both round alike.
#if defined(__x86_64__) && defined(__GNUC__)
#define SKIDFLOW_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SKIDFLOW_VECTOR_CLONES
#endif

inline Real* Data(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype Length(N_Vector v) { return NV_LENGTH_S(v); }

SKIDFLOW_VECTOR_CLONES void LinearSum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const Real *xd = Data(x), *yd = Data(y);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}
void Const(Real c, N_Vector z) { std::fill_n(Data(z), Length(z), c); }
void Prod(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = Data(x), *yd = Data(y);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = xd[i] * yd[i];
}
void Div(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = Data(x), *yd = Data(y);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = xd[i] / yd[i];
}
SKIDFLOW_VECTOR_CLONES void Scale(Real c, N_Vector x, N_Vector z) {
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = c * xd[i];
}
void Abs(N_Vector x, N_Vector z) {
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = std::abs(xd[i]);
}
void Inv(N_Vector x, N_Vector z) {
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}
void AddConst(N_Vector x, Real b, N_Vector z) {
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = xd[i] + b;
}
Real DotProd(N_Vector x, N_Vector y) {
  const Real *xd = Data(x), *yd = Data(y);
  Real sum = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}
Real MaxNorm(N_Vector x) {
  const Real* xd = Data(x);
  Real m = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) m = std::max(m, std::abs(xd[i]));
  return m;
}
Real WSqrSum(N_Vector x, N_Vector w) {
  const Real *xd = Data(x), *wd = Data(w);
  Real sum = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}
Real WSqrSumMask(N_Vector x, N_Vector w, N_Vector id) {
  const Real *xd = Data(x), *wd = Data(w), *idd = Data(id);
  Real sum = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i)
    if (idd[i] > 0.0) {
      const Real p = xd[i] * wd[i];
      sum += p * p;
    }
  return sum;
}
Real WrmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(WSqrSum(x, w) / static_cast<Real>(Length(x)));
}
Real WrmsNormMask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(WSqrSumMask(x, w, id) / static_cast<Real>(Length(x)));
}
Real Min(N_Vector x) {
  const Real* xd = Data(x);
  Real m = xd[0];
  for (sunindextype i = 1, n = Length(x); i < n; ++i) m = std::min(m, xd[i]);
  return m;
}
Real Wl2Norm(N_Vector x, N_Vector w) { return std::sqrt(WSqrSum(x, w)); }
Real L1Norm(N_Vector x) {
  const Real* xd = Data(x);
  Real sum = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) sum += std::abs(xd[i]);
  return sum;
}
void Compare(Real c, N_Vector x, N_Vector z) {
  const Real* xd = Data(x);
  Real* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}
sunbooleantype InvTest(N_Vector x, N_Vector z) {
  const Real* xd = Data(x);
  Real* zd = Data(z);
  sunbooleantype ok = SUNTRUE;
  for (sunindextype i = 0, n = Length(z); i < n; ++i) {
    if (xd[i] == 0.0) ok = SUNFALSE;
    else zd[i] = 1.0 / xd[i];
  }
  return ok;
}

// Fused operations: one pass instead of a loop of the standard ones.
SKIDFLOW_VECTOR_CLONES int LinearCombination(int count, Real* c, N_Vector* x, N_Vector z) {
  Real* zd = Data(z);
  const sunindextype n = Length(z);
  const Real* x0 = Data(x[0]);
  if (x0 == zd) {
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c[0];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * x0[i];
  }
  for (int k = 1; k < count; ++k) {
    const Real* xk = Data(x[k]);
    for (sunindextype i = 0; i < n; ++i) zd[i] += c[k] * xk[i];
  }
  return 0;
}
SKIDFLOW_VECTOR_CLONES int ScaleAddMulti(int count, Real* a, N_Vector x, N_Vector* y, N_Vector* z) {
  const Real* xd = Data(x);
  const sunindextype n = Length(x);
  for (int k = 0; k < count; ++k) {
    const Real* yd = Data(y[k]);
    Real* zd = Data(z[k]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}
int LinearSumVectorArray(int count, Real a, N_Vector* x, Real b, N_Vector* y, N_Vector* z) {
  for (int k = 0; k < count; ++k) LinearSum(a, x[k], b, y[k], z[k]);
  return 0;
}
int ScaleVectorArray(int count, Real* c, N_Vector* x, N_Vector* z) {
  for (int k = 0; k < count; ++k) Scale(c[k], x[k], z[k]);
  return 0;
}
int ConstVectorArray(int count, Real c, N_Vector* z) {
  for (int k = 0; k < count; ++k) Const(c, z[k]);
  return 0;
}
int WrmsNormVectorArray(int count, N_Vector* x, N_Vector* w, Real* norms) {
  for (int k = 0; k < count; ++k) norms[k] = WrmsNorm(x[k], w[k]);
  return 0;
}

// SUNDIALS' own sparse operations, for what the compiled ones leave to them.
int (*sundials_copy)(SUNMatrix, SUNMatrix) = nullptr;
int (*sundials_scale_add_identity)(sunrealtype, SUNMatrix) = nullptr;

int ZeroSparse(SUNMatrix a) {
  // The zero matrix in the structure already there (values zero): what follows writes both.
  std::fill_n(SM_DATA_S(a), SM_NNZ_S(a), 0.0);
  return SUNMAT_SUCCESS;
}

int CopySparse(SUNMatrix a, SUNMatrix b) {
  const sunindextype columns = SM_NP_S(a), used = SM_INDEXPTRS_S(a)[columns];
  if (SM_SPARSETYPE_S(a) != SM_SPARSETYPE_S(b) || SM_NP_S(b) != columns || SM_NNZ_S(b) < used)
    return sundials_copy(a, b);
  std::copy_n(SM_INDEXPTRS_S(a), columns + 1, SM_INDEXPTRS_S(b));
  std::copy_n(SM_INDEXVALS_S(a), used, SM_INDEXVALS_S(b));
  std::copy_n(SM_DATA_S(a), used, SM_DATA_S(b));
  return SUNMAT_SUCCESS;
}

// A = c*A + I, in place when every diagonal entry is in the structure (checked first, so
// that SUNDIALS' own operation, which grows the structure, gets the matrix untouched).
int ScaleAddIdentitySparse(sunrealtype c, SUNMatrix a) {
  if (SM_SPARSETYPE_S(a) != CSC_MAT || SM_ROWS_S(a) != SM_COLUMNS_S(a)) return sundials_scale_add_identity(c, a);
  const sunindextype n = SM_NP_S(a);
  const sunindextype* start = SM_INDEXPTRS_S(a);
  const sunindextype* row = SM_INDEXVALS_S(a);
  sunrealtype* value = SM_DATA_S(a);
  for (sunindextype j = 0; j < n; ++j)
    if (std::find(row + start[j], row + start[j + 1], j) == row + start[j + 1])
      return sundials_scale_add_identity(c, a);
  for (sunindextype j = 0; j < n; ++j)
    for (sunindextype e = start[j]; e < start[j + 1]; ++e) {
      value[e] *= c;
      if (row[e] == j) value[e] += 1.0;
    }
  return SUNMAT_SUCCESS;
}

SUNMatrix (*sundials_clone)(SUNMatrix) = nullptr;

// CVODE keeps the Jacobian in a clone of the Newton matrix; SUNDIALS' clone of a sparse
// matrix starts from its own operation table, so the table is set again here.
SUNMatrix CloneSparse(SUNMatrix a) {
  SUNMatrix b = sundials_clone(a);
  if (b) UseCompiledSparseMatrixKernels(b);
  return b;
}

}  // namespace

void UseCompiledSparseMatrixKernels(SUNMatrix m) {
  if (!sundials_copy) {
    sundials_copy = m->ops->copy;
    sundials_scale_add_identity = m->ops->scaleaddi;
    sundials_clone = m->ops->clone;
  }
  m->ops->clone = CloneSparse;
  m->ops->zero = ZeroSparse;
  m->ops->copy = CopySparse;
  m->ops->scaleaddi = ScaleAddIdentitySparse;
}

void UseCompiledVectorKernels(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = LinearSum;
  ops->nvconst = Const;
  ops->nvprod = Prod;
  ops->nvdiv = Div;
  ops->nvscale = Scale;
  ops->nvabs = Abs;
  ops->nvinv = Inv;
  ops->nvaddconst = AddConst;
  ops->nvdotprod = DotProd;
  ops->nvmaxnorm = MaxNorm;
  ops->nvwrmsnorm = WrmsNorm;
  ops->nvwrmsnormmask = WrmsNormMask;
  ops->nvmin = Min;
  ops->nvwl2norm = Wl2Norm;
  ops->nvl1norm = L1Norm;
  ops->nvcompare = Compare;
  ops->nvinvtest = InvTest;
  ops->nvlinearcombination = LinearCombination;
  ops->nvscaleaddmulti = ScaleAddMulti;
  ops->nvlinearsumvectorarray = LinearSumVectorArray;
  ops->nvscalevectorarray = ScaleVectorArray;
  ops->nvconstvectorarray = ConstVectorArray;
  ops->nvwrmsnormvectorarray = WrmsNormVectorArray;
  ops->nvdotprodlocal = DotProd;
  ops->nvmaxnormlocal = MaxNorm;
  ops->nvminlocal = Min;
  ops->nvl1normlocal = L1Norm;
  ops->nvinvtestlocal = InvTest;
  ops->nvwsqrsumlocal = WSqrSum;
  ops->nvwsqrsummasklocal = WSqrSumMask;
}

}  // namespace skidflow
