// Stroboscopic period detection (paper FIGURES 5-6) checked on sequences with known periods:
// the logistic map's period-doubling cascade and a sampled sine.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/support/parameters.hpp"
#include "runtime/signals/period_detection.hpp"

namespace {

// Iterates x -> r x (1 - x) from x0 = 0.2, drops `transient` iterates, returns the next `count`.
std::vector<Eigen::VectorXd> logistic(double r, int transient = 2000, int count = 200) {
  double x = 0.2;
  for (int k = 0; k < transient; ++k) x = r * x * (1 - x);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(Eigen::VectorXd::Constant(1, x));
    x = r * x * (1 - x);
  }
  return out;
}

const Eigen::VectorXd kUnitScale = Eigen::VectorXd::Ones(1);

TEST(PeriodDetection, LogisticFixedPoint) {
  // r = 2.8: stable fixed point 1 - 1/r (multiplier 2 - r = -0.8).
  gait::PeriodResult p = gait::detect_period(logistic(2.8), kUnitScale);
  EXPECT_EQ(p.period, 1);
  EXPECT_TRUE(p.bounded);
  EXPECT_EQ(p.samples_used, 200);
  EXPECT_LT(p.spread, 1e-12);
}

TEST(PeriodDetection, LogisticPeriodDoublingCascade) {
  EXPECT_EQ(gait::detect_period(logistic(3.2), kUnitScale).period, 2);
  EXPECT_EQ(gait::detect_period(logistic(3.5), kUnitScale).period, 4);
  // r = 3.83 lies in the period-3 window (opens at 1 + sqrt(8) = 3.8284).
  EXPECT_EQ(gait::detect_period(logistic(3.83), kUnitScale).period, 3);
}

TEST(PeriodDetection, LogisticChaosHasNoPeriod) {
  gait::PeriodResult p = gait::detect_period(logistic(3.9), kUnitScale);
  EXPECT_EQ(p.period, 0);
  EXPECT_TRUE(p.bounded);
  // The closest miss is far from the tolerance: chaos, not a slowly converging orbit.
  EXPECT_GT(p.spread, 0.1);
  EXPECT_TRUE(std::isfinite(p.spread));
}

TEST(PeriodDetection, SpreadIsForTheDetectedPeriod) {
  // Period 2 with a tiny alternating perturbation, below tolerance: n = 1 fails, n = 2 passes and
  // its spread is that of samples 2 apart.
  std::vector<Eigen::VectorXd> s;
  for (int k = 0; k < 40; ++k) s.push_back(Eigen::VectorXd::Constant(1, (k % 2) + 1e-5 * (k % 4)));
  gait::PeriodResult p = gait::detect_period(s, kUnitScale);
  EXPECT_EQ(p.period, 2);
  EXPECT_NEAR(p.spread, 2e-5, 1e-12);
}

TEST(PeriodDetection, SampledSineWithPeriodThreeSamples) {
  // Two components of very different magnitude (angle, rate): scales make them comparable.
  std::vector<Eigen::VectorXd> s;
  for (int k = 0; k < 30; ++k) {
    double ph = 2 * M_PI * k / 3.0 + 0.3;
    Eigen::VectorXd v(2);
    v << 0.4 * std::sin(ph), 25.0 * std::cos(ph);
    s.push_back(v);
  }
  Eigen::VectorXd scales(2);
  scales << 0.4, 25.0;
  gait::PeriodResult p = gait::detect_period(s, scales);
  EXPECT_EQ(p.period, 3);
  EXPECT_LT(p.spread, 1e-12);

  // A search limited to n <= 2 finds nothing; its closest miss is reported.
  gait::PeriodOptions limited;
  limited.max_period = 2;
  gait::PeriodResult q = gait::detect_period(s, scales, limited);
  EXPECT_EQ(q.period, 0);
  EXPECT_GT(q.spread, 1.0);

  // Fewer than two repetitions (5 samples of a 3-sample pattern) do not establish period 3.
  std::vector<Eigen::VectorXd> few(s.begin(), s.begin() + 5);
  EXPECT_EQ(gait::detect_period(few, scales).period, 0);
  std::vector<Eigen::VectorXd> two(s.begin(), s.begin() + 6);
  EXPECT_EQ(gait::detect_period(two, scales).period, 3);
}

TEST(PeriodDetection, NonFiniteOrHugeSampleIsUnbounded) {
  std::vector<Eigen::VectorXd> s = logistic(2.8, 2000, 20);
  s[7][0] = std::numeric_limits<double>::quiet_NaN();
  gait::PeriodResult p = gait::detect_period(s, kUnitScale);
  EXPECT_FALSE(p.bounded);
  EXPECT_EQ(p.period, 0);
  EXPECT_TRUE(std::isinf(p.spread));

  s[7][0] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(gait::detect_period(s, kUnitScale).bounded);

  std::vector<Eigen::VectorXd> big(20, Eigen::VectorXd::Constant(1, 5.0));
  gait::PeriodOptions opt;
  opt.bound = 4.0;  // constant, so period 1, but outside the bound
  EXPECT_FALSE(gait::detect_period(big, kUnitScale, opt).bounded);
  opt.bound = 6.0;
  EXPECT_EQ(gait::detect_period(big, kUnitScale, opt).period, 1);
}

TEST(PeriodDetection, RejectsBadInput) {
  std::vector<Eigen::VectorXd> s = logistic(2.8, 100, 10);
  EXPECT_THROW(gait::detect_period(s, Eigen::VectorXd::Ones(2)), std::invalid_argument);
  EXPECT_THROW(gait::detect_period(s, Eigen::VectorXd::Zero(1)), gait::ParameterError);
  gait::PeriodOptions bad;
  bad.max_period = 0;
  EXPECT_THROW(gait::detect_period(s, kUnitScale, bad), gait::ParameterError);
  gait::PeriodResult empty = gait::detect_period({}, kUnitScale);
  EXPECT_EQ(empty.period, 0);
  EXPECT_EQ(empty.samples_used, 0);
}

}  // namespace
