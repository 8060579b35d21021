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

// ---- An autonomous limit cycle through the Simulator and an event-defined section -------------
// The free rod (models/free_rod.yaml) driven by a Hopf oscillator carried as a force element's
// internal states (u, v): u' = u (1 - r^2) - w v, v' = v (1 - r^2) + w u, whose limit cycle r = 1
// has period T = 2 pi / w and radial multiplier exp(-2 T). The rod's x, y and angle are linear
// spring-dampers, y pulled towards a u (gravity balanced), so the monodromy matrix is block
// triangular: the nontrivial Floquet multipliers are exp(-2 T) and exp(lambda T) of each
// oscillator's two roots lambda = -c / 2m +- i sqrt(k / m - (c / 2m)^2), in closed form. The
// section is the rod's end_a reaching the ground while falling, an event of the Simulator as the
// walker's heel strike is; the map, its refinement and its multipliers are the walker's code.

#include "runtime/integration/simulator.hpp"
#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/mechanics/force_elements.hpp"

namespace {

struct Oscillator {
  double mass, stiffness, damping;
  std::complex<double> root() const {  // the upper root lambda
    const double decay = damping / (2 * mass);
    return {-decay, std::sqrt(stiffness / mass - decay * decay)};
  }
};

class HopfDrivenRod : public ForceElement {
 public:
  HopfDrivenRod(const MultibodySystem& s, double omega, double amplitude, Oscillator x, Oscillator y, Oscillator th)
      : x_(s.coord("x")), y_(s.coord("y")), th_(s.coord("th")), weight_(s.parameter("m_rod") * s.parameter("g")),
        omega_(omega), amplitude_(amplitude), ox_(x), oy_(y), oth_(th) {}
  void apply(const ForceContext& c, double* Q, double*) const override {
    Q[x_] += -ox_.stiffness * c.q[x_] - ox_.damping * c.qd[x_];
    Q[y_] += -oy_.stiffness * (c.q[y_] - amplitude_ * c.state[0]) - oy_.damping * c.qd[y_] + weight_;
    Q[th_] += -oth_.stiffness * c.q[th_] - oth_.damping * c.qd[th_];
  }
  int state_size() const override { return 2; }
  void initial_state(double* s) const override { s[0] = 1, s[1] = 0; }
  void state_derivatives(const ForceContext& c, double* ds) const override {
    const double u = c.state[0], v = c.state[1], r2 = u * u + v * v;
    ds[0] = u * (1 - r2) - omega_ * v;
    ds[1] = v * (1 - r2) + omega_ * u;
  }

 private:
  int x_, y_, th_;
  double weight_, omega_, amplitude_;
  Oscillator ox_, oy_, oth_;
};

}  // namespace

TEST(RefineAndJudge, AHopfDrivenRodsMultipliersThroughTheSimulatorAreTheClosedFormOnes) {
  MultibodySystem sys({gait_generated::find_model("free_rod")});
  const double omega = 2 * M_PI, period = 2 * M_PI / omega;  // T = 1 s
  const double m = sys.parameter("m_rod"), inertia = sys.parameter("I_rod"), half = sys.parameter("l_rod") / 2;
  const Oscillator ox{m, 20, 2 * m * std::log(1 / 0.7)}, oy{m, 100, 2 * m * std::log(1 / 0.5)},
      oth{inertia, 30 * inertia, 2 * inertia * std::log(1 / 0.3)};
  ConstrainedDynamics dyn(sys, {std::make_shared<HopfDrivenRod>(sys, omega, 0.03, ox, oy, oth)});
  SolverOptions tight = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
  tight.relative_tolerance = 1e-11, tight.absolute_tolerance = 1e-13;
  Simulator free_run(dyn, tight), to_section(dyn, tight);
  EventSpec strike;
  strike.name = "end_a strike", strike.index = sys.point("end_a"), strike.direction = -1, strike.terminal = true;
  to_section.add_event(strike);
  // State y = (x, y, th, dx, dy, dth, u, v); on the section end_a's height y - (l/2) sin th is 0,
  // so the section coordinates are the state without y.
  const int ix = sys.coord("x"), iy = sys.coord("y"), ith = sys.coord("th");
  auto state = [&](const Eigen::VectorXd& s) {
    std::vector<double> y(8);
    y[ix] = s[0], y[ith] = s[1], y[iy] = half * std::sin(s[1]);
    for (int i = 0; i < 5; ++i) y[3 + i] = s[2 + i];
    return y;
  };
  auto coordinates = [&](const std::vector<double>& y) {
    Eigen::VectorXd s(7);
    s << y[ix], y[ith], y[3], y[4], y[5], y[6], y[7];
    return s;
  };
  SectionMap F;
  F.map = [&](const Eigen::VectorXd& s) {
    StateMapResult r;
    // Half a period free (the start lies on the section), then on to the next strike.
    const SimulationResult a = free_run.run(0, state(s), 0.5 * period, 0);
    const SimulationResult b = a.ok() ? to_section.run(a.t_end, a.y_end, 3 * period, 0) : a;
    r.outcome = b.outcome == Outcome::terminal_event ? Outcome::completed : Outcome::solver_failure;
    r.message = b.message;
    if (r.ok()) r.s_next = coordinates(b.y_end), r.stride_time = b.t_end;
    return r;
  };
  F.scales = Eigen::VectorXd::Ones(7);
  F.perturbations = Eigen::VectorXd::Constant(7, 1e-6);
  // Near the orbit: on the Hopf circle, the rod at rest at the section.
  Eigen::VectorXd start(7);
  start << 0.01, 0.0, 0.0, -0.1, 0.0, 1.0, 0.0;
  const SettleResult settled = settle(F, start, 20);
  ASSERT_TRUE(settled.message.empty()) << settled.message;
  GaitStabilityOptions o;
  o.run.progress = false;
  o.run.threads = 1;
  o.central = true;
  const GaitStability g = refine_and_judge(F, settled.s, o);
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  ASSERT_TRUE(g.jacobian.ok) << g.jacobian.message;
  EXPECT_NEAR(F.map(g.fixed_point).stride_time, period, 1e-8) << "the orbit's period is the oscillator's";
  std::vector<std::complex<double>> expected = {std::exp(-2 * period)};
  for (const Oscillator& osc : {ox, oy, oth}) expected.push_back(std::exp(osc.root() * period)), expected.push_back(std::exp(std::conj(osc.root()) * period));
  ASSERT_EQ(g.eigen.eigenvalues.size(), 7);
  for (const auto& e : expected) {  // each closed-form multiplier is one of the computed ones
    double nearest = INFINITY;
    for (int i = 0; i < 7; ++i) nearest = std::min(nearest, std::abs(g.eigen.eigenvalues[i] - e));
    EXPECT_LT(nearest, 1e-5) << "closed-form multiplier " << e;
  }
  EXPECT_NEAR(g.eigen.largest_modulus, 0.7, 1e-5);
}
