// Kernels for SUNDIALS' serial N_Vector and sparse SUNMatrix, compiled with this project's
// optimization.
//
// Debian 12's libsundials is built without optimization: its machine code keeps every local on
// the stack, and its serial vector kernels (linear sums, weighted norms) took about half of the
// F-111 run, its sparse matrix copy, zero and I - gamma*J another tenth (callgrind). The data
// layouts stay SUNDIALS' own, so its solvers (and KLU) accept them; only the operation tables
// point here. Clones inherit the tables (a sparse matrix's clone is given them again).
#pragma once

#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace skidflow {

// Points the operations of a serial N_Vector (N_VNew_Serial) at the compiled kernels.
void UseCompiledVectorKernels(N_Vector serial);
// The same for a compressed-sparse-column SUNMatrix (SUNSparseMatrix, CSC_MAT): zero, copy and
// scale-add-identity in place; where the structure would have to grow (a missing diagonal,
// too little room), SUNDIALS' own operation does it.
void UseCompiledSparseMatrixKernels(SUNMatrix csc);

}  // namespace skidflow
