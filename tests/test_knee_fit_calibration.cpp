// Is the knee fit's uncertainty honest? Many synthetic measurements at a known truth (the model at
// the paper's k = 20400 N/m, c = 1020 N s/m plus noise), each fitted like a real record: the
// spread of the estimates must be the standard error the fit reports, the Wald 95 % interval must
// hold the truth about 95 % of the time, and the estimates must be unbiased. With autocorrelated
// noise (AR(1)), which the fit's white-noise covariance does not model, the intervals are too
// narrow, and this test measures by how much.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

using namespace gait;

namespace {

constexpr double kTrueK = 20400, kTrueC = 1020;  // N/m, N s/m (paper section 3.2)
constexpr double kSigmaDeg = 0.5;                // deg, the measurement noise

// Noise of standard deviation kSigmaDeg with lag-one correlation phi (0: white).
std::vector<double> with_noise(std::vector<double> curve, double phi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, kSigmaDeg * M_PI / 180);
  double e = normal(rng);
  for (double& v : curve) {
    v += e;
    e = phi * e + std::sqrt(1 - phi * phi) * normal(rng);
  }
  return curve;
}

struct Calibration {
  double mean_k = 0, sd_k = 0, mean_se_k = 0, coverage_k = 0;
  double mean_c = 0, sd_c = 0, mean_se_c = 0, coverage_c = 0;
  double correlation_reported = 0;   // the fits' mean k-c correlation
  double correlation_estimates = 0;  // the sample correlation of the estimates over the seeds
  double profile_coverage_k = NAN, profile_coverage_c = NAN;  // over the first profiled_seeds
};

// `seeds` fits of k and c, with sensitivities, from a start 10 % off the truth (no grid: the
// landscape's other minima are not this test's subject).
Calibration calibrate(double phi, int seeds, int profiled_seeds = 0) {
  const ProsthesisExperiment experiment{ProsthesisExperimentOptions{}};
  KneeFitOptions options;
  options.cycles = 4;
  options.grid_points = 0;
  options.profiles = false;
  options.sensitivities = true;
  options.start = {{"k", 1.1 * kTrueK}, {"c", 0.9 * kTrueC}};
  options.run.progress = false;
  const ProsthesisRun truth = experiment.simulate(kTrueK, kTrueC, options.cycles, 200);
  EXPECT_TRUE(truth.ok()) << truth.sim.message;
  std::vector<double> k, c, se_k, se_c, rho;
  int profile_in_k = 0, profile_in_c = 0;
  for (int s = 0; s < seeds; ++s) {
    options.profiles = s < profiled_seeds;
    const KneeFitResult fit = fit_knee(experiment, options, with_noise(truth.knee_model, phi, 1000 + s));
    if (options.profiles) {
      const FittedParameter &pk = fit.parameters.at(0), &pc = fit.parameters.at(1);
      profile_in_k += pk.interval_lower <= kTrueK && kTrueK <= pk.interval_upper;
      profile_in_c += pc.interval_lower <= kTrueC && kTrueC <= pc.interval_upper;
    }
    EXPECT_TRUE(fit.converged) << "seed " << s << ": " << fit.report;
    k.push_back(fit.k), c.push_back(fit.c), se_k.push_back(fit.se_k), se_c.push_back(fit.se_c);
    rho.push_back(fit.correlation.at(0).at(1));
  }
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x;
    return m / v.size();
  };
  auto sd = [&](const std::vector<double>& v) {
    const double m = mean(v);
    double s2 = 0;
    for (double x : v) s2 += (x - m) * (x - m);
    return std::sqrt(s2 / (v.size() - 1));
  };
  auto coverage = [](const std::vector<double>& v, const std::vector<double>& se, double true_value) {
    int in = 0;
    for (std::size_t i = 0; i < v.size(); ++i) in += std::abs(v[i] - true_value) <= 1.96 * se[i];
    return static_cast<double>(in) / v.size();
  };
  Calibration r;
  r.mean_k = mean(k), r.sd_k = sd(k), r.mean_se_k = mean(se_k), r.coverage_k = coverage(k, se_k, kTrueK);
  r.mean_c = mean(c), r.sd_c = sd(c), r.mean_se_c = mean(se_c), r.coverage_c = coverage(c, se_c, kTrueC);
  r.correlation_reported = mean(rho);
  if (profiled_seeds > 0) {
    r.profile_coverage_k = static_cast<double>(profile_in_k) / profiled_seeds;
    r.profile_coverage_c = static_cast<double>(profile_in_c) / profiled_seeds;
  }
  double covariance = 0;
  for (int s = 0; s < seeds; ++s) covariance += (k[s] - r.mean_k) * (c[s] - r.mean_c);
  r.correlation_estimates = covariance / (seeds - 1) / (r.sd_k * r.sd_c);
  std::printf("phi = %.2f, %d seeds: k mean %.1f, SD %.1f, mean SE %.1f (SD/SE %.3f), Wald coverage %.3f; "
              "c mean %.2f, SD %.2f, mean SE %.2f (SD/SE %.3f), coverage %.3f\n",
              phi, seeds, r.mean_k, r.sd_k, r.mean_se_k, r.sd_k / r.mean_se_k, r.coverage_k, r.mean_c, r.sd_c,
              r.mean_se_c, r.sd_c / r.mean_se_c, r.coverage_c);
  std::printf("  k-c correlation: reported %.3f (mean over the fits), of the estimates %.3f\n", r.correlation_reported,
              r.correlation_estimates);
  if (profiled_seeds > 0)
    std::printf("  profile 95 %% intervals over the first %d seeds: coverage k %.3f, c %.3f\n", profiled_seeds,
                r.profile_coverage_k, r.profile_coverage_c);
  return r;
}

}  // namespace

TEST(KneeFitCalibration, TheStandardErrorIsTheSpreadOfTheEstimatesAndTheWaldIntervalCoversUnderWhiteNoise) {
  const Calibration r = calibrate(0.0, 60, 20);
  EXPECT_NEAR(r.sd_k / r.mean_se_k, 1.0, 0.3);
  EXPECT_NEAR(r.sd_c / r.mean_se_c, 1.0, 0.3);
  EXPECT_GE(r.coverage_k, 0.85);
  EXPECT_LE(r.coverage_k, 0.99);
  EXPECT_GE(r.coverage_c, 0.85);
  EXPECT_LE(r.coverage_c, 0.99);
  EXPECT_LT(std::abs(r.mean_k - kTrueK), 0.5 * r.mean_se_k) << "bias of k";
  EXPECT_LT(std::abs(r.mean_c - kTrueC), 0.5 * r.mean_se_c) << "bias of c";
  // The correlation the fit reports (from s^2 (J'J)^-1) is the correlation of its estimates over
  // the seeds, to the sampling error of 60 seeds (about 0.13).
  EXPECT_NEAR(r.correlation_reported, r.correlation_estimates, 0.25);
  // The profile intervals (the fit's reported 95 % intervals) on the first 20 seeds.
  EXPECT_GE(r.profile_coverage_k, 0.85);
  EXPECT_LE(r.profile_coverage_k, 1.0);
  EXPECT_GE(r.profile_coverage_c, 0.85);
  EXPECT_LE(r.profile_coverage_c, 1.0);
}

// Noise correlated from sample to sample (phi = 0.8 at 200 samples per cycle: about 9 samples of
// memory) carries fewer independent measurements than samples, so the white-noise standard error
// is too small and the 95 % interval covers the truth far less often. The fit's header says so;
// here is by how much.
TEST(KneeFitCalibration, AutocorrelatedNoiseMakesTheIntervalsTooNarrowByAMeasuredFactor) {
  const Calibration r = calibrate(0.8, 30);
  EXPECT_GT(r.sd_k / r.mean_se_k, 1.5) << "the spread exceeds the white-noise standard error";
  EXPECT_LT(r.coverage_k, 0.85) << "under-coverage";
}
