// The knee fit: recovery of known parameters (k, c and a cylinder mount) from noisy synthetic
// knee angles with profile intervals covering them, a parameter ending on its bound, several
// cycles and a held-out one, an interval end at a jump, a local minimum told by its profile,
// records without a belt speed, and the refusal of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "runtime/support/interrupt.hpp"
#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/support/resumable_results.hpp"
#include "tests/params_copy.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

namespace {

std::vector<double> with_noise(std::vector<double> curve, double sigma_deg, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_deg * M_PI / 180);
  for (double& v : curve) v += noise(rng);
  return curve;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// `text` with the line that starts with `prefix` replaced by `line` (or removed when empty).
std::string replace_line(const std::string& text, const std::string& prefix, const std::string& line) {
  std::istringstream in(text);
  std::string out, l;
  bool found = false;
  while (std::getline(in, l)) {
    if (l.rfind(prefix, 0) == 0) {
      found = true;
      if (!line.empty()) out += line + "\n";
    } else {
      out += l + "\n";
    }
  }
  if (!found) throw std::runtime_error("no line starting with '" + prefix + "'");
  return out;
}

}  // namespace

// Three free parameters, one of them a position in the mechanism: the fit finds the truth from
// half the paper's k and c with the mount at its default, and each 95 % profile interval holds
// the true value (white noise: the intervals' assumptions hold here).
TEST(KneeFit, RecoversStiffnessDampingAndTheLowerMountWithIntervalsHoldingThem) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.free = {"k", "c", "cylinder_lower_offset"};
  options.cycles = 3;
  options.grid_points = 3;
  options.run.progress = false;
  const std::vector<double> truth = {15500, 1380, 0.017};
  const ProsthesisRun run = experiment.simulate(
      {{"hydraulic_stiffness", truth[0]}, {"hydraulic_damping", truth[1]}, {"cylinder_lower_offset", truth[2]}},
      options.cycles, 200);
  ASSERT_TRUE(run.ok()) << run.sim.message;
  const KneeFitResult fit = fit_knee(experiment, options, with_noise(run.knee_model, 0.5, 11));
  ASSERT_TRUE(fit.converged) << fit.report;
  ASSERT_EQ(fit.parameters.size(), 3u);
  // Each estimate within 3 of its own standard errors of the truth (the calibration test,
  // test_knee_fit_calibration, checks that the standard error is the estimates' spread).
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(fit.parameters[i].value - truth[i]), 3 * fit.parameters[i].std_error)
        << fit.parameters[i].name << " = " << fit.parameters[i].value << " +- " << fit.parameters[i].std_error;
  EXPECT_NEAR(fit.rms_deg, 0.5, 0.1);  // the residual is the noise
  for (int i = 0; i < 3; ++i) {
    const FittedParameter& p = fit.parameters[i];
    EXPECT_TRUE(p.identified) << p.name << ": " << p.verdict;
    EXPECT_FALSE(p.at_bound) << p.name;
    EXPECT_GT(p.std_error, 0) << p.name;
    EXPECT_LE(p.interval_lower, truth[i]) << p.name;
    EXPECT_GE(p.interval_upper, truth[i]) << p.name;
    EXPECT_LT(p.interval_lower, p.value) << p.name;
    EXPECT_GT(p.interval_upper, p.value) << p.name;
    EXPECT_DOUBLE_EQ(fit.correlation[i][i], 1.0);
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(fit.correlation[i][j], fit.correlation[j][i]);
  }
  EXPECT_TRUE(fit.lower_minimum.empty());
  for (const FittedParameter& p : fit.parameters) EXPECT_FALSE(p.lower_end_is_jump || p.upper_end_is_jump) << p.verdict;
}

// A fit that ends on its bound says so: no standard error, an open interval on that side, and a
// verdict naming the bound. The data come from c = 1020 N s/m; c's fit_range is [1500, 20000].
TEST(KneeFit, ADampingEndingOnItsBoundIsNotIdentifiedAndSaysWhy) {
  const gait_test::TempDir folder("params_narrow_c");
  gait_test::copy_params(default_params_dir(), folder);
  const std::string file = folder.file("prosthesis.yaml");
  write_text(file, replace_line(read_text(file), "hydraulic_damping:",
                                "hydraulic_damping: {value: 2000, unit: N s/m, fit_range: [1500, 2.0e4]}"));
  ProsthesisExperimentOptions narrow;
  narrow.params_dir = folder.str();
  const ProsthesisExperiment experiment(narrow);
  const ProsthesisExperiment bundled(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.free = {"c"};
  options.start = {{"c", 3000}};
  options.cycles = 3;
  options.grid_points = 3;
  options.run.progress = false;
  const ProsthesisRun truth = bundled.simulate(20400, 1020, options.cycles, 200);
  ASSERT_TRUE(truth.ok()) << truth.sim.message;
  const KneeFitResult fit = fit_knee(experiment, options, truth.knee_model);
  ASSERT_EQ(fit.parameters.size(), 1u);
  const FittedParameter& c = fit.parameters[0];
  EXPECT_EQ(c.name, "hydraulic_damping");
  EXPECT_TRUE(c.at_bound);
  EXPECT_DOUBLE_EQ(c.value, 1500);
  EXPECT_FALSE(std::isfinite(c.std_error));
  EXPECT_FALSE(std::isfinite(c.interval_lower));  // open: the bound is on that side
  EXPECT_FALSE(c.identified);
  EXPECT_NE(c.verdict.find("lower bound"), std::string::npos) << c.verdict;
  EXPECT_NE(c.verdict.find("prosthesis.yaml"), std::string::npos) << c.verdict;
  EXPECT_EQ(fit.k, 20400);  // not free: the file's value
}

// With the rest length at 166 mm the bundled record's k, c fit sits at the edge of a cliff of the
// cost (below it in c the knee response jumps to another branch, about 20 deg RMS;
// docs/prosthesis.md, fit_landscape.png): c's profile, with k fixed at that fit's value, ends at
// that jump, and says so.
TEST(KneeFit, AnIntervalEndAtAJumpOfTheResponseIsMarked) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();  // the profile's code runs under the sanitizers in the recovery test
  const gait_test::TempDir folder("params_l0_166");
  gait_test::copy_params(default_params_dir(), folder, {{"prosthesis.yaml", {{"hydraulic_rest_length", "0.166"}}}});
  ProsthesisExperimentOptions eo;
  eo.params_dir = folder.str();
  KneeFitOptions both;  // k and c from the default start, no profiles: where the cliff is
  both.profiles = false;
  both.run.progress = false;
  const KneeFitResult nested = fit_knee(ProsthesisExperiment(eo), both);
  ASSERT_TRUE(nested.converged) << nested.report;

  const gait_test::TempDir at_k("params_l0_166_k");
  char k[32];
  std::snprintf(k, sizeof k, "%.17g", nested.k);
  gait_test::copy_params(folder.str(), at_k, {{"prosthesis.yaml", {{"hydraulic_stiffness", k}}}});
  eo.params_dir = at_k.str();
  KneeFitOptions options;  // c alone
  options.free = {"c"};
  options.start = {{"c", 240}};
  options.grid_points = 0;
  options.run.progress = false;
  const KneeFitResult fit = fit_knee(ProsthesisExperiment(eo), options);
  const FittedParameter& c = fit.parameters.at(0);
  EXPECT_TRUE(c.identified) << c.verdict;
  EXPECT_TRUE(c.lower_end_is_jump) << c.verdict;
  EXPECT_FALSE(c.upper_end_is_jump) << c.verdict;
  EXPECT_NE(c.verdict.find("jump"), std::string::npos) << c.verdict;
  // The cliff is much nearer than the curvature puts a 95 % end (1.96 standard errors).
  EXPECT_LT(c.value - c.interval_lower, 0.5 * c.std_error) << c.verdict;
}

// A fit that stops in a local minimum is told by its profiles: the single-axis knee on the
// bundled record, from its default start (half the file's k and c), stops at about 9.2 deg RMS,
// and a profile refit reaches a valley below it (docs/prosthesis.md). The fit then reports the
// lower point, calls no parameter identified, and a fit restarted there goes at least as low as
// the cost the profile reported: the lower minimum is real, not an artefact of the profile.
TEST(KneeFit, ALocalMinimumIsReportedWithTheLowerPointItsProfileFound) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();  // as the jump test
  ProsthesisExperimentOptions eo;
  eo.model = "prosthesis_single_axis";
  const ProsthesisExperiment experiment(eo);
  KneeFitOptions options;
  options.run.progress = false;
  set_knee_start(experiment, std::nullopt, std::nullopt, options);
  const KneeFitResult fit = fit_knee(experiment, options);
  ASSERT_EQ(fit.lower_minimum.size(), 2u) << fit.report;
  EXPECT_LT(fit.lower_minimum_rms_deg, fit.rms_deg - 1.0) << fit.report;
  for (const FittedParameter& p : fit.parameters) {
    EXPECT_FALSE(p.identified) << p.name << ": " << p.verdict;
    EXPECT_NE(p.verdict.find("local minimum"), std::string::npos) << p.verdict;
  }

  KneeFitOptions restart = options;
  restart.start = {{"k", fit.lower_minimum[0]}, {"c", fit.lower_minimum[1]}};
  restart.grid_points = 0;
  restart.profiles = false;
  const KneeFitResult there = fit_knee(experiment, restart);
  EXPECT_LE(there.rms_deg, fit.lower_minimum_rms_deg + 1e-9) << there.report;
  EXPECT_LT(there.rms_deg, fit.rms_deg - 1.0) << there.report;
}

// Several measured cycles fitted together: the total RMS is the samples' mean over both, and a
// held-out cycle's RMS is that of its own simulation at the fitted values.
TEST(KneeFit, FitsSeveralCyclesTogetherAndReportsAHeldOutOne) {
  ProsthesisExperimentOptions first, second;
  first.cycle = 1, second.cycle = 2;
  const ProsthesisExperiment one(first), two(second);
  KneeFitOptions options;
  options.free = {"k"};
  options.start = {{"k", 15000}};
  options.cycles = 3;
  options.grid_points = 0;
  options.profiles = false;
  options.run.progress = false;
  const KneeFitResult joint = fit_knee({&one, &two}, options);
  ASSERT_EQ(joint.rms_per_cycle.size(), 2u);
  const double n1 = one.cycle().t.size(), n2 = two.cycle().t.size();
  EXPECT_NEAR(joint.rms_deg * joint.rms_deg,
              (n1 * joint.rms_per_cycle[0] * joint.rms_per_cycle[0] + n2 * joint.rms_per_cycle[1] * joint.rms_per_cycle[1]) /
                  (n1 + n2),
              1e-9);
  EXPECT_FALSE(std::isfinite(joint.validation_rms_deg));

  const KneeFitResult held_out = fit_knee({&two}, options, {}, &one);
  ASSERT_TRUE(std::isfinite(held_out.validation_rms_deg));
  EXPECT_EQ(held_out.validation_rms_deg, one.simulate(held_out.values(), options.cycles).rms_deg);
  EXPECT_NE(held_out.k, joint.k);  // the second cycle alone fits another k
}

// Only a record without hip_x_ground needs the subject's belt speed; its absence then is an
// error naming it, and 0 (overground: hip_x progresses) is accepted.
TEST(KneeFit, ARecordWithItsGroundFrameHipNeedsNoBeltSpeed) {
  const gait_test::TempDir dir("overground");
  const std::string bundled_subject = std::string(GAIT_SOURCE_DIR) + "/data/gait_primary.subject.yaml";
  const std::string no_belt = dir.file("no_belt.subject.yaml");
  write_text(no_belt, replace_line(read_text(bundled_subject), "belt_speed:", ""));
  ProsthesisExperimentOptions o;
  o.subject_file = no_belt;
  const ProsthesisExperiment overground(o);
  const ProsthesisExperiment treadmill(ProsthesisExperimentOptions{});
  EXPECT_EQ(overground.simulate(20400, 1020, 1).knee_model, treadmill.simulate(20400, 1020, 1).knee_model);

  // The record without its hip_x_ground column (the last one).
  std::istringstream in(read_text(default_gait_csv_path()));
  std::string line, csv;
  while (std::getline(in, line)) csv += line.substr(0, line.rfind(',')) + "\n";
  o.gait_csv = dir.file("no_ground_x.csv");
  write_text(o.gait_csv, csv);
  try {
    ProsthesisExperiment{o};
    ADD_FAILURE() << "a record without hip_x_ground was accepted without a belt speed";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("belt_speed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no_belt.subject.yaml"), std::string::npos) << e.what();
  }
  o.subject_file = dir.file("zero_belt.subject.yaml");
  write_text(o.subject_file, replace_line(read_text(bundled_subject), "belt_speed:",
                                          "belt_speed: {value: 0, unit: m/s, note: overground}"));
  const ProsthesisExperiment progressing(o);
  EXPECT_EQ(progressing.cycle().hip_x_ground_origin, "hip_x + 0 m/s * t");
}

// CVODES forward sensitivities of the knee curve against central differences of whole
// simulations, for a stiffness, a damping and a mount position, over the fit's 6 cycles and in
// the max norm per parameter (an aggregate L2 norm could hide an error near a contact event).
TEST(KneeFit, KneeSensitivitiesAgreeWithCentralDifferencesOfTheSimulation) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  const ParameterValues at = {{"hydraulic_stiffness", 15500}, {"hydraulic_damping", 1380}, {"cylinder_lower_offset", 0.017}};
  // The fit's steps: 3e-4 of the value (k, c) or of the fit_range width (the offset, 0.08 m).
  const ParameterValues steps = {{"hydraulic_stiffness", 15500 * 3e-4}, {"hydraulic_damping", 1380 * 3e-4}, {"cylinder_lower_offset", 0.08 * 3e-4}};
  // Central differences, Richardson-extrapolated (4 D(h/2) - D(h)) / 3 so that their own
  // truncation error (h^4) stays below the comparison's bound at steps large enough for the
  // simulations' round-off (the damping's differences are round-off-bound below ~10 N s/m).
  const std::vector<double> deltas = {15500 * 3e-3, 1380 * 1e-2, 2e-4};
  const int cycles = KneeFitOptions{}.cycles;
  std::vector<std::vector<double>> derivatives;
  const ProsthesisRun run = experiment.simulate_with_derivatives(at, steps, cycles, 200, derivatives);
  ASSERT_TRUE(run.ok()) << run.sim.message;
  ASSERT_EQ(derivatives.size(), 3u);
  const ProsthesisRun plain = experiment.simulate(at, cycles, 200);
  double base_difference = 0;
  for (std::size_t j = 0; j < run.knee_model.size(); ++j)
    base_difference = std::max(base_difference, std::fabs(run.knee_model[j] - plain.knee_model[j]));
  EXPECT_LT(base_difference, 1e-4) << "the knee curve itself moves with the sensitivities' error control";
  for (std::size_t p = 0; p < 3; ++p) {
    auto central_difference = [&](double h) {
      ParameterValues plus = at, minus = at;
      plus[p].value += h;
      minus[p].value -= h;
      const ProsthesisRun up = experiment.simulate(plus, cycles, 200), down = experiment.simulate(minus, cycles, 200);
      EXPECT_TRUE(up.ok() && down.ok());
      std::vector<double> d(up.knee_model.size());
      for (std::size_t j = 0; j < d.size(); ++j) d[j] = (up.knee_model[j] - down.knee_model[j]) / (2 * h);
      return d;
    };
    const std::vector<double> coarse = central_difference(deltas[p]), fine = central_difference(deltas[p] / 2);
    ASSERT_EQ(fine.size(), run.knee_model.size());
    double error = 0, norm = 0;  // max norms over the curve
    std::size_t worst = 0;
    for (std::size_t j = 0; j < run.knee_model.size(); ++j) {
      const double central = (4 * fine[j] - coarse[j]) / 3;
      if (std::fabs(derivatives[p][j] - central) > error) error = std::fabs(derivatives[p][j] - central), worst = j;
      norm = std::max(norm, std::fabs(central));
    }
    std::printf("%s: max |d knee/dp| = %.4g, largest difference from central differences %.3g of it (sample %zu of %zu)\n",
                at[p].name.c_str(), norm, error / norm, worst, run.knee_model.size());
    EXPECT_GT(norm, 0);
    // Measured: k 1.4e-3, c 6e-4, the mount 2.4e-3 of the largest derivative, the mount's at
    // one sample (26 of 119, the same for every difference step: the sensitivity's own error
    // there, not the differences'). The mount's bound is 3e-3, the others' 2e-3.
    EXPECT_LT(error / norm, at[p].name == "cylinder_lower_offset" ? 3e-3 : 2e-3) << at[p].name;
  }
}

namespace {
// The same noisy synthetic knee curve (the model at `truth` plus 0.5 deg noise, 4 cycles, no
// profiles) fitted with forward-difference and with sensitivity Jacobians: {differences,
// sensitivities}.
std::pair<KneeFitResult, KneeFitResult> fits_both_ways(const std::vector<std::string>& free, const ParameterValues& truth) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.cycles = 4;
  options.run.progress = false;
  options.profiles = false;
  options.free = free;
  const ProsthesisRun run = experiment.simulate(truth, options.cycles, 200);
  EXPECT_TRUE(run.ok()) << run.sim.message;
  const std::vector<double> target = with_noise(run.knee_model, 0.5, 5);
  const KneeFitResult differences = fit_knee(experiment, options, target);
  options.sensitivities = true;
  return {differences, fit_knee(experiment, options, target)};
}
}  // namespace

// The fit with sensitivity Jacobians reaches the fit with difference Jacobians (the same minimum
// of the same cost; the paths differ).
TEST(KneeFit, SensitivityAndDifferenceJacobiansReachTheSameFit) {
  const auto [differences, sensitivities] =
      fits_both_ways({"k", "c"}, {{"hydraulic_stiffness", 20400}, {"hydraulic_damping", 1020}});
  ASSERT_TRUE(differences.converged && sensitivities.converged) << sensitivities.report;
  EXPECT_NEAR(sensitivities.k / differences.k, 1.0, 2e-3);
  EXPECT_NEAR(sensitivities.c / differences.c, 1.0, 5e-3);
  EXPECT_NEAR(sensitivities.rms_deg, differences.rms_deg, 1e-3);
  EXPECT_NEAR(sensitivities.se_k / differences.se_k, 1.0, 0.02);
}

// The same with the cylinder's lower mount free: the three values, their standard errors and
// their correlations agree between the two Jacobians, to the difference Jacobian's accuracy: its
// forward step of 3e-4 of c (0.4 N s/m) is in the simulations' round-off (central differences of
// c stop improving below a 10 N s/m step, KneeSensitivitiesAgree... above), which moves c's
// standard error by 3.6 % and the correlations by up to 0.024 here.
TEST(KneeFit, SensitivityAndDifferenceJacobiansReachTheSameFitWithTheMountFree) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();  // the sensitivity fit runs under the sanitizers with k, c free
  const auto [differences, sensitivities] =
      fits_both_ways({"k", "c", "cylinder_lower_offset"},
                     {{"hydraulic_stiffness", 15500}, {"hydraulic_damping", 1380}, {"cylinder_lower_offset", 0.017}});
  ASSERT_TRUE(differences.converged && sensitivities.converged) << sensitivities.report;
  EXPECT_NEAR(sensitivities.rms_deg, differences.rms_deg, 1e-3);
  for (std::size_t i = 0; i < 3; ++i) {
    const FittedParameter &a = sensitivities.parameters.at(i), &b = differences.parameters.at(i);
    // The two minima agree to a small fraction of the standard error, the errors to 5 %.
    EXPECT_LT(std::abs(a.value - b.value), 0.05 * b.std_error) << b.name;
    EXPECT_NEAR(a.std_error / b.std_error, 1.0, 0.05) << b.name;
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_NEAR(sensitivities.correlation.at(i).at(j), differences.correlation.at(i).at(j), 0.04) << b.name << " x " << j;
  }
}

TEST(KneeFit, RefusesAFreeParameterWithoutAFitRangeOrUnknown) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.run.progress = false;
  options.free = {"knee_stop_stiffness"};
  try {
    fit_knee(experiment, options);
    ADD_FAILURE() << "a parameter without a fit_range was fitted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("fit_range"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("prosthesis.yaml"), std::string::npos) << e.what();
  }
  options.free = {"l_ADx"};
  EXPECT_THROW(fit_knee(experiment, options), ParameterError);
  options.free = {"k", "hydraulic_stiffness"};
  EXPECT_THROW(fit_knee(experiment, options), ParameterError);  // the same parameter twice
}

TEST(KneeFit, RecoversKnownStiffnessAndDampingFromNoisyKneeAngles) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.cycles = 4;
  options.run.progress = false;
  options.profiles = false;  // the intervals: RecoversStiffnessDampingAndTheLowerMount...
  // Synthetic "measurement": the model at k = 20400 N/m, c = 1020 N s/m plus 0.5 deg noise.
  const ProsthesisRun truth = experiment.simulate(20400, 1020, options.cycles, 200);
  ASSERT_TRUE(truth.ok()) << truth.sim.message;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5 * M_PI / 180);
  std::vector<double> target = truth.knee_model;
  for (double& v : target) v += noise(rng);
  options.start = {{"k", 10200}, {"c", 510}};  // half of each
  const KneeFitResult fit = fit_knee(experiment, options, target);
  // From half of each, the fit reaches the truth to 3 of its standard errors.
  EXPECT_LT(std::abs(fit.k - 20400), 3 * fit.se_k) << fit.report;
  EXPECT_LT(std::abs(fit.c - 1020), 3 * fit.se_c) << fit.report;
  EXPECT_NEAR(fit.rms_deg, 0.5, 0.15);  // the residual is the noise
  EXPECT_GT(fit.se_k, 0);
  EXPECT_GT(fit.simulations, 3);
}

TEST(KneeFit, RefusesNonPhysicalParameters) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  EXPECT_THROW(experiment.simulate(-1.0, 1020, 2), ParameterError);
  EXPECT_THROW(experiment.simulate(20400, std::nan(""), 2), ParameterError);
  KneeFitOptions bad;
  bad.start["k"] = -5;
  EXPECT_THROW(fit_knee(experiment, bad), ParameterError);
}

// A fit interrupted (gait::interrupted(), as after Ctrl-C) and rerun with its journal
// reuses the journaled simulations and ends at exactly the uninterrupted fit's k and c.
TEST(KneeFit, InterruptedFitResumesFromItsJournalToTheSameResult) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.cycles = 3;
  options.grid_points = 3;
  options.run.progress = false;
  options.profiles = false;  // resuming the profiles: Resume.FitKneeRerunReusesItsJournal (the app)
  const KneeFitResult reference = fit_knee(experiment, options);
  ASSERT_FALSE(reference.interrupted);

  const gait_test::TempDir dir("gait_fit_journal");
  const std::string journal = dir.file("fit_journal.csv");
  options.journal_path = journal;
  clear_interrupt();
  options.on_simulation = [](int count) {
    if (count == 12) request_interrupt();  // in the Ceres phase: 9 grid runs and the start come first
  };
  const KneeFitResult stopped = fit_knee(experiment, options);
  clear_interrupt();
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_GE(stopped.simulations, 12);
  EXPECT_LT(stopped.simulations, reference.simulations);

  options.on_simulation = {};
  const KneeFitResult resumed = fit_knee(experiment, options);
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_GE(resumed.reused_simulations, 10);
  EXPECT_EQ(resumed.k, reference.k);
  EXPECT_EQ(resumed.c, reference.c);
  EXPECT_EQ(resumed.rms_deg, reference.rms_deg);
  EXPECT_EQ(resumed.simulations + resumed.reused_simulations, reference.simulations);

  // A journal of another configuration is refused, naming the file.
  options.start["k"] *= 1.5;
  try {
    fit_knee(experiment, options);
    ADD_FAILURE() << "a foreign journal was accepted";
  } catch (const ResultsFileError& e) {
    EXPECT_NE(std::string(e.what()).find(journal), std::string::npos) << e.what();
  }
}

// A direction the data cannot determine: with the single-axis unit's spring removed (k = 0 in a
// copy of its parameter file), its neutral angle acts on nothing, so the cost is exactly flat
// along it. The fit reports it not identified, without a standard error or a correlation, and
// still determines the damping.
TEST(KneeFit, AParameterTheKneeDoesNotDependOnIsReportedAsAFlatDirection) {
  const gait_test::TempDir folder("params_no_spring");
  gait_test::copy_params(default_params_dir(), folder);
  {  // k = 0 lies below the unit's fit_range: the copy's range starts at 0 as well
    const std::string file = folder.file("prosthesis_single_axis.yaml");
    std::string yaml = read_text(file);
    const std::string from = "knee_stiffness:       {value: 20,    unit: N m/rad,   fit_range: [0.5, 2000]";
    ASSERT_NE(yaml.find(from), std::string::npos) << "the knee_stiffness line of " << file << " changed";
    yaml.replace(yaml.find(from), from.size(), "knee_stiffness: {value: 0, unit: N m/rad, fit_range: [0, 2000]");
    write_text(file, yaml);
  }
  ProsthesisExperimentOptions eo;
  eo.params_dir = folder.str();
  eo.model = "prosthesis_single_axis";
  const ProsthesisExperiment experiment(eo);
  KneeFitOptions options;
  options.free = {"c", "knee_neutral"};
  options.start = {{"c", 2.0}, {"knee_neutral", 0.05}};
  options.cycles = 4;
  options.grid_points = 0;
  options.profiles = false;
  options.run.progress = false;
  const KneeFitResult fit = fit_knee(experiment, options);
  const FittedParameter &c = fit.parameters.at(0), &neutral = fit.parameters.at(1);
  EXPECT_TRUE(std::isfinite(c.std_error)) << c.verdict;
  EXPECT_TRUE(c.identified) << c.verdict;
  EXPECT_FALSE(std::isfinite(neutral.std_error)) << neutral.verdict;
  EXPECT_FALSE(neutral.identified);
  EXPECT_NE(neutral.verdict.find("flat"), std::string::npos) << neutral.verdict;
  EXPECT_FALSE(std::isfinite(fit.correlation.at(0).at(1)));
  EXPECT_DOUBLE_EQ(neutral.value, 0.05) << "a flat direction leaves the parameter at its start";
}
