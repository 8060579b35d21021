// The right-hand side's fixed-storage Cholesky (runtime/mechanics/small_cholesky.hpp): A = L L' solves agree
// with Eigen's LLT to round-off on random SPD matrices of the sizes the models use, the forward
// and back substitutions compose to the solve, and a matrix that is not positive definite (or
// not finite) is refused rather than factored.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "runtime/mechanics/small_cholesky.hpp"

using gait::SmallCholesky;

namespace {
Eigen::MatrixXd random_spd(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = u(rng);
  return B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
}
}  // namespace

TEST(SmallCholesky, SolvesLikeEigenOnRandomSpdMatrices) {
  std::mt19937 rng(7);
  for (int n : {1, 2, 4, 7, 10, 16})
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::MatrixXd A = random_spd(n, rng);
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> a = A;
      Eigen::VectorXd b = Eigen::VectorXd::Random(n), x = b;
      SmallCholesky<16> chol;
      ASSERT_TRUE(chol.factor(n, a.data(), n));
      chol.solve(x.data());
      const Eigen::VectorXd expected = A.llt().solve(b);
      const double cond = A.norm() * A.inverse().norm();
      EXPECT_LE((x - expected).norm(), 1e-13 * cond * expected.norm()) << "n = " << n;
      EXPECT_LE((A * x - b).norm(), 1e-12 * A.norm() * x.norm()) << "n = " << n;
      Eigen::LLT<Eigen::MatrixXd> llt(A);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(chol.diagonal(i), llt.matrixL()(i, i), 1e-12 * std::sqrt(A.norm()));
      Eigen::VectorXd y = b;  // forward then back = solve
      chol.forward_solve(y.data());
      EXPECT_LE((llt.matrixL().toDenseMatrix() * y - b).norm(), 1e-12 * b.norm() * cond);
      chol.back_solve(y.data());
      EXPECT_LE((y - x).norm(), 1e-14 * cond * x.norm());
    }
}

// The substitutions go four columns (rows of L') per pass; each entry must still be rounded as in
// the textbook loops, one column at a time, or every trajectory would move by round-off. Sizes
// 1..16 cover every remainder of the passes.
TEST(SmallCholesky, SubstitutionsHaveTheBitsOfOneColumnAtATime) {
  std::mt19937 rng(3);
  for (int n = 1; n <= 16; ++n)
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> a = random_spd(n, rng);
      SmallCholesky<16> chol;
      ASSERT_TRUE(chol.factor(n, a.data(), n));
      // The reference factor: the textbook algorithm again (its pivots must equal chol's).
      Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
      for (int j = 0; j < n; ++j) {
        for (int i = j; i < n; ++i) {
          double s = a(i, j);
          for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
          L(i, j) = i == j ? std::sqrt(s) : s * (1 / L(j, j));
        }
      }
      for (int i = 0; i < n; ++i) ASSERT_EQ(chol.diagonal(i), L(i, i)) << "the factor itself is the textbook one";
      Eigen::VectorXd b = Eigen::VectorXd::Random(n), x = b, expected = b;
      chol.forward_solve(x.data());
      for (int k = 0; k < n; ++k) {
        const double xk = expected[k] *= 1 / L(k, k);
        for (int i = k + 1; i < n; ++i) expected[i] -= L(i, k) * xk;
      }
      for (int i = 0; i < n; ++i) EXPECT_EQ(x[i], expected[i]) << "forward, n " << n << ", row " << i;
      chol.back_solve(x.data());
      for (int i = n - 1; i >= 0; --i) {
        const double xi = expected[i] *= 1 / L(i, i);
        for (int k = 0; k < i; ++k) expected[k] -= L(i, k) * xi;
      }
      for (int i = 0; i < n; ++i) EXPECT_EQ(x[i], expected[i]) << "back, n " << n << ", row " << i;
    }
}

TEST(SmallCholesky, RefusesMatricesThatAreNotPositiveDefinite) {
  SmallCholesky<4> chol;
  const double indefinite[4] = {1, 2, 2, 1};  // eigenvalues 3, -1
  EXPECT_FALSE(chol.factor(2, indefinite, 2));
  const double singular[4] = {1, 1, 1, 1};
  EXPECT_FALSE(chol.factor(2, singular, 2));
  const double nan[4] = {std::numeric_limits<double>::quiet_NaN(), 0, 0, 1};
  EXPECT_FALSE(chol.factor(2, nan, 2));
  const double inf[4] = {std::numeric_limits<double>::infinity(), 0, 0, 1};
  EXPECT_FALSE(chol.factor(2, inf, 2));
  const double fine[4] = {4, 2, 2, 3};
  EXPECT_TRUE(chol.factor(2, fine, 2));
  EXPECT_DOUBLE_EQ(chol.diagonal(0), 2.0);
  EXPECT_DOUBLE_EQ(chol.diagonal(1), std::sqrt(2.0));
}
