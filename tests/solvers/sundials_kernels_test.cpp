// The compiled SUNDIALS kernels (engine/solvers/cvode/compiled_sundials_kernels.h) against SUNDIALS' own
// serial vector and sparse matrix operations, which define what each must compute: the same
// values on the same inputs (to rounding where the order of a sum differs).
#include <catch2/catch.hpp>

#include <cmath>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "engine/solvers/cvode/compiled_sundials_kernels.h"

using namespace skidflow;

namespace {

struct Context {
  SUNContext context = nullptr;
  Context() { SUNContext_Create(nullptr, &context); }
  ~Context() { SUNContext_Free(&context); }
};

void Fill(N_Vector v, double seed) {
  for (sunindextype i = 0; i < NV_LENGTH_S(v); ++i)
    NV_DATA_S(v)[i] = std::sin(seed + 1.7 * static_cast<double>(i)) * (i % 5 == 0 ? 0.0 : 3.0) + 0.25;
}

void RequireClose(N_Vector a, N_Vector b, int line) {
  INFO("operation on line " << line);
  for (sunindextype i = 0; i < NV_LENGTH_S(a); ++i)
    REQUIRE(NV_DATA_S(a)[i] == Approx(NV_DATA_S(b)[i]).epsilon(1e-14).margin(1e-15));
}

}  // namespace

TEST_CASE("compiled vector kernels compute what SUNDIALS' serial kernels compute", "[sundials]") {
  Context c;
  const sunindextype n = 37;
  N_Vector ref_x = N_VNew_Serial(n, c.context), ref_y = N_VNew_Serial(n, c.context), ref_z = N_VNew_Serial(n, c.context);
  N_Vector x = N_VNew_Serial(n, c.context);
  UseCompiledVectorKernels(x);
  N_Vector y = N_VClone(x), z = N_VClone(x);  // clones inherit the compiled table
  REQUIRE(z->ops->nvlinearsum == x->ops->nvlinearsum);
  REQUIRE(z->ops->nvlinearsum != ref_z->ops->nvlinearsum);
  auto reset = [&] {
    Fill(ref_x, 1.0); Fill(x, 1.0);
    Fill(ref_y, 2.0); Fill(y, 2.0);
    Fill(ref_z, 3.0); Fill(z, 3.0);
    for (N_Vector w : {ref_y, y}) NV_DATA_S(w)[4] = 0.5;  // keep divisors away from zero
    for (sunindextype i = 0; i < n; ++i) {
      if (NV_DATA_S(ref_y)[i] == 0.0) NV_DATA_S(ref_y)[i] = NV_DATA_S(y)[i] = 0.75;
    }
  };
  reset(); N_VLinearSum(0.3, ref_x, -1.2, ref_y, ref_z); N_VLinearSum(0.3, x, -1.2, y, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VLinearSum(1.0, ref_x, 1.0, ref_y, ref_y); N_VLinearSum(1.0, x, 1.0, y, y); RequireClose(y, ref_y, __LINE__);
  reset(); N_VConst(2.5, ref_z); N_VConst(2.5, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VProd(ref_x, ref_y, ref_z); N_VProd(x, y, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VDiv(ref_x, ref_y, ref_z); N_VDiv(x, y, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VScale(-0.7, ref_x, ref_z); N_VScale(-0.7, x, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VAbs(ref_x, ref_z); N_VAbs(x, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VInv(ref_y, ref_z); N_VInv(y, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VAddConst(ref_x, 0.1, ref_z); N_VAddConst(x, 0.1, z); RequireClose(z, ref_z, __LINE__);
  reset(); N_VCompare(0.5, ref_x, ref_z); N_VCompare(0.5, x, z); RequireClose(z, ref_z, __LINE__);
  reset(); CHECK(N_VInvTest(ref_x, ref_z) == N_VInvTest(x, z));  // x has zeros: false both
  reset(); CHECK(N_VInvTest(ref_y, ref_z) == N_VInvTest(y, z)); RequireClose(z, ref_z, __LINE__);
  reset();
  CHECK(N_VDotProd(x, y) == Approx(N_VDotProd(ref_x, ref_y)).epsilon(1e-14));
  CHECK(N_VMaxNorm(x) == N_VMaxNorm(ref_x));
  CHECK(N_VMin(x) == N_VMin(ref_x));
  CHECK(N_VL1Norm(x) == Approx(N_VL1Norm(ref_x)).epsilon(1e-14));
  CHECK(N_VWrmsNorm(x, y) == Approx(N_VWrmsNorm(ref_x, ref_y)).epsilon(1e-14));
  CHECK(N_VWL2Norm(x, y) == Approx(N_VWL2Norm(ref_x, ref_y)).epsilon(1e-14));
  CHECK(N_VWrmsNormMask(x, y, z) == Approx(N_VWrmsNormMask(ref_x, ref_y, ref_z)).epsilon(1e-14));
  CHECK(N_VWSqrSumLocal(x, y) == Approx(N_VWSqrSumLocal(ref_x, ref_y)).epsilon(1e-14));
  // Fused: z = 3 z + 0.5 x - 2 y (SUNDIALS allows z among the inputs only as the first),
  // against the same sum of standard operations.
  reset();
  {
    double coefficients[3] = {3.0, 0.5, -2.0};
    N_Vector vectors[3] = {z, x, y};
    N_VLinearCombination(3, coefficients, vectors, z);
    N_VScale(3.0, ref_z, ref_z);
    N_VLinearSum(1.0, ref_z, 0.5, ref_x, ref_z);
    N_VLinearSum(1.0, ref_z, -2.0, ref_y, ref_z);
    RequireClose(z, ref_z, __LINE__);
  }
  reset();
  {
    double a[2] = {2.0, -1.0};
    N_Vector ys[2] = {y, z}, zs[2] = {y, z}, ref_ys[2] = {ref_y, ref_z};
    N_VScaleAddMulti(2, a, x, ys, zs);
    N_VLinearSum(2.0, ref_x, 1.0, ref_ys[0], ref_ys[0]);
    N_VLinearSum(-1.0, ref_x, 1.0, ref_ys[1], ref_ys[1]);
    RequireClose(y, ref_y, __LINE__);
    RequireClose(z, ref_z, __LINE__);
  }
  for (N_Vector v : {ref_x, ref_y, ref_z, x, y, z}) N_VDestroy(v);
}

TEST_CASE("compiled sparse kernels: copy, zero and I - gamma*J as SUNDIALS computes them", "[sundials]") {
  Context c;
  // 3x3, CSC, columns {0: rows 0,2}, {1: row 1}, {2: rows 0,2}: every diagonal present.
  auto make = [&](bool compiled) {
    SUNMatrix m = SUNSparseMatrix(3, 3, 5, CSC_MAT, c.context);
    if (compiled) UseCompiledSparseMatrixKernels(m);
    sunindextype* p = SM_INDEXPTRS_S(m);
    sunindextype* r = SM_INDEXVALS_S(m);
    double* v = SM_DATA_S(m);
    p[0] = 0; p[1] = 2; p[2] = 3; p[3] = 5;
    r[0] = 0; r[1] = 2; r[2] = 1; r[3] = 0; r[4] = 2;
    v[0] = 1.5; v[1] = -2.0; v[2] = 4.0; v[3] = 0.25; v[4] = 3.0;
    return m;
  };
  SUNMatrix a = make(true), ref = make(false);
  REQUIRE(SUNMatScaleAddI(-0.1, a) == SUNMAT_SUCCESS);
  REQUIRE(SUNMatScaleAddI(-0.1, ref) == SUNMAT_SUCCESS);
  for (int e = 0; e < 5; ++e) {
    CHECK(SM_INDEXVALS_S(a)[e] == SM_INDEXVALS_S(ref)[e]);
    CHECK(SM_DATA_S(a)[e] == Approx(SM_DATA_S(ref)[e]).epsilon(1e-15));
  }
  SUNMatrix b = SUNMatClone(a);
  // CVODE copies its saved Jacobian (a clone) back into the Newton matrix: the clone has the
  // compiled operations too.
  CHECK(b->ops->copy == a->ops->copy);
  CHECK(b->ops->zero == a->ops->zero);
  CHECK(b->ops->scaleaddi == a->ops->scaleaddi);
  CHECK(b->ops->copy != ref->ops->copy);
  REQUIRE(SUNMatCopy(a, b) == SUNMAT_SUCCESS);
  for (int e = 0; e < 5; ++e) CHECK(SM_DATA_S(b)[e] == SM_DATA_S(a)[e]);
  for (int j = 0; j <= 3; ++j) CHECK(SM_INDEXPTRS_S(b)[j] == SM_INDEXPTRS_S(a)[j]);
  REQUIRE(SUNMatZero(b) == SUNMAT_SUCCESS);
  for (int e = 0; e < 5; ++e) CHECK(SM_DATA_S(b)[e] == 0.0);
  // A missing diagonal: SUNDIALS' own operation grows the structure; the result is still I - gJ.
  SUNMatrix d = SUNSparseMatrix(2, 2, 1, CSC_MAT, c.context);
  UseCompiledSparseMatrixKernels(d);
  SM_INDEXPTRS_S(d)[0] = 0; SM_INDEXPTRS_S(d)[1] = 1; SM_INDEXPTRS_S(d)[2] = 1;
  SM_INDEXVALS_S(d)[0] = 1; SM_DATA_S(d)[0] = 2.0;  // only entry (1, 0)
  REQUIRE(SUNMatScaleAddI(-1.0, d) == SUNMAT_SUCCESS);
  CHECK(SM_INDEXPTRS_S(d)[2] == 3);  // (0,0), (1,0), (1,1)
  for (SUNMatrix m : {a, ref, b, d}) SUNMatDestroy(m);
}
