// x <- U^-1 x for an upper triangular U given by its columns, four columns per pass.
//
// One routine for the two places that solve with an upper triangular factor: the Newton systems'
// U of Eigen's LU (integration/eigen_linear_solver.cpp, column-major: column j is contiguous) and
// the mass matrix's L' (mechanics/small_cholesky.hpp, row-major L: its row i is column i of L').
// `column(j)` points at column j, whose entries 0..j-1 lie above the diagonal; the diagonal enters
// as its reciprocals `inverse_diagonal`.
//
// Each pass takes four columns: the four solution entries that start it stay in registers, and
// every entry above subtracts the four terms one by one in column order. That is the sequence of
// roundings of one column at a time, so the bits are those of the textbook loop (tests
// SolutionsHaveTheBitsOfOneColumnAtATime, SubstitutionsHaveTheBitsOfOneColumnAtATime); but x is
// read and written once per pass. With one column per pass each entry would be loaded right after
// the previous column stored it (a store-to-load forwarding stall per column, most of the
// substitutions' time by perf).
#pragma once

namespace gait {

template <class Column>
inline void back_substitute(int n, Column column, const double* __restrict inverse_diagonal, double* __restrict x) {
  int j = n - 1;
  for (; j >= 3; j -= 4) {
    const double *__restrict c0 = column(j), *__restrict c1 = column(j - 1), *__restrict c2 = column(j - 2),
                 *__restrict c3 = column(j - 3);
    const double* d = inverse_diagonal;
    const double w0 = x[j] * d[j];
    const double w1 = (x[j - 1] - c0[j - 1] * w0) * d[j - 1];
    const double w2 = ((x[j - 2] - c0[j - 2] * w0) - c1[j - 2] * w1) * d[j - 2];
    const double w3 = (((x[j - 3] - c0[j - 3] * w0) - c1[j - 3] * w1) - c2[j - 3] * w2) * d[j - 3];
    x[j] = w0, x[j - 1] = w1, x[j - 2] = w2, x[j - 3] = w3;
    for (int i = 0; i < j - 3; ++i) x[i] = (((x[i] - c0[i] * w0) - c1[i] * w1) - c2[i] * w2) - c3[i] * w3;
  }
  for (; j >= 0; --j) {
    const double* __restrict c = column(j);
    const double wj = x[j] *= inverse_diagonal[j];
    for (int i = 0; i < j; ++i) x[i] -= c[i] * wj;
  }
}

}  // namespace gait
