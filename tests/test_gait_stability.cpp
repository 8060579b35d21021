// runtime/walker/gait_stability.cpp (settle, refine, judge) on section maps whose fixed point and
// multipliers are known in closed form: F(s) = s* + A (s - s*) + quadratic terms, so dF/ds at s*
// is A, and the eigenvalues of A are the multipliers the analysis must report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "runtime/walker/gait_stability.hpp"

using namespace gait;

namespace {

// A = P B P^-1 with B a rotation-scaling block (multipliers r e^{+-i w}) and one real multiplier.
struct KnownMap {
  Eigen::Vector3d fixed{0.2, -0.1, 1.5};
  Eigen::Matrix3d A;
  std::vector<std::complex<double>> multipliers;
  int fail_at_call = -1;  // the map fails on this call (counted from 0); -1: never
  mutable int calls = 0;

  KnownMap(double real_multiplier, double r, double w) {
    Eigen::Matrix3d B;
    B << r * std::cos(w), -r * std::sin(w), 0, r * std::sin(w), r * std::cos(w), 0, 0, 0, real_multiplier;
    Eigen::Matrix3d P;
    P << 1.0, 0.3, -0.2, 0.1, 1.0, 0.4, -0.3, 0.2, 1.0;
    A = P * B * P.inverse();
    multipliers = {std::polar(r, w), std::polar(r, -w), {real_multiplier, 0}};
    std::sort(multipliers.begin(), multipliers.end(),
              [](auto a, auto b) { return std::abs(a) != std::abs(b) ? std::abs(a) > std::abs(b) : a.imag() > b.imag(); });
  }

  SectionMap section_map() const {
    SectionMap m;
    m.map = [this](const Eigen::VectorXd& s) {
      StateMapResult r;
      if (calls++ == fail_at_call) {
        r.outcome = Outcome::fall;
        r.message = "the walker fell";
        return r;
      }
      const Eigen::Vector3d d = s - fixed;
      // Quadratic terms: the map is not linear, but its Jacobian at the fixed point is A.
      const Eigen::Vector3d quadratic(0.3 * d[0] * d[0], -0.2 * d[0] * d[1], 0.1 * d[2] * d[2]);
      r.outcome = Outcome::completed;
      r.s_next = fixed + A * d + quadratic;
      r.stride_time = 1.1;
      r.hip_advance = 1.3;
      return r;
    };
    m.scales = Eigen::Vector3d(1.0, 1.0, 0.1);         // the third coordinate is a "rate"
    m.perturbations = Eigen::Vector3d(1e-5, 1e-5, 1e-4);  // Eq. (20)
    return m;
  }
};

GaitStabilityOptions quiet() {
  GaitStabilityOptions o;
  o.run.progress = false;
  o.run.threads = 1;
  return o;
}

void expect_multipliers(const EigenAnalysis& e, const KnownMap& f, double tolerance) {
  ASSERT_EQ(e.eigenvalues.size(), 3);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(e.eigenvalues[i] - f.multipliers[i]), tolerance)
        << "multiplier " << i << ": " << e.eigenvalues[i] << " against " << f.multipliers[i];
  EXPECT_NEAR(e.largest_modulus, std::abs(f.multipliers[0]), tolerance);
}

}  // namespace

TEST(Settle, AttractingOrbitPullsTheIteratesInAtItsLeadingMultiplier) {
  const KnownMap f(-0.8, 0.5, 0.6);  // leading multiplier -0.8
  const Eigen::Vector3d start = f.fixed + Eigen::Vector3d(0.01, -0.02, 0.05);
  const SettleResult r = settle(f.section_map(), start, 60);
  EXPECT_TRUE(r.message.empty()) << r.message;
  ASSERT_EQ(r.costs.size(), 61u);
  EXPECT_EQ(r.stride_times.size(), 61u);
  EXPECT_DOUBLE_EQ(r.stride_lengths.back(), 1.3);
  // The cost |S (F(s) - s)| falls by |lambda_1| = 0.8 per iterate once the faster modes (0.5)
  // have died out and the quadratic terms are negligible.
  for (int i = 40; i < 60; ++i) EXPECT_NEAR(r.costs[i + 1] / r.costs[i], 0.8, 1e-3) << "iterate " << i;
  EXPECT_LT((r.s - f.fixed).norm(), 1e-5);
}

TEST(Settle, AFailedStrideEndsTheSettlingWithTheIterateAndTheReason) {
  KnownMap f(-0.8, 0.5, 0.6);
  f.fail_at_call = 3;
  const SettleResult r = settle(f.section_map(), f.fixed + Eigen::Vector3d(0.01, 0, 0), 10);
  EXPECT_EQ(r.costs.size(), 3u);
  EXPECT_NE(r.message.find("fall at iterate 3"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("the walker fell"), std::string::npos) << r.message;
}

TEST(RefineAndJudge, FindsAStableFixedPointAndItsMultipliers) {
  const KnownMap f(-0.7, 0.6, 0.9);
  const Eigen::Vector3d start = f.fixed + Eigen::Vector3d(0.03, -0.02, 0.2);
  const GaitStability g = refine_and_judge(f.section_map(), start, quiet());
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  EXPECT_LT(g.fixed.scaled_residual_norm, 1e-8);
  EXPECT_LT((g.fixed_point - f.fixed).norm(), 1e-8);
  ASSERT_TRUE(g.jacobian.ok) << g.jacobian.message;
  // Forward differences on quadratic terms of size 0.3: error ~ 0.3 * 1e-4 in the worst column.
  EXPECT_LT((g.jacobian.J - f.A).cwiseAbs().maxCoeff(), 1e-4);
  expect_multipliers(g.eigen, f, 1e-4);
  EXPECT_TRUE(g.eigen.stable);
}

TEST(RefineAndJudge, CentralDifferencesGiveTheJacobianToSecondOrder) {
  const KnownMap f(-0.7, 0.6, 0.9);
  GaitStabilityOptions o = quiet();
  o.central = true;
  const GaitStability g = refine_and_judge(f.section_map(), f.fixed + Eigen::Vector3d(0.01, 0.01, 0.01), o);
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  ASSERT_TRUE(g.jacobian.ok) << g.jacobian.message;
  // Central differences are exact on quadratic terms, so what remains is that the Jacobian is taken
  // at the refined point, not at s* itself: dF/ds there differs from A by ~0.6 |s - s*| (~1e-9).
  // Forward differences were off by ~1e-5 (the previous test).
  EXPECT_LT((g.jacobian.J - f.A).cwiseAbs().maxCoeff(), 1e-7);
  expect_multipliers(g.eigen, f, 1e-7);
}

TEST(RefineAndJudge, RefinementReachesAnUnstableFixedPointThatSettlingCannot) {
  const KnownMap f(1.25, 0.5, 0.3);  // one multiplier outside the unit circle
  const Eigen::Vector3d start = f.fixed + Eigen::Vector3d(0.02, 0.01, -0.03);
  const SettleResult settled = settle(f.section_map(), start, 15);
  ASSERT_FALSE(settled.costs.empty());
  EXPECT_GT(settled.costs.back(), settled.costs.front()) << "iterates of an unstable orbit move away";
  const GaitStability g = refine_and_judge(f.section_map(), start, quiet());
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  EXPECT_LT(g.fixed.scaled_residual_norm, 1e-8);
  // |S (F(s) - s)| < 1e-8 places s within |(S (A - I))^-1| 1e-8 of s*: A - I has the eigenvalue
  // 0.25 here and the third coordinate's weight is 0.1, so up to ~4e-7.
  EXPECT_LT((g.fixed_point - f.fixed).norm(), 1e-6);
  expect_multipliers(g.eigen, f, 1e-4);
  EXPECT_FALSE(g.eigen.stable);
}
