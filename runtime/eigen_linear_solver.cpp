#include "runtime/eigen_linear_solver.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <cmath>
#include <new>

namespace gait {
namespace {

struct Content {
  explicit Content(int size) : lu(size) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // preallocated once: no allocation per step
  sunindextype last_flag = 0;
};

Content* content(SUNLinearSolver S) { return static_cast<Content*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Content* c = content(S);
  const sunindextype n = SUNDenseMatrix_Rows(A);
  // SUNDenseMatrix stores column-major, Eigen's default.
  c->lu.compute(Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(A), n, n));
  const auto diag = c->lu.matrixLU().diagonal();
  for (sunindextype i = 0; i < n; ++i)
    if (diag[i] == 0.0 || !std::isfinite(diag[i])) {
      c->last_flag = i + 1;  // as SUNLinSol_Dense: the 1-based column of the zero pivot
      return SUNLS_LUFACT_FAIL;
    }
  c->last_flag = 0;
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype /*tol*/) {
  const sunindextype n = SUNDenseMatrix_Rows(A);
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), n);
  xv = content(S)->lu.solve(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), n));
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) { return content(S)->last_flag; }

int space(SUNLinearSolver S, long* real_words, long* int_words) {
  const long n = content(S)->lu.matrixLU().rows();
  *real_words = n * n;
  *int_words = n;
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_eigen_dense_solver(int size, SUNContext context) {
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
  S->content = new (std::nothrow) Content(size);
  if (S->content == nullptr) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  return S;
}

}  // namespace gait
