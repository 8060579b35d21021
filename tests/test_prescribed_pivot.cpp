// Prescribed coordinates (runtime/mechanics/constrained_dynamics.hpp, the equations behind every driven-
// prosthesis result) against closed forms that do not use the generator or the runtime:
//
// - a double pendulum on a pivot moving as (px(t), py(t)): in the pivot's frame it is the fixed-
//   pivot double pendulum in the effective gravity g_eff = (0, -g) - (px'', py''). The runtime
//   gets the pivot's acceleration only through M_fp qdd_p, so this checks that coupling and the
//   bias terms (the rods' centripetal coupling) with a full, non-diagonal M;
// - a free rod held at the moving pivot by a loop closure (models/moving_pivot_rod.yaml): the
//   constraint involves the prescribed coordinates, so Phi_p qdd_p and the Baumgarte terms with
//   moving pivot enter; the rod must swing as (I + m c^2) th'' = -m c (px'' cos th + (g + py'') sin th);
// - the Baumgarte stabilisation itself, with the projection off: a closure error xi0 with
//   dxi/dt = 0 obeys xi'' + 2 alpha xi' + beta^2 xi = 0, i.e. xi0 (1 + alpha t) e^(-alpha t) at
//   alpha = beta, and stays at xi0 without stabilisation.
// Each check is made at single states (the accelerations, to round-off) and over 2 s of
// integration against an RK4 solution of the closed form.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>

#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/integration/simulator.hpp"

using namespace gait;
using gait_generated::find_model;

namespace {

// The pivot's motion: a horizontal and a vertical oscillation of different frequencies.
struct PivotMotion {
  double ax = 0.15, wx = 5.0, ay = 0.08, wy = 7.0, y0 = 1.5;
  void operator()(double t, double* q, double* qd, double* qdd) const {
    q[0] = ax * std::sin(wx * t), qd[0] = ax * wx * std::cos(wx * t), qdd[0] = -ax * wx * wx * std::sin(wx * t);
    q[1] = y0 + ay * std::cos(wy * t), qd[1] = -ay * wy * std::sin(wy * t), qdd[1] = -ay * wy * wy * std::cos(wy * t);
  }
};

PrescribedMotion drive_pivot(const MultibodySystem& sys, const PivotMotion& pivot) {
  PrescribedMotion m;
  m.coords = {sys.coord("px"), sys.coord("py")};
  m.motion = pivot;
  return m;
}

SolverOptions tight_solver() {
  SolverOptions o = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
  o.set_uniform_tolerances(1e-10, 1e-12);
  return o;
}

// Classical RK4 of x' = f(t, x), many small steps: an integration independent of CVODE.
template <std::size_t N>
std::array<double, N> rk4(const std::function<std::array<double, N>(double, const std::array<double, N>&)>& f,
                          std::array<double, N> x, double t0, double t1, int steps) {
  const double h = (t1 - t0) / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = t0 + i * h;
    auto add = [&](const std::array<double, N>& a, const std::array<double, N>& b, double s) {
      std::array<double, N> r;
      for (std::size_t j = 0; j < N; ++j) r[j] = a[j] + s * b[j];
      return r;
    };
    const auto k1 = f(t, x), k2 = f(t + h / 2, add(x, k1, h / 2)), k3 = f(t + h / 2, add(x, k2, h / 2)),
               k4 = f(t + h, add(x, k3, h));
    for (std::size_t j = 0; j < N; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return x;
}

// ---- the double pendulum in the effective gravity ----

struct DoublePendulumClosedForm {
  double g, l1, l2, m1, m2, I1, I2;
  PivotMotion pivot;
  explicit DoublePendulumClosedForm(const MultibodySystem& sys, PivotMotion p)
      : g(sys.parameter("g")), l1(sys.parameter("l1")), l2(sys.parameter("l2")), m1(sys.parameter("m1")),
        m2(sys.parameter("m2")), I1(sys.parameter("I1")), I2(sys.parameter("I2")), pivot(p) {}
  // (th1'', th2'') from M th'' + h = Q(g_eff), rods' centres of mass at their midpoints.
  std::array<double, 2> accelerations(double t, double t1, double t2, double w1, double w2) const {
    double q[2], qd[2], a[2];
    pivot(t, q, qd, a);
    const double Gx = -a[0], Gy = -g - a[1];
    const double c1 = l1 / 2, c2 = l2 / 2, k = m2 * l1 * c2;
    const double M11 = I1 + m1 * c1 * c1 + m2 * l1 * l1, M12 = k * std::cos(t1 - t2), M22 = I2 + m2 * c2 * c2;
    const double h1 = k * std::sin(t1 - t2) * w2 * w2, h2 = -k * std::sin(t1 - t2) * w1 * w1;
    // Generalised forces of g_eff: sum over bodies of m G . d(r_com)/d(th_i), d u(a)/da = (cos a, sin a).
    const double Q1 = (m1 * c1 + m2 * l1) * (Gx * std::cos(t1) + Gy * std::sin(t1));
    const double Q2 = m2 * c2 * (Gx * std::cos(t2) + Gy * std::sin(t2));
    const double r1 = Q1 - h1, r2 = Q2 - h2, det = M11 * M22 - M12 * M12;
    return {(M22 * r1 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det};
  }
};

// ---- the rod on the pivot ----

struct RodClosedForm {
  double g, m, c, I;
  PivotMotion pivot;
  RodClosedForm(const MultibodySystem& sys, PivotMotion p)
      : g(sys.parameter("g")), m(sys.parameter("m_rod")), c(sys.parameter("l_rod") / 2), I(sys.parameter("I_rod")), pivot(p) {}
  double acceleration(double t, double th) const {
    double q[2], qd[2], a[2];
    pivot(t, q, qd, a);
    return -m * c * (a[0] * std::cos(th) + (g + a[1]) * std::sin(th)) / (I + m * c * c);
  }
  // The rod's state y = [x, y, th, x', y', th'] hanging from the pivot at time t.
  std::vector<double> state(double t, double th, double w, double x_offset = 0) const {
    double q[2], qd[2], a[2];
    pivot(t, q, qd, a);
    return {q[0] + c * std::sin(th) + x_offset, q[1] - c * std::cos(th), th,
            qd[0] + c * std::cos(th) * w, qd[1] + c * std::sin(th) * w, w};
  }
};

}  // namespace

TEST(PrescribedPivot, DoublePendulumAccelerationsAreTheFixedPivotOnesInEffectiveGravity) {
  MultibodySystem sys({find_model("moving_pivot_pendulum")});
  const PivotMotion pivot;
  ConstrainedDynamics dyn(sys, {}, drive_pivot(sys, pivot));
  DynamicsWorkspace work(dyn);
  ASSERT_EQ(dyn.n_free(), 2);
  const DoublePendulumClosedForm closed(sys, pivot);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-4.0, 4.0), time(0.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double t = time(rng);
    const std::vector<double> y = {angle(rng), angle(rng), rate(rng), rate(rng)};
    std::vector<double> ydot(4);
    ASSERT_EQ(dyn.derivatives(work, t, y.data(), ydot.data()), DynamicsStatus::ok);
    const auto a = closed.accelerations(t, y[0], y[1], y[2], y[3]);
    EXPECT_NEAR(ydot[0], y[2], 1e-15);
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(ydot[2 + i], a[i], 1e-11 * (1 + std::abs(a[i]))) << "th" << i + 1 << "'' at trial " << trial;
  }
}

TEST(PrescribedPivot, DoublePendulumTrajectoryMatchesAnIndependentIntegration) {
  MultibodySystem sys({find_model("moving_pivot_pendulum")});
  const PivotMotion pivot;
  ConstrainedDynamics dyn(sys, {}, drive_pivot(sys, pivot));
  DynamicsWorkspace work(dyn);
  const DoublePendulumClosedForm closed(sys, pivot);
  const std::array<double, 4> x0 = {0.4, -0.3, 0.5, -1.0};
  Simulator sim(dyn, tight_solver());
  const SimulationResult r = sim.run(0, {x0.begin(), x0.end()}, 2.0, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  const auto reference = rk4<4>(
      [&](double t, const std::array<double, 4>& x) {
        const auto a = closed.accelerations(t, x[0], x[1], x[2], x[3]);
        return std::array<double, 4>{x[2], x[3], a[0], a[1]};
      },
      x0, 0, 2.0, 40000);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.y_end[i], reference[i], 1e-6) << "state " << i << " at t = 2 s";
  // The pivot did move the pendulum: the same start on a still pivot ends elsewhere.
  PivotMotion still = pivot;
  still.ax = still.ay = 0;
  ConstrainedDynamics still_dyn(sys, {}, drive_pivot(sys, still));
  const SimulationResult s = Simulator(still_dyn, tight_solver()).run(0, {x0.begin(), x0.end()}, 2.0, 0.0);
  ASSERT_TRUE(s.ok()) << s.message;
  double moved = 0;
  for (int i = 0; i < 4; ++i) moved = std::max(moved, std::abs(s.y_end[i] - r.y_end[i]));
  EXPECT_GT(moved, 0.05);
}

TEST(PrescribedPivot, RodOnAClosureToTheMovingPivotSwingsAsTheClosedFormPendulum) {
  MultibodySystem sys({find_model("moving_pivot_rod")});
  const PivotMotion pivot;
  ConstrainedDynamics dyn(sys, {}, drive_pivot(sys, pivot));
  DynamicsWorkspace work(dyn);
  ASSERT_EQ(dyn.n_free(), 3);
  ASSERT_EQ(sys.n_constraints(), 2);
  const RodClosedForm closed(sys, pivot);
  // Accelerations at closed, consistent states: the Schur solve with Phi_p qdd_p.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-4.0, 4.0), time(0.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double t = time(rng), th = angle(rng), w = rate(rng);
    const std::vector<double> y = closed.state(t, th, w);
    std::vector<double> ydot(6);
    ASSERT_EQ(dyn.derivatives(work, t, y.data(), ydot.data()), DynamicsStatus::ok);
    const double a = closed.acceleration(t, th);
    EXPECT_NEAR(ydot[5], a, 1e-10 * (1 + std::abs(a))) << "th'' at trial " << trial;
    // The centre's acceleration follows from the pivot's and the rod's rotation.
    double q[2], qd[2], ap[2];
    pivot(t, q, qd, ap);
    EXPECT_NEAR(ydot[3], ap[0] + closed.c * (std::cos(th) * a - std::sin(th) * w * w), 1e-10 * (1 + std::abs(a)));
    EXPECT_NEAR(ydot[4], ap[1] + closed.c * (std::sin(th) * a + std::cos(th) * w * w), 1e-10 * (1 + std::abs(a)));
  }
  // Over 2 s of integration against RK4 of the scalar pendulum.
  const double th0 = 0.5, w0 = 0.0;
  Simulator sim(dyn, tight_solver());
  const SimulationResult r = sim.run(0, closed.state(0, th0, w0), 2.0, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  const auto reference = rk4<2>(
      [&](double t, const std::array<double, 2>& x) { return std::array<double, 2>{x[1], closed.acceleration(t, x[0])}; },
      {th0, w0}, 0, 2.0, 40000);
  EXPECT_NEAR(r.y_end[2], reference[0], 1e-6);
  EXPECT_NEAR(r.y_end[5], reference[1], 1e-6);
}

namespace {
// The horizontal closure error upper_end - pivot of the rod over a run without projection.
std::vector<std::pair<double, double>> closure_error_without_projection(double alpha, double beta, double offset) {
  MultibodySystem sys({find_model("moving_pivot_rod")});
  const PivotMotion pivot;
  ConstrainedDynamics dyn(sys, {}, drive_pivot(sys, pivot), StabilisationOptions{alpha, beta});
  DynamicsWorkspace work(dyn);
  const RodClosedForm closed(sys, pivot);
  SolverOptions o = tight_solver();
  o.project_constraints = false;
  o.stabilisation = {alpha, beta};
  Simulator sim(dyn, o);
  // The centre moved sideways by `offset`, velocities of the closed state: xi = (offset, 0) and
  // dxi/dt = 0 at t = 0.
  const SimulationResult r = sim.run(0, closed.state(0, 0.5, 1.0, offset), 0.5, 0.01);
  EXPECT_TRUE(r.ok()) << r.message;
  const auto x = r.trajectory.series("x"), th = r.trajectory.series("th"), px = r.trajectory.series("px"),
             t = r.trajectory.series("t");
  std::vector<std::pair<double, double>> xi;
  for (std::size_t i = 0; i < t.size(); ++i) xi.push_back({t[i], x[i] - closed.c * std::sin(th[i]) - px[i]});
  return xi;
}
}  // namespace

TEST(Baumgarte, ClosureErrorDecaysAsTheCriticallyDampedLawWithoutProjection) {
  const double alpha = 20, offset = 1e-3;
  const auto xi = closure_error_without_projection(alpha, alpha, offset);
  ASSERT_GT(xi.size(), 40u);
  for (const auto& [t, e] : xi)
    EXPECT_NEAR(e, offset * (1 + alpha * t) * std::exp(-alpha * t), 1e-8) << "t = " << t;
  EXPECT_LT(std::abs(xi.back().second), 1e-2 * offset) << "after 0.5 s = 10 / alpha";
}

TEST(Baumgarte, WithoutStabilisationTheClosureErrorStays) {
  const double offset = 1e-3;
  const auto xi = closure_error_without_projection(0, 0, offset);
  ASSERT_GT(xi.size(), 40u);
  for (const auto& [t, e] : xi) EXPECT_NEAR(e, offset, 1e-8) << "t = " << t;
}
