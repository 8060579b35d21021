// Parameter sweeps of the driven prosthesis (runtime/prosthesis/period_sweep.hpp): the results file
// is byte-identical across thread counts, an interrupted sweep resumes to the same file without
// recomputing finished points, a failed simulation is a recorded point, and the grid/parameter
// bookkeeping (c follows k, 2-D index order, drive experiments cached) is right.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "tests/temp_dir.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/prosthesis/period_sweep.hpp"

namespace fs = std::filesystem;

namespace {

// A fresh folder per test (tests/temp_dir.hpp), named after this suite.
struct TempDir : gait_test::TempDir {
  TempDir() : gait_test::TempDir("gait_period_sweep") {}
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A small sweep: 4 values of k, 8 cycles, transient 4.
gait::PeriodSweepSettings small_settings() {
  gait::PeriodSweepSettings s;
  s.axis = {gait::SweepParameter::k, 20400, 14000, 4};
  s.cycles = 8;
  s.transient = 4;
  s.output_per_cycle = 50;
  return s;
}

// One sweep object shared by the tests (its experiment takes a moment to build).
const gait::PeriodSweep& small_sweep() {
  static const gait::PeriodSweep sweep({}, small_settings());
  return sweep;
}

// The uninterrupted reference file, computed once on 1 thread.
const std::string& reference_file() {
  static const std::string content = [] {
    const fs::path dir = fs::temp_directory_path() / ("gait_period_sweep_ref_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    gait::SweepRunOptions o;
    o.run.threads = 1;
    o.run.stop = [] { return false; };
    const gait::SweepRunResult r = small_sweep().run((dir / "sweep.csv").string(), o);
    EXPECT_EQ(r.outcome.status, gait::Outcome::completed);
    EXPECT_EQ(r.outcome.computed, 4u);
    std::string c = slurp((dir / "sweep.csv").string());
    fs::remove_all(dir);
    return c;
  }();
  return content;
}

TEST(PeriodSweep, ResultsAreByteIdenticalAcrossThreadCounts) {
  TempDir tmp;
  gait::SweepRunOptions o;
  o.run.threads = 2;
  o.run.stop = [] { return false; };
  const gait::SweepRunResult r = small_sweep().run(tmp.file("sweep.csv"), o);
  EXPECT_EQ(r.outcome.status, gait::Outcome::completed);
  EXPECT_EQ(r.outcome.computed, 4u);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_EQ(slurp(tmp.file("sweep.csv")), reference_file());
  // The columns, then one line per point; the fingerprint (every setting, the resolved solver
  // options) in sweep.meta.json.
  const std::string& ref = reference_file();
  EXPECT_EQ(ref.rfind("index,", 0), 0u) << ref.substr(0, 200);
  EXPECT_EQ(std::count(ref.begin(), ref.end(), '\n'), 1 + 4);
  const std::string fingerprint = gait::read_csv_metadata(tmp.file("sweep.csv")).value()["fingerprint"];
  EXPECT_EQ(fingerprint.rfind("period_sweep v2; sweep k from 20400 to 14000", 0), 0u) << fingerprint.substr(0, 200);
  EXPECT_NE(fingerprint.find("; solver: rtol 9.9999999999999995e-08"), std::string::npos);
  for (int i = 0; i < 4; ++i) {
    const gait::SweepPoint& p = r.points[i];
    EXPECT_EQ(p.index, i);
    EXPECT_EQ(p.outcome, gait::Outcome::completed);
    EXPECT_TRUE(p.bounded);
    EXPECT_DOUBLE_EQ(p.parameters.k, 20400 - i * (6400 / 3.0));
    EXPECT_DOUBLE_EQ(p.parameters.c, 0.05 * p.parameters.k);  // damping follows k
    ASSERT_EQ(p.section.size(), 5u);                          // cycles 4..8
    EXPECT_EQ(p.cycle.front(), 4);
    for (const auto& s : p.section)
      for (double v : s) EXPECT_TRUE(std::isfinite(v));
    // The driven prosthesis settles quickly at these k (period 1 within the tolerance).
    EXPECT_EQ(p.period, 1) << "k = " << p.parameters.k << ", spread " << p.spread;
    EXPECT_LE(p.spread, small_settings().period.tolerance);
  }
}

TEST(PeriodSweep, InterruptedSweepResumesToTheSameFileWithoutRecomputing) {
  TempDir tmp;
  const std::string path = tmp.file("sweep.csv");
  gait::clear_interrupt();
  std::vector<long> first;
  {
    gait::SweepRunOptions o;
    o.run.threads = 1;  // exactly 2 points are in the file when the stop is seen
    o.on_point = [&](const gait::SweepPoint& p) {
      first.push_back(p.index);
      if (first.size() == 2) gait::request_interrupt();
    };
    const gait::SweepRunResult r = small_sweep().run(path, o);
    EXPECT_EQ(r.outcome.status, gait::Outcome::interrupted);
    EXPECT_EQ(r.outcome.computed, 2u);
    EXPECT_EQ(r.points.size(), 2u);
  }
  EXPECT_TRUE(gait::interrupted());
  EXPECT_EQ(first, (std::vector<long>{0, 1}));
  // The partial file: the column line and complete lines only, a prefix of the reference.
  const std::string partial = slurp(path);
  EXPECT_EQ(std::count(partial.begin(), partial.end(), '\n'), 1 + 2);
  EXPECT_EQ(reference_file().rfind(partial, 0), 0u);

  gait::clear_interrupt();
  std::vector<long> second;
  gait::SweepRunOptions o;
  o.run.threads = 2;
  o.on_point = [&](const gait::SweepPoint& p) { second.push_back(p.index); };
  const gait::SweepRunResult r = small_sweep().run(path, o);
  EXPECT_EQ(r.outcome.status, gait::Outcome::completed);
  EXPECT_EQ(r.outcome.skipped, 2u);
  EXPECT_EQ(r.outcome.computed, 2u);
  std::sort(second.begin(), second.end());
  EXPECT_EQ(second, (std::vector<long>{2, 3}));  // the finished points were not evaluated again
  EXPECT_EQ(r.points.size(), 4u);
  EXPECT_EQ(slurp(path), reference_file());

  // A third run has nothing to do.
  second.clear();
  const gait::SweepRunResult again = small_sweep().run(path, o);
  EXPECT_EQ(again.outcome.computed, 0u);
  EXPECT_EQ(again.outcome.skipped, 4u);
  EXPECT_TRUE(second.empty());
  EXPECT_EQ(slurp(path), reference_file());
}

TEST(PeriodSweep, OtherSettingsRefuseTheFileUnlessOverwriting) {
  TempDir tmp;
  const std::string path = tmp.file("sweep.csv");
  {
    std::ofstream(path) << reference_file();
  }
  gait::PeriodSweepSettings other = small_settings();
  other.period.tolerance = 0.05;  // any setting is part of the fingerprint
  const gait::PeriodSweep sweep({}, other);
  EXPECT_NE(sweep.fingerprint(), small_sweep().fingerprint());
  gait::SweepRunOptions o;
  o.run.stop = [] { return true; };  // nothing needs to run for this check
  EXPECT_THROW(sweep.run(path, o), gait::ResultsFileError);
  EXPECT_EQ(slurp(path), reference_file());
  o.overwrite = true;
  const gait::SweepRunResult r = sweep.run(path, o);
  EXPECT_EQ(r.outcome.status, gait::Outcome::interrupted);
  EXPECT_EQ(r.points.size(), 0u);
}

TEST(PeriodSweep, FieldsRoundTrip) {
  const gait::SweepPoint p = small_sweep().evaluate(3);
  const std::vector<std::string> f = small_sweep().fields(p);
  ASSERT_EQ(f.size(), small_sweep().columns().size());
  const gait::SweepPoint q = small_sweep().parse(3, f);
  EXPECT_EQ(small_sweep().fields(q), f);
  EXPECT_EQ(q.period, p.period);
  EXPECT_EQ(q.parameters.k, p.parameters.k);
  EXPECT_NEAR(q.section[2][0], p.section[2][0], 1e-8 * std::abs(p.section[2][0]));
}

TEST(PeriodSweep, AFailedSimulationIsARecordedPoint) {
  // A solver allowed 1 step per output interval fails at once.
  TempDir tmp;
  const fs::path params = tmp.path() / "params";
  fs::create_directories(params);
  for (const auto& e : fs::directory_iterator(std::string(GAIT_SOURCE_DIR) + "/params")) fs::copy(e.path(), params / e.path().filename());
  std::string solver = slurp((params / "solver.yaml").string());
  solver = std::regex_replace(solver, std::regex("max_steps: *\\{value: *[0-9]+"), "max_steps: {value: 1");
  std::ofstream((params / "solver.yaml").string()) << solver;
  gait::ProsthesisExperimentOptions eo;
  eo.params_dir = params.string();
  gait::PeriodSweepSettings s = small_settings();
  s.axis.points = 2;
  const gait::PeriodSweep sweep(eo, s);
  EXPECT_NE(sweep.fingerprint(), small_sweep().fingerprint());  // the input files are part of it
  gait::SweepRunOptions o;
  o.run.threads = 2;
  o.run.stop = [] { return false; };
  const gait::SweepRunResult r = sweep.run(tmp.file("sweep.csv"), o);
  EXPECT_EQ(r.outcome.status, gait::Outcome::completed);
  ASSERT_EQ(r.points.size(), 2u);
  for (const gait::SweepPoint& p : r.points) {
    EXPECT_EQ(p.outcome, gait::Outcome::solver_failure);
    EXPECT_FALSE(p.message.empty());
    EXPECT_EQ(p.message.find(','), std::string::npos);
    EXPECT_FALSE(p.bounded);
    EXPECT_EQ(p.period, 0);
    EXPECT_TRUE(std::isinf(p.spread));
    EXPECT_TRUE(std::isnan(p.section.back()[0]));  // not reached
  }
  const std::vector<gait::PeriodRange> ranges = gait::period_ranges(r.points);
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0].period, -1);
  EXPECT_EQ(ranges[0].points, 2);
}

TEST(PeriodSweep, GridParametersAndValidation) {
  EXPECT_EQ(gait::parse_sweep_parameter("c/k"), gait::SweepParameter::c_over_k);
  EXPECT_EQ(gait::parse_sweep_parameter("hip_y_scale"), gait::SweepParameter::hip_y_scale);
  EXPECT_THROW(gait::parse_sweep_parameter("stiffness"), gait::ParameterError);

  const gait::SweepAxis a{gait::SweepParameter::k, 20400, 8000, 32};
  EXPECT_EQ(a.value(0), 20400);
  EXPECT_EQ(a.value(31), 8000);
  EXPECT_DOUBLE_EQ(a.value(1), 20000);

  gait::PeriodSweepSettings s = small_settings();
  s.axis = {gait::SweepParameter::k, 20000, 10000, 3};
  s.axis2 = gait::SweepAxis{gait::SweepParameter::c_over_k, 0.02, 0.06, 2};
  const gait::PeriodSweep grid({}, s);
  EXPECT_EQ(grid.size(), 6);
  int i1, i2;
  double v1, v2;
  grid.grid(4, i1, i2, v1, v2);
  EXPECT_EQ(i1, 1);
  EXPECT_EQ(i2, 1);
  EXPECT_EQ(v1, 15000);
  EXPECT_EQ(v2, 0.06);
  const gait::PointParameters p = grid.parameters(4);
  EXPECT_EQ(p.k, 15000);
  EXPECT_DOUBLE_EQ(p.c, 0.06 * 15000);
  // Overrides for time series: k alone keeps the ratio, c fixes the damping.
  EXPECT_DOUBLE_EQ(grid.parameters({{gait::SweepParameter::k, 14000}}).c, 0.05 * 14000);
  EXPECT_EQ(grid.parameters({{gait::SweepParameter::k, 14000}, {gait::SweepParameter::c, 300}}).c, 300);

  gait::PeriodSweepSettings bad = small_settings();
  bad.axis2 = gait::SweepAxis{gait::SweepParameter::k, 1, 2, 2};
  EXPECT_THROW(bad.validate(), gait::ParameterError);  // same parameter twice
  bad = small_settings();
  bad.transient = 8;
  EXPECT_THROW(bad.validate(), gait::ParameterError);
  bad = small_settings();
  bad.axis.to = -5;
  EXPECT_THROW(bad.validate(), gait::ParameterError);
  bad = small_settings();
  bad.axis = {gait::SweepParameter::c, 100, 500, 3};
  bad.axis2 = gait::SweepAxis{gait::SweepParameter::c_over_k, 0.02, 0.06, 2};
  EXPECT_THROW(bad.validate(), gait::ParameterError);
}

TEST(PeriodSweep, DriveExperimentsAreCachedPerValue) {
  gait::PeriodSweepSettings s = small_settings();
  s.axis = {gait::SweepParameter::hip_y_scale, 1.0, 1.06, 2};
  const gait::PeriodSweep sweep({}, s);
  const auto e0 = sweep.experiment(sweep.parameters(0));
  const auto e1 = sweep.experiment(sweep.parameters(1));
  EXPECT_EQ(e0.get(), &sweep.base_experiment());
  EXPECT_NE(e1.get(), e0.get());
  EXPECT_EQ(sweep.experiment(sweep.parameters(1)).get(), e1.get());
  EXPECT_EQ(e1->options().drive.hip_y_scale, 1.06);
  // The offset follows the scaled drive (step b) unless it is fixed.
  EXPECT_NE(e1->hip_y_offset(), e0->hip_y_offset());
  gait::ProsthesisExperimentOptions fixed;
  fixed.drive.hip_y_offset = e0->hip_y_offset();
  const gait::PeriodSweep sweep_fixed(fixed, s);
  EXPECT_EQ(sweep_fixed.experiment(sweep_fixed.parameters(1))->hip_y_offset(), e0->hip_y_offset());
}

}  // namespace
