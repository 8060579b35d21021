// Fixed-point refinement (Ceres), finite-difference map Jacobians (paper Eq. 20) and their
// eigenvalues, checked on maps with closed-form fixed points and multipliers.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <limits>

#include "runtime/numerics/fixed_point.hpp"
#include "runtime/support/interrupt.hpp"

namespace {

using cd = std::complex<double>;

// Expected eigenvalues sorted like analyse_eigenvalues: by decreasing modulus, then real, imag.
void expect_eigenvalues(const Eigen::VectorXcd& got, std::vector<cd> want, double tol) {
  std::sort(want.begin(), want.end(), [](cd a, cd b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  ASSERT_EQ(got.size(), static_cast<Eigen::Index>(want.size()));
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_LT(std::abs(got[i] - want[i]), tol)
        << "eigenvalue " << i << ": " << got[i] << " vs " << want[i];
}

// ---------------------------------------------------------------------------------------------
// Affine map x -> A x + b with A = S B S^-1, B = blockdiag([0.3 -0.6; 0.6 0.3], 0.5, -1.3):
// eigenvalues 0.3 +- 0.6i, 0.5, -1.3 (unstable), fixed point (I - A)^-1 b.

struct Affine {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Affine() {
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4, 4);
    B << 0.3, -0.6, 0, 0, 0.6, 0.3, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, -1.3;
    Eigen::MatrixXd S(4, 4);
    S << 1, 0.2, -0.3, 0.1, 0.4, 1, 0.2, -0.5, 0, 0.3, 1, 0.2, -0.2, 0.1, 0.6, 1;
    A = S * B * S.inverse();
    b = Eigen::Vector4d(0.5, -1.0, 2.0, 0.25);
  }
  Eigen::VectorXd fixed_point() const {
    return (Eigen::MatrixXd::Identity(4, 4) - A).partialPivLu().solve(b);
  }
  gait::PointMap map() const {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
      px = A * x + b;
      return true;
    };
  }
};

TEST(FixedPoint, AffineMapFixedPointAndEigenvalues) {
  Affine aff;
  const Eigen::VectorXd xs = aff.fixed_point();
  Eigen::VectorXd x0 = xs + Eigen::Vector4d(1.0, -2.0, 0.5, 3.0);

  gait::FixedPointResult r = gait::refine_fixed_point(aff.map(), x0);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.x - xs).norm(), 1e-8);
  EXPECT_LT(r.residual_norm, 1e-9);
  EXPECT_EQ(r.failed_evaluations, 0);
  EXPECT_GT(r.map_evaluations, 9);  // at least one central Jacobian (2n + 1 = 9) and a check
  EXPECT_GT(r.wall_seconds, 0) << "the refinement records the time it took";

  // Eq. (20) perturbations: 1e-5 for the "positions" (0, 1), 1e-4 for the "velocities" (2, 3).
  const Eigen::VectorXd steps = Eigen::Vector4d(1e-5, 1e-5, 1e-4, 1e-4);
  for (auto scheme : {gait::DifferenceScheme::central, gait::DifferenceScheme::forward}) {
    gait::MapJacobian mj = gait::map_jacobian(aff.map(), r.x, steps, scheme, 2);
    ASSERT_TRUE(mj.ok) << mj.message;
    EXPECT_LT((mj.J - aff.A).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_EQ(mj.evaluations, scheme == gait::DifferenceScheme::central ? 9 : 5);
    gait::EigenAnalysis ea = gait::analyse_eigenvalues(mj.J);
    expect_eigenvalues(ea.eigenvalues, {cd(0.3, 0.6), cd(0.3, -0.6), cd(0.5, 0), cd(-1.3, 0)},
                       1e-6);
    EXPECT_NEAR(ea.largest_modulus, 1.3, 1e-6);
    EXPECT_FALSE(ea.stable);
  }
}

// A Jacobian from one call (the walker's monodromy matrix) replaces the differences: with the
// exact one the refinement needs one P call per Jacobian instead of 2n + 1, and with one off by
// 1e-3 (the monodromy against the difference Jacobian) it still reaches the goal, more slowly.
TEST(FixedPoint, AJacobianFromOneCallReplacesTheDifferences) {
  const Affine aff;
  const Eigen::VectorXd xs = aff.fixed_point(), x0 = xs + Eigen::Vector4d(1.0, -2.0, 0.5, 3.0);
  for (const double error : {0.0, 1e-3}) {
    int calls = 0;
    gait::FixedPointOptions o;
    o.jacobian = [&](const Eigen::VectorXd& x) {
      ++calls;
      gait::MapJacobian j;
      j.ok = true;
      j.J = aff.A * (1 + error) + error * Eigen::MatrixXd::Ones(4, 4);
      j.px = aff.A * x + aff.b;
      return j;
    };
    const gait::FixedPointResult r = gait::refine_fixed_point(aff.map(), x0, o);
    EXPECT_TRUE(r.converged) << r.message;
    EXPECT_LT((r.x - xs).norm(), 1e-8) << "Jacobian error " << error;
    EXPECT_GE(calls, 1) << "the callback gives the Jacobian";
    EXPECT_LT(r.map_evaluations, 2 + 2 * r.iterations + 2) << "no difference columns: one P call per evaluation";
    if (error == 0) {
      EXPECT_LE(r.iterations, 3) << "Newton on an affine map with its exact Jacobian";
    }
  }
}

TEST(FixedPoint, ScalingDoesNotMoveTheFixedPoint) {
  Affine aff;
  gait::FixedPointOptions o;
  o.scales = Eigen::Vector4d(0.1, 0.1, 10.0, 10.0);
  o.steps = Eigen::Vector4d(1e-5, 1e-5, 1e-4, 1e-4);
  o.run.threads = 2;
  gait::FixedPointResult r = gait::refine_fixed_point(aff.map(), Eigen::VectorXd::Zero(4), o);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.x - aff.fixed_point()).norm(), 1e-8);
  EXPECT_NEAR(r.scaled_residual_norm, r.residual.cwiseQuotient(o.scales).norm(), 1e-300);
}

// ---------------------------------------------------------------------------------------------
// Stroboscopic map of x'' + 2 zeta w x' + w^2 x = F cos(W t) over one forcing period T = 2 pi / W,
// state (x, x') at t = 0 mod T, integrated numerically by fixed-step RK4 (2000 steps per period:
// local error ~ (w h)^5 / 120 ~ 2e-14, so ~1e-10 on the map, far below the tolerances checked).
// Closed forms: the fixed point is the steady state x_p(t) = Re(F H e^{iWt}),
// H = 1 / (w^2 - W^2 + 2 i zeta w W), at t = 0: x = F Re H, x' = -W F Im H; the Floquet
// multipliers are exp(lambda T) with lambda = -zeta w +- i w sqrt(1 - zeta^2).

struct Oscillator {
  double zeta = 0.1, w = 2.0, W = 1.3, F = 1.5;
  int steps = 2000;
  double period() const { return 2 * M_PI / W; }
  Eigen::Vector2d rhs(double t, const Eigen::Vector2d& s) const {
    return {s[1], F * std::cos(W * t) - 2 * zeta * w * s[1] - w * w * s[0]};
  }
  Eigen::Vector2d flow(Eigen::Vector2d s) const {
    const double h = period() / steps;
    for (int k = 0; k < steps; ++k) {
      double t = k * h;
      Eigen::Vector2d k1 = rhs(t, s), k2 = rhs(t + h / 2, s + h / 2 * k1),
                      k3 = rhs(t + h / 2, s + h / 2 * k2), k4 = rhs(t + h, s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return s;
  }
  Eigen::Vector2d steady_state() const {
    cd H = 1.0 / cd(w * w - W * W, 2 * zeta * w * W);
    return {F * H.real(), -W * F * H.imag()};
  }
  std::vector<cd> multipliers() const {
    cd lambda(-zeta * w, w * std::sqrt(1 - zeta * zeta));
    return {std::exp(lambda * period()), std::exp(std::conj(lambda) * period())};
  }
  // The stroboscopic map x -> flow(x) (this oscillator must outlive it).
  gait::PointMap map() const {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
      px = flow(x);
      return true;
    };
  }
};

TEST(FixedPoint, DrivenOscillatorStroboscopicMap) {
  Oscillator osc;
  const gait::PointMap P = osc.map();
  gait::FixedPointOptions o;
  o.steps = Eigen::Vector2d(1e-5, 1e-4);  // position, velocity (paper Eq. 20)
  gait::FixedPointResult r = gait::refine_fixed_point(P, Eigen::Vector2d(1.0, -1.0), o);
  EXPECT_TRUE(r.converged) << r.message;
  const Eigen::Vector2d xs = osc.steady_state();
  EXPECT_LT((r.x - xs).norm(), 1e-8) << r.x.transpose() << " vs " << xs.transpose();
  EXPECT_LT(r.residual_norm, 1e-9);

  gait::MapJacobian mj = gait::map_jacobian(P, r.x, o.steps, gait::DifferenceScheme::forward);
  ASSERT_TRUE(mj.ok) << mj.message;
  gait::EigenAnalysis ea = gait::analyse_eigenvalues(mj.J);
  expect_eigenvalues(ea.eigenvalues, osc.multipliers(), 1e-6);
  EXPECT_NEAR(ea.largest_modulus, std::exp(-osc.zeta * osc.w * osc.period()), 1e-6);
  EXPECT_TRUE(ea.stable);
}

// ---------------------------------------------------------------------------------------------
// Maps that fail.

// P(x) = x - (atan(x0 - 1), atan(x1 + 2) / 2), fixed point (1, -2), undefined ("the walker fell")
// farther than 3 from it in either component. From (3.5, 0.4) the Gauss-Newton step overshoots
// into the undefined region (Newton on atan diverges beyond 1.39), so Ceres must back off.
struct Fragile {
  std::atomic<long> failures{0};
  gait::PointMap map() {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
      if (std::abs(x[0] - 1) > 3 || std::abs(x[1] + 2) > 3) {
        ++failures;
        return false;
      }
      px = x - Eigen::Vector2d(std::atan(x[0] - 1), 0.5 * std::atan(x[1] + 2));
      return true;
    };
  }
};

TEST(FixedPoint, FailingEvaluationsShrinkTheStepNotPoisonTheSolve) {
  Fragile fr;
  gait::FixedPointResult r = gait::refine_fixed_point(fr.map(), Eigen::Vector2d(3.5, 0.4));
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.x - Eigen::Vector2d(1, -2)).norm(), 1e-8);
  EXPECT_GT(fr.failures.load(), 0);  // the failure region was actually hit
  EXPECT_EQ(r.failed_evaluations, fr.failures.load());
  EXPECT_TRUE(r.x.allFinite());
}

TEST(FixedPoint, FailureAtTheStartIsReportedNotNaN) {
  Fragile fr;
  gait::FixedPointResult r = gait::refine_fixed_point(fr.map(), Eigen::Vector2d(10, 0));
  EXPECT_EQ(r.outcome, gait::Outcome::invalid_start);
  EXPECT_EQ(r.x, Eigen::Vector2d(10, 0));
  EXPECT_TRUE(std::isinf(r.residual_norm));
  EXPECT_EQ(r.residual.size(), 0);
  EXPECT_FALSE(r.converged);
  EXPECT_STREQ(gait::outcome_name(r.outcome), "invalid_start");

  // Maps that "succeed" with NaN or the wrong size are failures too.
  gait::PointMap nan_map = [](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    px = x;
    px[0] = std::nan("");
    return true;
  };
  EXPECT_EQ(gait::refine_fixed_point(nan_map, Eigen::Vector2d(0, 0)).outcome,
            gait::Outcome::invalid_start);
  gait::PointMap short_map = [](const Eigen::VectorXd&, Eigen::VectorXd& px) {
    px = Eigen::VectorXd::Zero(1);
    return true;
  };
  EXPECT_EQ(gait::refine_fixed_point(short_map, Eigen::Vector2d(0, 0)).outcome,
            gait::Outcome::invalid_start);
}

TEST(FixedPoint, JacobianNextToTheFailureRegionFails) {
  Fragile fr;
  const Eigen::Vector2d steps(1e-5, 1e-4);
  // x0 - 1 = 3 - 1e-6: the +h perturbation of component 0 leaves the domain.
  gait::MapJacobian mj = gait::map_jacobian(fr.map(), Eigen::Vector2d(4 - 1e-6, 0), steps);
  EXPECT_FALSE(mj.ok);
  EXPECT_EQ(mj.failed_component, 0);
  EXPECT_EQ(mj.J.size(), 0);
  EXPECT_EQ(mj.px.size(), 2);  // P(x) itself was fine
  EXPECT_NE(mj.message.find("x + h e_0"), std::string::npos) << mj.message;
  // With backward_on_failure the failed column is a backward difference, and says so.
  gait::MapJacobian back = gait::map_jacobian(fr.map(), Eigen::Vector2d(4 - 1e-6, 0), steps,
                                              gait::DifferenceScheme::forward, 1, /*backward_on_failure=*/true);
  ASSERT_TRUE(back.ok) << back.message;
  EXPECT_EQ(back.backward_components, std::vector<int>{0});
  EXPECT_NEAR(back.J(0, 0), 1 - 1 / (1 + 9.0), 1e-5);  // u = x0 - 1 = 3
  EXPECT_NEAR(back.J(1, 1), 1 - 0.5 / (1 + 4.0), 1e-4);  // v = x1 + 2 = 2
  // Outside: fails at x itself.
  gait::MapJacobian out = gait::map_jacobian(fr.map(), Eigen::Vector2d(9, 0), steps);
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.failed_component, -1);
  // Well inside: the analytic Jacobian diag(1 - 1/(1 + u^2), 1 - 0.5/(1 + v^2)).
  gait::MapJacobian in = gait::map_jacobian(fr.map(), Eigen::Vector2d(2, -1), steps);
  ASSERT_TRUE(in.ok);
  EXPECT_NEAR(in.J(0, 0), 0.5, 1e-9);
  EXPECT_NEAR(in.J(1, 1), 0.75, 1e-8);
  EXPECT_NEAR(in.J(0, 1), 0.0, 1e-12);
  EXPECT_THROW(gait::map_jacobian(fr.map(), Eigen::Vector2d(2, -1), Eigen::Vector2d(1e-5, 0)),
               std::invalid_argument);
}

// The Fragile map with thin failing slabs on both sides of the fixed point's x0 = 1, at 0.5 to 1.5
// Jacobian steps away: once the iterates are that close, both the forward perturbation and the
// mirrored one fail, so the refinement must take column 0 from its previous Jacobian (the
// stability Jacobian there must still fail: it has no such fallback).
TEST(FixedPoint, PerturbedFailuresNearTheFixedPointDoNotEndTheRefinement) {
  const double h = 1e-5;
  std::atomic<long> slab_hits{0};
  gait::PointMap map = [&](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    const double d = std::abs(x[0] - 1);
    if (d > 0.5 * h && d < 1.5 * h) {
      ++slab_hits;
      return false;
    }
    px = x - Eigen::Vector2d(std::atan(x[0] - 1), 0.5 * std::atan(x[1] + 2));
    return true;
  };
  gait::FixedPointOptions o;
  o.scheme = gait::DifferenceScheme::forward;
  o.steps = Eigen::Vector2d(h, h);
  o.residual_tolerance = 1e-12;
  const gait::FixedPointResult r = gait::refine_fixed_point(map, Eigen::Vector2d(1.3, -1.8), o);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.x - Eigen::Vector2d(1, -2)).norm(), 1e-11);
  EXPECT_GT(slab_hits.load(), 0) << "the slabs were never hit: the test does not test the fallback";
  EXPECT_FALSE(gait::map_jacobian(map, Eigen::Vector2d(1 + 0.2 * h, -2), o.steps, o.scheme).ok);
}

TEST(FixedPoint, ExceptionsAndInterruptsEndTheSolve) {
  std::atomic<int> calls{0};
  gait::PointMap throwing = [&](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    if (++calls > 3) throw std::runtime_error("integrator blew up");
    px = 0.5 * x;
    return true;
  };
  EXPECT_THROW(gait::refine_fixed_point(throwing, Eigen::Vector2d(1, 1)), std::runtime_error);

  Oscillator osc;
  gait::PointMap P = [&](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    gait::request_interrupt();
    px = osc.flow(x);
    return true;
  };
  gait::FixedPointResult r = gait::refine_fixed_point(P, Eigen::Vector2d(1.0, -1.0));
  EXPECT_EQ(r.outcome, gait::Outcome::interrupted) << r.message;
  EXPECT_TRUE(r.x.allFinite());
  gait::clear_interrupt();
}

// RunOptions::stop ends the refinement as an interrupt does, with the process flag untouched.
TEST(FixedPoint, TheRunOptionsStopPredicateEndsTheSolve) {
  Oscillator osc;
  const gait::PointMap P = osc.map();
  gait::FixedPointOptions o;
  o.run.stop = [] { return true; };
  const gait::FixedPointResult r = gait::refine_fixed_point(P, Eigen::Vector2d(1.0, -1.0), o);
  EXPECT_EQ(r.outcome, gait::Outcome::interrupted) << r.message;
  EXPECT_FALSE(gait::interrupted());
}

TEST(FixedPoint, EigenAnalysisChecksItsInput) {
  EXPECT_THROW(gait::analyse_eigenvalues(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(2, 2);
  bad(0, 1) = std::nan("");
  EXPECT_THROW(gait::analyse_eigenvalues(bad), std::invalid_argument);
  Eigen::Matrix2d rot;
  rot << 0, -0.9, 0.9, 0;  // eigenvalues +-0.9i
  gait::EigenAnalysis ea = gait::analyse_eigenvalues(rot);
  EXPECT_TRUE(ea.stable);
  EXPECT_NEAR(ea.largest_modulus, 0.9, 1e-14);
  EXPECT_GT(ea.eigenvalues[0].imag(), 0);  // ties in modulus: ordered by imaginary part
}

}  // namespace
