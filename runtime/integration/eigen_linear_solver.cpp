#include "runtime/integration/eigen_linear_solver.hpp"

#include "runtime/support/back_substitution.hpp"
#include "runtime/support/isa_clones.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

namespace gait {
namespace {

// One LU factorization and its pivots' reciprocals (for the back substitution of lu_solve).
struct LuFactors {
  explicit LuFactors(int size = 0) : lu(size) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd inverse_pivots;
};

struct Content {
  Content(int size, int kinematic) : n(size), k(kinematic), full(size), reduced(size - kinematic) {
    coupling.resize(size - kinematic, kinematic);
    schur.resize(size - kinematic, size - kinematic);
    rhs.resize(size - kinematic);
    in_closed.resize(size);
    work.resize(size);
  }
  int n, k;
  // Preallocated once: no allocation per step (the split blocks only when their sizes change).
  LuFactors full, reduced, closed_lu, rest_lu;
  Eigen::MatrixXd coupling;  // A[k:, :k], for the right-hand side
  Eigen::MatrixXd schur;     // the reduced block (rates qd, then internal states s)
  // The split of the reduced block: rows [closed_begin, closed_end) are internal states that
  // depend on no row outside the range; the rest are the other rows; rest_closed is the
  // (rest, closed) block. Found once and re-verified at every set-up (cheap), searched again
  // only when it no longer holds, or every kSplitRetry set-ups when there is none.
  int closed_begin = 0, closed_end = 0;
  int setups_since_search = 0;
  bool searched = false;
  // The closed block is exactly the identity (states whose Newton rows the simulator makes
  // I: SolverOptions::internal_states_in_newton_matrix = false): no factorization, no solve.
  bool closed_identity = false;
  std::vector<char> in_closed;  // search workspace
  Eigen::MatrixXd closed_block, rest_block, rest_closed;
  Eigen::VectorXd rhs, closed_x, rest_rhs, work;
  double gamma = 0;
  Factorization used = Factorization::full;
  sunindextype last_flag = 0;
};

Content* content(SUNLinearSolver S) { return static_cast<Content*>(S->content); }

// x <- A^-1 x from Eigen's factors A = P^-1 L U: PartialPivLU::solve's permutation and
// substitutions as plain column loops (axpy on the contiguous columns of the column-major
// factors), multiplying by the pivots' reciprocals. Eigen's triangular solves are panel-blocked
// and size-generic, and at the walker's 16 and 26 unknowns, called once per Newton iteration,
// they were about 10 % of a stride (perf); a division per row, each waiting for the last, then
// set the pace of the back substitution.
//
// Four columns per pass, through L here and through U by back_substitute
// (support/back_substitution.hpp, which says why): every entry still subtracts the columns' terms
// one by one in column order, so the bits are those of one column at a time. In every
// instruction set (isa_clones.hpp: no reduction, no contraction).
GAIT_ISA_CLONES void substitute(int n, const int* to, const double* __restrict LU, const double* __restrict inverse_pivots,
                                double* x, double* __restrict work) {
  for (int i = 0; i < n; ++i) work[to[i]] = x[i];
  auto column = [LU, n](int j) { return LU + static_cast<std::size_t>(j) * n; };
  int j = 0;
  for (; j + 4 <= n; j += 4) {  // L unit lower triangular: columns j .. j+3
    const double *__restrict c0 = column(j), *__restrict c1 = column(j + 1), *__restrict c2 = column(j + 2),
                 *__restrict c3 = column(j + 3);
    const double w0 = work[j];
    const double w1 = work[j + 1] - c0[j + 1] * w0;
    const double w2 = (work[j + 2] - c0[j + 2] * w0) - c1[j + 2] * w1;
    const double w3 = ((work[j + 3] - c0[j + 3] * w0) - c1[j + 3] * w1) - c2[j + 3] * w2;
    work[j + 1] = w1, work[j + 2] = w2, work[j + 3] = w3;
    for (int i = j + 4; i < n; ++i) work[i] = (((work[i] - c0[i] * w0) - c1[i] * w1) - c2[i] * w2) - c3[i] * w3;
  }
  for (; j < n; ++j) {
    const double wj = work[j];
    const double* __restrict c = column(j);
    for (int i = j + 1; i < n; ++i) work[i] -= c[i] * wj;
  }
  back_substitute(n, column, inverse_pivots, work);  // U upper triangular
  for (int i = 0; i < n; ++i) x[i] = work[i];
}

// res <- res - A x for the column-major rows x cols matrix A, in the order of Eigen's gemv
// (general_matrix_vector_product, which `res.noalias() -= A * x` calls): each entry's products
// summed from zero in column order, then subtracted from res; so the same bits. Four columns per
// pass over `sum` (rows entries), as in the substitutions, in every instruction set
// (isa_clones.hpp). Eigen's size-generic kernel, at 42 x 10 and 26 x 16, costs 3 % of a stride.
GAIT_ISA_CLONES void subtract_product(int rows, int cols, const double* __restrict A, const double* __restrict x,
                                      double* __restrict res, double* __restrict sum) {
  for (int i = 0; i < rows; ++i) sum[i] = 0.0;
  auto column = [A, rows](int j) { return A + static_cast<std::size_t>(j) * rows; };
  int j = 0;
  for (; j + 4 <= cols; j += 4) {
    const double *__restrict c0 = column(j), *__restrict c1 = column(j + 1), *__restrict c2 = column(j + 2),
                 *__restrict c3 = column(j + 3);
    const double x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
    for (int i = 0; i < rows; ++i) sum[i] = (((sum[i] + c0[i] * x0) + c1[i] * x1) + c2[i] * x2) + c3[i] * x3;
  }
  for (; j < cols; ++j) {
    const double* __restrict c = column(j);
    const double xj = x[j];
    for (int i = 0; i < rows; ++i) sum[i] = sum[i] + c[i] * xj;
  }
  for (int i = 0; i < rows; ++i) res[i] = res[i] - sum[i];
}

void lu_solve(const LuFactors& f, double* x, double* __restrict work) {
  substitute(static_cast<int>(f.lu.rows()), f.lu.permutationP().indices().data(), f.lu.matrixLU().data(),
             f.inverse_pivots.data(), x, work);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

// Rows 0..k-1 of A are exactly [I, -gamma I, 0] for one gamma (q' = qd), column-major data.
// Every entry is compared at every set-up, so the loop has no early exit and no per-entry branch
// (it vectorises): column j's rows are zero but at most one, row j (1) for j < k, row j - k
// (-gamma) for k <= j < 2k. A NaN compares unequal, as it should.
bool has_kinematic_rows(const double* A, int n, int k, double* gamma) {
  if (k == 0 || 2 * k > n) return false;
  const double g = -A[static_cast<std::size_t>(k) * n];  // A(0, k)
  bool differs = false;
  for (int j = 0; j < n; ++j) {
    const double* col = A + static_cast<std::size_t>(j) * n;
    const int special = j < k ? j : (j < 2 * k ? j - k : -1);
    const double expected = j < k ? 1.0 : -g;
    for (int i = 0; i < k; ++i) differs |= (col[i] != 0.0) & (i != special);
    if (special >= 0) differs |= col[special] != expected;
  }
  if (differs) return false;
  *gamma = g;
  return true;
}

// Factors `a` into f and checks its pivots (every factorization of the set-up): `offset` maps a
// reduced block's columns back. Also stores the pivots' reciprocals.
int factor(Content* c, LuFactors& f, const Eigen::Ref<const Eigen::MatrixXd>& a, int offset) {
  f.lu.compute(a);
  const auto diag = f.lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < diag.size(); ++i)
    if (diag[i] == 0.0 || !std::isfinite(diag[i])) {
      c->last_flag = offset + i + 1;  // as SUNLinSol_Dense: the 1-based column of the zero pivot
      return SUNLS_LUFACT_FAIL;
    }
  f.inverse_pivots = diag.cwiseInverse();
  c->last_flag = 0;
  return SUNLS_SUCCESS;
}

constexpr int kSplitRetry = 50;

// Whether rows [b, e) of the reduced block have exact zeros outside columns [b, e).
bool range_is_closed(const Content* c, int b, int e) {
  const int m = c->n - c->k, len = e - b;
  if (len <= 0) return false;
  return (c->schur.block(b, 0, len, b).array() == 0.0).all() &&
         (c->schur.block(b, e, len, m - e).array() == 0.0).all();
}

// Finds the largest set of internal rows whose nonzeros all lie in the set's columns (offenders
// removed until none is left) and sets [closed_begin, closed_end) to its first contiguous run
// (the CPG's rhythm network; isolated rows, such as a silent neuron's adaptation state, may join
// the set elsewhere). The caller checks that the run is closed by itself.
void search_closed_range(Content* c) {
  const int k = c->k, m = c->n - c->k;
  std::vector<char>& in = c->in_closed;
  for (int i = 0; i < m; ++i) in[i] = i >= k;  // candidates: every internal state
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = k; i < m; ++i) {
      if (!in[i]) continue;
      for (int j = 0; j < m; ++j)
        if (!in[j] && c->schur(i, j) != 0.0) {  // depends on a state outside the set
          in[i] = 0;
          changed = true;
          break;
        }
    }
  }
  int b = k;
  while (b < m && !in[b]) ++b;
  int e = b;
  while (e < m && in[e]) ++e;
  c->closed_begin = b;
  c->closed_end = e;
  c->setups_since_search = 0;
}

// Keeps the split valid for the current reduced block; true when there is one.
bool split_closed_states(Content* c) {
  if (range_is_closed(c, c->closed_begin, c->closed_end)) return true;
  const bool had_one = c->closed_end > c->closed_begin;
  if (!c->searched || had_one || ++c->setups_since_search >= kSplitRetry) {
    search_closed_range(c);
    c->searched = true;
  }
  return c->closed_end > c->closed_begin && range_is_closed(c, c->closed_begin, c->closed_end);
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Content* c = content(S);
  const int n = c->n, k = c->k, m = n - k;
  const double* data = SUNDenseMatrix_Data(A);
  Eigen::Map<const Eigen::MatrixXd> a(data, n, n);  // SUNDenseMatrix stores column-major
  if (!has_kinematic_rows(data, n, k, &c->gamma)) {
    c->used = Factorization::full;
    return factor(c, c->full, a, 0);
  }
  // dq = b_q + gamma dqd: the lower rows become [A_v + gamma A_q, A_s] (dqd, ds) = b - A_q b_q.
  c->coupling = a.bottomLeftCorner(m, k);
  c->schur = a.bottomRightCorner(m, m);
  c->schur.leftCols(k) += c->gamma * c->coupling;
  // Internal states that do not depend on the mechanics (the CPG's rhythm network without
  // sensory feedback: its rows have exact zeros outside its own columns) decouple: with them
  // first, the reduced block is block lower triangular, and the two diagonal blocks are factored
  // apart (for the walker 16^3 + 26^3 instead of 42^3 flops). The split is checked entry by entry
  // (split_closed_states), so it is exact, never an approximation.
  if (split_closed_states(c)) {
    const int b = c->closed_begin, e = c->closed_end, nc = e - b, tail = m - e, nr = m - nc;
    c->closed_block = c->schur.block(b, b, nc, nc);
    c->rest_block.resize(nr, nr);  // rows and columns [0, b) and [e, m)
    c->rest_block.topLeftCorner(b, b) = c->schur.topLeftCorner(b, b);
    c->rest_block.topRightCorner(b, tail) = c->schur.topRightCorner(b, tail);
    c->rest_block.bottomLeftCorner(tail, b) = c->schur.bottomLeftCorner(tail, b);
    c->rest_block.bottomRightCorner(tail, tail) = c->schur.bottomRightCorner(tail, tail);
    c->rest_closed.resize(nr, nc);
    c->rest_closed.topRows(b) = c->schur.block(0, b, b, nc);
    c->rest_closed.bottomRows(tail) = c->schur.block(e, b, tail, nc);
    c->closed_identity = c->closed_block.isIdentity(0.0);  // exactly: entries 1 and 0
    c->used = c->closed_identity ? Factorization::identity_block : Factorization::block_triangular;
    if (!c->closed_identity) {
      const int flag = factor(c, c->closed_lu, c->closed_block, k);
      if (flag != SUNLS_SUCCESS) return flag;
    }
    return factor(c, c->rest_lu, c->rest_block, k);
  }
  c->used = Factorization::reduced;
  return factor(c, c->reduced, c->schur, k);
}

int solve(SUNLinearSolver S, SUNMatrix /*A*/, N_Vector x, N_Vector b, realtype /*tol*/) {
  Content* c = content(S);
  const int n = c->n, k = c->k, m = n - k;
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), n);
  Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), n);
  double* work = c->work.data();
  if (c->used == Factorization::full) {
    xv = bv;  // x and b may alias
    lu_solve(c->full, xv.data(), work);
  } else {
    c->rhs = bv.tail(m);
    subtract_product(m, k, c->coupling.data(), bv.data(), c->rhs.data(), work);
    if (c->used == Factorization::reduced) {
      lu_solve(c->reduced, c->rhs.data(), work);
      xv.tail(m) = c->rhs;  // x and b may alias: b_q is read below, before x_q
    } else {  // block triangular: the closed internal states first, then the others
      const int first = c->closed_begin, e = c->closed_end, nc = e - first, tail = m - e;
      c->closed_x = c->rhs.segment(first, nc);
      if (!c->closed_identity) lu_solve(c->closed_lu, c->closed_x.data(), work);
      c->rest_rhs.resize(m - nc);
      c->rest_rhs.head(first) = c->rhs.head(first);
      c->rest_rhs.tail(tail) = c->rhs.tail(tail);
      subtract_product(m - nc, nc, c->rest_closed.data(), c->closed_x.data(), c->rest_rhs.data(), work);
      lu_solve(c->rest_lu, c->rest_rhs.data(), work);
      xv.segment(k, first) = c->rest_rhs.head(first);
      xv.segment(k + first, nc) = c->closed_x;
      xv.tail(tail) = c->rest_rhs.tail(tail);
    }
    xv.head(k) = bv.head(k) + c->gamma * xv.segment(k, k);
  }
  c->last_flag = 0;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) { return content(S)->last_flag; }

int space(SUNLinearSolver S, long* real_words, long* int_words) {
  const long n = content(S)->n, m = n - content(S)->k;
  *real_words = n * n + 3 * m * m + m * n;
  *int_words = 2 * n + m;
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

Factorization eigen_solver_factorization(SUNLinearSolver solver) { return content(solver)->used; }

SUNMatrix make_newton_matrix(int size, SUNContext context) {
  SUNMatrix A = SUNDenseMatrix(size, size, context);
  if (A != nullptr) install_fast_operations(A);
  return A;
}

}  // namespace gait
