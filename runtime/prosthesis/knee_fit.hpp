// Fitting the prosthesis' parameters to measured knee-angle curves (paper section 3.2: the
// hydraulic stiffness k and damping c; any other constant of prosthesis.yaml or parameter of the
// prosthesis description, such as the cylinder's mount offsets, with --free).
//
// Nonlinear least squares (Ceres, Levenberg-Marquardt) on r_i = knee_model(t_i; p) -
// knee_target(t_i) over the last of `cycles` simulated driving cycles of each fitted measured
// cycle, all cycles' residuals together. A free parameter whose fit_range (prosthesis.yaml) is
// positive is fitted in log p, the others in p / (range width), so that one relative step suits
// all. Derivatives are forward differences of the simulation (the perturbed runs in parallel) or,
// with `sensitivities`, CVODES forward sensitivities of one run.
//
// Uncertainty, per free parameter (MODEL.md is silent; the standard nonlinear-regression recipe):
//  - the standard error from the Gauss-Newton covariance s^2 (J'J)^-1 with s^2 = 2 cost / (N - p),
//    over the parameters not at a bound; undefined (NaN) at a bound and along a direction J does
//    not determine (eigenvalue of J'J below 1e-10 of the largest);
//  - the 95 % profile interval: the values at which the cost, minimised over the other free
//    parameters, has risen by 1.92 s^2 (chi^2_1(0.95) / 2 in units of cost = sum r^2 / 2); an
//    end where the profile reaches the bound without crossing is open (NaN): the data do not
//    bound the parameter on that side.
// The knee samples of one cycle are serially correlated (the residual is a smooth curve, not white
// noise), so these intervals are lower bounds on the real uncertainty; compare them between
// settings, not with the spread between subjects.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/support/run_options.hpp"

namespace gait {

struct KneeFitOptions {
  // Free parameters: k, c or any name of prosthesis.yaml or of the prosthesis description that
  // has a fit_range in prosthesis.yaml. The others keep their file (or description) values.
  std::vector<std::string> free = {"k", "c"};
  // Start values by name; a free parameter without one starts at its file value. The defaults are
  // half the paper's k and c, a start the fit must work from.
  std::map<std::string, double> start = {{"k", 10200}, {"c", 510}};
  int cycles = 6;                 // simulated cycles per evaluation (last one compared)
  int max_iterations = 25;
  double relative_step = 1e-4;    // finite-difference step in the fitted coordinate (log p or p / width)
  // Derivatives of the knee curve for Levenberg-Marquardt from CVODES forward sensitivities
  // (ProsthesisExperiment::simulate_with_derivatives, one run per Jacobian) instead of forward
  // differences of 1 + p runs.
  bool sensitivities = false;
  RunOptions run{0, true};        // all cores, progress lines; stop: Ctrl-C (then interrupted)
  // The knee response is not a convex function of (k, c): Levenberg-Marquardt from a poor start
  // can stop in a local minimum (seen: from half the true values it stops at k = 0.7 k_true,
  // c = 8.7 c_true), and with the cylinder's lower mount free it stops at an offset of -3 mm
  // (8.7 deg RMS) when one of +17 mm fits to 1.4 deg. A coarse grid of grid_points^d simulations
  // over the first d = min(3, free) free parameters is evaluated first (in parallel) and the
  // refinement starts from its best point:
  // log-spaced over [start / grid_span, start * grid_span] for a log parameter, evenly over the
  // fit_range for the others. grid_points = 0 disables it.
  int grid_points = 5;
  double grid_span = 3.0;
  // With k, c and more free: fit k and c alone first and start from that optimum as well, so the
  // larger fit never ends worse than its nested one (KneeFitResult::nested_rms_deg).
  bool start_from_nested = true;
  // The part of each cycle the fit compares [fractions of the cycle from heel strike]; the default
  // is the whole cycle. A window on stance or on swing asks what a constant k, c would be if only
  // that part counted (a microprocessor knee changes its damping between them).
  std::pair<double, double> phase_window{0.0, 1.0};
  bool profiles = true;            // compute the 95 % profile intervals (a few dozen simulations per side)
  int profile_max_iterations = 8;  // Levenberg-Marquardt iterations of each profile point's inner fit
  // n x n cost landscape over the two most correlated free parameters, the others at their fitted
  // values (0: none; it needs two free parameters).
  int landscape_points = 0;
  // Journal of every simulation (its parameter values and knee curves; ResumableResults): a fit
  // interrupted by Ctrl-C (gait::interrupted()) and rerun with the same inputs and options takes
  // the journaled simulations instead of repeating them and reaches the identical result. Empty:
  // no journal. A journal of another configuration (fingerprint) is a ResultsFileError naming the
  // file.
  std::string journal_path;
  bool journal_overwrite = false;  // replace a journal of another configuration instead of refusing it
  // Called after every simulation this run performs (not the reused ones), with their count.
  std::function<void(int)> on_simulation;
};

struct FittedParameter {
  std::string name, unit;     // the files' name (k -> hydraulic_stiffness)
  double value = 0, start = 0;
  double lower = 0, upper = 0;   // its fit_range
  bool log_scale = false;        // fitted in log p (a positive fit_range)
  double std_error = NAN;        // NaN: not defined (at a bound, or a direction the data do not determine)
  double interval_lower = NAN, interval_upper = NAN;  // 95 % profile interval; NaN: open on that side (or not computed)
  bool at_bound = false;
  // An interval end where the profile cost jumps (the knee response changes branch) rather than
  // rises: the interval there is the cliff's position, not a statistical bound.
  bool lower_end_is_jump = false, upper_end_is_jump = false;
  bool identified = false;       // a standard error and both interval ends
  std::string verdict;           // in words: identified, or why not
};

// The cost over two free parameters around the fit, with the fit's path through it.
struct KneeFitLandscape {
  int x = -1, y = -1;                        // indices into KneeFitResult::parameters
  std::vector<double> xs, ys;                // grid values (parameter units)
  std::vector<std::vector<double>> rms_deg;  // [j][i] at (xs[i], ys[j]); NaN where a simulation failed
};

struct KneeFitResult {
  std::vector<FittedParameter> parameters;          // in the order of KneeFitOptions::free
  std::vector<std::vector<double>> correlation;     // free x free; NaN where a standard error is not defined
  std::vector<std::vector<double>> path;            // parameter values at the start of the refinement and after each iteration
  KneeFitLandscape landscape;                       // empty unless landscape_points > 1
  double k = 0, c = 0, c_over_k = 0;  // the hydraulic constants of the fit (fitted or fixed)
  double se_k = NAN, se_c = NAN;      // their standard errors (NaN when not free or not defined)
  double rms_deg = 0;                 // RMS of the final residual over all fitted cycles, degrees
  std::vector<double> rms_per_cycle;  // degrees, per fitted cycle
  double validation_rms_deg = NAN;    // RMS on the held-out cycle at the fitted values (NaN: none)
  // When a profile met a cost clearly below the fit's (by more than an interval's rise), the fit
  // is a local minimum: the free parameters' values there, and the RMS; empty otherwise.
  std::vector<double> lower_minimum;
  double lower_minimum_rms_deg = NAN;
  double nested_rms_deg = NAN;        // the nested k, c fit's RMS (NaN: no nested fit was run)
  int simulations_nested = 0;         // its simulations (not in `simulations`)
  int simulations = 0, iterations = 0;
  int reused_simulations = 0;  // taken from the journal instead of simulated
  bool interrupted = false;    // stopped by gait::interrupted(); rerun with the journal to resume
  double wall_seconds = 0;
  bool converged = false;
  std::string report;                  // Ceres' brief report
  std::vector<double> cost_history;    // cost per iteration
  std::vector<ProsthesisRun> best;     // the runs at the fitted values, one per fitted cycle
  ProsthesisRun validation;            // the held-out cycle's run (when one was given)
  ParameterValues values() const;      // the fitted values by name
};

// The share of the cycle counted as stance for a fitted knee's stance flexion (fit.json's
// knee_features, runtime/signals/knee_features.hpp).
constexpr double kKneeStanceEnd = 0.40;

// Fits to `targets` (rad, one curve per experiment, one value per sample of its cycle()); empty =
// the measured knee angles. `validation`, when given, is simulated at the fitted values and its
// RMS reported. When interrupted, returns at once with interrupted = true (parameters: the start;
// nothing else valid).
KneeFitResult fit_knee(const std::vector<const ProsthesisExperiment*>& experiments, const KneeFitOptions& options,
                       std::vector<std::vector<double>> targets = {}, const ProsthesisExperiment* validation = nullptr);
// One measured cycle.
KneeFitResult fit_knee(const ProsthesisExperiment& experiment, const KneeFitOptions& options,
                       std::vector<double> target = {});

// The users' start of the knee's k and c (fit_knee app, Python fit_knee): the given value, else
// half the value in the experiment's parameter file (a start the fit must work from), unless
// options.start already names the constant by its file name. Any model: k and c are the
// description's knee_fit constants.
void set_knee_start(const ProsthesisExperiment& experiment, std::optional<double> k, std::optional<double> c,
                    KneeFitOptions& options);

}  // namespace gait
