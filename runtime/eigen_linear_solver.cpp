#include "runtime/eigen_linear_solver.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <new>

namespace gait {
namespace {

struct Content {
  Content(int size, int kinematic) : n(size), k(kinematic), full(size), reduced(size - kinematic) {
    coupling.resize(size - kinematic, kinematic);
    schur.resize(size - kinematic, size - kinematic);
    rhs.resize(size - kinematic);
  }
  int n, k;
  Eigen::PartialPivLU<Eigen::MatrixXd> full, reduced;  // preallocated once: no allocation per step
  Eigen::MatrixXd coupling;                            // A[k:, :k], for the right-hand side
  Eigen::MatrixXd schur;                               // the reduced block being factored
  Eigen::VectorXd rhs;
  double gamma = 0;
  bool use_reduced = false;
  sunindextype last_flag = 0;
};

Content* content(SUNLinearSolver S) { return static_cast<Content*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

// Rows 0..k-1 of A are exactly [I, -gamma I, 0] for one gamma (q' = qd), column-major data.
bool has_kinematic_rows(const double* A, int n, int k, double* gamma) {
  if (k == 0 || 2 * k > n) return false;
  const double g = -A[static_cast<std::size_t>(k) * n];  // A(0, k)
  for (int j = 0; j < n; ++j) {
    const double* col = A + static_cast<std::size_t>(j) * n;
    for (int i = 0; i < k; ++i) {
      const double expected = j == i ? 1.0 : (j == k + i ? -g : 0.0);
      if (col[i] != expected) return false;
    }
  }
  *gamma = g;
  return true;
}

// Pivot check shared by both factorizations: `offset` maps the reduced block's columns back.
int check_pivots(Content* c, const Eigen::PartialPivLU<Eigen::MatrixXd>& lu, int offset) {
  const auto diag = lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < diag.size(); ++i)
    if (diag[i] == 0.0 || !std::isfinite(diag[i])) {
      c->last_flag = offset + i + 1;  // as SUNLinSol_Dense: the 1-based column of the zero pivot
      return SUNLS_LUFACT_FAIL;
    }
  c->last_flag = 0;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Content* c = content(S);
  const int n = c->n, k = c->k, m = n - k;
  const double* data = SUNDenseMatrix_Data(A);
  Eigen::Map<const Eigen::MatrixXd> a(data, n, n);  // SUNDenseMatrix stores column-major
  c->use_reduced = has_kinematic_rows(data, n, k, &c->gamma);
  if (!c->use_reduced) {
    c->full.compute(a);
    return check_pivots(c, c->full, 0);
  }
  // dq = b_q + gamma dqd: the lower rows become [A_v + gamma A_q, A_s] (dqd, ds) = b - A_q b_q.
  c->coupling = a.bottomLeftCorner(m, k);
  c->schur = a.bottomRightCorner(m, m);
  c->schur.leftCols(k) += c->gamma * c->coupling;
  c->reduced.compute(c->schur);
  return check_pivots(c, c->reduced, k);
}

int solve(SUNLinearSolver S, SUNMatrix /*A*/, N_Vector x, N_Vector b, realtype /*tol*/) {
  Content* c = content(S);
  const int n = c->n, k = c->k, m = n - k;
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), n);
  Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), n);
  if (!c->use_reduced) {
    xv = c->full.solve(bv);
  } else {
    c->rhs.noalias() = bv.tail(m) - c->coupling * bv.head(k);
    xv.tail(m) = c->reduced.solve(c->rhs);  // x and b may alias: b_q is read below, before x_q
    xv.head(k) = bv.head(k) + c->gamma * xv.segment(k, k);
  }
  c->last_flag = 0;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) { return content(S)->last_flag; }

int space(SUNLinearSolver S, long* real_words, long* int_words) {
  const long n = content(S)->n, m = n - content(S)->k;
  *real_words = n * n + 2 * m * m + m * n;
  *int_words = n + m;
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

// --- the Newton matrix: SUNDenseMatrix with contiguous-loop operations -------------------------

std::size_t entries(SUNMatrix A) {
  return static_cast<std::size_t>(SUNDenseMatrix_Rows(A)) * static_cast<std::size_t>(SUNDenseMatrix_Columns(A));
}
bool same_shape(SUNMatrix A, SUNMatrix B) {
  return SUNMatGetID(B) == SUNMATRIX_DENSE && SUNDenseMatrix_Rows(A) == SUNDenseMatrix_Rows(B) &&
         SUNDenseMatrix_Columns(A) == SUNDenseMatrix_Columns(B);
}

int matrix_zero(SUNMatrix A) {
  std::fill_n(SUNDenseMatrix_Data(A), entries(A), 0.0);
  return SUNMAT_SUCCESS;
}

int matrix_copy(SUNMatrix A, SUNMatrix B) {  // B = A
  if (!same_shape(A, B)) return SUNMAT_ILL_INPUT;
  std::copy_n(SUNDenseMatrix_Data(A), entries(A), SUNDenseMatrix_Data(B));
  return SUNMAT_SUCCESS;
}

int matrix_scale_add_identity(realtype factor, SUNMatrix A) {  // A = factor A + I
  if (SUNDenseMatrix_Rows(A) != SUNDenseMatrix_Columns(A)) return SUNMAT_ILL_INPUT;
  double* data = SUNDenseMatrix_Data(A);
  const std::size_t count = entries(A), rows = static_cast<std::size_t>(SUNDenseMatrix_Rows(A));
  for (std::size_t i = 0; i < count; ++i) data[i] *= factor;
  for (std::size_t i = 0; i < rows; ++i) data[i * rows + i] += 1.0;
  return SUNMAT_SUCCESS;
}

void install_fast_operations(SUNMatrix A);

SUNMatrix matrix_clone(SUNMatrix A) {
  SUNMatrix B = SUNDenseMatrix(SUNDenseMatrix_Rows(A), SUNDenseMatrix_Columns(A), A->sunctx);
  if (B != nullptr) install_fast_operations(B);
  return B;
}

void install_fast_operations(SUNMatrix A) {
  A->ops->zero = matrix_zero;
  A->ops->copy = matrix_copy;
  A->ops->scaleaddi = matrix_scale_add_identity;
  A->ops->clone = matrix_clone;
}

}  // namespace

SUNLinearSolver make_eigen_dense_solver(int size, SUNContext context, int kinematic_rows) {
  if (kinematic_rows < 0 || 2 * kinematic_rows > size) return nullptr;
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  if (S == nullptr) return nullptr;
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->space = space;
  S->ops->free = free_solver;
  S->content = new (std::nothrow) Content(size, kinematic_rows);
  if (S->content == nullptr) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  return S;
}

bool eigen_solver_used_reduction(SUNLinearSolver solver) { return content(solver)->use_reduced; }

SUNMatrix make_newton_matrix(int size, SUNContext context) {
  SUNMatrix A = SUNDenseMatrix(size, size, context);
  if (A != nullptr) install_fast_operations(A);
  return A;
}

}  // namespace gait
