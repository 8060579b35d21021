// The gait-quality report (runtime/walker/gait_quality.hpp) on synthetic trajectories with known answers,
// and on the bundled measured record.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/walker/gait_quality.hpp"

using namespace gait;

namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kT = 1.2;       // s, stride
constexpr double kSpeed = 1.0;   // m/s
constexpr double kWeight = 650;  // N

// A synthetic measured cycle: thigh, knee, ankle as sines (rad), force a half-sine of 1 BW in stance.
MeasuredGait synthetic_measured(int phases = 101) {
  MeasuredGait m;
  m.period = kT, m.speed = kSpeed, m.body_mass = kWeight / 9.81;
  for (int i = 0; i < phases; ++i) {
    const double p = 100.0 * i / (phases - 1), s = p / 100;
    m.phase.push_back(p);
    m.thigh.push_back(0.25 * std::cos(2 * M_PI * s));
    m.knee.push_back(0.6 - 0.5 * std::cos(2 * M_PI * s));
    m.ankle.push_back(0.1 * std::sin(2 * M_PI * s));
    m.vertical_force.push_back(s < 0.6 ? std::sin(M_PI * s / 0.6) : 0.0);
  }
  return m;
}

// A model trajectory over three healthy cycles: the measured curves shifted by `offset` (rad), the
// healthy foot's force as measured (with `bounces` extra short contacts after each strike), the
// prosthetic foot the same half a cycle later; the hip moves at kSpeed.
Trajectory synthetic_walk(double offset, int bounces, double force_scale, GaitSteps& steps) {
  Trajectory tr;
  tr.names = {"t", "x", "hip1", "knee1", "ankle1", "knee2", "heel1_normal", "toe1_normal", "heel2_normal", "toe2_normal"};
  auto force = [&](double phase) {  // N, phase in [0, 1)
    double f = phase < 0.6 ? std::sin(M_PI * phase / 0.6) : 0.0;
    for (int b = 1; b <= bounces; ++b)  // short lift-offs early in stance: extra contact phases
      if (std::abs(phase - 0.05 * b) < 0.004) f = 0;
    return force_scale * kWeight * f;
  };
  const int rows = 3600;  // 3 kT in 1 ms steps
  for (int i = 0; i <= rows; ++i) {
    const double t = 3 * kT * i / rows;
    const double s = std::fmod(t / kT, 1.0), sp = std::fmod(t / kT + 0.5, 1.0);
    tr.rows.push_back({t, kSpeed * t, 0.25 * std::cos(2 * M_PI * s) + offset, 0.6 - 0.5 * std::cos(2 * M_PI * s) + offset,
                       0.1 * std::sin(2 * M_PI * s) + offset, 0.6 - 0.5 * std::cos(2 * M_PI * sp) + offset,
                       0.3 * force(s), 0.7 * force(s), 0.5 * force(sp), 0.5 * force(sp)});
  }
  steps = {};
  for (int c = 0; c <= 3; ++c) {
    steps.steps.push_back({0, c * kT, "heel1", kSpeed * c * kT});
    if (c < 3) steps.steps.push_back({1, (c + 0.5) * kT, "heel2", kSpeed * (c + 0.5) * kT});
  }
  return tr;
}

GaitQualitySettings settings() {
  GaitQualitySettings s;
  s.body_weight = kWeight;
  return s;
}

}  // namespace

TEST(GaitQuality, IdenticalCurvesGiveZeroDifferencesAndTheKnownGaitNumbers) {
  GaitSteps steps;
  const Trajectory tr = synthetic_walk(0.0, 0, 1.0, steps);
  const GaitQuality q = assess_gait(tr, steps, synthetic_measured(), settings());
  ASSERT_TRUE(q.ok) << q.message;
  // The last complete cycles: healthy [2T, 3T], prosthetic [1.5T, 2.5T].
  EXPECT_NEAR(q.healthy_cycle.t_start, 2 * kT, 1e-12);
  EXPECT_NEAR(q.healthy_cycle.t_end, 3 * kT, 1e-12);
  EXPECT_NEAR(q.prosthetic_cycle.t_start, 1.5 * kT, 1e-12);
  EXPECT_NEAR(q.prosthetic_cycle.t_end, 2.5 * kT, 1e-12);
  EXPECT_LT(q.thigh_rms, 0.05);
  EXPECT_LT(q.knee_rms, 0.05);
  EXPECT_LT(q.ankle_rms, 0.05);
  EXPECT_LT(q.force_rms, 2e-3);
  EXPECT_NEAR(q.force_peak_healthy, 1.0, 1e-4);
  EXPECT_NEAR(q.force_peak_prosthetic, 1.0, 1e-4);
  EXPECT_EQ(q.contact_phases_healthy, 1);
  EXPECT_EQ(q.contact_phases_prosthetic, 1);
  EXPECT_NEAR(q.speed, kSpeed, 1e-9);
  EXPECT_NEAR(q.stride_time, kT, 1e-9);
  EXPECT_NEAR(q.step_time_healthy, 0.5 * kT, 1e-9);
  EXPECT_NEAR(q.step_length_prosthetic, 0.5 * kSpeed * kT, 1e-9);
  EXPECT_NEAR(q.step_length_symmetry, 0.0, 1e-9);
  EXPECT_NEAR(q.healthy_knee_min, 0.1 / kDeg, 0.01);
  EXPECT_NEAR(q.prosthetic_knee_peak, 1.1 / kDeg, 0.01);
  EXPECT_NEAR(q.thigh_min, -0.25 / kDeg, 0.01);
  EXPECT_NEAR(q.thigh_max, 0.25 / kDeg, 0.01);
}

TEST(GaitQuality, AnOffsetBouncesAndImpactsAreMeasuredAsSuch) {
  GaitSteps steps;
  const Trajectory tr = synthetic_walk(2 * kDeg, 2, 1.8, steps);
  const GaitQuality q = assess_gait(tr, steps, synthetic_measured(), settings());
  ASSERT_TRUE(q.ok) << q.message;
  EXPECT_NEAR(q.thigh_rms, 2.0, 1e-6);  // a constant offset is its own RMS
  EXPECT_NEAR(q.knee_rms, 2.0, 1e-6);
  EXPECT_NEAR(q.ankle_rms, 2.0, 1e-6);
  EXPECT_EQ(q.contact_phases_healthy, 3);  // two bounces: three contact intervals
  EXPECT_EQ(q.contact_phases_prosthetic, 3);
  EXPECT_NEAR(q.force_peak_healthy, 1.8, 1e-3);
  EXPECT_GT(q.force_rms, 0.3);
  const nlohmann::json t = q.targets();
  EXPECT_TRUE(t["thigh_rms_deg"]["met"].get<bool>());   // 2 <= 5
  EXPECT_FALSE(t["grf_peak_healthy_bw"]["met"].get<bool>());
  EXPECT_FALSE(t["contact_phases_healthy"]["met"].get<bool>());
  EXPECT_FALSE(q.all_targets_met());
}

TEST(GaitQuality, AsymmetricStepsGiveTheSymmetryIndex) {
  GaitSteps steps;
  Trajectory tr = synthetic_walk(0.0, 0, 1.0, steps);
  // Move every prosthetic strike to 40 % of the cycle: steps 0.4 T and 0.6 T.
  for (auto& s : steps.steps)
    if (s.foot == 1) s.t -= 0.1 * kT, s.hip_x = kSpeed * s.t;
  const GaitQuality q = assess_gait(tr, steps, synthetic_measured(), settings());
  ASSERT_TRUE(q.ok);
  EXPECT_NEAR(q.step_time_prosthetic, 0.4 * kT, 1e-9);
  EXPECT_NEAR(q.step_time_healthy, 0.6 * kT, 1e-9);
  EXPECT_NEAR(q.step_time_symmetry, 200.0 * 0.2 / 1.0, 1e-6);  // 200 |0.6 - 0.4| / (0.6 + 0.4)
  EXPECT_NEAR(q.step_length_symmetry, 40.0, 1e-6);
}

TEST(GaitQuality, NoCompleteCycleIsReportedNotInvented) {
  GaitSteps steps;
  const Trajectory tr = synthetic_walk(0.0, 0, 1.0, steps);
  GaitSteps one;
  one.steps = {steps.steps[0], steps.steps[1]};
  const GaitQuality q = assess_gait(tr, one, synthetic_measured(), settings());
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.message.find("no complete healthy gait cycle"), std::string::npos);
  EXPECT_FALSE(q.all_targets_met());
}

TEST(GaitQuality, BundledReferenceIsTheMeasuredCycle) {
  const MeasuredGait m = load_measured_gait();
  ASSERT_EQ(m.phase.size(), 101u);
  EXPECT_NEAR(m.period, 2.591666 - 1.403580, 1e-9);
  EXPECT_NEAR(m.body_mass, 67.2, 1e-12);
  // data/README.md: knee 4.6-65.2 deg, thigh -9.0 to 23.7 deg over both cycles; force plate peaks ~1.03-1.06 BW.
  double kmax = -1e9, tmin = 1e9, fmax = -1e9;
  for (std::size_t i = 0; i < m.phase.size(); ++i)
    kmax = std::max(kmax, m.knee[i]), tmin = std::min(tmin, m.thigh[i]), fmax = std::max(fmax, m.vertical_force[i]);
  EXPECT_NEAR(kmax / kDeg, 64.5, 1.5);
  EXPECT_NEAR(tmin / kDeg, -9.0, 1.0);
  EXPECT_GT(fmax, 1.0);
  EXPECT_LT(fmax, 1.15);
  // Heel strike opens the cycle: the force is near zero there and the foot is loaded at 20 %.
  EXPECT_LT(m.vertical_force.front(), 0.1);
  EXPECT_GT(m.vertical_force[20], 0.8);
}

TEST(GaitQuality, MissingForceFileIsNamed) {
  MeasuredGaitSources s;
  s.forces = "/nonexistent/forces.csv";
  try {
    load_measured_gait(s);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/forces.csv"), std::string::npos) << e.what();
  }
}
