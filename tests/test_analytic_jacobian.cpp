// The analytic Jacobian of the right-hand side (ConstrainedDynamics::jacobian) against
// central finite differences of ConstrainedDynamics::derivatives (Richardson-extrapolated, so the
// truncation error is O(h^4)) at random states of
//   (a) the driven prosthesis of runtime/prosthesis/prosthesis_experiment.hpp (hip x, y, thigh a2 prescribed,
//       four-bar closed, cylinder, knee stop, ankle spring, contact at heel2 and toe2), and
//   (b) the free coupled model with contact at both heels and toes and the prosthesis' passive
//       elements (ten coordinates, no prescribed motion),
// with contacts active in some of the states (heel or toe below ground). Each column is compared
// relative to its largest entry; the tolerance is 1e-6. States closer than the differencing
// step to a switch of a force law (contact on/off, clipped normal force, stop engaged) are
// resampled: there the derivative is not defined. Also: the numeric fallback for an element with
// internal states, and one cycle of the prosthesis with the analytic Jacobian against CVODE's
// difference quotients.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "runtime/walker/eta_file.hpp"
#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/control/matsuoka_cpg.hpp"
#include "runtime/mechanics/force_elements.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/integration/simulator.hpp"

using namespace gait;
using gait_generated::find_model;

namespace {

const ContactParameters kContact = ContactParameters::from(load_params(default_params_dir(), "contact.yaml"));
const ParameterSet kProsthesis = load_params(default_params_dir(), "prosthesis.yaml");

std::vector<double> finite_difference_jacobian(const ConstrainedDynamics& dyn, double t, const std::vector<double>& y) {
  DynamicsWorkspace work(dyn);
  const int size = dyn.state_size();
  std::vector<double> J(size * size), yp = y, fp(size), fm(size);
  auto central = [&](int j, double h, std::vector<double>& d) {
    yp[j] = y[j] + h;
    EXPECT_EQ(dyn.derivatives(work, t, yp.data(), fp.data()), DynamicsStatus::ok);
    yp[j] = y[j] - h;
    EXPECT_EQ(dyn.derivatives(work, t, yp.data(), fm.data()), DynamicsStatus::ok);
    yp[j] = y[j];
    for (int i = 0; i < size; ++i) d[i] = (fp[i] - fm[i]) / (2 * h);
  };
  std::vector<double> d1(size), d2(size);
  for (int j = 0; j < size; ++j) {
    // Rounding dominates below h ~ 3e-5 (the contact stiffness makes the entries large); the
    // states keep the contact points 0.2 mm from the switch, more than this step moves them.
    const double h = 1e-4 * std::max(1.0, std::abs(y[j]));
    central(j, h, d1);
    central(j, h / 2, d2);
    for (int i = 0; i < size; ++i) J[i * size + j] = (4 * d2[i] - d1[i]) / 3;
  }
  return J;
}

// Worst over the columns of max_i |analytic - numeric| / max_i |numeric|.
double worst_column_error(const ConstrainedDynamics& dyn, double t, const std::vector<double>& y) {
  const int size = dyn.state_size();
  std::vector<double> Ja(size * size);
  DynamicsWorkspace work(dyn);
  EXPECT_EQ(dyn.jacobian(work, t, y.data(), Ja.data()), DynamicsStatus::ok);
  const std::vector<double> Jn = finite_difference_jacobian(dyn, t, y);
  double worst = 0;
  for (int j = 0; j < size; ++j) {
    double scale = 0, err = 0;
    for (int i = 0; i < size; ++i) {
      scale = std::max(scale, std::abs(Jn[i * size + j]));
      err = std::max(err, std::abs(Ja[i * size + j] - Jn[i * size + j]));
    }
    if (scale > 0) worst = std::max(worst, err / scale);
    else worst = std::max(worst, err);
  }
  return worst;
}

// Contact state of each contact element: +1 pressing (well away from the switches), 0 in the
// air (well above the ground), -1 too close to a switch for a derivative.
int contact_state(const ConstrainedDynamics& dyn, double t, const std::vector<double>& y, const std::string& point) {
  DynamicsWorkspace work(dyn);
  const Kinematics& k = dyn.evaluate(work, t, y.data());
  const int p = dyn.system().point(point);
  const double h = k.r[2 * p + 1], xd = k.v[2 * p], yd = k.v[2 * p + 1];
  if (h > 1e-3) return 0;
  if (h > -2e-4) return -1;  // the atan switch (C1 = 1e6 1/m) and the differencing step
  const double spring = -(kContact.stiffness * h + kContact.damping * yd);
  if (spring < 0.05 * kContact.stiffness * std::abs(h)) return -1;  // near (or at) the clipped zone
  if (std::abs(xd) < 0.02) return -1;                                // the friction atan (C2 = 1e4 s/m)
  return 1;
}

// Joint angles well away from the stops' switches (theta = limit).
bool joints_clear(const ConstrainedDynamics& dyn, double t, const std::vector<double>& y) {
  DynamicsWorkspace work(dyn);
  const Kinematics& k = dyn.evaluate(work, t, y.data());
  const MultibodySystem& sys = dyn.system();
  const double knee = k.theta[sys.joint("knee2")], ankle = k.theta[sys.joint("ankle2")];
  const double lower = kProsthesis.get("knee_stop_angle", "rad");
  const double a_lo = kProsthesis.get("ankle_range_lower", "rad"), a_hi = kProsthesis.get("ankle_range_upper", "rad");
  return std::abs(knee - lower) > 1e-3 && std::abs(ankle - a_lo) > 1e-3 && std::abs(ankle - a_hi) > 1e-3;
}

// The four contacts of the coupled model.
const char* const kCoupledContacts[] = {"heel1", "toe1", "heel2", "toe2"};

// No contact and no joint stop of the coupled model near a switch (contact_state, joints_clear);
// `in_contact`: some foot point presses on the ground.
bool coupled_state_clear(const ConstrainedDynamics& dyn, double t, const std::vector<double>& y, bool& in_contact) {
  bool clear = joints_clear(dyn, t, y);
  in_contact = false;
  for (const char* c : kCoupledContacts) {
    const int st = contact_state(dyn, t, y, c);
    clear = clear && st >= 0;
    in_contact = in_contact || st > 0;
  }
  return clear;
}

int slot(const ConstrainedDynamics& dyn, const std::string& name) {
  const int z = dyn.system().coord(name);
  for (int a = 0; a < dyn.n_free(); ++a)
    if (dyn.free_coords()[a] == z) return a;
  return -1;
}

struct Summary {
  int states = 0, with_contact = 0;
  double worst = 0;
};

TEST(AnalyticJacobian, DrivenProsthesisMatchesFiniteDifferences) {
  const ProsthesisExperiment ex(ProsthesisExperimentOptions{});
  const MultibodySystem& sys = ex.system();
  ForceList forces = ground_contacts(sys, {"heel2", "toe2"}, kContact);
  for (auto& f : prosthesis_passive_elements(sys, kProsthesis, 20400, 1020)) forces.push_back(f);
  PrescribedMotion drive;
  drive.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
  const HipDrive* hip = &ex.drive();
  drive.motion = [hip](double t, double* q, double* qd, double* qdd) { hip->evaluate(t, q, qd, qdd); };
  const ConstrainedDynamics dyn(sys, forces, drive);
  DynamicsWorkspace work(dyn);
  const std::vector<double> y0 = ex.initial_state(dyn);
  const int nf = dyn.n_free();

  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1), phase(0, 1);
  Summary s;
  for (int attempt = 0; attempt < 400 && s.states < 16; ++attempt) {
    const double t = phase(rng) * ex.period();
    double pos[3], vel[3], acc[3];
    ex.drive().evaluate(t, pos, vel, acc);
    std::vector<double> y = y0;
    const double knee = 0.6 * (1 + u(rng)) / 2 + 0.01;  // flexed 0.6 deg .. 35 deg, or ..
    const double a22 = pos[2] - (attempt % 3 == 0 ? -0.02 * (1 + u(rng)) : knee);  // .. hyperextended (stop)
    y[slot(dyn, "a22")] = a22;
    y[slot(dyn, "thA")] = a22 + 0.0117;
    y[slot(dyn, "thB")] = a22 - 0.205;
    y[slot(dyn, "b2")] = a22 + 0.3 * u(rng);
    for (int a = 0; a < nf; ++a) y[nf + a] = 3 * u(rng);
    if (!dyn.project(work, t, y.data(), 1e-12, {sys.coord("thA"), sys.coord("thB")})) continue;
    const int heel = contact_state(dyn, t, y, "heel2"), toe = contact_state(dyn, t, y, "toe2");
    if (heel < 0 || toe < 0 || !joints_clear(dyn, t, y)) continue;
    const bool contact = heel > 0 || toe > 0;
    if (!contact && s.states - s.with_contact >= 6) continue;  // most states with contact
    const double err = worst_column_error(dyn, t, y);
    EXPECT_LT(err, 1e-6) << "t = " << t << ", heel " << heel << ", toe " << toe;
    s.worst = std::max(s.worst, err);
    ++s.states;
    s.with_contact += contact;
  }
  std::printf("driven prosthesis: %d states (%d with contact), worst column-relative error %.3g\n", s.states,
              s.with_contact, s.worst);
  EXPECT_GE(s.states, 12);
  EXPECT_GE(s.with_contact, 6);
}

TEST(AnalyticJacobian, FreeCoupledModelWithContactsMatchesFiniteDifferences) {
  const MultibodySystem sys({find_model("coupled")});
  ForceList forces = ground_contacts(sys, {"heel1", "toe1", "heel2", "toe2"}, kContact);
  for (auto& f : prosthesis_passive_elements(sys, kProsthesis, 20400, 1020)) forces.push_back(f);
  const ConstrainedDynamics dyn(sys, forces);
  DynamicsWorkspace work(dyn);
  ASSERT_EQ(dyn.n_free(), 10);
  const int nf = dyn.n_free();

  std::mt19937 rng(88);
  std::uniform_real_distribution<double> u(-1, 1), depth(3e-4, 6e-3);
  Summary s;
  for (int attempt = 0; attempt < 400 && s.states < 12; ++attempt) {
    std::vector<double> y(dyn.state_size(), 0.0);
    auto set = [&](const char* name, double v) { y[slot(dyn, name)] = v; };
    const double a1 = 0.4 * u(rng), a2 = 0.4 * u(rng), a22 = a2 - 0.05 - 0.4 * (1 + u(rng)) / 2;
    set("x", u(rng));
    set("y", 1.0);
    set("a1", a1);
    set("a11", a1 - 0.5 * (1 + u(rng)) / 2);
    set("b1", 0.3 * u(rng));
    set("a2", a2);
    set("a22", a22);
    set("thA", a22 + 0.0117);
    set("thB", a22 - 0.205);
    set("b2", a22 + 0.3 * u(rng));
    for (int a = 0; a < nf; ++a) y[nf + a] = 2 * u(rng);
    if (!dyn.project(work, 0, y.data(), 1e-12, {sys.coord("thA"), sys.coord("thB")})) continue;
    // Lower the hip so that the lowest contact point presses in by 0.3-6 mm (a translation keeps
    // the closure); the others are wherever the posture puts them.
    const Kinematics& k = dyn.evaluate(work, 0, y.data());
    double lowest = 1e9;
    for (const char* c : kCoupledContacts) lowest = std::min(lowest, k.r[2 * sys.point(c) + 1]);
    y[slot(dyn, "y")] -= lowest + (attempt % 4 == 0 ? -0.05 : depth(rng));  // every 4th in the air
    bool contact = false;
    if (!coupled_state_clear(dyn, 0, y, contact)) continue;
    const double err = worst_column_error(dyn, 0, y);
    EXPECT_LT(err, 1e-6) << "attempt " << attempt;
    s.worst = std::max(s.worst, err);
    ++s.states;
    s.with_contact += contact;
  }
  std::printf("free coupled model: %d states (%d with contact), worst column-relative error %.3g\n", s.states,
              s.with_contact, s.worst);
  EXPECT_GE(s.states, 8);
  EXPECT_GE(s.with_contact, 5);
}

// The coupled walker as it walks: both limbs, four contacts, the cylinder and the CPG drive with
// its 32 states and contact feedback, whose Jacobian (torques, network, feedback) is analytic too.
// States every 50 ms along the first stride of the earlier walking network (params/cpg_walk.yaml
// from params/walk_best_eta.json, without the healthy joint limits), where no contact, joint stop
// or neuron (u = 0, where y = max(0, u) kinks) is within a differencing step of a switch. (The
// default gait always has a stance foot at rest, inside the friction law's arctan zone, where
// differences of C2 = 1e4 s/m cannot be compared; the stops' derivatives are in test_joint_stops.)
// The run is repeated with a stiffness-proportional damping on every joint (damping_per_stiffness,
// 0.01 s), whose torque depends on the stiffness network's states as well.
class CoupledWalkerJacobian : public ::testing::TestWithParam<double> {};

TEST_P(CoupledWalkerJacobian, WithCpgMatchesFiniteDifferences) {
  double phase = -1;
  const Eq18Vector eta = read_eta_file(default_params_dir() + "/walk_best_eta.json", &phase);
  CoupledGaitOptions o;
  o.cpg_file = "cpg_walk.yaml";
  if (GetParam() > 0) {
    auto cpg = std::make_shared<ParameterSet>(load_params(default_params_dir(), "cpg_walk.yaml"));
    for (const char* joint : {"hip1", "hip2", "knee", "ankle"})
      cpg->set(std::string("damping_per_stiffness_") + joint, GetParam(), "s");
    o.cpg_parameters = cpg;
  }
  o.healthy_joint_limits = false;
  WalkSettings ws = WalkSettings::from(load_params(default_params_dir(), "walk.yaml"));
  ws.cpg_phase = phase;
  o.walk_settings = std::make_shared<const WalkSettings>(ws);
  const CoupledGaitModel model(o);
  const ConstrainedDynamics& dyn = model.dynamics();
  const Completion start = complete_eq18(model, eta, 1e-12);
  ASSERT_TRUE(start.ok) << start.message;
  Simulator sim(dyn, model.solver_options());
  const int cpg = 2 * dyn.n_free();  // the CPG's states follow q_f, qd_f
  ASSERT_EQ(dyn.n_internal(), MatsuokaCpg::kStateSize);
  std::vector<double> y = start.y;
  double t = 0;
  Summary s;
  for (int step = 0; step < 24; ++step) {
    const SimulationResult r = sim.run(t, y, t + 0.05, 0.0);
    ASSERT_TRUE(r.ok()) << r.message;
    t = r.t_end, y = r.y_end;
    bool contact = false;
    bool clear = coupled_state_clear(dyn, t, y, contact);
    for (int net = 0; net < 2; ++net)
      for (int j = 0; j < kCpgJoints; ++j)
        for (int var = 0; var < 2; ++var) clear = clear && std::abs(y[cpg + MatsuokaCpg::index(net, j, var)]) > 1e-3;
    if (!clear) continue;
    const double err = worst_column_error(dyn, t, y);
    EXPECT_LT(err, 1e-6) << "t = " << t;
    s.worst = std::max(s.worst, err);
    ++s.states;
    s.with_contact += contact;
  }
  std::printf("coupled walker with CPG: %d states (%d with contact), worst column-relative error %.3g\n", s.states,
              s.with_contact, s.worst);
  EXPECT_GE(s.states, 5);
  EXPECT_GE(s.with_contact, 3);
}

INSTANTIATE_TEST_SUITE_P(AnalyticJacobian, CoupledWalkerJacobian, ::testing::Values(0.0, 0.01),
                         [](const ::testing::TestParamInfo<double>& p) { return p.param > 0 ? "StiffnessProportionalDamping" : "Eq12Damping"; });

// An element with one internal state (a first-order lag of the knee angle driving a torque on
// a22): its rows and its dQ are differenced by the fallback inside jacobian().
class LaggedTorque : public ForceElement {
 public:
  explicit LaggedTorque(const MultibodySystem& sys) : z_(sys.coord("a22")), w_(sys.coord("b2")), n_(sys.n_coords()) {}
  void apply(const ForceContext& c, double* Q, double*) const override {
    Q[z_] += 5 * c.state[0] * std::cos(c.q[w_]);
    Q[w_] -= 2 * c.state[0] * c.qd[z_];
  }
  int state_size() const override { return 1; }
  void initial_state(double* s) const override { s[0] = 0.3; }
  void state_derivatives(const ForceContext& c, double* ds) const override {
    ds[0] = (std::sin(c.q[z_]) + 0.5 * c.qd[w_] - c.state[0]) / 0.05;
  }

 private:
  int z_, w_, n_;
};

TEST(AnalyticJacobian, ElementsWithInternalStatesUseTheNumericFallback) {
  const MultibodySystem sys({find_model("prosthesis")});
  ForceList forces = prosthesis_passive_elements(sys, kProsthesis, 20400, 1020);
  forces.push_back(std::make_shared<LaggedTorque>(sys));
  const ConstrainedDynamics dyn(sys, forces);
  DynamicsWorkspace work(dyn);
  ASSERT_EQ(dyn.n_internal(), 1);
  std::vector<double> y(dyn.state_size(), 0.0);
  const int nf = dyn.n_free();
  y[slot(dyn, "y")] = 1.0;
  y[slot(dyn, "a2")] = 0.2;
  y[slot(dyn, "a22")] = -0.1;
  y[slot(dyn, "thA")] = -0.1 + 0.0117;
  y[slot(dyn, "thB")] = -0.1 - 0.205;
  y[slot(dyn, "b2")] = 0.05;
  for (int a = 0; a < nf; ++a) y[nf + a] = 0.3 * std::sin(a + 1.0);
  y[2 * nf] = 0.7;
  ASSERT_TRUE(dyn.project(work, 0, y.data(), 1e-12, {sys.coord("thA"), sys.coord("thB")}));
  const double err = worst_column_error(dyn, 0, y);
  std::printf("internal-state fallback: worst column-relative error %.3g\n", err);
  EXPECT_LT(err, 1e-6);
}

// The Jacobian only steers Newton's iteration: both runs solve the same ODE to the tolerances.
TEST(AnalyticJacobian, ProsthesisCycleAgreesWithTheDifferenceQuotientRun) {
  const ProsthesisExperiment ex(ProsthesisExperimentOptions{});
  const MultibodySystem& sys = ex.system();
  ForceList forces = ground_contacts(sys, {"heel2", "toe2"}, kContact);
  for (auto& f : prosthesis_passive_elements(sys, kProsthesis, 20400, 1020)) forces.push_back(f);
  PrescribedMotion drive;
  drive.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
  const HipDrive* hip = &ex.drive();
  drive.motion = [hip](double t, double* q, double* qd, double* qdd) { hip->evaluate(t, q, qd, qdd); };
  SolverOptions options = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
  EXPECT_TRUE(options.analytic_jacobian);  // params/solver.yaml
  const ConstrainedDynamics dyn(sys, forces, drive, options.stabilisation);
  const std::vector<double> y0 = ex.initial_state(dyn);
  SimulationResult runs[2];
  for (int analytic = 0; analytic < 2; ++analytic) {
    options.analytic_jacobian = analytic;
    Simulator sim(dyn, options);
    runs[analytic] = sim.run(0, y0, ex.period(), ex.period() / 50);
    ASSERT_TRUE(runs[analytic].ok()) << runs[analytic].message;
  }
  ASSERT_EQ(runs[0].trajectory.rows.size(), runs[1].trajectory.rows.size());
  const int knee = runs[0].trajectory.column("knee2");
  double worst = 0;
  for (std::size_t i = 0; i < runs[0].trajectory.rows.size(); ++i)
    worst = std::max(worst, std::abs(runs[0].trajectory.rows[i][knee] - runs[1].trajectory.rows[i][knee]));
  std::printf("one cycle: DQ %ld steps %ld RHS %ld Jac; analytic %ld steps %ld RHS %ld Jac; max knee difference %.3g rad\n",
              runs[0].stats.steps, runs[0].stats.rhs_evals, runs[0].stats.jac_evals, runs[1].stats.steps,
              runs[1].stats.rhs_evals, runs[1].stats.jac_evals, worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(runs[1].stats.jac_evals, 0);
}

}  // namespace
