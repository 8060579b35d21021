// Tests of the measured-data stage: reading the gait CSV and events, cutting one cycle, the
// Fourier representation of the prescribed hip/thigh motion (MODEL.md "Analyses in the paper"
// item 1), and the PNG figure writer.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "runtime/signals/gait_data.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/signals/periodic_signal.hpp"
#include "runtime/presentation/plot.hpp"

namespace fs = std::filesystem;
using namespace gait;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A fresh directory per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "gait_data_test.XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& content) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p) << content;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The DataError message of `f`, or a test failure if it does not throw one.
std::string data_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a DataError";
  return "";
}

void expect_mentions(const std::string& message, const std::vector<std::string>& parts) {
  for (const auto& p : parts)
    EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' missing in: " << message;
}

// A small valid gait CSV: n rows over one period T = (n - 1) * dt of smooth periodic motion.
// `corrupt(row, column)` may replace the text of a field (row 0 is the first data row).
std::string synthetic_csv(int n, double dt,
                          const std::function<std::string(int, const std::string&, double)>& field =
                              nullptr,
                          double hip_y_drift = 0.0) {
  const double T = (n - 1) * dt;
  std::ostringstream os;
  os.precision(10);
  os << "t,hip_x,hip_y,thigh_angle,knee_angle,shank_angle\n";
  for (int i = 0; i < n; ++i) {
    const double t = i * dt, ph = 2 * kPi * t / T;
    const double v[] = {t, 0.65 + 0.03 * std::sin(ph), 0.93 + 0.015 * std::cos(2 * ph) +
                                                            hip_y_drift * t / T,
                        0.2 * std::cos(ph), 0.5 - 0.5 * std::cos(ph), -0.1 * std::sin(ph)};
    const char* names[] = {"t", "hip_x", "hip_y", "thigh_angle", "knee_angle", "shank_angle"};
    for (int c = 0; c < 6; ++c) {
      std::ostringstream f;
      f.precision(10);
      f << v[c];
      os << (c ? "," : "") << (field ? field(i, names[c], v[c]) : f.str());
    }
    os << "\n";
  }
  return os.str();
}

std::string number(double v) {
  std::ostringstream f;
  f.precision(10);
  f << v;
  return f.str();
}

GaitCycle bundled_cycle2() {
  const GaitRecord record = load_gait_csv(default_gait_csv_path());
  return extract_cycle(record, load_gait_events(default_gait_events_path()));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Reading the bundled recording and events

TEST(GaitCsv, BundledRecordLoads) {
  const GaitRecord r = load_gait_csv(default_gait_csv_path());
  EXPECT_EQ(r.rows(), 301u);  // 0.00 .. 3.00 s at 100 Hz (README)
  const auto& t = r.t();
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), 3.0, 1e-12);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], 0.01, 1e-9) << i;
  for (const char* c : {"hip_x", "hip_y", "thigh_angle", "knee_angle", "hip_x_ground",
                        "foot_angle", "shank_angle", "ankle_angle", "mt5_y"})
    EXPECT_TRUE(r.has(c)) << c;
  EXPECT_EQ(r.lines.front(), 2);  // header is line 1
  EXPECT_EQ(r.lines.back(), 302);
  // README "Columns": knee_angle = thigh_angle - shank_angle.
  const auto &knee = r.column("knee_angle"), &thigh = r.column("thigh_angle"),
             &shank = r.column("shank_angle");
  for (std::size_t i = 0; i < r.rows(); ++i) EXPECT_NEAR(knee[i], thigh[i] - shank[i], 2e-6);
  EXPECT_THROW(r.column("no_such_column"), DataError);
}

TEST(GaitCsv, EventsByMethod) {
  const GaitEvents grf = load_gait_events(default_gait_events_path());
  EXPECT_EQ(grf.method, "grf_20N");
  ASSERT_EQ(grf.heel_strikes.size(), 3u);
  ASSERT_EQ(grf.toe_offs.size(), 2u);
  EXPECT_NEAR(grf.heel_strikes[0], 0.2003, 1e-4);
  EXPECT_NEAR(grf.heel_strikes[1], 1.4036, 1e-4);
  EXPECT_NEAR(grf.heel_strikes[2], 2.5917, 1e-4);
  EXPECT_NEAR(grf.toe_offs[1], 2.1731, 1e-4);
  const GaitEvents kin = load_gait_events(default_gait_events_path(), "kinematic");
  ASSERT_EQ(kin.heel_strikes.size(), 3u);
  EXPECT_NEAR(kin.heel_strikes[1], 1.3596, 1e-4);
  const std::string msg =
      data_error_of([] { load_gait_events(default_gait_events_path(), "optical"); });
  expect_mentions(msg, {"gait_primary_events.csv", "optical", "grf_20N", "kinematic"});
}

TEST(GaitCycle, Cycle2OfTheReadme) {
  const GaitCycle c = bundled_cycle2();
  EXPECT_NEAR(c.period(), 1.1881, 1e-3);
  EXPECT_NEAR(c.t_start, 1.4036, 1e-4);
  EXPECT_EQ(c.event_method, "grf_20N");
  // The time axis starts at the heel strike; samples are the record's, strictly inside.
  ASSERT_GE(c.samples(), 118u);
  EXPECT_GE(c.t.front(), 0.0);
  EXPECT_LT(c.t.front(), 0.01);
  EXPECT_LE(c.t.back(), c.period());
  EXPECT_GT(c.t.back(), c.period() - 0.01);
  EXPECT_NEAR(c.toe_off, 2.1731 - 1.4036, 1e-3);  // stance about 65 % of the cycle
  EXPECT_NEAR(c.toe_off / c.period(), 0.65, 0.02);
  // README closures of cycle 2: hip_x +0.48 cm, hip_y +0.28 cm, thigh -0.34 deg, knee +1.14 deg.
  EXPECT_NEAR(c.closure.at("hip_x"), 0.0048, 0.0005);
  EXPECT_NEAR(c.closure.at("hip_y"), 0.0028, 0.0005);
  EXPECT_NEAR(c.closure.at("thigh_angle") / kDeg, -0.34, 0.05);
  EXPECT_NEAR(c.closure.at("knee_angle") / kDeg, 1.14, 0.05);
  // Ground-frame x from the file's hip_x_ground = hip_x + belt speed * t. The file's column
  // implies 0.96997 m/s (the unrounded estimate, not README's rounded 0.970): 0.09 mm at 3 s.
  EXPECT_EQ(c.hip_x_ground_origin, "column hip_x_ground");
  const auto& hx = c.column("hip_x");
  for (std::size_t i = 0; i < c.samples(); ++i) {
    const double t_record = c.t[i] + c.t_start;
    EXPECT_NEAR((c.hip_x_ground[i] - hx[i]) / t_record, 0.96997, 1e-5);
    EXPECT_EQ(c.hip_x_ground[i], c.column("hip_x_ground")[i]);
  }
}

TEST(GaitCycle, GroundFrameXFromBeltSpeedWithoutColumn) {
  ScratchDir dir;
  const std::string path = dir.write("no_ground.csv", synthetic_csv(60, 0.02));
  const GaitRecord r = load_gait_csv(path);
  CycleOptions opt;  // [0.1, 1.0] s is not a whole period of the synthetic motion
  opt.hip_y_closure_tolerance = 1.0;
  opt.angle_closure_tolerance = 3.0;
  opt.belt_speed = 1.25;
  const GaitCycle c = extract_cycle(r, 0.1, 1.0, opt);
  const auto& hx = c.column("hip_x");
  for (std::size_t i = 0; i < c.samples(); ++i)
    EXPECT_NEAR(c.hip_x_ground[i], hx[i] + 1.25 * (c.t[i] + 0.1), 1e-12);
  EXPECT_NE(c.hip_x_ground_origin.find("1.25"), std::string::npos);
}

TEST(GaitCycle, BadCycleRequests) {
  const GaitRecord r = load_gait_csv(default_gait_csv_path());
  const GaitEvents e = load_gait_events(default_gait_events_path());
  expect_mentions(data_error_of([&] { extract_cycle(r, e, 3); }), {"cycle 3", "3 heel strikes"});
  expect_mentions(data_error_of([&] { extract_cycle(r, 2.5, 3.5); }), {"gait_primary.csv", "3.5"});
  EXPECT_THROW(extract_cycle(r, 1.5, 1.4), DataError);
}

// ---------------------------------------------------------------------------------------------
// Bad input files: each error names the file, the line and the column.

TEST(GaitCsvErrors, MissingRequiredColumn) {
  ScratchDir dir;
  const std::string path =
      dir.write("missing.csv", "t,hip_x,hip_y,thigh_angle\n0,1,2,3\n0.01,1,2,3\n");
  expect_mentions(data_error_of([&] { load_gait_csv(path); }),
                  {"missing.csv", "line 1", "'knee_angle'", "missing"});
}

TEST(GaitCsvErrors, NonNumericField) {
  ScratchDir dir;
  const std::string path = dir.write("text.csv", synthetic_csv(20, 0.01, [](int i, const std::string& c, double v) {
    return (i == 2 && c == "hip_y") ? std::string("0.9x3") : number(v);
  }));
  // data row 2 (0-based) is file line 4
  expect_mentions(data_error_of([&] { load_gait_csv(path); }),
                  {"text.csv", "line 4", "'hip_y'", "0.9x3", "not a number"});
}

TEST(GaitCsvErrors, EmptyField) {
  ScratchDir dir;
  const std::string path = dir.write("blank_field.csv", synthetic_csv(20, 0.01, [](int i, const std::string& c, double v) {
    return (i == 5 && c == "knee_angle") ? std::string("") : number(v);
  }));
  expect_mentions(data_error_of([&] { load_gait_csv(path); }),
                  {"blank_field.csv", "line 7", "'knee_angle'"});
}

TEST(GaitCsvErrors, NanAndInf) {
  ScratchDir dir;
  const std::string nan_path = dir.write("nan.csv", synthetic_csv(20, 0.01, [](int i, const std::string& c, double v) {
    return (i == 1 && c == "thigh_angle") ? std::string("NaN") : number(v);
  }));
  expect_mentions(data_error_of([&] { load_gait_csv(nan_path); }),
                  {"nan.csv", "line 3", "'thigh_angle'", "not finite"});
  const std::string inf_path = dir.write("inf.csv", synthetic_csv(20, 0.01, [](int i, const std::string& c, double v) {
    return (i == 9 && c == "shank_angle") ? std::string("-inf") : number(v);
  }));
  // extra (not required) columns are checked just as strictly
  expect_mentions(data_error_of([&] { load_gait_csv(inf_path); }),
                  {"inf.csv", "line 11", "'shank_angle'", "not finite"});
}

TEST(GaitCsvErrors, NonIncreasingTime) {
  ScratchDir dir;
  const std::string path = dir.write("time.csv", synthetic_csv(20, 0.01, [](int i, const std::string& c, double v) {
    return (i == 4 && c == "t") ? std::string("0.03") : number(v);  // equals row 3's time
  }));
  expect_mentions(data_error_of([&] { load_gait_csv(path); }),
                  {"time.csv", "line 6", "'t'", "does not increase"});
}

TEST(GaitCsvErrors, RaggedRow) {
  ScratchDir dir;
  std::string csv = synthetic_csv(10, 0.01);
  // append a field to data row 3 (file line 5)
  std::size_t pos = 0;
  for (int line = 1; line < 5; ++line) pos = csv.find('\n', pos) + 1;
  csv.insert(csv.find('\n', pos), ",7");
  const std::string path = dir.write("ragged.csv", csv);
  expect_mentions(data_error_of([&] { load_gait_csv(path); }),
                  {"ragged.csv", "line 5", "7 fields", "header has 6"});
}

TEST(GaitCsvErrors, EmptyFileAndHeaderOnly) {
  ScratchDir dir;
  const std::string empty = dir.write("empty.csv", "");
  expect_mentions(data_error_of([&] { load_gait_csv(empty); }), {"empty.csv", "empty"});
  const std::string header = dir.write("header.csv", "t,hip_x,hip_y,thigh_angle,knee_angle\n\n");
  expect_mentions(data_error_of([&] { load_gait_csv(header); }), {"header.csv", "no data rows"});
  expect_mentions(data_error_of([&] { load_gait_csv(dir.path().string() + "/absent.csv"); }),
                  {"absent.csv", "cannot open"});
}

TEST(GaitCsvErrors, BlankLineBetweenRows) {
  ScratchDir dir;
  const std::string path = dir.write(
      "gap.csv", "t,hip_x,hip_y,thigh_angle,knee_angle\n0,1,2,3,4\n\n0.02,1,2,3,4\n");
  expect_mentions(data_error_of([&] { load_gait_csv(path); }), {"gap.csv", "line 3", "blank"});
}

TEST(GaitCsv, ByteOrderMarkIsIgnored) {
  ScratchDir dir;
  const std::string path = dir.write("bom.csv", "\xEF\xBB\xBF" + synthetic_csv(5, 0.01));
  const GaitRecord r = load_gait_csv(path);
  EXPECT_EQ(r.columns.front(), "t");
  EXPECT_EQ(r.rows(), 5u);
}

TEST(GaitCsvErrors, DuplicateColumn) {
  ScratchDir dir;
  const std::string path =
      dir.write("dup.csv", "t,hip_x,hip_y,thigh_angle,knee_angle,hip_y\n0,1,2,3,4,5\n");
  expect_mentions(data_error_of([&] { load_gait_csv(path); }), {"dup.csv", "line 1", "'hip_y'"});
}

TEST(GaitEventsErrors, UnknownEventAndBadTime) {
  ScratchDir dir;
  const std::string kind = dir.write(
      "events_kind.csv", "event,t,method\nheel_strike,0.2,grf_20N\nmidswing,0.5,grf_20N\n");
  expect_mentions(data_error_of([&] { load_gait_events(kind); }),
                  {"events_kind.csv", "line 3", "'event'", "midswing"});
  const std::string time = dir.write(
      "events_time.csv", "event,t,method\nheel_strike,0.2,grf_20N\ntoe_off,soon,grf_20N\n");
  expect_mentions(data_error_of([&] { load_gait_events(time); }),
                  {"events_time.csv", "line 3", "'t'", "soon"});
}

TEST(GaitCsvErrors, TooFewSamplesForTheHarmonics) {
  ScratchDir dir;
  const std::string path = dir.write("short.csv", synthetic_csv(10, 0.1));  // 10 samples
  const GaitCycle c = extract_cycle(load_gait_csv(path), 0.0, 0.9);
  ASSERT_EQ(c.samples(), 10u);
  expect_mentions(data_error_of([&] { fit_cycle_column(c, "hip_y", 8); }),
                  {"short.csv", "'hip_y'", "8 harmonics", "at least 17", "got 10"});
  HipDriveOptions opt;
  opt.harmonics = 5;  // 11 unknowns for y and a2, 12 for x with its trend
  expect_mentions(data_error_of([&] { HipDrive drive(c, opt); }),
                  {"short.csv", "hip x", "at least 12", "got 10"});
  opt.harmonics = 4;  // 9 and 10 unknowns: enough
  EXPECT_NO_THROW(HipDrive(c, opt));
}

TEST(GaitCsvErrors, NonPeriodicCycle) {
  ScratchDir dir;
  // hip height drifts 2 cm over the cycle: more than the 1 cm default tolerance
  const std::string path = dir.write("drift.csv", synthetic_csv(61, 0.02, nullptr, 0.02));
  const GaitRecord r = load_gait_csv(path);
  expect_mentions(data_error_of([&] { extract_cycle(r, 0.0, 1.2); }),
                  {"drift.csv", "'hip_y'", "not periodic", "2 cm"});
  CycleOptions loose;
  loose.hip_y_closure_tolerance = 0.03;
  EXPECT_NO_THROW(extract_cycle(r, 0.0, 1.2, loose));
  // half a cycle: the thigh goes from 0.2 to -0.2 rad (-22.92 deg), far from closing
  expect_mentions(data_error_of([&] { extract_cycle(r, 0.0, 0.6, loose); }),
                  {"drift.csv", "'thigh_angle'", "-22.92 deg", "tolerance 3 deg"});
  // the knee is checked too: 0 -> 1 rad (57.3 deg) once the thigh is allowed
  loose.angle_closure_tolerance = 0.5;
  expect_mentions(data_error_of([&] { extract_cycle(r, 0.0, 0.6, loose); }),
                  {"drift.csv", "'knee_angle'", "57.3 deg"});
}

// ---------------------------------------------------------------------------------------------
// PeriodicSignal

namespace {
// s(t) = 0.3 + 0.2 cos(wt) - 0.1 sin(wt) + 0.02 sin(2wt) + 0.05 cos(3wt) - 0.01 sin(3wt)
struct TrigPoly {
  double T = 1.1881;
  double w() const { return 2 * kPi / T; }
  double s(double t) const {
    const double p = w() * t;
    return 0.3 + 0.2 * std::cos(p) - 0.1 * std::sin(p) + 0.02 * std::sin(2 * p) +
           0.05 * std::cos(3 * p) - 0.01 * std::sin(3 * p);
  }
  double ds(double t) const {
    const double p = w() * t, W = w();
    return W * (-0.2 * std::sin(p) - 0.1 * std::cos(p) + 0.04 * std::cos(2 * p) -
                0.15 * std::sin(3 * p) - 0.03 * std::cos(3 * p));
  }
  double dds(double t) const {
    const double p = w() * t, W = w();
    return W * W * (-0.2 * std::cos(p) + 0.1 * std::sin(p) - 0.08 * std::sin(2 * p) -
                    0.45 * std::cos(3 * p) + 0.09 * std::sin(3 * p));
  }
};
}  // namespace

TEST(PeriodicSignal, ReproducesTrigPolynomialWithDerivatives) {
  const TrigPoly f;
  std::vector<double> t, v;
  for (int i = 0; i < 40; ++i) {  // unevenly spread over one period
    const double ti = f.T * (i + 0.3 * std::sin(i)) / 40.0;
    t.push_back(ti);
    v.push_back(f.s(ti));
  }
  const PeriodicSignal p = PeriodicSignal::fit(t, v, f.T, 5, false, "trig");
  ASSERT_EQ(p.harmonics(), 5);
  EXPECT_NEAR(p.constant(), 0.3, 1e-12);
  EXPECT_NEAR(p.cos_coeffs()[0], 0.2, 1e-12);
  EXPECT_NEAR(p.sin_coeffs()[0], -0.1, 1e-12);
  EXPECT_NEAR(p.sin_coeffs()[1], 0.02, 1e-12);
  EXPECT_NEAR(p.cos_coeffs()[2], 0.05, 1e-12);
  EXPECT_NEAR(p.cos_coeffs()[4], 0.0, 1e-12);  // the unused 5th harmonic stays zero
  EXPECT_DOUBLE_EQ(p.trend(), 0.0);
  // periodic extension: times far outside the fitted period, negative included
  for (double tt : {-3.7, -0.2, 0.0, 0.41, 1.1881, 2.9, 57.3}) {
    double val, rate, acc;
    p.evaluate(tt, val, rate, acc);
    EXPECT_NEAR(val, f.s(tt), 1e-12) << tt;
    EXPECT_NEAR(rate, f.ds(tt), 1e-11) << tt;   // |ds| ~ 1, relative 1e-12
    EXPECT_NEAR(acc, f.dds(tt), 1e-10) << tt;   // |dds| ~ 10
    EXPECT_DOUBLE_EQ(p.value(tt), val);
    EXPECT_DOUBLE_EQ(p.rate(tt), rate);
    EXPECT_DOUBLE_EQ(p.acceleration(tt), acc);
  }
}

TEST(PeriodicSignal, FromCoefficientsMatchesFormula) {
  const TrigPoly f;
  const PeriodicSignal p(f.T, 0.3, {0.2, 0.0, 0.05}, {-0.1, 0.02, -0.01});
  for (double tt : {0.0, 0.33, 1.0, 10.0}) {
    EXPECT_NEAR(p.value(tt), f.s(tt), 1e-13);
    EXPECT_NEAR(p.rate(tt), f.ds(tt), 1e-12);
    EXPECT_NEAR(p.acceleration(tt), f.dds(tt), 1e-11);
  }
  EXPECT_THROW(PeriodicSignal(0.0, 0, {}, {}), DataError);
  EXPECT_THROW(PeriodicSignal(1.0, 0, {1.0}, {}), DataError);
}

TEST(PeriodicSignal, TrendAbsorbsForwardProgression) {
  const TrigPoly f;
  const double x0 = 2.04, v = 0.9735;
  std::vector<double> t, x;
  for (int i = 0; i < 119; ++i) {
    const double ti = 0.0064 + 0.01 * i;  // like the cycle: not aligned with the heel strike
    t.push_back(ti);
    x.push_back(x0 + v * ti + 0.1 * f.s(ti));
  }
  const PeriodicSignal p = PeriodicSignal::fit(t, x, f.T, 4, true, "x");
  EXPECT_NEAR(p.trend(), v, 1e-12);
  EXPECT_NEAR(p.constant(), x0 + 0.03, 1e-12);
  for (double tt : {0.0, 0.5, 3.3}) {
    EXPECT_NEAR(p.value(tt), x0 + v * tt + 0.1 * f.s(tt), 1e-12);
    EXPECT_NEAR(p.rate(tt), v + 0.1 * f.ds(tt), 1e-11);
    EXPECT_NEAR(p.acceleration(tt), 0.1 * f.dds(tt), 1e-10);
    // one period later the hip is v T further forward and otherwise the same
    EXPECT_NEAR(p.value(tt + f.T) - p.value(tt), v * f.T, 1e-12);
  }
  EXPECT_NEAR(p.mean_over_period(), x0 + 0.03 + 0.5 * v * f.T, 1e-12);
}

TEST(PeriodicSignal, RefusesTooFewOrDegenerateSamples) {
  std::vector<double> t(12), v(12, 1.0);
  for (int i = 0; i < 12; ++i) t[i] = 0.1 * i;
  expect_mentions(data_error_of([&] { PeriodicSignal::fit(t, v, 1.2, 6, false, "knee"); }),
                  {"knee", "6 harmonics", "at least 13", "got 12"});
  expect_mentions(data_error_of([&] { PeriodicSignal::fit(t, v, 1.2, 6, true, "x"); }),
                  {"x", "and a trend", "at least 14"});
  EXPECT_NO_THROW(PeriodicSignal::fit(t, v, 1.2, 5, false, "knee"));
  // 30 samples but only at two phases (0 and T/2): they cannot determine 3 harmonics
  std::vector<double> t2, v2;
  for (int i = 0; i < 30; ++i) {
    t2.push_back(0.6 * (i % 2) + 1.2 * (i / 2));
    v2.push_back(i % 2);
  }
  expect_mentions(data_error_of([&] { PeriodicSignal::fit(t2, v2, 1.2, 3, false, "y"); }),
                  {"y", "rank"});
  EXPECT_THROW(PeriodicSignal::fit(t, std::vector<double>(11, 0.0), 1.2, 2, false, "n"), DataError);
}

TEST(PeriodicSignal, ScaleAboutMeanScalesPeakToPeakAndKeepsMean) {
  const TrigPoly f;
  PeriodicSignal p(f.T, 0.3, {0.2, 0.0, 0.05}, {-0.1, 0.02, -0.01});
  const int n = 20000;
  auto stats = [&](const PeriodicSignal& s, double& lo, double& hi, double& mean) {
    lo = INFINITY, hi = -INFINITY, mean = 0;
    for (int i = 0; i < n; ++i) {
      const double v = s.value(f.T * i / n);
      lo = std::min(lo, v), hi = std::max(hi, v), mean += v / n;
    }
  };
  double lo0, hi0, mean0, lo1, hi1, mean1;
  stats(p, lo0, hi0, mean0);
  p.scale_about_mean(1.06);
  stats(p, lo1, hi1, mean1);
  // the sampled extremes fall at the same phases, so the ratio is exact to rounding
  EXPECT_NEAR((hi1 - lo1) / (hi0 - lo0), 1.06, 1e-12);
  EXPECT_NEAR(mean1, mean0, 1e-13);
  EXPECT_NEAR(mean0, 0.3, 1e-13);
  EXPECT_NEAR(p.value(0.4) - 0.3, 1.06 * (f.s(0.4) - 0.3), 1e-14);
  EXPECT_NEAR(p.rate(0.4), 1.06 * f.ds(0.4), 1e-12);
  // with a trend: the trend and the mean over a period are kept
  PeriodicSignal x(f.T, 2.0, {0.01}, {0.02}, 0.97);
  x.scale_about_mean(0.5);
  EXPECT_DOUBLE_EQ(x.trend(), 0.97);
  EXPECT_DOUBLE_EQ(x.constant(), 2.0);
  EXPECT_DOUBLE_EQ(x.cos_coeffs()[0], 0.005);
  EXPECT_THROW(p.scale_about_mean(-1.0), ParameterError);
  EXPECT_THROW(p.scale_about_mean(NAN), ParameterError);
}

// ---------------------------------------------------------------------------------------------
// HipDrive on the measured cycle 2

TEST(HipDrive, FitsMeasuredCycle) {
  const GaitCycle c = bundled_cycle2();
  const HipDrive drive(c);  // 8 harmonics
  EXPECT_NEAR(drive.period(), c.period(), 1e-15);
  EXPECT_LT(rms_error(drive.y, c.t, c.column("hip_y")), 0.002);
  EXPECT_LT(rms_error(drive.thigh, c.t, c.column("thigh_angle")), 1.0 * kDeg);
  EXPECT_LT(rms_error(fit_cycle_column(c, "knee_angle", 8), c.t, c.column("knee_angle")),
            1.0 * kDeg);
  EXPECT_LT(rms_error(drive.x, c.t, c.hip_x_ground), 0.002);
  // mean forward speed: belt 0.970 m/s plus the subject's drift forward on the belt
  // (hip_x closes +0.48 cm over 1.188 s, README)
  EXPECT_NEAR(drive.walking_speed(), 0.970 + 0.0048 / 1.188, 0.003);
  // vertical hip excursion about 3.8 cm peak to peak (README sanity numbers)
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < 1000; ++i) {
    const double y = drive.y.value(drive.period() * i / 1000.0);
    lo = std::min(lo, y), hi = std::max(hi, y);
  }
  EXPECT_NEAR(hi - lo, 0.0379, 0.003);
}

TEST(HipDrive, EvaluateIsConsistentAndPeriodic) {
  const GaitCycle c = bundled_cycle2();
  const HipDrive drive(c);
  const double T = drive.period(), h = 1e-5;
  for (double t : {0.0, 0.3, 0.77, 1.1, 5.0}) {
    double p[3], v[3], a[3], pp[3], vp[3], ap[3], pm[3], vm[3], am[3], pT[3], vT[3], aT[3];
    drive.evaluate(t, p, v, a);
    drive.evaluate(t + h, pp, vp, ap);
    drive.evaluate(t - h, pm, vm, am);
    drive.evaluate(t + T, pT, vT, aT);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(v[k], (pp[k] - pm[k]) / (2 * h), 1e-6) << k << " at " << t;
      EXPECT_NEAR(a[k], (vp[k] - vm[k]) / (2 * h), 1e-4) << k << " at " << t;
      EXPECT_NEAR(vT[k], v[k], 1e-9);
      EXPECT_NEAR(aT[k], a[k], 1e-8);
    }
    EXPECT_NEAR(pT[0] - p[0], drive.walking_speed() * T, 1e-9);  // x advances one stride
    EXPECT_NEAR(pT[1], p[1], 1e-12);
    EXPECT_NEAR(pT[2], p[2], 1e-12);
  }
  // t = 0 is the heel strike: the fit there is close to the measured value at 1.4036 s
  double p0[3], v0[3], a0[3];
  drive.evaluate(0.0, p0, v0, a0);
  EXPECT_NEAR(p0[1], c.column("hip_y").front(), 0.003);
  EXPECT_NEAR(p0[2], c.column("thigh_angle").front(), 1.5 * kDeg);
}

TEST(HipDrive, OptionsScaleAndOffset) {
  const GaitCycle c = bundled_cycle2();
  const HipDrive base(c);
  HipDriveOptions opt;
  opt.drive.hip_y_scale = 1.06;
  opt.drive.thigh_scale = 0.9;
  opt.drive.hip_y_offset = 0.075;
  const HipDrive mod(c, opt);
  EXPECT_NEAR(mod.y.mean_over_period(), base.y.mean_over_period() - 0.075, 1e-12);
  for (double t : {0.1, 0.5, 0.9}) {
    EXPECT_NEAR(mod.y.value(t) - mod.y.mean_over_period(),
                1.06 * (base.y.value(t) - base.y.mean_over_period()), 1e-12);
    EXPECT_NEAR(mod.thigh.value(t) - mod.thigh.mean_over_period(),
                0.9 * (base.thigh.value(t) - base.thigh.mean_over_period()), 1e-12);
    EXPECT_DOUBLE_EQ(mod.x.value(t), base.x.value(t));
  }
  opt.harmonics = 0;
  EXPECT_THROW(HipDrive(c, opt), ParameterError);
}

// ---------------------------------------------------------------------------------------------
// Figures

namespace {
bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  const unsigned char expected[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return in.gcount() == 8 && std::equal(sig, sig + 8, reinterpret_cast<const char*>(expected));
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// Plot scratch directories of this process still present in the temp directory.
int leftover_plot_dirs() {
  const std::string prefix = "gait_plot." + std::to_string(::getpid()) + ".";
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}
}  // namespace

TEST(Plot, WritesPngAtomically) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  ScratchDir dir;
  const GaitCycle c = bundled_cycle2();
  Figure fig;
  fig.title = "knee_angle, cycle 2";
  fig.xlabel = "time since heel strike [s]";
  fig.ylabel = "angle [deg]";
  Series knee{"measured knee", c.t, {}, "points"};
  for (double k : c.column("knee_angle")) knee.y.push_back(k / kDeg);
  fig.series.push_back(knee);
  const std::string png = (dir.path() / "sub" / "knee.png").string();  // parent created
  write_png(fig, png);
  ASSERT_TRUE(fs::exists(png));
  EXPECT_TRUE(is_png(png));
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_EQ(entries(dir.path() / "sub"), std::vector<std::string>{"knee.png"});
  EXPECT_EQ(leftover_plot_dirs(), 0);

  // overwriting, multi-panel with a stick figure (NaN breaks), heat map
  Figure sticks;
  sticks.title = "stick figure";
  sticks.equal_aspect = true;
  sticks.series.push_back(
      {"legs", {0, 0.1, NAN, 0.5, 0.6, NAN, 1.0, 1.1}, {0.9, 0.0, NAN, 0.9, 0.0, NAN, 0.9, 0.1},
       "linespoints"});
  write_png(std::vector<Figure>{fig, sticks}, png);
  EXPECT_TRUE(is_png(png));
  const std::string map = (dir.path() / "sub" / "map.png").string();
  write_heatmap_png("period map", "k [N/m]", "hip_y scale", {14000, 15200, 20400}, {1.0, 1.06},
                    {{2, 3, 1}, {1, NAN, 1}}, "period", map);
  EXPECT_TRUE(is_png(map));
  auto names = entries(dir.path() / "sub");
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"knee.png", "map.png"}));
  EXPECT_EQ(leftover_plot_dirs(), 0);
}

TEST(Plot, RejectsMalformedFiguresWithoutWriting) {
  ScratchDir dir;
  const std::string png = (dir.path() / "bad.png").string();
  Figure fig;
  fig.title = "bad";
  EXPECT_THROW(write_png(fig, png), std::invalid_argument);  // no series
  fig.series.push_back({"a", {1, 2}, {1}, "lines"});
  EXPECT_THROW(write_png(fig, png), std::invalid_argument);  // ragged
  fig.series[0] = {"a", {1, 2}, {1, 2}, "bars"};
  EXPECT_THROW(write_png(fig, png), std::invalid_argument);  // unknown style
  fig.series[0] = {"a", {NAN}, {1}, "lines"};
  EXPECT_THROW(write_png(fig, png), std::invalid_argument);  // nothing to draw
  EXPECT_THROW(write_heatmap_png("m", "x", "y", {1, 1}, {1}, {{1, 2}}, "c", png),
               std::invalid_argument);  // x not increasing
  EXPECT_THROW(write_heatmap_png("m", "x", "y", {1, 2}, {1}, {{1}}, "c", png),
               std::invalid_argument);  // row size
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(Plot, MissingGnuplotIsAClearError) {
  ScratchDir dir;
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", dir.path().c_str(), 1);  // a directory without gnuplot
  Figure fig;
  fig.series.push_back({"a", {1, 2}, {1, 2}, "lines"});
  std::string message;
  try {
    write_png(fig, (dir.path() / "x.png").string());
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  const bool available = gnuplot_available();
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(available);
  EXPECT_EQ(message, "gnuplot not found: install gnuplot-nox");
  EXPECT_FALSE(fs::exists(dir.path() / "x.png"));
}
