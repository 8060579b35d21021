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
  o.set_uniform_tolerances(1e-10, 1e-12);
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

// ---- The knee's force laws from physics: the hydraulic cylinder of the four-bar knee (Eqs. 7-8,
// F = -k (l - l0) - c dl/dt along B-D, Q = F dl/dq) and the single-axis knee's rotational unit
// (tau = -k (theta - theta0) - c dtheta/dt). In free flight no ground and no stop acts, so the
// law is the only non-conservative force: with c = 0 the mechanism conserves T + V plus the
// spring's stored energy, with c > 0 it loses exactly the integral of c (dl/dt)^2.

namespace {

// The energy ledger of one knee law, computed from the kinematics alone (not from the law's
// force): its output is the spring's stored energy 1/2 k (x - x0)^2, and its one internal state
// integrates the dissipated power c (dx/dt)^2, where x is the cylinder's length (Kinematics::l)
// or the joint's angle (Kinematics::theta). It adds no force.
class KneeLawLedger : public ForceElement {
 public:
  enum class Coordinate { line_length, joint_angle };
  KneeLawLedger(Coordinate kind, int index, int n, double stiffness, double damping, double rest)
      : kind_(kind), index_(index), n_(n), k_(stiffness), c_(damping), rest_(rest) {}
  void apply(const ForceContext& c, double*, double* outputs) const override {
    if (!outputs) return;
    const double stretch = value(c) - rest_;
    outputs[0] = 0.5 * k_ * stretch * stretch;
    outputs[1] = c.state[0];
  }
  std::vector<std::string> output_names() const override { return {"stored_energy", "dissipated_energy"}; }
  int state_size() const override { return 1; }
  void initial_state(double* s) const override { s[0] = 0; }
  void state_derivatives(const ForceContext& c, double* ds) const override {
    const double r = rate(c);
    ds[0] = c_ * r * r;
  }

 private:
  double value(const ForceContext& c) const {
    return kind_ == Coordinate::line_length ? c.k->l[index_] : c.k->theta[index_];
  }
  double rate(const ForceContext& c) const {
    if (kind_ == Coordinate::joint_angle) return c.k->theta_rate[index_];
    double r = 0;
    for (int i = 0; i < n_; ++i) r += c.k->dl[index_ * n_ + i] * c.qd[i];
    return r;
  }
  Coordinate kind_;
  int index_, n_;
  double k_, c_, rest_;
};

// Runs the free mechanism from y0 for 3 s and checks its energy balance,
//   T + V + stored(t) + dissipated(t) = T0 + V0 + stored(0),
// to 1e-6 of the energy scale; returns the largest stored and the final dissipated energy,
// relative to that scale, so that a caller can check the law did work at all.
std::pair<double, double> expect_energy_balance(const ConstrainedDynamics& dyn, const std::vector<double>& y0) {
  const MultibodySystem& sys = dyn.system();
  const int n = sys.n_coords();
  Simulator sim(dyn, tight_solver());
  const SimulationResult r = sim.run(0, y0, 3.0, 0.01);
  EXPECT_TRUE(r.ok()) << r.message;
  const int stored = r.trajectory.column("stored_energy"), dissipated = r.trajectory.column("dissipated_energy");
  auto balance = [&](const std::vector<double>& row) {
    double T, V;
    sys.energies(&row[1], &row[1 + n], T, V);
    return T + V + row[stored] + row[dissipated];
  };
  const auto& first = r.trajectory.rows.front();
  double T0, V0;
  sys.energies(&first[1], &first[1 + n], T0, V0);
  const double scale = T0 + std::abs(V0) + first[stored];
  const double e0 = balance(first);
  double worst = 0, most_stored = 0;
  for (const auto& row : r.trajectory.rows) {
    worst = std::max(worst, std::abs(balance(row) - e0));
    most_stored = std::max(most_stored, row[stored]);
  }
  EXPECT_LT(worst / scale, 1e-6) << "energy balance off by " << worst << " J against scale " << scale << " J";
  return {most_stored / scale, r.trajectory.rows.back()[dissipated] / scale};
}

// The free four-bar prosthesis thrown spinning, its knee flexed to 0.3 rad with the cylinder's
// rest length at 0.6 rad (away from the linkage's lock at full extension).
struct FreeFourBar {
  MultibodySystem sys{{find_model("prosthesis")}};
  double rest_length = 0;
  std::vector<double> y0;
  FreeFourBar() {
    ConstrainedDynamics bare(sys, {});
    DynamicsWorkspace work(bare);
    const std::vector<double> rest_pose = closed_prosthesis_state(bare, 1.0, 0.0, -0.6);
    rest_length = bare.evaluate(work, 0, rest_pose.data()).l[sys.force("hydraulic_cylinder")];
  }
  ConstrainedDynamics dynamics(double k, double c) {
    ConstrainedDynamics dyn(sys, {std::make_shared<LinearSpringDamper>(sys, "hydraulic_cylinder", k, c, rest_length),
                                  std::make_shared<KneeLawLedger>(KneeLawLedger::Coordinate::line_length,
                                                                  sys.force("hydraulic_cylinder"), sys.n_coords(), k,
                                                                  c, rest_length)});
    DynamicsWorkspace work(dyn);
    y0 = closed_prosthesis_state(dyn, 1.0, 0.3, 0.0);
    const int nf = dyn.n_free();
    y0[nf + sys.coord("x")] = 0.5;
    y0[nf + sys.coord("y")] = 2.0;
    y0[nf + sys.coord("a2")] = 1.0;
    y0[nf + sys.coord("a22")] = 1.0;
    EXPECT_TRUE(dyn.project(work, 0, y0.data(), 1e-13));
    return dyn;
  }
};

}  // namespace

TEST(KneeLaw, TheFourBarsCylinderWithoutDampingConservesTheMechanismsAndItsSpringsEnergy) {
  FreeFourBar bar;
  const ConstrainedDynamics dyn = bar.dynamics(20400, 0);  // params/prosthesis.yaml's k
  const auto [stored, dissipated] = expect_energy_balance(dyn, bar.y0);
  EXPECT_GT(stored, 0.02) << "the spring stores energy: the test exercises the law";
  EXPECT_EQ(dissipated, 0);
}

TEST(KneeLaw, TheFourBarsCylinderDissipatesTheIntegralOfCTimesItsRateSquared) {
  FreeFourBar bar;
  const ConstrainedDynamics dyn = bar.dynamics(20400, 1020);  // params/prosthesis.yaml's k and c
  const auto [stored, dissipated] = expect_energy_balance(dyn, bar.y0);
  EXPECT_GT(dissipated, 0.02) << "the damper takes out a measurable share of the energy";
}

namespace {

// The four-bar's closure solved by hand (MODEL.md "Prosthetic knee geometry"): with the socket
// at a2 = 0 and the pylon at a22 = -theta, C = D + w with w = l_CD u(a22 + pi + gamma2), and
// |C - B| = l_BC fixes the link AD's angle thA: with P = A + w - B,
//   |P + l_AD u(thA)|^2 = l_BC^2  ->  P . u(thA) = (l_BC^2 - |P|^2 - l_AD^2) / (2 l_AD),
// and P . u(thA) = |P| sin(thA - phi), phi = atan2(P_y, P_x). The cylinder runs from B to D.
double hand_cylinder_length(const MultibodySystem& sys, double theta, double branch_near) {
  auto u = [](double a) { return Eigen::Vector2d(std::sin(a), -std::cos(a)); };
  const double a2 = 0, a22 = -theta;
  const Eigen::Vector2d A = sys.parameter("l_t2") * u(a2);
  const Eigen::Vector2d B = A + sys.parameter("l_AB") * u(a2 - sys.parameter("gamma1"));
  const Eigen::Vector2d w = sys.parameter("l_CD") * u(a22 + M_PI + sys.parameter("gamma2"));
  const double l_AD = sys.parameter("l_AD"), l_BC = sys.parameter("l_BC");
  const Eigen::Vector2d P = A + w - B;
  const double s = (l_BC * l_BC - P.squaredNorm() - l_AD * l_AD) / (2 * l_AD * P.norm());
  const double phi = std::atan2(P.y(), P.x());
  double thA = phi + std::asin(s);
  const double other = phi + M_PI - std::asin(s);
  auto wrap = [](double a) { return std::remainder(a, 2 * M_PI); };
  if (std::abs(wrap(other - branch_near)) < std::abs(wrap(thA - branch_near))) thA = other;
  return (A + l_AD * u(thA) - B).norm();
}

}  // namespace

TEST(KneeLaw, TheFourBarsStaticKneeTorqueIsTheCylinderForceTimesItsArmByHand) {
  // At rest (qd = 0) the cylinder's generalized force along the knee's one degree of freedom of
  // the closed linkage, Q . dq/dtheta, is the knee torque F dl/dtheta of virtual work, with F =
  // -k (l - l0) and l(theta) from the hand-solved closure.
  MultibodySystem sys({find_model("prosthesis")});
  ConstrainedDynamics dyn(sys, {});
  DynamicsWorkspace work(dyn);
  const int n = sys.n_coords();
  const double k = 20400, l0 = 0.16879, theta = 0.5, h = 1e-6;
  auto pose = [&](double knee) {
    const std::vector<double> y = closed_prosthesis_state(dyn, 1.0, 0.0, -knee);
    std::vector<double> q(n), qd(n);
    dyn.full_state(0, y.data(), q.data(), qd.data());
    return q;
  };
  const std::vector<double> q = pose(theta), zero(n, 0.0);
  Kinematics kin = sys.make_workspace();
  sys.evaluate(q.data(), zero.data(), kin);
  const LinearSpringDamper cylinder(sys, "hydraulic_cylinder", k, 1020, l0);
  std::vector<double> Q(n, 0.0), out(2);
  const ForceContext context{0, q.data(), zero.data(), &kin};
  cylinder.apply(context, Q.data(), out.data());
  const std::vector<double> plus = pose(theta + h), minus = pose(theta - h);
  double torque = 0;
  for (int i = 0; i < n; ++i) torque += Q[i] * (plus[i] - minus[i]) / (2 * h);

  const double thA = q[sys.coord("thA")];
  const double l = hand_cylinder_length(sys, theta, thA);
  const double arm = (hand_cylinder_length(sys, theta + h, thA) - hand_cylinder_length(sys, theta - h, thA)) / (2 * h);
  EXPECT_NEAR(out[0], l, 1e-12) << "the cylinder's length, model against hand";
  EXPECT_NEAR(out[1], -k * (l - l0), 1e-8) << "the static force, Eq. (7)";
  ASSERT_GT(std::abs(arm), 1e-3) << "a moment arm to check";
  EXPECT_NEAR(torque / (-k * (l - l0) * arm), 1.0, 1e-6)
      << "knee torque " << torque << " N m, hand F dl/dtheta " << -k * (l - l0) * arm << " N m (arm " << arm << " m/rad)";
}

namespace {

// The free single-axis prosthesis thrown spinning, knee flexed 0.3 rad, the unit's neutral at
// 0.6 rad; its extension stop is left out (infinite range), so the unit alone acts on the knee.
struct FreeSingleAxis {
  MultibodySystem sys{{find_model("prosthesis_single_axis")}};
  double neutral = 0.6;
  std::vector<double> y0;
  ConstrainedDynamics dynamics(double k, double c) {
    JointSpringParameters unit;
    unit.stiffness = k, unit.damping = c, unit.neutral = neutral;
    ConstrainedDynamics dyn(sys, {std::make_shared<JointSpring>(sys, "knee2", unit),
                                  std::make_shared<KneeLawLedger>(KneeLawLedger::Coordinate::joint_angle,
                                                                  sys.joint("knee2"), sys.n_coords(), k, c, neutral)});
    y0.assign(dyn.state_size(), 0.0);
    const int nf = dyn.n_free();
    y0[sys.coord("y")] = 1.0;
    y0[sys.coord("a2")] = 0.3;  // knee = a2 - a22 = 0.3
    y0[nf + sys.coord("x")] = 0.5;
    y0[nf + sys.coord("y")] = 2.0;
    y0[nf + sys.coord("a2")] = 1.0;
    y0[nf + sys.coord("a22")] = -2.0;
    return dyn;
  }
};

}  // namespace

TEST(KneeLaw, TheSingleAxisUnitWithoutDampingConservesTheMechanismsAndItsSpringsEnergy) {
  FreeSingleAxis knee;
  const ConstrainedDynamics dyn = knee.dynamics(81.5, 0);  // TF19's fitted k (docs/amputees.md)
  const auto [stored, dissipated] = expect_energy_balance(dyn, knee.y0);
  EXPECT_GT(stored, 0.02);
  EXPECT_EQ(dissipated, 0);
}

TEST(KneeLaw, TheSingleAxisUnitDissipatesTheIntegralOfCTimesTheKneeRateSquared) {
  FreeSingleAxis knee;
  const ConstrainedDynamics dyn = knee.dynamics(81.5, 1.0);
  const auto [stored, dissipated] = expect_energy_balance(dyn, knee.y0);
  EXPECT_GT(dissipated, 0.02);
}

TEST(KneeLaw, TheSingleAxisStaticKneeTorqueIsMinusKTimesTheFlexionPastNeutral) {
  // Flexion positive (MODEL.md): at rest, the unit's generalized force along the knee angle
  // theta = a2 - a22 (a2 held, a22 = a2 - theta) is -k (theta - theta0): it extends a knee flexed
  // past its neutral.
  MultibodySystem sys({find_model("prosthesis_single_axis")});
  const int n = sys.n_coords();
  const double k = 81.5, neutral = -0.0387, theta = 0.4;
  JointSpringParameters unit;
  unit.stiffness = k, unit.damping = 6.81, unit.neutral = neutral;
  const JointSpring spring(sys, "knee2", unit);
  std::vector<double> q(n, 0.0), qd(n, 0.0), Q(n, 0.0), out(1);
  q[sys.coord("y")] = 1.0, q[sys.coord("a2")] = 0.2, q[sys.coord("a22")] = 0.2 - theta;
  Kinematics kin = sys.make_workspace();
  sys.evaluate(q.data(), qd.data(), kin);
  const ForceContext context{0, q.data(), qd.data(), &kin};
  spring.apply(context, Q.data(), out.data());
  const double torque = -Q[sys.coord("a22")];  // dq/dtheta = -e_a22
  EXPECT_NEAR(torque, -k * (theta - neutral), 1e-10);
  EXPECT_NEAR(out[0], -k * (theta - neutral), 1e-10);
  EXPECT_NEAR(Q[sys.coord("a2")], -k * (theta - neutral), 1e-10) << "the reaction on the socket";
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
