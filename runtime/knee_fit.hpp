// Fitting the hydraulic stiffness k and damping c to a knee-angle curve (paper section 3.2).
//
// Nonlinear least squares (Ceres, Levenberg-Marquardt) on r_i = knee_model(t_i; k, c) -
// knee_target(t_i) over the last of `cycles` simulated driving cycles (the earlier ones are the
// transient). The unknowns are log k and log c, so both stay positive; bounds apply to them.
// Derivatives are forward differences of the simulation, the base and the two perturbed runs
// evaluated in parallel. Standard errors come from Ceres' covariance of the log parameters,
// scaled by the residual variance s^2 = 2 cost / (N - 2), and mapped back (se_k = k se_logk).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "runtime/prosthesis_experiment.hpp"

namespace gait {

struct KneeFitOptions {
  double k_start = 10200, c_start = 510;  // N/m, N s/m
  double k_min = 500, k_max = 2e5;        // N/m
  double c_min = 1, c_max = 2e4;          // N s/m
  int cycles = 6;                         // simulated cycles per evaluation (last one compared)
  int max_iterations = 25;
  double relative_step = 1e-4;            // finite-difference step in log k, log c
  unsigned threads = 0;                   // 0 = all cores
  bool progress = true;
  // The knee response is not a convex function of (k, c): Levenberg-Marquardt from a poor start
  // can stop in a local minimum (seen: from half the true values it stops at k = 0.7 k_true,
  // c = 8.7 c_true). A coarse log-spaced grid of grid_points^2 simulations spanning
  // [start / grid_span, start * grid_span] in k and c is evaluated first (in parallel) and the
  // refinement starts from its best point. grid_points = 0 disables it.
  int grid_points = 5;
  double grid_span = 3.0;
  // Journal of every simulation (its k, c and knee curve; ResumableResults): a fit interrupted by
  // Ctrl-C (gait::interrupted()) and rerun with the same inputs and options takes the journaled
  // simulations instead of repeating them and reaches the identical result. Empty: no journal.
  // A journal of another configuration (fingerprint) is a ResultsFileError naming the file.
  std::string journal_path;
  bool journal_overwrite = false;  // replace a journal of another configuration instead of refusing it
  // Called after every simulation this run performs (not the reused ones), with their count.
  std::function<void(int)> on_simulation;
};

struct KneeFitResult {
  double k = 0, c = 0, c_over_k = 0;
  double se_k = 0, se_c = 0;  // standard errors (NaN if the covariance is rank-deficient)
  double rms_deg = 0;         // RMS of the final residual, degrees
  int simulations = 0, iterations = 0;
  int reused_simulations = 0;  // taken from the journal instead of simulated
  bool interrupted = false;    // stopped by gait::interrupted(); rerun with the journal to resume
  double wall_seconds = 0;
  bool converged = false;
  std::string report;                        // Ceres' brief report
  std::vector<double> cost_history;          // cost per iteration
  ProsthesisRun best;                        // the run at the fitted k, c
};

// Fits to `target` (rad, one value per sample of experiment.cycle()); empty = the measured knee.
// When interrupted, returns at once with interrupted = true (k, c: the start; nothing else valid).
KneeFitResult fit_knee(const ProsthesisExperiment& experiment, const KneeFitOptions& options,
                       std::vector<double> target = {});

}  // namespace gait
