// Cholesky factorisation A = L L' of a small symmetric positive definite matrix, in fixed storage.
//
// The right-hand side factors the free mass matrix M_ff (10 x 10 for the walker, 4 x 4 for the
// driven prosthesis) and the Schur complement S (2 x 2) at every call. Eigen's LLT on
// dynamic-size matrices goes through its blocked, size-generic kernels (gemv on one-row blocks,
// triangular solves in panels), which at these sizes cost more than the arithmetic: perf put
// llt_inplace, gemv and the triangular solves at about 30 % of a walker right-hand side. This is
// the textbook column-by-column algorithm (Golub & Van Loan, alg. 4.2.1) on a row-major array,
// with the forward and back substitutions; no allocation, no branches but the loops.
// The substitutions multiply by the pivots' reciprocals, computed once per factorisation.
#pragma once
#include <cmath>

#include "runtime/support/back_substitution.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#define GAIT_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define GAIT_SCALAR_LOOPS
#endif

namespace gait {

template <int Capacity>
class SmallCholesky {
 public:
  // Factors the n x n matrix a (row-major, row stride lda; only the lower triangle is read).
  // False when a pivot is not positive (A not positive definite) or not finite.
  // Not vectorised: the dot products read row entries this loop has just stored one by one, and
  // GCC's paired loads of them waited for those single stores (a store-to-load forwarding stall);
  // scalar loads take the stored values directly. The same operations in the same order either
  // way (same bits): the driven prosthesis' right-hand side 511 -> 470 ns, the walker's level
  // (bench_runtime --benchmark_filter=Rhs, alternated).
  GAIT_SCALAR_LOOPS bool factor(int n, const double* a, int lda) {
    n_ = n;
    for (int j = 0; j < n; ++j) {
      double d = a[j * lda + j];
      const double* Lj = L_[j];
      for (int k = 0; k < j; ++k) d -= Lj[k] * Lj[k];
      if (!(d > 0) || !std::isfinite(d)) return false;
      const double pivot = std::sqrt(d);
      L_[j][j] = pivot;
      const double inverse = 1 / pivot;
      inverse_diagonal_[j] = inverse;
      for (int i = j + 1; i < n; ++i) {
        double s = a[i * lda + j];
        const double* Li = L_[i];
        for (int k = 0; k < j; ++k) s -= Li[k] * Lj[k];
        L_[i][j] = s * inverse;
      }
    }
    return true;
  }
  int size() const { return n_; }
  // L's diagonal entry i (the square root of the i-th pivot).
  double diagonal(int i) const { return L_[i][i]; }
  // x <- L^-1 x (forward substitution). Column by column: once x_k is final it is subtracted
  // from every later row at once, so the dependent chain is one multiply-subtract per row
  // (the row-by-row dot products chain all of theirs, and at these sizes latency is the cost).
  // Four columns per pass, with the rounding of one at a time: every entry subtracts the four
  // terms one by one in column order, but the four entries that start the pass stay in
  // registers and x is read and written once per pass, so no entry is loaded right after the
  // previous column stored it (with one column per pass, perf puts most of the Jacobian's 52
  // solves on those loads). The substitutions below are those of SmallCholeskyTest's textbook loops, bit
  // for bit (tests/test_small_cholesky.cpp).
  void forward_solve(double* x) const {
    const double* d = inverse_diagonal_;
    int k = 0;
    for (; k + 4 <= n_; k += 4) {
      const double* L1 = L_[k + 1];
      const double* L2 = L_[k + 2];
      const double* L3 = L_[k + 3];
      const double w0 = x[k] * d[k];
      const double w1 = (x[k + 1] - L1[k] * w0) * d[k + 1];
      const double w2 = ((x[k + 2] - L2[k] * w0) - L2[k + 1] * w1) * d[k + 2];
      const double w3 = (((x[k + 3] - L3[k] * w0) - L3[k + 1] * w1) - L3[k + 2] * w2) * d[k + 3];
      x[k] = w0, x[k + 1] = w1, x[k + 2] = w2, x[k + 3] = w3;
      for (int i = k + 4; i < n_; ++i) {
        const double* Li = L_[i];
        x[i] = (((x[i] - Li[k] * w0) - Li[k + 1] * w1) - Li[k + 2] * w2) - Li[k + 3] * w3;
      }
    }
    for (; k < n_; ++k) {
      const double xk = x[k] *= d[k];
      for (int i = k + 1; i < n_; ++i) x[i] -= L_[i][k] * xk;
    }
  }
  // x <- L'^-1 x (back substitution), column by column of L' = row by row of L (contiguous),
  // four per pass (support/back_substitution.hpp).
  void back_solve(double* x) const {
    back_substitute(n_, [this](int i) { return L_[i]; }, inverse_diagonal_, x);
  }
  // x <- A^-1 x for one vector of size().
  void solve(double* x) const {
    forward_solve(x);
    back_solve(x);
  }

 private:
  int n_ = 0;
  double L_[Capacity][Capacity];
  // 1 / L_ii: the substitutions multiply (a division's latency, in the chain of dependent rows,
  // would be most of a solve's time).
  double inverse_diagonal_[Capacity];
};

}  // namespace gait
