// The ImEx integrator's Newton matrix for benchmarks: I - gamma J on a Jacobian's fixed CSR
// pattern, factorised by KLU; refactor() is the numeric refactorisation on the same pattern.
#pragma once

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <vector>

#include "quakerail/solve/jacobian.hpp"

class KluNewtonMatrix {
 public:
  // amd_ordering: the integrator's choice (KLU ordering 0); otherwise KLU's default (COLAMD).
  KluNewtonMatrix(const quakerail::solve::SparsePattern& p, bool amd_ordering) : p_(p) {
    SUNContext_Create(nullptr, &ctx_);
    v_ = N_VNew_Serial(p.n, ctx_);
    A_ = SUNSparseMatrix(p.n, p.n, p.nnz(), CSR_MAT, ctx_);
    std::copy(p.row_ptr.begin(), p.row_ptr.end(), SUNSparseMatrix_IndexPointers(A_));
    std::copy(p.col.begin(), p.col.end(), SUNSparseMatrix_IndexValues(A_));
    ls_ = SUNLinSol_KLU(v_, A_, ctx_);
    if (amd_ordering) SUNLinSol_KLUSetOrdering(ls_, 0);
    SUNLinSolInitialize(ls_);
  }
  ~KluNewtonMatrix() {
    SUNLinSolFree(ls_);
    SUNMatDestroy(A_);
    N_VDestroy(v_);
    SUNContext_Free(&ctx_);
  }
  KluNewtonMatrix(const KluNewtonMatrix&) = delete;
  KluNewtonMatrix& operator=(const KluNewtonMatrix&) = delete;

  // Forms I - gamma J from the Jacobian values J (pattern order) and factorises: the first call
  // symbolically and numerically, later calls numerically on the same pattern.
  void refactor(const std::vector<double>& J, double gamma) {
    double* a = SUNSparseMatrix_Data(A_);
    for (int r = 0; r < p_.n; ++r)
      for (long k = p_.row_ptr[r]; k < p_.row_ptr[r + 1]; ++k) a[k] = (p_.col[k] == r ? 1.0 : 0.0) - gamma * J[k];
    SUNLinSolSetup(ls_, A_);
  }

 private:
  const quakerail::solve::SparsePattern& p_;
  SUNContext ctx_ = nullptr;
  N_Vector v_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
};
