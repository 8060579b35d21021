// Physics of the runtime: energy conservation, contact statics and friction, the free
// four-bar pendulum against its hand-computed small-oscillation period, event location, and
// prescribed motion. Each test asserts a number that an independent route gives.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/mechanics/force_elements.hpp"
#include "runtime/integration/simulator.hpp"

using namespace gait;
using gait_generated::find_model;

namespace {

SolverOptions tight_solver() {
  SolverOptions o = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  return o;
}

ContactParameters table2_contact() { return ContactParameters::from(load_params(default_params_dir(), "contact.yaml")); }

// The prosthesis at a2 = a22 = 0 with the closure solved (the working branch of MODEL.md).
std::vector<double> closed_prosthesis_state(const ConstrainedDynamics& dyn, double y_hip, double a2, double a22) {
  DynamicsWorkspace work(dyn);
  const auto& sys = dyn.system();
  std::vector<double> y(dyn.state_size(), 0.0);
  auto set = [&](const char* name, double v) {
    const int z = sys.coord(name);
    for (int a = 0; a < dyn.n_free(); ++a)
      if (dyn.free_coords()[a] == z) y[a] = v;
  };
  set("y", y_hip);
  set("a2", a2);
  set("a22", a22);
  set("thA", 0.0117);
  set("thB", -0.205);
  EXPECT_TRUE(dyn.project(work, 0, y.data(), 1e-13, {sys.coord("thA"), sys.coord("thB")}));
  return y;
}

double total_energy(const ConstrainedDynamics& dyn, double t, const double* y) {
  DynamicsWorkspace work(dyn);
  const int n = dyn.system().n_coords();
  std::vector<double> q(n), qd(n);
  dyn.full_state(t, y, q.data(), qd.data());
  double T, V;
  dyn.system().energies(q.data(), qd.data(), T, V);
  return T + V;
}

// Drift of T + V over 5 s relative to T0 + |V0| (V's datum is y = 0, the hip starts near 1 m).
void expect_energy_conserved(const ConstrainedDynamics& dyn, std::vector<double> y0) {
  DynamicsWorkspace work(dyn);
  const int n = dyn.system().n_coords();
  std::vector<double> q(n), qd(n);
  dyn.full_state(0, y0.data(), q.data(), qd.data());
  double T0, V0;
  dyn.system().energies(q.data(), qd.data(), T0, V0);
  const double scale = T0 + std::abs(V0);
  Simulator sim(dyn, tight_solver());
  const double e0 = total_energy(dyn, 0, y0.data());
  const SimulationResult r = sim.run(0, y0, 5.0, 0.05);
  ASSERT_TRUE(r.ok()) << r.message;
  double worst = 0;
  const int nf = dyn.n_free();
  for (const auto& row : r.trajectory.rows) {
    std::vector<double> y(dyn.state_size());
    for (int a = 0; a < nf; ++a) y[a] = row[1 + dyn.free_coords()[a]], y[nf + a] = row[1 + dyn.system().n_coords() + dyn.free_coords()[a]];
    worst = std::max(worst, std::abs(total_energy(dyn, row[0], y.data()) - e0));
  }
  EXPECT_LT(worst / scale, 1e-6) << "energy drift " << worst << " J against scale " << scale << " J";
}

}  // namespace

TEST(Energy, FreeProsthesisConservesEnergy) {
  MultibodySystem sys({find_model("prosthesis")});
  ConstrainedDynamics dyn(sys, {});
  DynamicsWorkspace work(dyn);
  std::vector<double> y0 = closed_prosthesis_state(dyn, 1.0, 0.3, 0.1);
  const int nf = dyn.n_free();
  y0[nf + sys.coord("x")] = 0.5;   // throw it forwards and up, swinging
  y0[nf + sys.coord("y")] = 2.0;
  y0[nf + sys.coord("a2")] = 3.0;
  y0[nf + sys.coord("a22")] = -2.0;
  ASSERT_TRUE(dyn.project(work, 0, y0.data(), 1e-13));
  expect_energy_conserved(dyn, y0);
}

TEST(Energy, FreeCoupledModelConservesEnergy) {
  MultibodySystem sys({find_model("healthy"), find_model("prosthesis")}, coupled_coordinate_order());
  ConstrainedDynamics dyn(sys, {});
  DynamicsWorkspace work(dyn);
  std::vector<double> y0 = closed_prosthesis_state(dyn, 1.0, 0.2, 0.05);
  const int nf = dyn.n_free();
  y0[sys.coord("a1")] = -0.3;
  y0[sys.coord("a11")] = -0.5;
  y0[nf + sys.coord("a1")] = 2.0;
  y0[nf + sys.coord("a11")] = -1.0;
  y0[nf + sys.coord("b1")] = 3.0;
  y0[nf + sys.coord("a2")] = 1.5;  // flexing the knee: the free linkage stays away from its lock
  y0[nf + sys.coord("y")] = 1.0;
  ASSERT_TRUE(dyn.project(work, 0, y0.data(), 1e-13));
  expect_energy_conserved(dyn, y0);
}

TEST(Contact, DroppedRodSettlesAtStaticPenetration) {
  MultibodySystem sys({find_model("free_rod")});
  const ContactParameters contact = table2_contact();
  ConstrainedDynamics dyn(sys, ground_contacts(sys, {"end_a", "end_b"}, contact));
  DynamicsWorkspace work(dyn);
  std::vector<double> y0(dyn.state_size(), 0.0);
  y0[sys.coord("y")] = 0.02;  // dropped flat from 2 cm
  Simulator sim(dyn, SolverOptions::from(load_params(default_params_dir(), "solver.yaml")));
  const SimulationResult r = sim.run(0, y0, 3.0, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  // Each end carries half the weight: K_N * penetration = m g / 2.
  const double expected = -sys.parameter("m_rod") * 9.81 / 2 / contact.stiffness;
  const double penetration = r.y_end[sys.coord("y")];
  EXPECT_NEAR(penetration / expected, 1.0, 0.01) << "penetration " << penetration << " m, m g / K_N per point " << expected;
  EXPECT_NEAR(r.y_end[sys.coord("th")], 0.0, 1e-9);
}

TEST(Contact, SlidingBlockDeceleratesAtMuG) {
  MultibodySystem sys({find_model("free_rod")});
  const ContactParameters contact = table2_contact();
  ConstrainedDynamics dyn(sys, ground_contacts(sys, {"end_a", "end_b"}, contact));
  DynamicsWorkspace work(dyn);
  std::vector<double> y0(dyn.state_size(), 0.0);
  y0[sys.coord("y")] = -sys.parameter("m_rod") * 9.81 / 2 / contact.stiffness;  // resting on the ground
  y0[dyn.n_free() + sys.coord("x")] = 2.0;                                     // pushed at 2 m/s
  Simulator sim(dyn, SolverOptions::from(load_params(default_params_dir(), "solver.yaml")));
  const SimulationResult r = sim.run(0, y0, 0.25, 0.01);
  ASSERT_TRUE(r.ok()) << r.message;
  const auto t = r.trajectory.series("t"), v = r.trajectory.series("dx");
  // Deceleration over [0.05, 0.25] s while still sliding fast (v >> 1/C2).
  const std::size_t a = 5, b = t.size() - 1;
  ASSERT_GT(v[b], 0.1);
  const double decel = -(v[b] - v[a]) / (t[b] - t[a]);
  EXPECT_NEAR(decel / (contact.friction * 9.81), 1.0, 0.02) << "deceleration " << decel << " m/s^2";
}

TEST(FourBar, FreeSwingKeepsClosureAndMatchesSmallOscillationPeriod) {
  // Hip and socket held still (x, y, a2 prescribed at rest), no contact, no cylinder: the knee
  // swings as a linkage pendulum with two degrees of freedom (a22 and the foot b2).
  MultibodySystem sys({find_model("prosthesis")});
  PrescribedMotion hold;
  hold.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
  hold.motion = [](double, double* q, double* qd, double* qdd) {
    q[0] = 0, q[1] = 1.0, q[2] = 0;
    for (int i = 0; i < 3; ++i) qd[i] = qdd[i] = 0;
  };
  ConstrainedDynamics dyn(sys, {}, hold);
  DynamicsWorkspace work(dyn);
  const int nf = dyn.n_free();  // a22, thA, thB, b2
  auto slot = [&](const char* name) {
    for (int a = 0; a < nf; ++a)
      if (dyn.free_coords()[a] == sys.coord(name)) return a;
    return -1;
  };
  // Equilibrium and the reduced (tangent-space) mass and stiffness, computed by hand: positions on
  // the closure manifold are parametrised by s = (a22, b2), thA and thB solved from xi = 0.
  auto on_manifold = [&](double a22, double b2) {
    std::vector<double> y(dyn.state_size(), 0.0);
    y[slot("a22")] = a22;
    y[slot("b2")] = b2;
    y[slot("thA")] = 0.0117;
    y[slot("thB")] = -0.205;
    EXPECT_TRUE(dyn.project(work, 0, y.data(), 1e-14, {sys.coord("thA"), sys.coord("thB")}));
    return y;
  };
  auto potential = [&](double a22, double b2) {
    std::vector<double> y = on_manifold(a22, b2);
    return total_energy(dyn, 0, y.data());  // velocities are zero: T = 0
  };
  // Equilibrium by Newton on the gradient of V(s).
  double s0 = 0, s1 = -M_PI / 2;  // the free foot hangs toes down: its centre of mass is ahead of the ankle
  const double h = 1e-4;
  for (int it = 0; it < 20; ++it) {
    const double g0 = (potential(s0 + h, s1) - potential(s0 - h, s1)) / (2 * h);
    const double g1 = (potential(s0, s1 + h) - potential(s0, s1 - h)) / (2 * h);
    const double v00 = (potential(s0 + h, s1) - 2 * potential(s0, s1) + potential(s0 - h, s1)) / (h * h);
    const double v11 = (potential(s0, s1 + h) - 2 * potential(s0, s1) + potential(s0, s1 - h)) / (h * h);
    const double v01 = (potential(s0 + h, s1 + h) - potential(s0 + h, s1 - h) - potential(s0 - h, s1 + h) +
                        potential(s0 - h, s1 - h)) / (4 * h * h);
    const double det = v00 * v11 - v01 * v01;
    s0 -= (v11 * g0 - v01 * g1) / det;
    s1 -= (-v01 * g0 + v00 * g1) / det;
  }
  Eigen::Matrix2d K;
  K(0, 0) = (potential(s0 + h, s1) - 2 * potential(s0, s1) + potential(s0 - h, s1)) / (h * h);
  K(1, 1) = (potential(s0, s1 + h) - 2 * potential(s0, s1) + potential(s0, s1 - h)) / (h * h);
  K(0, 1) = K(1, 0) = (potential(s0 + h, s1 + h) - potential(s0 + h, s1 - h) - potential(s0 - h, s1 + h) +
                       potential(s0 - h, s1 - h)) / (4 * h * h);
  // Reduced mass T' M T with T = dq/ds on the manifold (finite differences of the closure solution).
  const std::vector<double> base = on_manifold(s0, s1);
  Eigen::Matrix<double, Eigen::Dynamic, 2> T(sys.n_coords(), 2);
  for (int c = 0; c < 2; ++c) {
    const std::vector<double> plus = on_manifold(s0 + (c == 0 ? h : 0), s1 + (c == 1 ? h : 0));
    const std::vector<double> minus = on_manifold(s0 - (c == 0 ? h : 0), s1 - (c == 1 ? h : 0));
    std::vector<double> qp(sys.n_coords()), qm(sys.n_coords()), qdd(sys.n_coords());
    dyn.full_state(0, plus.data(), qp.data(), qdd.data());
    dyn.full_state(0, minus.data(), qm.data(), qdd.data());
    for (int i = 0; i < sys.n_coords(); ++i) T(i, c) = (qp[i] - qm[i]) / (2 * h);
  }
  std::vector<double> q(sys.n_coords()), qd(sys.n_coords());
  dyn.full_state(0, base.data(), q.data(), qd.data());
  Kinematics k = sys.make_workspace();
  sys.evaluate(q.data(), qd.data(), k);
  const Eigen::Matrix2d Mred = T.transpose() * k.M.topLeftCorner(sys.n_coords(), sys.n_coords()) * T;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(K, Mred);
  const double omega = std::sqrt(modes.eigenvalues()[0]);
  const double expected_period = 2 * M_PI / omega;
  const Eigen::Vector2d shape = modes.eigenvectors().col(0);
  ASSERT_TRUE(std::isfinite(expected_period)) << "equilibrium (a22, b2) = (" << s0 << ", " << s1 << "), K = " << K << ", M = " << Mred;

  // Start displaced along the slow mode by a small amplitude and integrate.
  const double amp = 0.01 / std::abs(shape[0]);
  std::vector<double> y0 = on_manifold(s0 + amp * shape[0], s1 + amp * shape[1]);
  Simulator sim(dyn, tight_solver());
  const SimulationResult r = sim.run(0, y0, 6 * expected_period, expected_period / 400);
  ASSERT_TRUE(r.ok()) << r.message;
  double worst_closure = 0;
  for (double v : r.trajectory.series("closure_residual")) worst_closure = std::max(worst_closure, v);
  EXPECT_LT(worst_closure, 1e-8);
  // Period from the upward crossings of the knee angle through its equilibrium value.
  const auto t = r.trajectory.series("t"), knee = r.trajectory.series("knee2");
  const double knee_eq = -s0;  // knee = a2 - a22 with a2 = 0
  std::vector<double> crossings;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (knee[i - 1] < knee_eq && knee[i] >= knee_eq)
      crossings.push_back(t[i - 1] + (knee_eq - knee[i - 1]) / (knee[i] - knee[i - 1]) * (t[i] - t[i - 1]));
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(period / expected_period, 1.0, 0.01) << "measured " << period << " s, hand-computed " << expected_period << " s";
}

TEST(Events, HeelStrikeLocatedToANanosecond) {
  // A rod in free fall (no contact) hits y = 0 with its lower end at t* = sqrt(2 h / g).
  MultibodySystem sys({find_model("free_rod")});
  ConstrainedDynamics dyn(sys, {});
  DynamicsWorkspace work(dyn);
  Simulator sim(dyn, tight_solver());
  sim.add_contact_events({"end_a"}, {});
  std::vector<double> y0(dyn.state_size(), 0.0);
  y0[sys.coord("y")] = 0.8;
  const SimulationResult r = sim.run(0, y0, 1.0, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events[0].name, "heel_strike:end_a");
  EXPECT_NEAR(r.events[0].t, std::sqrt(2 * 0.8 / 9.81), 1e-9);
}

TEST(Prescribed, ExactSolutionLeavesZeroResidual) {
  // Free flight of a spinning rod is exact: x = vx t, y = y0 + vy t - g t^2 / 2, th = w t.
  // (a) Driving x and y by it, the integrated th stays w t; (b) driving all coordinates, the
  // equations of motion M qdd + h + N hold with zero residual at every instant.
  MultibodySystem sys({find_model("free_rod")});
  const double vx = 0.7, vy = 2.0, y0v = 1.0, w = 3.0, g = 9.81;
  PrescribedMotion drive;
  drive.coords = {sys.coord("x"), sys.coord("y")};
  drive.motion = [&](double t, double* q, double* qd, double* qdd) {
    q[0] = vx * t, qd[0] = vx, qdd[0] = 0;
    q[1] = y0v + vy * t - g * t * t / 2, qd[1] = vy - g * t, qdd[1] = -g;
  };
  ConstrainedDynamics dyn(sys, {}, drive);
  DynamicsWorkspace work(dyn);
  Simulator sim(dyn, tight_solver());
  std::vector<double> y0 = {0.0, w};  // th, dth
  const SimulationResult r = sim.run(0, y0, 1.0, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.y_end[0], w * 1.0, 1e-8);
  EXPECT_NEAR(r.y_end[1], w, 1e-8);

  Kinematics k = sys.make_workspace();
  for (double t = 0; t <= 1.0; t += 0.1) {
    const double q[3] = {vx * t, y0v + vy * t - g * t * t / 2, w * t};
    const double qd[3] = {vx, vy - g * t, w};
    const double qdd[3] = {0, -g, 0};
    sys.evaluate(q, qd, k);
    for (int i = 0; i < 3; ++i) {
      double residual = k.h[i] + k.N[i];
      for (int j = 0; j < 3; ++j) residual += k.M(i, j) * qdd[j];
      EXPECT_NEAR(residual, 0.0, 1e-12) << "equation " << i << " at t = " << t;
    }
  }
}
