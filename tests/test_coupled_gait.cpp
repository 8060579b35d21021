// The coupled walking model: standing statics against the body weight, the Eq. (18)
// completion against the ground and closure constraints, determinism of a simulated stride, and
// the CPG drive's torques against Eq. (12) computed by hand.
#include <gtest/gtest.h>

#include "runtime/walker/eta_file.hpp"

#include <cmath>
#include <cstdio>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"

using namespace gait;

namespace {

// The standing posture held by the joint springs (and the Eq. 18 vector that builds it): legs
// vertical, healthy knee flexed 0.05 rad, healthy foot flat, prosthetic knee at its stop.
constexpr double kStandKnee = 0.05;
const Eq18Vector kStanding = {0.0, 0.0, kStandKnee, 0.0, 0.0, 0, 0, 0, 0, 0};

ForceList standing_springs(const MultibodySystem& sys) {
  auto spring = [&](const char* joint, double neutral) {
    JointSpringParameters p;
    p.stiffness = 3000;  // N m/rad: stiff, the knees deflect a few milliradians under the body
    p.damping = 60;      // N m s/rad
    p.neutral = neutral;
    return std::make_shared<JointSpring>(sys, joint, p);
  };
  // hip1 = a1, hip2 = a2, knee1 = a1 - a11, ankle1 = b1 - a11 (foot flat: b1 = 0, a11 = -0.05).
  return {spring("hip1", 0.0), spring("hip2", 0.0), spring("knee1", kStandKnee), spring("ankle1", kStandKnee)};
}

double max_abs_constraint(const CoupledGaitModel& m, const std::vector<double>& y, double* velocity) {
  const MultibodySystem& sys = m.system();
  DynamicsWorkspace work_k(m.dynamics());
  const Kinematics& k = m.dynamics().evaluate(work_k, 0, y.data());
  const int n = sys.n_coords(), nf = m.dynamics().n_free();
  const int toe = sys.point("toe1"), heel = sys.point("heel2");
  double pos = std::max({std::abs(k.r[2 * toe]), std::abs(k.r[2 * toe + 1]), std::abs(k.r[2 * heel + 1]),
                         std::abs(k.xi[0]), std::abs(k.xi[1])});
  // Rates: toe1 velocity, heel2 vertical velocity, Phi qd.
  double vel = std::max({std::abs(k.v[2 * toe]), std::abs(k.v[2 * toe + 1]), std::abs(k.v[2 * heel + 1])});
  for (int r = 0; r < 2; ++r) {
    double s = 0;
    for (int i = 0; i < n; ++i) s += k.Phi(r, i) * y[nf + i];
    vel = std::max(vel, std::abs(s));
  }
  *velocity = vel;
  return pos;
}

}  // namespace

TEST(CoupledGait, StandingOnJointSpringsCarriesTheBodyWeight) {
  CoupledGaitOptions o;
  o.cpg_drive = false;
  o.extra_forces = standing_springs;
  CoupledGaitModel model(o);
  const Completion c = complete_eq18(model, kStanding);
  ASSERT_TRUE(c.ok) << c.message;
  Simulator sim(model.dynamics(), model.solver_options());
  const SimulationResult r = sim.run(0, c.y, 4.0, 0.01);
  ASSERT_TRUE(r.ok()) << r.message;

  const double weight = model.total_mass() * model.gravity();
  // The mass from the parameters equals the generalized gravity force on the hip height (every
  // body's height moves one-for-one with y): an independent check of total_mass().
  DynamicsWorkspace work_k(model.dynamics());
  const Kinematics& k = model.dynamics().evaluate(work_k, 0, c.y.data());
  EXPECT_NEAR(k.N[model.system().coord("y")], weight, 1e-9 * weight);
  // MODEL.md body table: trunk, healthy thigh, shank, foot, stump (62.93 kg) plus socket, the four
  // links, pylon and prosthetic foot (3.0097 kg): a 70 kg subject minus the amputated limb.
  EXPECT_NEAR(model.total_mass(), 47.46 + 7.0 + 3.255 + 1.015 + 4.2 + 1.0 + 0.333 + 0.2444 + 0.1356 + 0.1967 + 0.5 + 0.6,
              1e-12);

  // The TABLE 2 contact damping (20 N s/m) leaves the body's vertical bounce on the contact
  // springs almost undamped (damping ratio ~0.004), so the normal forces still oscillate by a
  // few newtons after 4 s; their mean over the last second is the static load.
  const Trajectory& tr = r.trajectory;
  const auto& last = tr.rows.back();
  double total = 0, foot[2] = {0, 0};
  const char* points[4] = {"heel1", "toe1", "heel2", "toe2"};
  int samples = 0;
  for (const auto& row : tr.rows) {
    if (row[0] < 3.0) continue;
    ++samples;
    for (int p = 0; p < 4; ++p) {
      const double fn = row[tr.column(std::string(points[p]) + "_normal")];
      total += fn;
      foot[p / 2] += fn;
    }
  }
  ASSERT_GT(samples, 50);
  total /= samples, foot[0] /= samples, foot[1] /= samples;
  EXPECT_NEAR(total, weight, 0.005 * weight) << "sum of the normal forces " << total << " N, weight " << weight << " N";
  std::printf("standing: sum of normal forces %.4f N, body weight %.4f N (%.2e relative); healthy foot %.1f N, "
              "prosthetic foot %.1f N\n", total, weight, (total - weight) / weight, foot[0], foot[1]);
  // Both feet on the ground, each carrying a real share.
  EXPECT_GT(foot[0], 0.2 * weight);
  EXPECT_GT(foot[1], 0.2 * weight);
  // Settled: at rest (rates small) and the hip still up.
  const int n = model.system().n_coords();
  for (int i = 0; i < n; ++i) EXPECT_LT(std::abs(last[1 + n + i]), 1e-3) << model.system().coord_names()[i];
  EXPECT_GT(last[tr.column("y")], 0.8);
}

TEST(CoupledGait, Eq18CompletionSatisfiesGroundAndClosureConstraints) {
  CoupledGaitModel model;
  const Eq18Vector cases[] = {
      kPaperOptimalEta,
      kStanding,
      {-0.30, 0.45, 0.15, 0.10, -0.15, 1.5, -2.5, 0.9, 0.8, -0.9},  // near the corners of the paper's box
      {-0.17, 0.35, 0.00, 0.00, -0.05, -1.0, 0.0, 0.0, 0.0, 0.0},
  };
  for (const auto& eta : cases) {
    const Completion c = complete_eq18(model, eta, 1e-12);
    ASSERT_TRUE(c.ok) << c.message;
    double vel = 0;
    const double pos = max_abs_constraint(model, c.y, &vel);
    EXPECT_LT(pos, 1e-10);
    EXPECT_LT(vel, 1e-10);
    // The free part is eta itself.
    const Eq18Vector back = eq18_of_state(model, c.y);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(back[i], eta[i], 1e-14) << eq18_names()[i];
    // The working four-bar branch: cylinder length near l0 (MODEL.md 168.77 mm at a2 = a22 = 0).
    DynamicsWorkspace work_k(model.dynamics());
    const Kinematics& k = model.dynamics().evaluate(work_k, 0, c.y.data());
    EXPECT_NEAR(k.l[model.system().force("hydraulic_cylinder")], 0.1688, 0.01);
  }
  // Bad input is refused with a message, not a wrong state.
  Eq18Vector bad = kPaperOptimalEta;
  bad[0] = std::nan("");
  EXPECT_FALSE(complete_eq18(model, bad).ok);
  // A crouched healthy leg with a long prosthetic leg: the constraints hold, but the prosthetic
  // foot is tilted toes-down through the floor (toe2 about 44 mm deep): refused, named.
  const Completion deep = complete_eq18(model, {-0.25, 0.3, 0.2, 0.1, -0.1, 0, 0, 0, 0, 0});
  EXPECT_FALSE(deep.ok);
  EXPECT_EQ(deep.lowest_point, "toe2");
  EXPECT_LT(deep.lowest_height, -0.04);
  EXPECT_NE(deep.message.find("toe2"), std::string::npos);
}

TEST(CoupledGait, SimulatedStrideIsDeterministic) {
  auto once = [] {
    CoupledGaitModel model;
    WalkSettings ws = model.walk_settings();
    double phase = -1;
    const Eq18Vector start = read_eta_file(default_params_dir() + "/human_gait_start.json", &phase);
    const Completion c = complete_eq18(model, start, 1e-12, model.drive()->limit_cycle_state(ws.cpg_phase));
    EXPECT_TRUE(c.ok) << c.message;
    ws.chunk = 0.5;
    ws.max_stride_time = 1.3;
    return simulate_walk(model, c.y, 1, ws);
  };
  const WalkResult a = once(), b = once();
  // With params/cpg_human.yaml its start walks: one full stride (prosthetic heel strike to the
  // next, a healthy step between), cut at its end.
  EXPECT_EQ(a.outcome, Outcome::completed) << a.message;
  ASSERT_EQ(a.gait.strides.size(), 1u);
  EXPECT_GT(a.gait.strides[0].duration, 0.9);
  EXPECT_LT(a.gait.strides[0].duration, 1.5);
  EXPECT_EQ(a.run.t_end, a.gait.strides[0].t_end);
  ASSERT_EQ(a.run.y_end.size(), b.run.y_end.size());
  EXPECT_EQ(a.run.t_end, b.run.t_end);
  for (std::size_t i = 0; i < a.run.y_end.size(); ++i) EXPECT_EQ(a.run.y_end[i], b.run.y_end[i]) << "state " << i;
  ASSERT_EQ(a.run.events.size(), b.run.events.size());
  for (std::size_t i = 0; i < a.run.events.size(); ++i) EXPECT_EQ(a.run.events[i].t, b.run.events[i].t);
  ASSERT_EQ(a.run.trajectory.rows.size(), b.run.trajectory.rows.size());
  for (std::size_t i = 0; i < a.run.trajectory.rows.size(); ++i) ASSERT_EQ(a.run.trajectory.rows[i], b.run.trajectory.rows[i]);
  EXPECT_EQ(a.run.stats.steps, b.run.stats.steps);
  EXPECT_EQ(a.run.stats.rhs_evals, b.run.stats.rhs_evals);
}

TEST(CoupledGait, CpgDriveTorquesAreEq12) {
  CoupledGaitModel model;
  const CpgJointDrive& drive = *model.drive();
  const MatsuokaCpg& cpg = drive.cpg();
  const MultibodySystem& sys = model.system();
  const int n = sys.n_coords();
  // A state with every joint moving, the healthy foot on the ground and a CPG state on its cycle.
  Completion c = complete_eq18(model, {-0.2201, 0.3805, 0.0211, 0.0388, -0.012, 0.7, -1.2, 0.9, 0.4, -0.6}, 1e-12,
                               drive.limit_cycle_state(0.4));
  ASSERT_TRUE(c.ok) << c.message;
  const int nf = model.dynamics().n_free();
  DynamicsWorkspace work_k(model.dynamics());
  const Kinematics& k = model.dynamics().evaluate(work_k, 0, c.y.data());
  std::vector<double> q(n), qd(n);
  model.dynamics().full_state(0, c.y.data(), q.data(), qd.data());
  const double* s = c.y.data() + 2 * nf;
  ForceContext ctx{0, q.data(), qd.data(), &k, s};

  // Eq. (12) by hand, with the joint angles written out from the coordinates (MODEL.md).
  auto Z = [&](const char* name) { return q[sys.coord(name)]; };
  auto Zd = [&](const char* name) { return qd[sys.coord(name)]; };
  const double theta[4] = {Z("a1"), Z("a2"), Z("a1") - Z("a11"), Z("b1") - Z("a11")};
  const double rate[4] = {Zd("a1"), Zd("a2"), Zd("a1") - Zd("a11"), Zd("b1") - Zd("a11")};
  double ref[4], stiff[4], tau[4];
  cpg.outputs(s, ref, stiff);
  for (int j = 0; j < 4; ++j) tau[j] = -stiff[j] * (theta[j] - ref[j]) - cpg.damping(j, stiff[j]) * rate[j];

  std::vector<double> Q(n, 0.0), out(drive.output_names().size());
  drive.apply(ctx, Q.data(), out.data());
  // Virtual work: Q_a1 = tau_hip1 + tau_knee, Q_a2 = tau_hip2, Q_a11 = -tau_knee - tau_ankle, Q_b1 = tau_ankle.
  EXPECT_NEAR(Q[sys.coord("a1")], tau[0] + tau[2], 1e-10);
  EXPECT_NEAR(Q[sys.coord("a2")], tau[1], 1e-10);
  EXPECT_NEAR(Q[sys.coord("a11")], -tau[2] - tau[3], 1e-10);
  EXPECT_NEAR(Q[sys.coord("b1")], tau[3], 1e-10);
  for (const char* other : {"x", "y", "a22", "thA", "thB", "b2"}) EXPECT_EQ(Q[sys.coord(other)], 0.0) << other;
  // Reported outputs: theta_ref, k, tau per joint, then the contact flags.
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(out[j], ref[j]);
    EXPECT_EQ(out[4 + j], stiff[j]);
    EXPECT_NEAR(out[8 + j], tau[j], 1e-12);
    EXPECT_GT(std::abs(tau[j]), 1e-3) << "a trivial torque would not test anything";
  }
  // Feedback: the healthy toe is on the ground (at height 0 the contact law gives no force yet,
  // so press it 1 mm in), the prosthetic heel likewise; flags follow tanh(F / F_ref).
  std::vector<double> y = c.y;
  y[model.y_index("y")] -= 1e-3;
  DynamicsWorkspace work_k2(model.dynamics());
  const Kinematics& k2 = model.dynamics().evaluate(work_k2, 0, y.data());
  model.dynamics().full_state(0, y.data(), q.data(), qd.data());
  ForceContext ctx2{0, q.data(), qd.data(), &k2, s};
  const CpgFeedback fb = drive.feedback(ctx2);
  for (int f = 0; f < 2; ++f) {
    double load = 0;
    for (const char* p : {f ? "heel2" : "heel1", f ? "toe2" : "toe1"}) {
      double fn, ff;
      const int i = sys.point(p);
      GroundContact::contact_force(model.contact(), k2.r[2 * i + 1], k2.v[2 * i], k2.v[2 * i + 1], fn, ff);
      load += std::max(0.0, fn);
    }
    EXPECT_GT(load, 10.0);
    EXPECT_NEAR(fb.contact[f], std::tanh(load / model.walk_settings().contact_force_scale), 1e-15);
  }
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(fb.theta[j], theta[j], 1e-12);
  // The internal states' rates are the CPG's own with that feedback.
  double ds_drive[MatsuokaCpg::kStateSize], ds_cpg[MatsuokaCpg::kStateSize];
  drive.state_derivatives(ctx2, ds_drive);
  cpg.derivatives(0, s, fb, ds_cpg);
  for (int i = 0; i < MatsuokaCpg::kStateSize; ++i) EXPECT_EQ(ds_drive[i], ds_cpg[i]);
}
