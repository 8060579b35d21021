// The gait-quality report (runtime/walker/gait_quality.hpp) on synthetic trajectories with known answers,
// and on the bundled measured record.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "runtime/walker/gait_quality.hpp"
#include "tests/temp_dir.hpp"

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
  EXPECT_LT(q.prosthetic_knee_rms, 0.05);  // from its own strikes, against the measured knee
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
  EXPECT_NEAR(q.prosthetic_knee_rms, 2.0, 1e-6);
  EXPECT_EQ(q.contact_phases_healthy, 3);  // two bounces: three contact intervals
  EXPECT_EQ(q.contact_phases_prosthetic, 3);
  EXPECT_NEAR(q.force_peak_healthy, 1.8, 1e-3);
  // The force RMS by hand on the 1 % grid: the model's 1.8 f (zero at the bounces' grid points
  // 5 % and 10 %) against the plate's f, f = sin(pi s / 0.6) in stance.
  double sum = 0;
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0, f = s < 0.6 ? std::sin(M_PI * s / 0.6) : 0.0;
    const double model = (i == 5 || i == 10) ? 0.0 : 1.8 * f;
    sum += (model - f) * (model - f);
  }
  EXPECT_NEAR(q.force_rms, std::sqrt(sum / 101), 1e-5);
  const nlohmann::json t = q.targets();
  EXPECT_TRUE(t["thigh_rms_deg"]["met"].get<bool>());   // 2 <= 5
  EXPECT_FALSE(t["grf_peak_healthy_bw"]["met"].get<bool>());
  EXPECT_FALSE(t["contact_phases_healthy"]["met"].get<bool>());
  EXPECT_FALSE(q.all_targets_met());
}

// A healthy foot that touches down twice per stride (a light touch, a lift, the strike): the step
// detection reports two healthy steps between prosthetic strikes; the healthy cycle is still the
// whole stride from the first of them, and the bounce is a second contact phase in it.
TEST(GaitQuality, AHealthyFootTouchingDownTwiceKeepsTheWholeStrideAsItsCycle) {
  GaitSteps steps;
  const Trajectory tr = synthetic_walk(0.0, 1, 1.0, steps);
  // The second touch at 0.054 T after each healthy strike (the synthetic bounce lifts at 0.05 T).
  std::vector<GaitStep> with_touch;
  for (const GaitStep& s : steps.steps) {
    with_touch.push_back(s);
    if (s.foot == 0 && s.t < 2.9 * kT) with_touch.push_back({0, s.t + 0.054 * kT, "heel1", kSpeed * (s.t + 0.054 * kT)});
  }
  steps.steps = with_touch;
  const GaitQuality q = assess_gait(tr, steps, synthetic_measured(), settings());
  ASSERT_TRUE(q.ok) << q.message;
  EXPECT_NEAR(q.healthy_cycle.t_start, 2 * kT, 1e-12);
  EXPECT_NEAR(q.healthy_cycle.t_end, 3 * kT, 1e-12);
  EXPECT_NEAR(q.stride_time, kT, 1e-9);
  EXPECT_LT(q.thigh_rms, 0.05);  // the curves are compared over the whole stride
  EXPECT_EQ(q.contact_phases_healthy, 2);
}

// The stance share of a half-sine load W sin(pi s / 0.6) over s < 0.6 by hand: above the
// threshold F while sin > F / W, i.e. 60 % less (120 / pi) asin(F / W) %. On a 0.1 % grid the
// report resolves it to a grid interval at each end.
double half_sine_stance_share(double weight, double threshold) {
  return 60.0 - 120.0 / M_PI * std::asin(threshold / weight);
}

TEST(GaitQuality, TheModelFeetsStanceShareOfAHalfSineLoadIsTheAnalyticOne) {
  GaitSteps steps;
  const Trajectory tr = synthetic_walk(0.0, 0, 1.0, steps);
  GaitQualitySettings s = settings();
  s.phases = 1001;
  const GaitQuality q = assess_gait(tr, steps, synthetic_measured(1001), s);
  ASSERT_TRUE(q.ok) << q.message;
  const double expected = half_sine_stance_share(kWeight, s.contact_threshold);
  EXPECT_NEAR(q.stance_share_healthy, expected, 0.2);
  EXPECT_NEAR(q.stance_share_prosthetic, expected, 0.2);
  // A foot loaded at 5 times the weight stands longer: the threshold is crossed sooner.
  const Trajectory heavy = synthetic_walk(0.0, 0, 5.0, steps);
  const GaitQuality h = assess_gait(heavy, steps, synthetic_measured(1001), s);
  EXPECT_NEAR(h.stance_share_healthy, half_sine_stance_share(5 * kWeight, s.contact_threshold), 0.2);
  EXPECT_GT(h.stance_share_healthy, q.stance_share_healthy + 0.3);
}

TEST(GaitQuality, TheForcePlatesStanceShareOfAHalfSineLoadIsTheAnalyticOne) {
  // A record whose plate carries the half-sine in each cycle's first 60 %.
  gait_test::TempDir dir("stance_share");
  const std::string stem = dir.file("plate");
  const double mass = 70, weight = mass * 9.81;
  {
    std::ofstream csv(stem + ".csv"), events(stem + "_events.csv"), plate(stem + "_forces.csv");
    std::ofstream subject(stem + ".subject.yaml");
    csv.precision(17), events.precision(17), plate.precision(17);
    csv << "t,hip_x,hip_y,thigh_angle,knee_angle,ankle_angle\n";
    plate << "t,grf_y\n";
    for (int i = 0; i <= 3000; ++i) {
      const double t = 3 * kT * i / 3000, s = std::fmod(i / 1000.0, 1.0);
      csv << t << "," << kSpeed * t << ",0.9," << 0.25 * std::cos(2 * M_PI * s) << ","
          << 0.6 - 0.5 * std::cos(2 * M_PI * s) << "," << 0.1 * std::sin(2 * M_PI * s) << "\n";
      plate << t << "," << (s < 0.6 ? weight * std::sin(M_PI * s / 0.6) : 0.0) << "\n";
    }
    events << "event,t,method\n";
    for (int c = 0; c <= 3; ++c) events << "heel_strike," << c * kT << ",grf_20N\n";
    subject << "body_mass: {value: " << mass << ", unit: kg}\nheight: {value: 1.75, unit: m}\nbelt_speed: {value: 0, unit: m/s}\n";
  }
  MeasuredGaitSources src;
  src.kinematics = stem + ".csv", src.events = stem + "_events.csv", src.forces = stem + "_forces.csv";
  src.cycle = 2, src.phases = 1001;
  const MeasuredGait m = load_measured_gait(src);
  EXPECT_NEAR(m.period, kT, 1e-9);
  EXPECT_NEAR(m.stance_share, half_sine_stance_share(weight, 20), 0.2);
}

// A stance that begins just before the heel-strike event (the foot loads 3 % of a cycle early)
// runs across the cycle's end into its start: around the cycle it is one contact phase, not two.
TEST(GaitQuality, AStanceAcrossTheCycleBoundaryIsOneContactPhase) {
  GaitSteps steps;
  Trajectory tr = synthetic_walk(0.0, 0, 1.0, steps);
  const int t = tr.column("t"), heel = tr.column("heel1_normal"), toe = tr.column("toe1_normal");
  for (auto& row : tr.rows) {
    const double s = std::fmod(row[t] / kT + 0.03, 1.0), f = s < 0.6 ? kWeight * std::sin(M_PI * s / 0.6) : 0.0;
    row[heel] = 0.3 * f, row[toe] = 0.7 * f;
  }
  const GaitQuality q = assess_gait(tr, steps, synthetic_measured(), settings());
  ASSERT_TRUE(q.ok) << q.message;
  ASSERT_GT(q.healthy_cycle.force_healthy.front(), 0.05) << "the foot is loaded at the cycle's start";
  ASSERT_GT(q.healthy_cycle.force_healthy[99], 0.05) << "and at its end";
  EXPECT_EQ(q.contact_phases_healthy, 1);
  EXPECT_TRUE(q.targets()["contact_phases_healthy"]["met"].get<bool>());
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

// ---- against an amputee's record pair --------------------------------------------------------

namespace {

// The prosthetic side of a synthetic pair (rad, phase s in [0, 1) from its own heel strike): a
// knee that flexes to 0.05 rad at 20 % in stance (0-40 %) and peaks at 0.9 rad at 70 % in swing.
double pair_knee(double s) {
  return s < 0.4 ? 0.05 * std::pow(std::sin(M_PI * s / 0.4), 2) : 0.9 * std::pow(std::sin(M_PI * (s - 0.4) / 0.6), 2);
}
double pair_thigh(double s) { return 0.2 * std::cos(2 * M_PI * s) + 0.05; }
double pair_ankle(double s) { return 0.05 * std::sin(2 * M_PI * s); }
// The sound side: the able-bodied curves of synthetic_measured.
double sound_thigh(double s) { return 0.25 * std::cos(2 * M_PI * s); }
double sound_knee(double s) { return 0.6 - 0.5 * std::cos(2 * M_PI * s); }
double sound_ankle(double s) { return 0.1 * std::sin(2 * M_PI * s); }

// Writes DIR/CODE{,_sound}.csv, _events.csv and .subject.yaml in the importer's format: t = 0 at
// that side's heel strike, `cycles` identical cycles of period kT, 101 samples per cycle.
std::string write_pair(const gait_test::TempDir& dir, double contralateral, double belt_speed, int cycles = 3,
                       double sound_toe_off = 0.62) {
  const std::string stem = dir.file("TFX");
  for (const std::string side : {"", "_sound"}) {
    const bool sound = side == "_sound";
    std::ofstream csv(stem + side + ".csv");
    csv.precision(17);
    csv << "t,hip_x,hip_y,hip_x_ground,thigh_angle,knee_angle,shank_angle,ankle_angle,foot_angle\n";
    for (int i = 0; i <= 100 * cycles; ++i) {
      const double t = kT * i / 100.0, s = std::fmod(i / 100.0, 1.0);
      const double thigh = sound ? sound_thigh(s) : pair_thigh(s), knee = sound ? sound_knee(s) : pair_knee(s);
      const double ankle = sound ? sound_ankle(s) : pair_ankle(s), shank = thigh - knee;
      csv << t << ",0," << 0.9 << "," << belt_speed * t << "," << thigh << "," << knee << "," << shank << "," << ankle << ","
          << shank + ankle << "\n";
    }
    std::ofstream events(stem + side + "_events.csv");
    events.precision(17);
    events << "event,t,method\n";
    for (int k = 0; k <= cycles; ++k) {
      events << "heel_strike," << k * kT << ",record\n";
      if (k < cycles) events << "toe_off," << (k + (sound ? sound_toe_off : 0.60)) * kT << ",record\n";
    }
    std::ofstream subject(stem + side + ".subject.yaml");
    subject << "height: {value: 1.70, unit: m}\nbody_mass: {value: 75, unit: kg}\n"
            << "subject_thigh_length: {value: 0.41, unit: m}\nsubject_shank_length: {value: 0.42, unit: m}\n"
            << "belt_speed: {value: " << belt_speed << ", unit: m/s}\nstride_time: {value: " << kT << ", unit: s}\n"
            << "contralateral_heel_strike: {value: " << (sound ? 100 - contralateral : contralateral) << ", unit: \"%\"}\n"
            << "stance_penetration: {value: 0.003, unit: m}\namputated_side: {text: left}\nknee: {text: 3R80}\n"
            << "side: {text: " << (sound ? "sound" : "prosthetic") << "}\n";
  }
  return stem;
}

// A walk over three healthy cycles whose healthy leg is the sound side's curves plus `d_sound`
// and whose prosthetic leg (from its own strikes, half a cycle later) is the prosthetic side's
// plus `d_thigh`, `d_knee`, `d_ankle` (rad); one contact phase per foot.
Trajectory synthetic_pair_walk(double d_sound, double d_thigh, double d_knee, double d_ankle, GaitSteps& steps) {
  Trajectory tr;
  tr.names = {"t", "x", "hip1", "knee1", "ankle1", "knee2", "heel1_normal", "toe1_normal", "heel2_normal", "toe2_normal",
              "hip2", "ankle2"};
  auto force = [&](double phase) { return phase < 0.6 ? kWeight * std::sin(M_PI * phase / 0.6) : 0.0; };
  const int rows = 3600;
  for (int i = 0; i <= rows; ++i) {
    const double t = 3 * kT * i / rows;
    const double s = std::fmod(t / kT, 1.0), sp = std::fmod(t / kT + 0.5, 1.0);
    tr.rows.push_back({t, kSpeed * t, sound_thigh(s) + d_sound, sound_knee(s) + d_sound, sound_ankle(s) + d_sound,
                       pair_knee(sp) + d_knee, 0.5 * force(s), 0.5 * force(s), 0.5 * force(sp), 0.5 * force(sp),
                       pair_thigh(sp) + d_thigh, pair_ankle(sp) + d_ankle});
  }
  steps = {};
  for (int c = 0; c <= 3; ++c) {
    steps.steps.push_back({0, c * kT, "heel1", kSpeed * c * kT});
    if (c < 3) steps.steps.push_back({1, (c + 0.5) * kT, "heel2", kSpeed * (c + 0.5) * kT});
  }
  return tr;
}

GaitQualitySettings pair_settings() {
  GaitQualitySettings s = gait_quality_settings("", true);
  s.body_weight = kWeight;
  return s;
}

}  // namespace

TEST(GaitQualityAmputee, ARecordPairIsReadSideBySide) {
  gait_test::TempDir dir("gait_quality_pair");
  MeasuredGaitSources sources;
  sources.pair = write_pair(dir, 52, 1.0);
  const MeasuredGait m = load_measured_gait(sources);
  ASSERT_TRUE(m.amputee_pair);
  ASSERT_EQ(m.phase.size(), 101u);
  EXPECT_NEAR(m.period, kT, 1e-12);
  EXPECT_NEAR(m.prosthetic_period, kT, 1e-12);
  EXPECT_NEAR(m.belt_speed, 1.0, 1e-12);
  EXPECT_NEAR(m.body_mass, 75, 1e-12);
  EXPECT_NEAR(m.contralateral_heel_strike, 52, 1e-12);
  // Each side's stance share from its own events' toe-off (no force plate in a pair).
  EXPECT_NEAR(m.stance_share, 62, 1e-9);
  EXPECT_NEAR(m.prosthetic_stance_share, 60, 1e-9);
  for (std::size_t i = 0; i < m.phase.size(); ++i) {
    const double s = std::fmod(m.phase[i] / 100.0, 1.0);
    EXPECT_NEAR(m.thigh[i], sound_thigh(s), 1e-12);  // the sound side for the healthy leg
    EXPECT_NEAR(m.prosthetic_knee[i], pair_knee(s), 1e-12);
    EXPECT_NEAR(m.prosthetic_thigh[i], pair_thigh(s), 1e-12);
  }
  EXPECT_NE(m.description.find("TFX_sound.csv"), std::string::npos) << m.description;
  EXPECT_NE(m.prosthetic_description.find("TFX.csv"), std::string::npos) << m.prosthetic_description;
  EXPECT_NE(m.description.find("record heel strikes"), std::string::npos) << m.description;
}

TEST(GaitQualityAmputee, EachLegAgainstItsOwnSideGivesTheKnownAnswers) {
  gait_test::TempDir dir("gait_quality_pair");
  MeasuredGaitSources sources;
  sources.pair = write_pair(dir, 52, 1.0);
  const MeasuredGait m = load_measured_gait(sources);
  GaitSteps steps;
  const double d_sound = 1 * kDeg, d_thigh = 3 * kDeg, d_knee = 4 * kDeg, d_ankle = 2 * kDeg;
  const Trajectory tr = synthetic_pair_walk(d_sound, d_thigh, d_knee, d_ankle, steps);
  const GaitQuality q = assess_gait(tr, steps, m, pair_settings());
  ASSERT_TRUE(q.ok) << q.message;
  ASSERT_TRUE(q.amputee.present);
  // A constant offset is its own RMS: each leg against its own side, from its own heel strike.
  EXPECT_NEAR(q.thigh_rms, 1.0, 1e-6);
  EXPECT_NEAR(q.knee_rms, 1.0, 1e-6);
  EXPECT_NEAR(q.ankle_rms, 1.0, 1e-6);
  EXPECT_NEAR(q.amputee.prosthetic_thigh_rms, 3.0, 1e-6);
  EXPECT_NEAR(q.prosthetic_knee_rms, 4.0, 1e-6);
  EXPECT_NEAR(q.amputee.prosthetic_ankle_rms, 2.0, 1e-6);
  // Stance maximum (0-40 %): 0.05 rad at 20 %; swing peak 0.9 rad at 70 %; the model's 4 deg more.
  EXPECT_NEAR(q.amputee.knee_stance_max_measured, 0.05 / kDeg, 1e-9);
  EXPECT_NEAR(q.amputee.knee_stance_max_model, 0.05 / kDeg + 4, 1e-9);
  EXPECT_NEAR(q.amputee.knee_swing_peak_measured, 0.9 / kDeg, 1e-9);
  EXPECT_NEAR(q.amputee.knee_swing_peak_phase_measured, 70, 1e-9);
  EXPECT_NEAR(q.amputee.knee_swing_peak_model, 0.9 / kDeg + 4, 1e-9);
  EXPECT_NEAR(q.amputee.knee_swing_peak_phase_model, 70, 1e-6);
  // The most extended sound thigh: -0.25 rad at 50 % (the model's 1 deg less extended).
  EXPECT_NEAR(q.amputee.sound_thigh_min_measured, -0.25 / kDeg, 1e-9);
  EXPECT_NEAR(q.thigh_min, -0.25 / kDeg + 1, 1e-6);
  // Steps: the model's symmetric, the record's sound strike at 52 % of the prosthetic cycle:
  // 0.52 T and 0.48 T, symmetry index 200 x 0.04 / 1 = 8 %.
  EXPECT_NEAR(q.step_time_symmetry, 0.0, 1e-9);
  EXPECT_NEAR(q.amputee.step_time_healthy_measured, 0.52 * kT, 1e-12);
  EXPECT_NEAR(q.amputee.step_time_prosthetic_measured, 0.48 * kT, 1e-12);
  EXPECT_NEAR(q.amputee.step_time_asymmetry_measured, 8.0, 1e-9);
  // The amputee targets: a 4 deg knee offset puts the stance maximum at 6.9 deg, above 5 deg.
  const nlohmann::json t = q.targets();
  EXPECT_TRUE(t["sound_thigh_rms_deg"]["met"].get<bool>());
  EXPECT_TRUE(t["prosthetic_thigh_rms_deg"]["met"].get<bool>());    // 3 <= 6
  EXPECT_TRUE(t["prosthetic_knee_rms_deg"]["met"].get<bool>());     // 4 <= 6
  EXPECT_FALSE(t["prosthetic_knee_stance_max_deg"]["met"].get<bool>());
  EXPECT_TRUE(t["speed_m_s"]["met"].get<bool>());                   // 1.0 within 1.0 +- 0.05
  EXPECT_FALSE(t.contains("healthy_knee_min_deg"));                 // the able-bodied targets are not the amputee's
  EXPECT_FALSE(q.all_targets_met());
  const nlohmann::json j = gait_quality_json(q, m);
  EXPECT_NEAR(j["amputee"]["prosthetic_rms_deg"]["knee"].get<double>(), 4.0, 1e-6);
  EXPECT_NEAR(j["amputee"]["step_time_asymmetry_percent"]["measured"].get<double>(), 8.0, 1e-9);
}

TEST(GaitQualityAmputee, AStraightStanceKneeAtTheBeltSpeedMeetsTheTargets) {
  gait_test::TempDir dir("gait_quality_pair");
  MeasuredGaitSources sources;
  sources.pair = write_pair(dir, 50, 1.0);
  GaitSteps steps;
  const Trajectory tr = synthetic_pair_walk(0, 0, 0, 0, steps);
  const GaitQuality q = assess_gait(tr, steps, load_measured_gait(sources), pair_settings());
  ASSERT_TRUE(q.ok) << q.message;
  EXPECT_TRUE(q.all_targets_met()) << q.targets().dump(1);
  // A sound side that stands to 75 % of its cycle: the healthy foot's 58 % misses it by more than
  // the tolerance, the prosthetic foot still meets its side's 60 %.
  gait_test::TempDir long_stance_dir("gait_quality_pair");
  sources.pair = write_pair(long_stance_dir, 50, 1.0, 3, 0.75);
  const nlohmann::json long_stance = assess_gait(tr, steps, load_measured_gait(sources), pair_settings()).targets();
  EXPECT_FALSE(long_stance["stance_share_healthy_percent"]["met"].get<bool>()) << long_stance.dump(1);
  EXPECT_TRUE(long_stance["stance_share_prosthetic_percent"]["met"].get<bool>());
  // The same walk against a record at 1.1 m/s misses the speed band of +- 0.05 m/s only.
  gait_test::TempDir fast_dir("gait_quality_pair");
  sources.pair = write_pair(fast_dir, 50, 1.1);
  const GaitQuality fast = assess_gait(tr, steps, load_measured_gait(sources), pair_settings());
  EXPECT_FALSE(fast.targets()["speed_m_s"]["met"].get<bool>());
  EXPECT_TRUE(fast.targets()["prosthetic_knee_stance_max_deg"]["met"].get<bool>());
  EXPECT_FALSE(fast.all_targets_met());
}

TEST(GaitQualityAmputee, AMissingSideIsNamed) {
  gait_test::TempDir dir("gait_quality_pair");
  MeasuredGaitSources sources;
  sources.pair = write_pair(dir, 52, 1.0);
  std::filesystem::remove(sources.pair + "_sound.csv");
  try {
    load_measured_gait(sources);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("TFX_sound.csv"), std::string::npos) << e.what();
  }
}

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// Runs build/apps/walk with `args`; its exit status.
int run_walk(const std::string& args, const std::string& log) {
  const int raw = std::system((std::string(GAIT_BINARY_DIR) + "/apps/walk --quiet " + args + " > " + log + " 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

TEST(GaitQualityAmputee, WalkAgainstAPairTakesThePersonsBodyAndItsWeight) {
  gait_test::TempDir dir("gait_quality_pair");
  const std::string stem = write_pair(dir, 52, 1.0);
  // The person defaults to DIR/CODE.subject.yaml (1.70 m, 75 kg): the model's total mass is 75 kg
  // and the report's body weight is that model's (a walk that ends early still writes it).
  const int status = run_walk("--strides 2 --reference " + stem + " --out " + dir.file("scaled"), dir.file("log"));
  ASSERT_TRUE(status == 0 || status == 3) << status;
  const nlohmann::json summary = read_json(dir.file("scaled/summary.json"));
  EXPECT_NEAR(summary["total_mass_kg"].get<double>(), 75.0, 1e-9);
  EXPECT_NEAR(summary["body"]["height_m"].get<double>(), 1.70, 1e-12);
  EXPECT_EQ(summary["body"]["subject_file"].get<std::string>(), stem + ".subject.yaml");
  const nlohmann::json quality = read_json(dir.file("scaled/gait_quality.json"));
  EXPECT_NEAR(quality["vertical_force_bw"]["body_weight_N"].get<double>(), 75.0 * 9.81, 1e-9);
  EXPECT_TRUE(quality["targets"].contains("prosthetic_knee_stance_max_deg"));
  EXPECT_NEAR(quality["amputee"]["step_time_asymmetry_percent"]["measured"].get<double>(), 8.0, 1e-9);
  // --default-body keeps the descriptions' body against the same pair.
  ASSERT_EQ(run_walk("--strides 2 --default-body --reference " + stem + " --out " + dir.file("default"), dir.file("log")), 0);
  const nlohmann::json default_summary = read_json(dir.file("default/summary.json"));
  EXPECT_TRUE(default_summary["body"].is_string());
  EXPECT_NEAR(default_summary["total_mass_kg"].get<double>(), 65.9397, 1e-9);
  // A pair names its own files: --data beside it is refused (exit status 2).
  EXPECT_EQ(run_walk("--strides 1 --reference " + stem + " --data " + GAIT_SOURCE_DIR + "/data/gait_primary.csv --out " +
                         dir.file("bad"),
                     dir.file("log")),
            2);
  std::ifstream log(dir.file("log"));
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("names its own"), std::string::npos) << text;
}
