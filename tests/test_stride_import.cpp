// The importer of time-normalised strides (runtime/signals/stride_import.hpp) on a case with a
// known answer: a walk of the model itself, each side resampled to per cent of its own cycle as
// the study tables are, run through the importer, and its estimates (stride time, the other
// side's heel strike, the hip's vertical motion) compared with the walk's own. And the importer's
// refusals of malformed tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "runtime/walker/eta_file.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/signals/stride_import.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

namespace {

double column_at(const Trajectory& tr, const std::string& c, double s) { return tr.interpolate(tr.column(c), s); }

// One side of the walk from its heel strike t0 to the next, t1, at 0..100 %: the thigh, knee and
// ankle columns as a study table has them.
NormalisedStride resample(const Trajectory& tr, double t0, double t1, const std::string& side, const std::string& thigh,
                          const std::string& knee, const std::string& ankle) {
  NormalisedStride s;
  s.subject = "WALK", s.trial = "0p957_01", s.side = side, s.stride_id = side, s.source = "the model's walk";
  for (int p = 0; p <= 100; ++p) {
    const double t = t0 + (t1 - t0) * p / 100.0;
    s.thigh.push_back(column_at(tr, thigh, t));
    s.knee.push_back(column_at(tr, knee, t));
    s.ankle.push_back(column_at(tr, ankle, t));
  }
  return s;
}

struct KnownWalk {
  WalkResult walk;
  double t_prosthetic = 0, t_healthy = 0, stride_time = 0, speed = 0;  // the second stride's heel strikes
};

const KnownWalk& known_walk() {
  static const KnownWalk w = [] {
    KnownWalk k;
    const CoupledGaitModel model;
    k.walk = simulate_walk(model, read_state_file(default_params_dir() + "/human_gait_state.json", model), 3,
                           model.walk_settings());
    const Stride& stride = k.walk.gait.strides.at(1);
    k.t_prosthetic = stride.t_start, k.stride_time = stride.duration, k.speed = stride.speed;
    for (const GaitStep& step : k.walk.gait.steps)
      if (step.foot == 0 && step.t > stride.t_start && step.t < stride.t_end) k.t_healthy = step.t;
    return k;
  }();
  return w;
}

// The model's own geometry: Winter's lengths at 1.75 m and a foot without ankle height.
StrideImportSettings model_foot() {
  StrideImportSettings s = StrideImportSettings::load(default_params_dir());
  s.ankle_height_per_height = 0;
  return s;
}

StrideImport import_known_walk() {
  const KnownWalk& w = known_walk();
  const Trajectory& tr = w.walk.run.trajectory;
  const double T = w.stride_time;
  // The healthy side's cycle: its heel strike to the next (the orbit is periodic).
  const std::vector<NormalisedStride> strides = {
      resample(tr, w.t_prosthetic, w.t_prosthetic + T, "L", "hip2", "knee2", "ankle2"),
      resample(tr, w.t_healthy, w.t_healthy + T, "R", "hip1", "knee1", "ankle1")};
  StrideSubject subject;
  subject.code = "WALK", subject.amputated_side = "Left", subject.knee = "four-bar", subject.height = 1.75;
  subject.body_mass = 65.94, subject.source = "the model";
  return import_strides(strides, subject, model_foot(), {});
}

}  // namespace

TEST(StrideImport, RecoversTheStrideTimeOfAKnownWalk) {
  const KnownWalk& w = known_walk();
  ASSERT_EQ(w.walk.outcome, Outcome::completed) << w.walk.message;
  const StrideImport im = import_known_walk();
  // The trial name carries the walk's speed to 3 digits (0.957 m/s).
  EXPECT_NEAR(im.speed, w.speed, 1e-3);
  std::printf("stride time %.4f s (walk %.4f), stride length %.4f m (walk %.4f)\n", im.stride_time, w.stride_time,
              im.stride_length, w.stride_time * w.speed);
  EXPECT_NEAR(im.stride_time / w.stride_time, 1.0, 0.03);
}

TEST(StrideImport, RecoversTheContralateralHeelStrikeOfAKnownWalk) {
  const KnownWalk& w = known_walk();
  const StrideImport im = import_known_walk();
  const double truth = 100 * (w.t_healthy - w.t_prosthetic) / w.stride_time;
  std::printf("sound heel strike %.2f %% (walk %.2f %%), chains %.2f mm apart\n", im.prosthetic.contralateral_heel_strike,
              truth, im.double_support_mismatch * 1000);
  // Within the +-5 % of the cycle the fits' sensitivity study spans (docs/amputees.md).
  EXPECT_NEAR(im.prosthetic.contralateral_heel_strike, truth, 5.0);
  EXPECT_NEAR(im.sound.contralateral_heel_strike, 100 - im.prosthetic.contralateral_heel_strike, 1e-12);
}

TEST(StrideImport, RecoversTheHipHeightOfAKnownWalk) {
  const KnownWalk& w = known_walk();
  const StrideImport im = import_known_walk();
  const Trajectory& tr = w.walk.run.trajectory;
  double sum = 0, mean_error = 0, lo = 1e9, hi = -1e9;
  std::vector<double> error;
  for (int i = 0; i < 100; ++i) {
    const double y = column_at(tr, "y", w.t_prosthetic + w.stride_time * i / 100.0);
    error.push_back(im.prosthetic.hip_y[i] - y);
    mean_error += error.back() / 100;
    lo = std::min(lo, y), hi = std::max(hi, y);
  }
  for (double e : error) sum += (e - mean_error) * (e - mean_error);
  const double shape_rms = std::sqrt(sum / 100);
  std::printf("hip height: offset %.2f mm, shape RMS %.2f mm (walk excursion %.1f mm)\n", mean_error * 1000,
              shape_rms * 1000, (hi - lo) * 1000);
  // The walk's feet sink a few millimetres into the compliant ground; the chain stands on it.
  EXPECT_NEAR(mean_error, 0.0, 0.01);
  EXPECT_LT(shape_rms, 0.2 * (hi - lo));
}

namespace {

const std::string kStrides = std::string(GAIT_SOURCE_DIR) + "/data/amputee/hood2020_strides.csv";
const std::string kSubjects = std::string(GAIT_SOURCE_DIR) + "/data/amputee/subjects.csv";

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The bundled table with line `line` (1-based) passed through `edit`, written to `path`.
std::string edited_table(const gait_test::TempDir& dir, int line, const std::function<std::string(std::string)>& edit) {
  std::vector<std::string> lines = lines_of(kStrides);
  lines.at(line - 1) = edit(lines.at(line - 1));
  const std::string path = dir.path().string() + "/strides.csv";
  std::ofstream out(path);
  for (const auto& l : lines) out << l << "\n";
  return path;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StrideImport, ReadsTheStudyTableInTheProjectsConventions) {
  const std::vector<NormalisedStride> s = read_normalised_strides(kStrides, "TF19");
  ASSERT_EQ(s.size(), 2u);
  const NormalisedStride& left = s[0].side == "L" ? s[0] : s[1];
  EXPECT_EQ(left.trial, "0p8_05");
  ASSERT_EQ(left.thigh.size(), 101u);
  // Line 75 is TF19 L PelvisAngles Dim 2 at 0 %: 10.4151020050049 deg; line 78 HipAngles Dim 2:
  // 28.4063549041748 deg. The thigh is hip flexion less the pelvic tilt.
  EXPECT_NEAR(left.thigh[0] * 180 / M_PI, 28.4063549041748 - 10.4151020050049, 1e-9);
  const StrideSubject subject = read_stride_subject(kSubjects, "TF19");
  EXPECT_EQ(subject.amputated_side, "Left");
  EXPECT_DOUBLE_EQ(subject.height, 1.6);
  EXPECT_DOUBLE_EQ(subject.body_mass, 59);
  EXPECT_DOUBLE_EQ(trial_speed("tf01_0p8_03", "x"), 0.8);
  EXPECT_DOUBLE_EQ(trial_speed("1p25_02", "x"), 1.25);
}

TEST(StrideImport, RefusesMalformedTablesNamingTheFileLineAndColumn) {
  gait_test::TempDir dir("stride_import");
  EXPECT_NE(message_of([] { read_normalised_strides(kStrides, "TF99"); }).find("subjects in the file: TF01, TF07"),
            std::string::npos);
  EXPECT_NE(message_of([] { read_stride_subject(kSubjects, "TF99"); }).find("has no subject 'TF99'"), std::string::npos);
  // A number that is not one: line 80 is TF19 L KneeAngles.
  const std::string bad = edited_table(dir, 80, [](std::string l) { return l.replace(l.rfind(','), std::string::npos, ",abc"); });
  const std::string m = message_of([&] { read_normalised_strides(bad, "TF19"); });
  EXPECT_NE(m.find("line 80, column 'GCpc_100': 'abc' is not a number"), std::string::npos) << m;
  // A row with a field missing.
  const std::string short_row = edited_table(dir, 81, [](std::string l) { return l.substr(0, l.rfind(',')); });
  EXPECT_NE(message_of([&] { read_normalised_strides(short_row, "TF19"); }).find("line 81: 106 fields, the header has 107"),
            std::string::npos);
  // A side without its knee row (the row renamed to another variable).
  const std::string no_knee = edited_table(dir, 80, [](std::string l) { return l.replace(l.find("KneeAngles"), 10, "KneeMoment"); });
  EXPECT_NE(message_of([&] { read_normalised_strides(no_knee, "TF19"); }).find("has no KneeAngles Dim 2 row"),
            std::string::npos);
  // Missing samples: two inside the cycle are interpolated (and noted), one at its start is refused.
  const std::string gap = edited_table(dir, 80, [](std::string l) {
    for (int k = 0; k < 50; ++k) l = l.substr(0, l.rfind(','));  // keep GCpc_0..GCpc_50
    std::string tail;
    for (int p = 51; p <= 100; ++p) tail += p == 60 || p == 61 ? ",NaN" : ",1.0";
    return l + tail;
  });
  std::vector<std::string> notes;
  const std::vector<NormalisedStride> filled = read_normalised_strides(gap, "TF19", &notes);
  const NormalisedStride& left = filled[0].side == "L" ? filled[0] : filled[1];
  EXPECT_NEAR(left.knee[60] * 180 / M_PI, 1.0, 1e-9);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("2 missing samples filled"), std::string::npos) << notes[0];
  const std::string at_start = edited_table(dir, 80, [](std::string l) {
    const std::size_t seventh = [&] { std::size_t p = 0; for (int k = 0; k < 6; ++k) p = l.find(',', p) + 1; return p; }();
    return l.substr(0, seventh) + "NaN" + l.substr(l.find(',', seventh));
  });
  EXPECT_NE(message_of([&] { read_normalised_strides(at_start, "TF19"); }).find("at an end of the cycle"), std::string::npos);
  // A trial name without a speed.
  EXPECT_NE(message_of([] { trial_speed("baseline_05", "f"); }).find("holds no speed"), std::string::npos);
}

TEST(StrideImport, RefusesAKneeRowThatIsNotSagittal) {
  std::vector<NormalisedStride> strides = read_normalised_strides(kStrides, "TF19");
  for (double& v : strides[0].knee) v = 0.1 * v;  // a frontal-plane knee: a few degrees
  const StrideSubject subject = read_stride_subject(kSubjects, "TF19");
  const std::string m = message_of([&] { import_strides(strides, subject, model_foot(), {}); });
  EXPECT_NE(m.find("a sagittal knee flexes 20 deg or more in swing"), std::string::npos) << m;
}

TEST(StrideImport, WritesRecordsEveryAppReads) {
  gait_test::TempDir dir("stride_import");
  const StrideImportSettings settings = StrideImportSettings::load(default_params_dir());
  const StrideImport im = import_strides(read_normalised_strides(kStrides, "TF19"), read_stride_subject(kSubjects, "TF19"),
                                         settings, {});
  const std::string stem = dir.path().string() + "/TF19";
  write_imported_side(im, im.sound, stem + "_sound", 3, settings);
  const GaitRecord record = load_gait_csv(stem + "_sound.csv");
  EXPECT_EQ(record.rows(), 301u);
  const GaitEvents events = load_gait_events(stem + "_sound_events.csv");  // the default method finds "record"
  EXPECT_EQ(events.method, "record");
  ASSERT_EQ(events.heel_strikes.size(), 4u);
  EXPECT_NEAR(events.heel_strikes[3], 3 * im.stride_time, 1e-9);
  const ParameterSet subject = ParameterSet::load(stem + "_sound.subject.yaml");
  EXPECT_EQ(subject.text("side"), "sound");
  EXPECT_EQ(subject.text("knee"), "3R80 Obk");
  EXPECT_NEAR(subject.get("contralateral_heel_strike", "%"), 100 - im.prosthetic.contralateral_heel_strike, 1e-6);
  // A cycle cut from it closes (the stride was made periodic) and advances at the belt speed.
  const GaitCycle cycle = extract_cycle(record, events, 2, cycle_options_for(record, subject));
  EXPECT_NEAR(walking_speed(cycle), 0.8, 1e-6);
  EXPECT_NEAR(cycle.period(), im.stride_time, 1e-9);
}
