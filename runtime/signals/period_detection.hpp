// Period of a response from its stroboscopic section (paper section 3.2, FIGURES 5-6).
//
// The isolated prosthesis is driven by the periodic hip motion of period T. Sampling its state
// once per driving cycle (at the same phase each time) after the transients gives a sequence
// s_0, s_1, ...: a period-1 response repeats every sample, the period-doubled one of FIGURE 5
// (k = 14000 N/m) every 2 samples, the k = 15200 N/m one every 3. A response with no period up to
// the search limit (quasi-periodic or chaotic) is reported as period 0.
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace gait {

struct PeriodOptions {
  int max_period = 8;       // search n = 1..max_period (>= 1)
  double tolerance = 1e-3;  // samples k and k+n "agree" if their scaled distance is <= tolerance
  double bound = 1e6;       // bounded: every |s_k[i]| / scale[i] <= bound (and finite)
  int min_repetitions = 2;  // period n needs >= min_repetitions * n samples (>= 2)
};

struct PeriodResult {
  int period = 0;        // smallest n in 1..max_period that repeats, 0 = no period found
  double spread = 0;     // max scaled distance between samples n apart for the detected n, or for
                         // the best (smallest-spread) testable n when none is found; +inf when no n
                         // is testable (too few samples) or the samples are not bounded
  bool bounded = false;  // all samples finite and within the bound
  int samples_used = 0;  // number of samples examined
};

// Scaled distance between two samples: max_i |a_i - b_i| / scales_i (a dimensionless infinity norm,
// so a knee angle in rad and a knee rate in rad/s are compared on their own scales).
double scaled_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& scales);

// `samples`: the section samples after transients, in time order, all of the same size m >= 1.
// `scales`: m positive finite per-component scales (e.g. the component's range over the run, or
// its physical magnitude: 1 rad, 10 rad/s). Period n is accepted when
//   max_{k, k+n < N} scaled_distance(s_k, s_{k+n}) <= tolerance   and   N >= min_repetitions * n.
// Throws std::invalid_argument on size mismatches and ParameterError on bad options or scales.
PeriodResult detect_period(const std::vector<Eigen::VectorXd>& samples,
                           const Eigen::VectorXd& scales, const PeriodOptions& options = {});

}  // namespace gait
