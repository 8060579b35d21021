// The knee fit's stages and what they share, for the files that hold them: knee_fit.cpp (the
// inputs, the simulations and their journal, the starts, Levenberg-Marquardt, the covariance, the
// validation and the report), knee_fit_profiles.cpp (the 95 % profile intervals and the verdicts)
// and knee_fit_landscape.cpp (the cost landscape). Not an interface: that is knee_fit.hpp.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/prosthesis/knee_fit.hpp"

namespace gait::knee_fit_detail {

// A free parameter and its fitted coordinate u: log p for a positive fit_range, p / width
// otherwise, so that one relative step and one trust region suit stiffnesses and offsets alike.
struct FreeParameter {
  TunableParameter t;
  double lower = 0, upper = 0, start = 0;
  bool log_scale = false;
  double u(double value) const { return log_scale ? std::log(value) : value / (upper - lower); }
  double value(double u) const {  // within the range also where exp(log(bound)) rounds outside it
    return std::min(upper, std::max(lower, log_scale ? std::exp(u) : u * (upper - lower)));
  }
  double u_lower() const { return u(lower); }
  double u_upper() const { return u(upper); }
};

// The fit's simulations and their journal (knee_fit.cpp).
class KneeRuns;

// The free parameters refitted with some held fixed (KneeFit::refit).
struct Refit {
  std::vector<double> u;     // (p) where Levenberg-Marquardt stopped [fitted coordinates]
  double cost = INFINITY;    // sum r^2 / 2 there
  bool usable = false;       // Ceres' solution is usable (its cost is one)
};

// What the stages of one fit share: its inputs as the fit sees them (the fitted cycles' samples
// concatenated, n in all), the free parameters (p), the simulations and the point reached. The
// stages fill it in the order fit_knee calls them; KneeRuns holds references into it, so it
// stays where it was built.
struct KneeFit {
  KneeFit(const std::vector<const ProsthesisExperiment*>& e, const KneeFitOptions& options,
          std::vector<std::vector<double>> cycle_targets);
  ~KneeFit();
  KneeFit(const KneeFit&) = delete;
  KneeFit& operator=(const KneeFit&) = delete;

  // The knee curves of simulation `index` at x [fitted coordinates]; nullopt where it failed or
  // the fit was interrupted (KneeRuns::knee).
  std::optional<std::vector<double>> knee_at_u(long index, const std::vector<double>& x);
  // The sum of squared residuals of simulation `index` at x (infinite where it failed).
  double sse(long index, const std::vector<double>& x);
  // Levenberg-Marquardt from x over the free parameters not `fixed`, profile_max_iterations at
  // most, serially, its simulations numbered from `index` on.
  Refit refit(const std::vector<double>& x, const std::vector<bool>& fixed, long& index);
  double rms_deg(double sum_of_squares_over_fit) const {  // RMS over the samples that count, degrees
    return std::sqrt(sum_of_squares_over_fit / n_fit) * 180 / M_PI;
  }

  const std::vector<const ProsthesisExperiment*>& experiments;
  const KneeFitOptions& o;
  std::vector<std::vector<double>> targets;  // per fitted cycle, one value per sample of its cycle() [rad]
  std::vector<double> target;                // (n) all cycles' targets, concatenated [rad]
  std::vector<std::size_t> cycle_end;        // (cycles) end of each cycle's samples in target
  std::vector<FreeParameter> free;           // (p)
  int p = 0;
  std::vector<char> in_window;               // (n) 1: the sample lies inside the fitted phase window
  std::vector<std::size_t> window_count;     // (cycles) samples inside the window
  std::size_t n = 0;                         // residuals (those outside the window are zero)
  std::size_t n_fit = 0;                     // the samples that count
  bool from_nested = false;                  // also start from the nested k, c fit's optimum
  std::string k_name, c_name;                // the files' names of k and c
  std::chrono::steady_clock::time_point t0;
  std::unique_ptr<KneeRuns> runs;
  std::vector<double> u;                     // (p) the start, then the fitted point [fitted coordinates]
  double cost = NAN;                         // at the fit: sum r^2 / 2
  double s2 = NAN;                           // residual variance 2 cost / (n_fit - p)
  std::vector<double> se_u;                  // (p) standard errors in u; NaN: not defined
  std::vector<double> final_residuals;       // (n) at the fit (the curves Ceres simulated there)
};

// sum (knee_i - target_i)^2 over the target's samples.
double sum_of_squares(const std::vector<double>& knee, const std::vector<double>& target);
// v to four digits and its unit ("1.02e+04 N/m").
std::string number(double v, const std::string& unit);

// The 95 % profile intervals (KneeFitResult: each parameter's interval ends and jumps, and a
// lower minimum a profile met); false: interrupted (knee_fit_profiles.cpp).
bool fit_profile_intervals(KneeFit& fit, KneeFitResult& result);
// Each parameter's `identified` and verdict in words (knee_fit_profiles.cpp).
void fit_verdicts(const KneeFit& fit, KneeFitResult& result);
// The cost landscape over the two most correlated free parameters; false: interrupted
// (knee_fit_landscape.cpp).
bool fit_cost_landscape(KneeFit& fit, KneeFitResult& result);

}  // namespace gait::knee_fit_detail
