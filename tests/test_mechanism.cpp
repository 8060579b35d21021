// The mechanism from the description (models/*.yaml: assembly, passive_elements, drawing,
// knee_fit): the four-bar's elements bound from its description act as the hand-built force laws
// with the parameter file's constants, its closure assembles on the working branch from the
// description's guess, and the single-axis knee (models/prosthesis_single_axis.yaml) runs through
// the driven-prosthesis experiment and the knee fit with no code of its own.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/walker/eta_file.hpp"
#include "runtime/mechanics/assembly.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/mechanics/force_elements.hpp"
#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/prosthesis/period_sweep.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/presentation/stick_figure.hpp"

using namespace gait;
using gait_generated::find_model;

namespace {

// Q of `forces` at (q, qd) of `sys` (all coordinates free).
std::vector<double> generalized_forces(const MultibodySystem& sys, const ForceList& forces, const std::vector<double>& q,
                                       const std::vector<double>& qd) {
  Kinematics k = sys.make_workspace();
  sys.evaluate(q.data(), qd.data(), k);
  std::vector<double> Q(sys.n_coords(), 0.0);
  ForceContext c{0, q.data(), qd.data(), &k, nullptr};
  for (const auto& f : forces) f->apply(c, Q.data(), nullptr);
  return Q;
}

// An assembled four-bar state: a bent knee and a plantarflexed foot, the closure solved.
std::vector<double> assembled_state(const MultibodySystem& sys, double a2, double a22) {
  const ConstrainedDynamics dyn(sys, {});
  std::vector<double> y(dyn.state_size(), 0.0);
  y[sys.coord("y")] = 1.0;
  y[sys.coord("a2")] = a2;
  y[sys.coord("a22")] = a22;
  y[sys.coord("b2")] = a22 - 0.2;
  y[sys.n_coords() + sys.coord("a2")] = 1.5;  // rates: the knee flexing
  y[sys.n_coords() + sys.coord("a22")] = -2.0;
  EXPECT_TRUE(assemble(dyn, 0, y.data(), 1e-13));
  return y;
}

}  // namespace

TEST(Mechanism, TheFourBarsElementsFromItsDescriptionAreTheHandBuiltLawsWithTheFilesConstants) {
  const MultibodySystem sys({find_model("prosthesis")});
  const ParameterSet p = load_params(default_params_dir(), "prosthesis.yaml");
  const ForceList bound = passive_elements(sys, *find_model("prosthesis"), p);
  ASSERT_EQ(bound.size(), 3u);
  EXPECT_EQ(bound[0]->output_names(), (std::vector<std::string>{"hydraulic_cylinder_length", "hydraulic_cylinder_force"}));
  EXPECT_EQ(bound[1]->output_names(), (std::vector<std::string>{"knee2_torque"}));
  EXPECT_EQ(bound[2]->output_names(), (std::vector<std::string>{"ankle2_torque"}));
  // The same laws built by hand from the file (Eqs. 7-8, the knee's extension stop, the ankle).
  JointSpringParameters knee, ankle;
  knee.lower = p.get("knee_stop_angle", "rad");
  knee.stop_stiffness = p.get("knee_stop_stiffness", "N m/rad");
  knee.stop_damping = p.get("knee_stop_damping", "N m s/rad");
  knee.stop_damping_depth = ankle.stop_damping_depth = p.get("stop_damping_depth", "rad");
  ankle.stiffness = p.get("ankle_stiffness", "N m/rad");
  ankle.damping = p.get("ankle_damping", "N m s/rad");
  ankle.neutral = p.get("ankle_neutral", "rad");
  ankle.lower = p.get("ankle_range_lower", "rad");
  ankle.upper = p.get("ankle_range_upper", "rad");
  ankle.stop_stiffness = p.get("ankle_stop_stiffness", "N m/rad");
  ankle.stop_damping = p.get("ankle_stop_damping", "N m s/rad");
  const ForceList by_hand = {
      std::make_shared<LinearSpringDamper>(sys, "hydraulic_cylinder", p.get("hydraulic_stiffness", "N/m"),
                                          p.get("hydraulic_damping", "N s/m"), p.get("hydraulic_rest_length", "m")),
      std::make_shared<JointSpring>(sys, "knee2", knee), std::make_shared<JointSpring>(sys, "ankle2", ankle)};
  // Hyperextended (-2 deg, in the stop) and flexed (40 deg), the foot past its plantarflexion limit.
  for (const double knee_angle : {-0.035, 0.70}) {
    const std::vector<double> y = assembled_state(sys, 0.2, 0.2 - knee_angle);
    const int n = sys.n_coords();
    const std::vector<double> q(y.begin(), y.begin() + n), qd(y.begin() + n, y.begin() + 2 * n);
    const std::vector<double> a = generalized_forces(sys, bound, q, qd), b = generalized_forces(sys, by_hand, q, qd);
    double largest = 0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(b[i]));
    EXPECT_GT(largest, 1.0) << "the elements act at knee angle " << knee_angle;
    for (int i = 0; i < n; ++i) EXPECT_EQ(a[i], b[i]) << sys.coord_names()[i] << " at knee angle " << knee_angle;
  }
}

TEST(Mechanism, TheFourBarAssemblesOnItsWorkingBranchFromTheDescriptionsGuess) {
  const MultibodySystem sys({find_model("prosthesis")});
  EXPECT_EQ(assembly_coordinates(sys), (std::vector<int>{sys.coord("thA"), sys.coord("thB")}));
  for (const double knee_angle : {0.0, 0.3, 0.9, 1.2}) {
    const std::vector<double> y = assembled_state(sys, 0.25, 0.25 - knee_angle);
    const int n = sys.n_coords();
    Kinematics k = sys.make_workspace();
    sys.evaluate(y.data(), y.data() + n, k);
    EXPECT_LT(k.xi.lpNorm<Eigen::Infinity>(), 1e-12) << knee_angle;
    const double closure_rate = (k.Phi * Eigen::Map<const Eigen::VectorXd>(y.data() + n, n)).lpNorm<Eigen::Infinity>();
    EXPECT_LT(closure_rate, 1e-10) << knee_angle;
    // The working assembly: D below A (the crossed one has D above A).
    EXPECT_LT(k.r[2 * sys.point("D") + 1], k.r[2 * sys.point("A") + 1]) << knee_angle;
    // Only the unknowns moved: the knee angle is the one asked for.
    EXPECT_DOUBLE_EQ(k.theta[sys.joint("knee2")], knee_angle);
  }
}

TEST(Mechanism, TheSingleAxisKneeHasNoClosureAndOneHydraulicUnitOnTheKneeAngle) {
  const MultibodySystem sys({find_model("prosthesis_single_axis")});
  EXPECT_EQ(sys.n_constraints(), 0);
  EXPECT_TRUE(assembly_coordinates(sys).empty());
  const ParameterSet p = load_params(default_params_dir(), "prosthesis_single_axis.yaml");
  const ModelDescriptor& model = knee_model(sys);
  EXPECT_STREQ(model.knee_stiffness, "knee_stiffness");
  const ForceList forces = prosthesis_passive_elements(sys, p, 15.0, 0.8);  // k, c override the file
  ASSERT_EQ(forces.size(), 3u);  // the knee's unit, its weight-activated stance control, the ankle
  // In flexion, away from the stop: tau = -k theta - c dtheta/dt on the knee angle a2 - a22, so
  // Q = tau d theta/dq = (0, 0, tau, -tau, 0) plus the ankle's spring on b2 - a22.
  const int n = sys.n_coords();
  std::vector<double> q(n, 0.0), qd(n, 0.0);
  q[sys.coord("y")] = 1.0;
  q[sys.coord("a2")] = 0.3, q[sys.coord("a22")] = -0.2, q[sys.coord("b2")] = -0.2;  // knee 0.5 rad, ankle neutral
  qd[sys.coord("a2")] = 1.0, qd[sys.coord("a22")] = -1.0, qd[sys.coord("b2")] = -1.0;
  const std::vector<double> Q = generalized_forces(sys, {forces[0]}, q, qd);
  const double tau = -15.0 * 0.5 - 0.8 * 2.0;
  EXPECT_NEAR(Q[sys.coord("a2")], tau, 1e-12);
  EXPECT_NEAR(Q[sys.coord("a22")], -tau, 1e-12);
  EXPECT_EQ(Q[sys.coord("x")], 0.0);
  EXPECT_EQ(Q[sys.coord("b2")], 0.0);
  // The stance control, at the file's stance_damping 0, adds nothing; with damping it closes as
  // the heel sinks: half at 2 h, 98 % at 4 h, under 2 % at touch (its law's constants).
  const std::vector<double> Q_stance = generalized_forces(sys, {forces[1]}, q, qd);
  for (double v : Q_stance) EXPECT_EQ(v, 0.0);
  const WeightActivatedDamper valve(sys, "knee2", "heel2", 500.0, 0.001);
  EXPECT_NEAR(valve.engagement(-0.002), 0.5, 1e-12);
  EXPECT_NEAR(valve.engagement(-0.004), 0.5 * (1 + std::tanh(2.0)), 1e-12);
  EXPECT_LT(valve.engagement(0.0), 0.02);
  EXPECT_LT(valve.engagement(0.01), 1e-8);  // in the air: no drag on the swing
  // A straight, upright leg with the flat foot's heel 2 mm into the ground: half closed, the
  // torque resists the knee's rate, tau = -c_s / 2 * dtheta/dt on a2 - a22.
  std::vector<double> q_stance(n, 0.0), qd_stance(n, 0.0);
  q_stance[sys.coord("y")] = sys.parameter("l_t2") + sys.parameter("l_s2") - 0.002;
  qd_stance[sys.coord("a2")] = 0.5, qd_stance[sys.coord("a22")] = -0.5;  // flexing at 1 rad/s
  const std::vector<double> Q_valve = generalized_forces(sys, {std::make_shared<WeightActivatedDamper>(valve)}, q_stance, qd_stance);
  EXPECT_NEAR(Q_valve[sys.coord("a2")], -250.0, 1e-9);
  EXPECT_NEAR(Q_valve[sys.coord("a22")], 250.0, 1e-9);
  // Its stick figure is the description's drawing: socket, pylon, foot.
  const StickFigure figure(sys);
  ASSERT_EQ(figure.limbs().size(), 1u);
  EXPECT_EQ(figure.limbs()[0].name, "prosthesis");
  EXPECT_EQ(figure.limbs()[0].segments.size(), 3u);
  EXPECT_EQ(figure.limbs()[0].foot, (std::vector<std::string>{"heel2", "toe2"}));
}

TEST(Mechanism, TheSingleAxisKneeFollowsTheMeasuredKneeOnceFitted) {
  ProsthesisExperimentOptions options;
  options.model = "prosthesis_single_axis";
  const ProsthesisExperiment experiment(options);
  EXPECT_EQ(experiment.tunable("k").name, "knee_stiffness");
  EXPECT_EQ(experiment.tunable("c").unit, "N m s/rad");
  // The file's constants (k = 20 N m/rad) hold the knee far too stiff in swing.
  const ProsthesisRun stiff = experiment.simulate(experiment.tunable("k").value, experiment.tunable("c").value, 6);
  ASSERT_TRUE(stiff.ok()) << stiff.sim.message;
  EXPECT_GT(stiff.rms_deg, 10.0);
  // Fitted from near its minimum (fit_knee's profile finds it from the default start), the knee
  // follows the record's within a few degrees.
  KneeFitOptions fit;
  fit.run.progress = false;
  fit.profiles = false;
  fit.landscape_points = 0;
  fit.start = {{"k", 0.62}, {"c", 0.33}};
  const KneeFitResult r = fit_knee(experiment, fit);
  EXPECT_LT(r.rms_deg, 4.0);
  EXPECT_GT(r.k, 0.5);
  EXPECT_LT(r.k, 1.0);
}

TEST(Mechanism, AnUnknownModelNamesTheKnownProsthesisModels) {
  ProsthesisExperimentOptions options;
  options.model = "polycentric";
  try {
    const ProsthesisExperiment experiment(options);
    FAIL() << "accepted an unknown model";
  } catch (const ParameterError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'polycentric'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("prosthesis, prosthesis_single_axis"), std::string::npos) << msg;
  }
}

// The walker with the single-axis knee: z has no thA, thB; Eq. (18) completes with the foot and
// the hip alone (no closure) from the human-like gait's eta and CPG phase, and the model walks.
TEST(Mechanism, TheWalkerWithASingleAxisKneeCompletesEq18AndWalks) {
  CoupledGaitOptions o;
  o.prosthesis_model = "prosthesis_single_axis";
  const CoupledGaitModel model(o);
  EXPECT_EQ(model.system().coord_names(), (std::vector<std::string>{"x", "y", "a1", "a2", "a11", "b1", "a22", "b2"}));
  EXPECT_EQ(model.system().n_constraints(), 0);
  double phase = 0;
  const Eq18Vector eta = read_eta_file(default_params_dir() + "/human_gait_start.json", &phase);
  WalkSettings settings = model.walk_settings();
  settings.cpg_phase = phase;
  const Completion c = complete_eq18(model, eta, 1e-12, model.drive()->limit_cycle_state(phase));
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_LT(c.position_residual, 1e-12);
  EXPECT_LT(c.velocity_residual, 1e-9);
  const WalkResult w = simulate_walk(model, c.y, 2, settings);
  EXPECT_EQ(w.outcome, Outcome::completed) << w.message;
  ASSERT_EQ(w.gait.strides.size(), 2u);
  EXPECT_GT(w.gait.mean_speed, 0.2);
}

TEST(Mechanism, APeriodSweepOfTheSingleAxisKneeSaysItsUnits) {
  ProsthesisExperimentOptions e;
  e.model = "prosthesis_single_axis";
  PeriodSweepSettings s;
  s.axis = {SweepParameter::k, 0.5, 1.0, 2};
  s.c = 0.5;
  const PeriodSweep sweep(e, s);
  EXPECT_EQ(parameter_unit(SweepParameter::k, sweep.settings()), "N m/rad");
  EXPECT_NE(sweep.settings().describe().find("c fixed 0.5 N m s/rad"), std::string::npos) << sweep.settings().describe();
}

// The contact points come from each description's drawn foot (drawing: foot, heel then toe), not
// from names written in the runtime: the walker's four, the prosthesis' two, none for a rod.
TEST(Mechanism, FeetAreTheDescriptionsDrawnFootPoints) {
  const CoupledGaitModel walker;
  const std::vector<FootPoints> walker_feet = feet(walker.system());
  ASSERT_EQ(walker_feet.size(), 2u);
  EXPECT_EQ(walker_feet[0].heel, "heel1");
  EXPECT_EQ(walker_feet[0].toe, "toe1");
  EXPECT_EQ(walker_feet[1].heel, "heel2");
  EXPECT_EQ(walker_feet[1].toe, "toe2");
  EXPECT_EQ(foot_contact_points(walker.system()), (std::vector<std::string>{"heel1", "toe1", "heel2", "toe2"}));
  for (const char* knee : {"prosthesis", "prosthesis_single_axis"}) {
    const MultibodySystem prosthesis({find_model(knee)});
    EXPECT_EQ(foot_contact_points(prosthesis), (std::vector<std::string>{"heel2", "toe2"})) << knee;
  }
  const MultibodySystem rod({find_model("free_rod")});
  EXPECT_TRUE(feet(rod).empty());
  try {
    foot_of(*find_model("free_rod"));
    FAIL() << "a description without a foot gave one";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("free_rod.yaml"), std::string::npos) << e.what();
  }
}
