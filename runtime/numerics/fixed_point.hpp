// Fixed points of a map P: R^n -> R^n and their stability (paper section 3.3, Eqs. 16-20).
//
// A periodic gait is a fixed point psi* = P(psi*) of the Poincare (stride) map, or a stroboscopic
// map for the driven prosthesis. The paper finds it by particle swarm (Eq. 17, pso.hpp) and stops
// at |P - psi| = 1.448; here a swarm (or any) guess is refined by Ceres least squares on
// r(x) = (P(x) - x) ./ scales until the residual vanishes to solver tolerance. Stability follows
// from the eigenvalues of the map's Jacobian by finite differences (Eq. 20, perturbation 1e-5 on
// positions and 1e-4 on velocities, hence per-component steps): stable iff all moduli < 1.
//
// Maps may fail (a simulation that falls, leaves its domain or does not reach the section): they
// return false, and a failure is reported as such, never as NaN. An output of the wrong size or
// with non-finite entries counts as a failure too.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "runtime/support/outcome.hpp"
#include "runtime/support/run_options.hpp"

namespace gait {

// Writes P(x) into px (resized by the map as needed) and returns true, or returns false when P is
// undefined at x. Must be thread safe when called with threads != 1.
using PointMap = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& px)>;

enum class DifferenceScheme {
  forward,  // (P(x + h_j e_j) - P(x)) / h_j: the paper's Eq. (20); n + 1 evaluations
  central   // (P(x + h_j e_j) - P(x - h_j e_j)) / (2 h_j): O(h^2); 2n + 1 evaluations
};

struct MapJacobian {
  bool ok = false;
  Eigen::MatrixXd J;          // n x n, J(i, j) = dP_i / dx_j; empty unless ok
  Eigen::VectorXd px;         // P(x); empty if P failed at x
  int failed_component = -1;  // when !ok: the j whose perturbed evaluation failed, -1 for x itself
  long evaluations = 0;       // calls of P
  std::vector<int> backward_components;  // columns by backward differences (forward one failed)
  std::vector<int> reused_components;    // refinement only: columns kept from the previous Jacobian
  std::string message;        // why it failed
};

// Finite-difference Jacobian of P at x with steps[j] > 0 (absolute, same unit as x[j]) for
// component j. The perturbed evaluations run on `threads` threads (0 = all cores); a failed one
// makes the whole Jacobian fail, unless `backward_on_failure` (forward scheme only): then a
// failed x + h_j e_j is retried at x - h_j e_j, the column is a backward difference (same order)
// and j is listed in backward_components, never silently. Throws std::invalid_argument if the
// sizes differ or a step is not positive and finite.
MapJacobian map_jacobian(const PointMap& P, const Eigen::VectorXd& x, const Eigen::VectorXd& steps,
                         DifferenceScheme scheme = DifferenceScheme::central, unsigned threads = 1,
                         bool backward_on_failure = false);

struct EigenAnalysis {
  Eigen::VectorXcd eigenvalues;  // sorted by decreasing modulus (ties: real, then imaginary part)
  double largest_modulus = 0;    // spectral radius
  bool stable = false;           // all moduli < 1 (the paper's criterion for the gait)
};

// Eigenvalues of a square, finite J (Eigen::EigenSolver). Throws std::invalid_argument for a
// non-square or non-finite matrix and std::runtime_error if the QR iteration does not converge.
EigenAnalysis analyse_eigenvalues(const Eigen::MatrixXd& J);

struct FixedPointOptions {
  Eigen::VectorXd scales;  // r_i = (P_i(x) - x_i) / scales[i], > 0; empty = all 1. Put angles
                           // and rates on comparable scales (e.g. 0.1 rad, 1 rad/s).
  Eigen::VectorXd steps;   // Jacobian steps per component; empty = 6e-6 * max(1, |x0_j|)
                           // (~cbrt(machine epsilon), right for central differences)
  DifferenceScheme scheme = DifferenceScheme::central;
  // The map's Jacobian at a point from one call (a monodromy matrix), used instead of differences
  // of P with `steps` and `scheme` when set; the residual stays P's own. An approximate Jacobian
  // slows Levenberg-Marquardt to a linear rate set by its error, not its goal.
  std::function<MapJacobian(const Eigen::VectorXd&)> jacobian;
  int max_iterations = 50;            // Levenberg-Marquardt iterations
  double residual_tolerance = 1e-9;   // converged iff |r(x*)|_2 <= this; set it above the map's
                                      // own numerical noise (e.g. the integrator's tolerance)
  double function_tolerance = 1e-16;  // Ceres' stopping tolerances: tight, because the residual
  double gradient_tolerance = 1e-20;  // is driven to zero rather than to a least-squares minimum
  double parameter_tolerance = 1e-14;
  int max_consecutive_failures = 20;  // failed map evaluations in a row before giving up (each
                                      // one shrinks the Levenberg-Marquardt trust region)
  RunOptions run{1};                  // Jacobian evaluations in parallel (0 = all cores); stop: Ctrl-C
  bool verbose = false;               // Ceres' per-iteration progress on stdout
  // Called after every Levenberg-Marquardt iteration with its number (from 1) and the scaled
  // residual |r| at the current point (progress lines; empty: nothing).
  std::function<void(int iteration, double scaled_residual)> on_iteration;
};

struct FixedPointResult {
  // How the refinement ended (outcome.hpp): completed (Ceres ran to its end, converged or not),
  // invalid_start (P failed at x0, so there was nothing to refine) or interrupted (the run
  // options' stop predicate became true).
  Outcome outcome = Outcome::invalid_start;
  bool converged = false;           // |r(x*)| <= residual_tolerance (also when interrupted after reaching it)
  Eigen::VectorXd x;                // best point found (x0 if P failed there)
  Eigen::VectorXd residual;         // P(x) - x, unscaled; empty if P failed at x
  double residual_norm = 0;         // |P(x) - x|_2, unscaled (Eq. 17's f); +inf if P failed at x
  double scaled_residual_norm = 0;  // |r(x)|_2; +inf if P failed at x
  int iterations = 0;               // Levenberg-Marquardt iterations (successful or not)
  long map_evaluations = 0;         // calls of P, Jacobians included
  long failed_evaluations = 0;      // of which P failed
  double wall_seconds = 0;
  std::string message;  // Ceres' termination reason, or the failure
};

// Refines a fixed point of P from x0 (size n >= 1) with Ceres' Levenberg-Marquardt on r(x), its
// Jacobian (J_P - I) ./ scales from map_jacobian with options.steps. A failed evaluation makes
// Ceres' evaluation fail, so the trust region shrinks away from where P is undefined. An
// exception thrown by P aborts the solve and is rethrown. Throws std::invalid_argument for bad
// sizes, ParameterError for bad options.
FixedPointResult refine_fixed_point(const PointMap& P, const Eigen::VectorXd& x0,
                                    const FixedPointOptions& options = {});

}  // namespace gait
