// The Eigen-backed CVODE linear solver (runtime/integration/eigen_linear_solver.hpp): it solves what
// SUNLinSol_Dense solves, reports a zero pivot as SUNDIALS' recoverable set-up failure, and a
// simulation through it follows the same trajectory as through SUNLinSol_Dense.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <utility>
#include <sstream>

#include "runtime/integration/eigen_linear_solver.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "sundials_context.hpp"
#include "tests/params_copy.hpp"

using namespace gait;

namespace {

using Sundials = gait_test::SundialsContext;

// max_i |(A x - b)_i| with the dense A.
double largest_residual(SUNMatrix A, N_Vector x, N_Vector b, int n) {
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    double r = -NV_Ith_S(b, i);
    for (int j = 0; j < n; ++j) r += SM_ELEMENT_D(A, i, j) * NV_Ith_S(x, j);
    worst = std::max(worst, std::abs(r));
  }
  return worst;
}

TEST(EigenLinearSolver, SolvesRandomSystemsLikeSunLinSolDense) {
  Sundials s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {1, 3, 8, 52}) {
    SUNMatrix A = SUNDenseMatrix(n, n, s.ctx), A2 = SUNDenseMatrix(n, n, s.ctx);
    N_Vector x = N_VNew_Serial(n, s.ctx), x2 = N_VNew_Serial(n, s.ctx), b = N_VNew_Serial(n, s.ctx);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) SM_ELEMENT_D(A, i, j) = u(rng) + (i == j ? 2.0 : 0.0);
    for (int i = 0; i < n; ++i) NV_Ith_S(b, i) = u(rng);
    SUNMatCopy(A, A2);
    SUNLinearSolver eigen = make_eigen_dense_solver(n, s.ctx), dense = SUNLinSol_Dense(x2, A2, s.ctx);
    ASSERT_NE(eigen, nullptr);
    EXPECT_EQ(SUNLinSolGetType(eigen), SUNLINEARSOLVER_DIRECT);
    ASSERT_EQ(SUNLinSolInitialize(eigen), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSetup(eigen, A), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(eigen, A, x, b, 0.0), SUNLS_SUCCESS);
    SUNLinSolInitialize(dense);
    ASSERT_EQ(SUNLinSolSetup(dense, A2), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(dense, A2, x2, b, 0.0), SUNLS_SUCCESS);
    // The residual of A x = b with the original A (the Eigen solver leaves A untouched).
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(NV_Ith_S(x, i), NV_Ith_S(x2, i), 1e-12 * (1 + std::abs(NV_Ith_S(x2, i)))) << "n " << n << ", row " << i;
    EXPECT_LT(largest_residual(A, x, b, n), 1e-12) << "n " << n;
    SUNLinSolFree(eigen);
    SUNLinSolFree(dense);
    SUNMatDestroy(A);
    SUNMatDestroy(A2);
    N_VDestroy(x);
    N_VDestroy(x2);
    N_VDestroy(b);
  }
}

// A Newton matrix I - gamma J of a mechanical state (q, qd, s): rows of q are [I, -gamma I, 0].
// With `autonomous` > 0, the first `autonomous` internal states (rows 2k..2k+autonomous) depend
// only on each other (a CPG rhythm network without feedback); the other rows are dense.
// With `identity_rows`, every internal state's row is the identity's (their Jacobian rows left
// out of the Newton matrix: SolverOptions::internal_states_in_newton_matrix = false).
void fill_newton_matrix(SUNMatrix A, int n, int k, double gamma, std::mt19937& rng, int autonomous = 0,
                        bool identity_rows = false) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double& a = SM_ELEMENT_D(A, i, j);
      a = i < k ? (i == j ? 1.0 : (j == k + i ? -gamma : 0.0)) : u(rng) + (i == j ? 3.0 : 0.0);
      const bool in_network = i >= 2 * k && i < 2 * k + autonomous, column_in = j >= 2 * k && j < 2 * k + autonomous;
      if (in_network && !column_in) a = 0.0;
      if (identity_rows && i >= 2 * k) a = i == j ? 1.0 : 0.0;
    }
}

TEST(EigenLinearSolver, KinematicRowsAndAutonomousStatesAreEliminatedAndGiveTheFullSolution) {
  Sundials s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  struct Case {
    int n, k, autonomous;
    Factorization expected;
    bool identity_rows = false;
  };
  // The walker: 10 rates, 32 CPG states of which the rhythm network's 16 are autonomous, or all
  // 32 with identity rows (the CPG off the Newton matrix).
  for (const Case& c : {Case{8, 4, 0, Factorization::reduced}, Case{52, 10, 0, Factorization::reduced},
                        Case{20, 10, 0, Factorization::reduced}, Case{52, 10, 16, Factorization::block_triangular},
                        Case{52, 10, 32, Factorization::block_triangular}, Case{13, 4, 5, Factorization::block_triangular},
                        Case{52, 10, 0, Factorization::identity_block, true},
                        Case{13, 4, 0, Factorization::identity_block, true}}) {
    const int n = c.n, k = c.k;
    const double gamma = 3.7e-4;
    SUNMatrix A = make_newton_matrix(n, s.ctx);
    fill_newton_matrix(A, n, k, gamma, rng, c.autonomous, c.identity_rows);
    N_Vector x = N_VNew_Serial(n, s.ctx), b = N_VNew_Serial(n, s.ctx);
    for (int i = 0; i < n; ++i) NV_Ith_S(b, i) = u(rng);
    SUNLinearSolver reduced = make_eigen_dense_solver(n, s.ctx, k);
    ASSERT_NE(reduced, nullptr);
    SUNLinSolInitialize(reduced);
    ASSERT_EQ(SUNLinSolSetup(reduced, A), SUNLS_SUCCESS);
    EXPECT_EQ(eigen_solver_factorization(reduced), c.expected) << "n " << n;
    ASSERT_EQ(SUNLinSolSolve(reduced, A, x, b, 0.0), SUNLS_SUCCESS);
    EXPECT_LT(largest_residual(A, x, b, n), 1e-13) << "residual of A x = b, n " << n << ", " << c.autonomous << " autonomous states";
    // x and b may be the same vector (SUNDIALS allows it).
    N_Vector xb = N_VClone(b);
    N_VScale(1.0, b, xb);
    ASSERT_EQ(SUNLinSolSolve(reduced, A, xb, xb, 0.0), SUNLS_SUCCESS);
    for (int i = 0; i < n; ++i) EXPECT_EQ(NV_Ith_S(xb, i), NV_Ith_S(x, i)) << "aliased solve, row " << i;
    N_VDestroy(xb);
    SUNLinSolFree(reduced);
    SUNMatDestroy(A);
    N_VDestroy(x);
    N_VDestroy(b);
  }
}

// The reference the solver must equal bit for bit: Eigen's partial-pivoting LU of a, then one
// column at a time, forward through L and backward through U, multiplying by the pivots'
// reciprocals.
Eigen::VectorXd one_column_at_a_time(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  const Eigen::MatrixXd& LU = lu.matrixLU();
  const Eigen::VectorXd inverse_pivots = LU.diagonal().cwiseInverse();
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd x = lu.permutationP() * b;
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) x[i] -= LU(i, j) * x[j];
  for (int j = n - 1; j >= 0; --j) {
    x[j] *= inverse_pivots[j];
    for (int i = 0; i < j; ++i) x[i] -= LU(i, j) * x[j];
  }
  return x;
}

// The substitutions go four columns per pass, and the reduced system's right-hand side is a plain
// loop instead of Eigen's gemv: both must round exactly as the textbook order does, or every
// trajectory would move by round-off. Sizes 1..45 cover every remainder of the four-column passes;
// the unstructured matrices make the pivoting swap rows (the permutation is applied too).
TEST(EigenLinearSolver, SolutionsHaveTheBitsOfOneColumnAtATime) {
  Sundials s;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 1; n <= 45; ++n)
    for (int k : {0, n / 4}) {
      if (k > 0 && 2 * k > n) continue;
      SUNMatrix A = make_newton_matrix(n, s.ctx);
      const double gamma = 2.9e-3;
      fill_newton_matrix(A, n, k, gamma, rng);
      if (k == 0)  // no diagonal to favour: the partial pivoting swaps rows
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) SM_ELEMENT_D(A, i, j) = u(rng);
      Eigen::Map<const Eigen::MatrixXd> a(SUNDenseMatrix_Data(A), n, n);
      N_Vector x = N_VNew_Serial(n, s.ctx), b = N_VNew_Serial(n, s.ctx);
      Eigen::Map<Eigen::VectorXd> xv(NV_DATA_S(x), n), bv(NV_DATA_S(b), n);
      for (int i = 0; i < n; ++i) bv[i] = u(rng);
      SUNLinearSolver solver = make_eigen_dense_solver(n, s.ctx, k);
      SUNLinSolInitialize(solver);
      ASSERT_EQ(SUNLinSolSetup(solver, A), SUNLS_SUCCESS);
      ASSERT_EQ(SUNLinSolSolve(solver, A, x, b, 0.0), SUNLS_SUCCESS);
      Eigen::VectorXd expected(n);
      if (k == 0) {
        ASSERT_EQ(eigen_solver_factorization(solver), Factorization::full);
        expected = one_column_at_a_time(a, bv);
      } else {  // dq = b_q + gamma dqd, [A_v + gamma A_q, A_s] (dqd, ds) = b - A_q b_q (Eigen's gemv)
        ASSERT_EQ(eigen_solver_factorization(solver), Factorization::reduced) << "n " << n;
        const int m = n - k;
        const Eigen::MatrixXd coupling = a.bottomLeftCorner(m, k);
        Eigen::MatrixXd reduced = a.bottomRightCorner(m, m);
        reduced.leftCols(k) += gamma * coupling;
        Eigen::VectorXd rhs(m);
        rhs.noalias() = bv.tail(m) - coupling * bv.head(k);
        expected.tail(m) = one_column_at_a_time(reduced, rhs);
        expected.head(k) = bv.head(k) + gamma * expected.segment(k, k);
      }
      for (int i = 0; i < n; ++i) EXPECT_EQ(xv[i], expected[i]) << "n " << n << ", k " << k << ", row " << i;
      SUNLinSolFree(solver);
      SUNMatDestroy(A);
      N_VDestroy(x);
      N_VDestroy(b);
    }
}

TEST(EigenLinearSolver, WithoutTheKinematicStructureTheFullLuIsUsed) {
  Sundials s;
  std::mt19937 rng(5);
  const int n = 12, k = 4;
  SUNMatrix A = make_newton_matrix(n, s.ctx);
  SUNLinearSolver solver = make_eigen_dense_solver(n, s.ctx, k);
  SUNLinSolInitialize(solver);
  // Difference-quotient Jacobians make the q rows only nearly [I, -gamma I, 0].
  for (auto spoil : {std::pair{0, 1}, std::pair{2, k + 2}, std::pair{3, n - 1}}) {
    fill_newton_matrix(A, n, k, 0.01, rng);
    SM_ELEMENT_D(A, spoil.first, spoil.second) += 1e-15;
    ASSERT_EQ(SUNLinSolSetup(solver, A), SUNLS_SUCCESS);
    EXPECT_EQ(eigen_solver_factorization(solver), Factorization::full) << "entry (" << spoil.first << ", " << spoil.second << ")";
  }
  fill_newton_matrix(A, n, k, 0.01, rng, n - 2 * k);
  ASSERT_EQ(SUNLinSolSetup(solver, A), SUNLS_SUCCESS);
  EXPECT_EQ(eigen_solver_factorization(solver), Factorization::block_triangular);
  SM_ELEMENT_D(A, 2 * k, 1) = 1e-300;  // one internal state that feels q: the reduced block whole
  ASSERT_EQ(SUNLinSolSetup(solver, A), SUNLS_SUCCESS);
  EXPECT_EQ(eigen_solver_factorization(solver), Factorization::reduced);
  SUNLinSolFree(solver);
  SUNMatDestroy(A);
}

TEST(EigenLinearSolver, NewtonMatrixOperationsAreTheDenseOnes) {
  Sundials s;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 7;
  SUNMatrix fast = make_newton_matrix(n, s.ctx), dense = SUNDenseMatrix(n, n, s.ctx);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) SM_ELEMENT_D(fast, i, j) = SM_ELEMENT_D(dense, i, j) = u(rng);
  SUNMatrix fast_copy = SUNMatClone(fast), dense_copy = SUNMatClone(dense);
  EXPECT_EQ(fast_copy->ops->scaleaddi, fast->ops->scaleaddi) << "a clone keeps the fast operations";
  ASSERT_EQ(SUNMatCopy(fast, fast_copy), SUNMAT_SUCCESS);
  ASSERT_EQ(SUNMatCopy(dense, dense_copy), SUNMAT_SUCCESS);
  ASSERT_EQ(SUNMatScaleAddI(-0.37, fast_copy), SUNMAT_SUCCESS);
  ASSERT_EQ(SUNMatScaleAddI(-0.37, dense_copy), SUNMAT_SUCCESS);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) EXPECT_EQ(SM_ELEMENT_D(fast_copy, i, j), SM_ELEMENT_D(dense_copy, i, j));
  ASSERT_EQ(SUNMatZero(fast_copy), SUNMAT_SUCCESS);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) EXPECT_EQ(SM_ELEMENT_D(fast_copy, i, j), 0.0);
  SUNMatrix other = SUNDenseMatrix(n + 1, n + 1, s.ctx);
  EXPECT_NE(SUNMatCopy(fast, other), SUNMAT_SUCCESS) << "shapes must agree";
  for (SUNMatrix m : {fast, dense, fast_copy, dense_copy, other}) SUNMatDestroy(m);
}

TEST(EigenLinearSolver, ZeroPivotIsARecoverableSetupFailure) {
  Sundials s;
  const int n = 3;
  SUNMatrix A = SUNDenseMatrix(n, n, s.ctx);
  SUNMatZero(A);
  SM_ELEMENT_D(A, 0, 0) = 1;
  SM_ELEMENT_D(A, 1, 1) = 1;  // column 3 is zero: singular
  SUNLinearSolver eigen = make_eigen_dense_solver(n, s.ctx);
  SUNLinSolInitialize(eigen);
  const int flag = SUNLinSolSetup(eigen, A);
  EXPECT_GT(flag, 0) << "a positive flag tells CVODE to retry with a smaller step";
  EXPECT_EQ(flag, SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(eigen), 3);
  SUNLinSolFree(eigen);
  SUNMatDestroy(A);
}

TEST(EigenLinearSolver, DrivenProsthesisFollowsTheSameKneeAngleAsSunLinSolDense) {
  // ProsthesisExperiment reads the solver options from a parameter folder: two folders that
  // differ only in eigen_linear_solver.
  const ProsthesisExperiment experiment{ProsthesisExperimentOptions{}};
  const ProsthesisRun eigen = experiment.simulate(20400, 1020, 3, 100);
  ASSERT_TRUE(eigen.ok()) << eigen.sim.message;
  ProsthesisExperimentOptions o;
  const gait_test::TempDir dir("eigen_lu");
  gait_test::copy_params(default_params_dir(), dir, {{"solver.yaml", {{"eigen_linear_solver", "0"}}}});
  o.params_dir = dir.str();
  const ProsthesisExperiment dense_experiment{o};
  const ProsthesisRun dense = dense_experiment.simulate(20400, 1020, 3, 100);
  ASSERT_TRUE(dense.ok()) << dense.sim.message;
  EXPECT_STREQ(eigen.sim.stats.linear_solver, "eigen_lu");
  EXPECT_STREQ(dense.sim.stats.linear_solver, "sundials_dense") << "the parameter file's switch did not reach the simulator";
  ASSERT_EQ(eigen.knee_model.size(), dense.knee_model.size());
  double worst = 0;
  for (std::size_t i = 0; i < eigen.knee_model.size(); ++i)
    worst = std::max(worst, std::abs(eigen.knee_model[i] - dense.knee_model[i]));
  // Both integrate to rtol 1e-7; the LU round-off only moves the step sequence.
  EXPECT_LT(worst * 180 / M_PI, 1e-3) << "largest knee-angle difference " << worst * 180 / M_PI << " deg";
}

}  // namespace
