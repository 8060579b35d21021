// The k/c fit: recovery of known parameters from noisy synthetic knee angles, and the
// refusal of non-physical input.
#include <gtest/gtest.h>

#include <random>

#include "runtime/interrupt.hpp"
#include "runtime/knee_fit.hpp"
#include "runtime/resumable_results.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

TEST(KneeFit, RecoversKnownStiffnessAndDampingFromNoisyKneeAngles) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.cycles = 4;
  options.progress = false;
  // Synthetic "measurement": the model at k = 20400 N/m, c = 1020 N s/m plus 0.5 deg noise.
  const ProsthesisRun truth = experiment.simulate(20400, 1020, options.cycles, 200);
  ASSERT_TRUE(truth.ok()) << truth.sim.message;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5 * M_PI / 180);
  std::vector<double> target = truth.knee_model;
  for (double& v : target) v += noise(rng);
  options.start = {{"k", 10200}, {"c", 510}};  // half of each
  const KneeFitResult fit = fit_knee(experiment, options, target);
  EXPECT_NEAR(fit.k / 20400, 1.0, 0.02) << fit.report;
  EXPECT_NEAR(fit.c / 1020, 1.0, 0.02) << fit.report;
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
  options.progress = false;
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
