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
