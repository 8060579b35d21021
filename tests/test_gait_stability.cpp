// runtime/walker/gait_stability.cpp (settle, refine, judge) on section maps whose fixed point and
// multipliers are known in closed form: F(s) = s* + A (s - s*) + quadratic terms, so dF/ds at s*
// is A, and the eigenvalues of A are the multipliers the analysis must report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "tests/sanitizer_build.hpp"
#include "runtime/walker/gait_stability.hpp"

using namespace gait;

namespace {

// The distance from the multiplier e to the nearest of `among` (a partner within a tolerance: the
// same multiplier computed another way).
double distance_to_nearest(const std::complex<double>& e, const Eigen::VectorXcd& among) {
  double nearest = INFINITY;
  for (Eigen::Index i = 0; i < among.size(); ++i) nearest = std::min(nearest, std::abs(among[i] - e));
  return nearest;
}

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

// KnownMap's section map with its exact Jacobian A + d(quadratic)/ds as the map's one-call
// Jacobian (what the walker's monodromy is), counting its calls.
SectionMap with_exact_jacobian(const KnownMap& f, int& calls) {
  SectionMap F = f.section_map();
  const auto map = F.map;
  F.jacobian = [&f, &calls, map](const Eigen::VectorXd& s) {
    ++calls;
    const Eigen::Vector3d d = s - f.fixed;
    Eigen::Matrix3d dq = Eigen::Matrix3d::Zero();
    dq(0, 0) = 0.6 * d[0];
    dq(1, 0) = -0.2 * d[1], dq(1, 1) = -0.2 * d[0];
    dq(2, 2) = 0.2 * d[2];
    MapJacobian j;
    j.ok = true;
    j.J = f.A + dq;
    j.px = map(s).s_next;
    j.evaluations = 1;
    return j;
  };
  return F;
}

}  // namespace

// The chord method (GaitStabilityOptions::chord_jacobian): the refinement's Jacobian once, at its
// start; the same fixed point and multipliers as a new Jacobian per iteration, for fewer Jacobians.
TEST(RefineAndJudge, TheChordMethodReachesTheSameFixedPointWithOneRefinementJacobian) {
  const KnownMap f(0.6, 0.5, 0.7);
  const Eigen::Vector3d start = f.fixed + Eigen::Vector3d(0.02, -0.01, 0.03);
  int full_calls = 0, chord_calls = 0;
  GaitStabilityOptions o = quiet();
  const GaitStability full = refine_and_judge(with_exact_jacobian(f, full_calls), start, o);
  o.chord_jacobian = true;
  const GaitStability chord = refine_and_judge(with_exact_jacobian(f, chord_calls), start, o);
  ASSERT_TRUE(full.converged()) << full.fixed.message;
  ASSERT_TRUE(chord.converged()) << chord.fixed.message;
  EXPECT_LT((chord.fixed_point - f.fixed).norm(), 1e-8);
  EXPECT_LT((chord.fixed_point - full.fixed_point).norm(), 1e-8);
  EXPECT_EQ(chord_calls, 2) << "one Jacobian for the refinement, one at the fixed point for its multipliers";
  EXPECT_GT(full_calls, chord_calls);
  expect_multipliers(chord.eigen, f, 1e-7);
}

// Far from the fixed point the chord's linear rate does not reach the goal in the iterations
// given; the refinement goes on from its best point with a new Jacobian at every iteration.
TEST(RefineAndJudge, AChordThatDoesNotConvergeGoesOnWithANewJacobianEachIteration) {
  const KnownMap f(0.6, 0.5, 0.7);
  const Eigen::Vector3d start = f.fixed + Eigen::Vector3d(0.5, -0.4, 0.6);
  int calls = 0;
  GaitStabilityOptions o = quiet();
  o.refine_iterations = 4;  // from here 4 iterations with a new Jacobian each end at 1.95e-8, above the goal
  o.chord_jacobian = true;
  const GaitStability g = refine_and_judge(with_exact_jacobian(f, calls), start, o);
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  EXPECT_GT(g.fixed.iterations, 4) << "the chord's 4 iterations and the new Jacobians' after them";
  EXPECT_GT(calls, 2);
  EXPECT_LT((g.fixed_point - f.fixed).norm(), 1e-8);
}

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

namespace {

// The rod, its Hopf drive, the section and the map, with the closed-form multipliers.
struct HopfRod {
  MultibodySystem sys{{gait_generated::find_model("free_rod")}};
  const double omega = 2 * M_PI, period = 2 * M_PI / omega;  // T = 1 s
  const double m = sys.parameter("m_rod"), inertia = sys.parameter("I_rod"), half = sys.parameter("l_rod") / 2;
  const Oscillator ox{m, 20, 2 * m * std::log(1 / 0.7)}, oy{m, 100, 2 * m * std::log(1 / 0.5)},
      oth{inertia, 30 * inertia, 2 * inertia * std::log(1 / 0.3)};
  ConstrainedDynamics dyn{sys, {std::make_shared<HopfDrivenRod>(sys, omega, 0.03, ox, oy, oth)}};
  SolverOptions tight = [] {
    SolverOptions o = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
    o.set_uniform_tolerances(1e-11, 1e-13);
    // The Hopf states in the Newton matrix, as at the walker's fixed-point tolerances: the
    // difference multipliers need the map smooth far below its tolerance (gait_stability.cpp).
    o.internal_states_in_newton_matrix = true;
    return o;
  }();
  Simulator free_run{dyn, tight}, to_section{dyn, tight};
  EventSpec strike;
  const int ix = sys.coord("x"), iy = sys.coord("y"), ith = sys.coord("th");

  HopfRod() {
    strike.name = "end_a strike", strike.index = sys.point("end_a"), strike.direction = -1, strike.terminal = true;
    to_section.add_event(strike);
  }
  // State y = (x, y, th, dx, dy, dth, u, v); on the section end_a's height y - (l/2) sin th is 0,
  // so the section coordinates are the state without y.
  std::vector<double> state(const Eigen::VectorXd& s) const {
    std::vector<double> y(8);
    y[ix] = s[0], y[ith] = s[1], y[iy] = half * std::sin(s[1]);
    for (int i = 0; i < 5; ++i) y[3 + i] = s[2 + i];
    return y;
  }
  Eigen::VectorXd coordinates(const std::vector<double>& y) const {
    Eigen::VectorXd s(7);
    s << y[ix], y[ith], y[3], y[4], y[5], y[6], y[7];
    return s;
  }
  // Half a period free (the start lies on the section), then on to the next strike; with
  // start-state directions, their sensitivities carried through both runs.
  std::pair<SimulationResult, std::vector<std::vector<double>>> stride(const Eigen::VectorXd& s,
                                                                       std::vector<std::vector<double>> directions = {}) const {
    auto specs = [](std::vector<std::vector<double>>& d) {
      std::vector<SensitivitySpec> out;
      for (auto& column : d) out.push_back(SensitivitySpec::of_start_state(std::move(column)));
      return out;
    };
    SimulationResult a = free_run.run(0, state(s), 0.5 * period, 0, specs(directions));
    if (!a.ok()) return {a, {}};
    SimulationResult b = to_section.run(a.t_end, a.y_end, 3 * period, 0, specs(a.end_sensitivities));
    return {b, b.end_sensitivities};
  }
  SectionMap section() const {
    SectionMap F;
    F.map = [this](const Eigen::VectorXd& s) {
      StateMapResult r;
      const SimulationResult b = stride(s).first;
      r.outcome = b.outcome == Outcome::terminal_event ? Outcome::completed : Outcome::solver_failure;
      r.message = b.message;
      if (r.ok()) r.s_next = coordinates(b.y_end), r.stride_time = b.t_end;
      return r;
    };
    F.scales = Eigen::VectorXd::Ones(7);
    F.perturbations = Eigen::VectorXd::Constant(7, 1e-6);
    return F;
  }
  // The monodromy through the section: d y0 / d s (y follows th on the section), the flow's
  // sensitivities, the saltation at the strike, and the section coordinates' rows.
  std::vector<std::vector<double>> start_directions(const Eigen::VectorXd& s) const {
    std::vector<std::vector<double>> directions(7, std::vector<double>(8, 0.0));
    const int y_of_s[7] = {ix, ith, 3, 4, 5, 6, 7};
    for (int j = 0; j < 7; ++j) directions[j][y_of_s[j]] = 1;
    directions[1][iy] = half * std::cos(s[1]);
    return directions;
  }
  MapJacobian monodromy(const Eigen::VectorXd& s) const {
    auto [end, columns] = stride(s, start_directions(s));
    MapJacobian J;
    if (end.outcome != Outcome::terminal_event || !apply_section_saltation(dyn, strike, end.t_end, end.y_end, columns)) {
      J.message = "no strike";
      return J;
    }
    J.J.resize(7, 7);
    for (int j = 0; j < 7; ++j) J.J.col(j) = coordinates(columns[j]);
    J.px = coordinates(end.y_end);
    J.evaluations = 1;
    J.ok = true;
    return J;
  }
  std::vector<std::complex<double>> closed_form_multipliers() const {
    std::vector<std::complex<double>> expected = {std::exp(-2 * period)};
    for (const Oscillator& osc : {ox, oy, oth})
      expected.push_back(std::exp(osc.root() * period)), expected.push_back(std::exp(std::conj(osc.root()) * period));
    return expected;
  }
};

void expect_closed_form(const HopfRod& rod, const GaitStability& g, double tolerance) {
  ASSERT_EQ(g.eigen.eigenvalues.size(), 7);
  for (const auto& e : rod.closed_form_multipliers()) {  // each closed-form multiplier is one of the computed ones
    EXPECT_LT(distance_to_nearest(e, g.eigen.eigenvalues), tolerance) << "closed-form multiplier " << e;
  }
  EXPECT_NEAR(g.eigen.largest_modulus, 0.7, tolerance);
}

// Near the orbit: on the Hopf circle, the rod at rest at the section, settled onto the orbit.
Eigen::VectorXd settled_start(const SectionMap& F) {
  Eigen::VectorXd start(7);
  start << 0.01, 0.0, 0.0, -0.1, 0.0, 1.0, 0.0;
  const SettleResult settled = settle(F, start, 20);
  EXPECT_TRUE(settled.message.empty()) << settled.message;
  return settled.s;
}

}  // namespace

TEST(RefineAndJudge, AHopfDrivenRodsMultipliersThroughTheSimulatorAreTheClosedFormOnes) {
  const HopfRod rod;
  const SectionMap F = rod.section();  // no monodromy: by differences
  GaitStabilityOptions o;
  o.run.progress = false;
  o.run.threads = 1;
  o.central = true;
  const GaitStability g = refine_and_judge(F, settled_start(F), o);
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  ASSERT_TRUE(g.jacobian.ok) << g.jacobian.message;
  EXPECT_NEAR(F.map(g.fixed_point).stride_time, rod.period, 1e-8) << "the orbit's period is the oscillator's";
  expect_closed_form(rod, g, 1e-5);
}

// The same multipliers from one stride with forward sensitivities (start-state directions, the
// analytic Jacobian in their right-hand side) and the section's saltation: the monodromy route
// the walker's stability takes (StrideStateMap::monodromy), checked where the answer is known.
TEST(Monodromy, AHopfDrivenRodsMonodromyThroughSensitivitiesHasTheClosedFormMultipliers) {
  const HopfRod rod;
  SectionMap F = rod.section();
  F.jacobian = [&rod](const Eigen::VectorXd& s) { return rod.monodromy(s); };
  GaitStabilityOptions o;
  o.run.progress = false;
  o.run.threads = 1;
  const GaitStability g = refine_and_judge(F, settled_start(F), o);
  ASSERT_TRUE(g.converged()) << g.fixed.message;
  ASSERT_TRUE(g.jacobian.ok) << g.jacobian.message;
  EXPECT_EQ(g.jacobian.evaluations, 1) << "one stride, not a difference Jacobian";
  expect_closed_form(rod, g, 1e-6);
  // Without the saltation the multiplier along the flow (1) would replace the section's: the
  // strike time moves with the start, and the Jacobian must know it.
  const auto columns = rod.stride(g.fixed_point, rod.start_directions(g.fixed_point)).second;
  Eigen::MatrixXd unsalted(7, 7);
  for (int j = 0; j < 7; ++j) unsalted.col(j) = rod.coordinates(columns[j]);
  EXPECT_GT((unsalted - g.jacobian.J).norm(), 1e-3) << "the saltation changes the Jacobian";
}

// ---- The walker's monodromy against its difference Jacobian -----------------------------------
#include <cstdio>

#include "runtime/walker/eta_file.hpp"

// At the committed human-like gait (find_gait's fixed point), the multipliers from one stride
// with forward sensitivities (at the walker's walking tolerances) are those of the 47-stride
// difference Jacobian (Eq. 20's perturbations) at the fixed-point tolerances.
TEST(Monodromy, TheCommittedGaitsMultipliersAreThoseOfTheDifferenceJacobian) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();
  const StrideStateMap F(fixed_point_map_options(PoincareOptions{}));
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  const Eigen::VectorXd s = F.coordinates(read_state_file(state_file, F.model()));
  const StateMapJacobian monodromy = F.monodromy(s);
  ASSERT_TRUE(monodromy.ok) << monodromy.message;
  // The monodromy runs at the walker's walking tolerances; its sensitivities take part in the
  // error test, so its stride steps differently from a plain one at those tolerances: the two
  // end within the walking map's accuracy (|S ds| <= 1e-5 against 1000x tighter tolerances).
  const StateMapResult plain = StrideStateMap(PoincareOptions{})(s);
  ASSERT_TRUE(plain.ok()) << plain.message;
  const double end_difference = (monodromy.value.s_next - plain.s_next).cwiseProduct(F.scales()).norm();
  std::printf("stride with sensitivities against one without: |S ds| %.3g\n", end_difference);
  EXPECT_LT(end_difference, 1e-5) << "the stride with sensitivities ends where the stride without them does";
  const SectionMap map = section_map(F);
  const PointMap point_map = [&](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    const StateMapResult r = F(x);
    if (r.ok()) px = r.s_next;
    return r.ok();
  };
  const MapJacobian differences =
      map_jacobian(point_map, s, map.perturbations, DifferenceScheme::forward, 0, /*backward_on_failure=*/true);
  ASSERT_TRUE(differences.ok) << differences.message;
  const EigenAnalysis a = analyse_eigenvalues(monodromy.J), b = analyse_eigenvalues(differences.J);
  std::printf("largest moduli: monodromy %.6f, differences %.6f; |J_m - J_d| / |J_d| = %.3g\n", a.largest_modulus,
              b.largest_modulus, (monodromy.J - differences.J).norm() / differences.J.norm());
  EXPECT_NEAR(a.largest_modulus, b.largest_modulus, 1e-3);
  // Every multiplier of modulus above 0.01 (below it the difference Jacobian's columns are at
  // the level of the map's noise over the perturbation) has a partner within 1e-3.
  int compared = 0;
  for (const auto& e : a.eigenvalues) {
    if (std::abs(e) < 0.01) continue;
    EXPECT_LT(distance_to_nearest(e, b.eigenvalues), 1e-3) << "monodromy multiplier " << e;
    ++compared;
  }
  std::printf("%d multipliers above 0.01 compared\n", compared);
  EXPECT_GE(compared, 3);
}

#include "tests/params_copy.hpp"

// The monodromy's sensitivities are held to walker_sensitivity_tolerance_factor (10) times the
// state's tolerances: the human-like gait's multipliers stay within their tolerance (1e-3) of the
// monodromy whose sensitivities have the state's own tolerances (factor 1, CVodeSensEEtolerances),
// at the committed fixed point and at its next two iterates (points as close to the orbit as a
// refinement ends). A cluster of three multipliers near 0.085 is the most sensitive: at factor 10
// it moves by up to 7.4e-4, at 30 by 2.6e-3 and at 100 by 5.7e-3 (docs/performance.md).
TEST(Monodromy, LooserSensitivityTolerancesKeepTheMultipliersWithinTheirTolerance) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();
  gait_test::TempDir own_tolerances("gait_sensitivity_tolerances");
  gait_test::copy_params(default_params_dir(), own_tolerances, {{"solver.yaml", {{"walker_sensitivity_tolerance_factor", "1"}}}});
  PoincareOptions tight;
  tight.model.params_dir = own_tolerances.path().string();
  const StrideStateMap F(fixed_point_map_options(PoincareOptions{})), F_tight(fixed_point_map_options(tight));
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  Eigen::VectorXd s = F.coordinates(read_state_file(state_file, F.model()));
  for (int point = 0; point < 3; ++point) {
    const StateMapJacobian loose = F.monodromy(s), own = F_tight.monodromy(s);
    ASSERT_TRUE(loose.ok) << loose.message;
    ASSERT_TRUE(own.ok) << own.message;
    const EigenAnalysis a = analyse_eigenvalues(loose.J), b = analyse_eigenvalues(own.J);
    double worst = 0;
    for (const auto& e : a.eigenvalues) {
      if (std::abs(e) < 0.01) continue;
      worst = std::max(worst, distance_to_nearest(e, b.eigenvalues));
    }
    std::printf("point %d: largest moduli %.6f (factor of the file) and %.6f (factor 1); worst multiplier distance %.3g\n",
                point, a.largest_modulus, b.largest_modulus, worst);
    EXPECT_LT(worst, 1e-3) << "point " << point;
    EXPECT_GT((loose.J - own.J).norm(), 0.0) << "the factor reached the sensitivities";
    const StateMapResult next = F(s);
    ASSERT_TRUE(next.ok()) << next.message;
    s = next.s_next;
  }
}
