// Particle swarm optimisation over a box (paper section 3.3, Eq. 19), used to find the fixed
// point of the Poincare map by minimising f = |P(psi) - psi| (Eq. 17) over the 10-dimensional
// parametrisation of Eq. (18) and its search ranges.
//
//   v_i <- w v_i + c1 r1 .* (p_i - x_i) + c2 r2 .* (g - x_i),   x_i <- x_i + v_i        (Eq. 19)
//
// with r1, r2 uniform in [0, 1) drawn per component, p_i the best position particle i has seen and
// g the best of the swarm. Iteration 0 evaluates the initial swarm (uniform in the box, zero
// velocities); each of the `iterations` further iterations updates all particles, then evaluates
// them, then updates p_i and g (synchronous update, in particle order, strict improvement).
//
// Reproducibility: every random number is drawn on the calling thread from std::mt19937_64(seed)
// in a fixed order (particle by particle, component by component, r1 before r2) and mapped to
// [0, 1) by its top 53 bits, and the objective is evaluated in parallel only between draws, so
// the result is bit-identical for any thread count (given a deterministic objective).
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/support/evaluation_journal.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/run_options.hpp"

namespace gait {


// The cost of a point. Must be thread safe when threads != 1. Non-finite costs (a failed
// simulation) are replaced by PsoOptions::failure_cost; exceptions propagate out of minimize_pso.
using PsoObjective = std::function<double(const Eigen::VectorXd&)>;

struct PsoOptions {
  int particles = 30;    // swarm size (paper: 30)
  int iterations = 30;   // update iterations after the initial swarm (paper: 30)
  double inertia = 0.7;  // w
  double c1 = 1.5;       // cognitive (own best) learning coefficient
  double c2 = 1.5;       // social (swarm best) learning coefficient
  std::uint64_t seed = 1;
  double velocity_clamp = 0.2;  // |v_j| <= velocity_clamp * (hi_j - lo_j); 0 = no clamp
  bool clamp_positions = true;  // keep particles in the box (the velocity component hitting a
                                // wall is zeroed); false lets them fly and evaluates them outside
  RunOptions run{1};            // objective evaluations in parallel (0 = all cores); stop: Ctrl-C
  double failure_cost = 1e300;  // replaces NaN/inf costs, so results never hold NaN
};

// State after an iteration, for progress display and checkpointing. References are valid only
// during the callback.
struct PsoIteration {
  int iteration;                  // 0 = initial swarm
  double best_cost;               // g's cost
  const Eigen::VectorXd& best_x;  // g
  const std::vector<Eigen::VectorXd>& positions;
  const std::vector<double>& costs;  // this iteration's costs (failures replaced)
  long evaluations;                  // objective calls so far
};
// Called after every completed iteration; returning false stops the swarm (status interrupted).
using PsoCallback = std::function<bool(const PsoIteration&)>;

// Optional record of every evaluation (runtime/support/evaluation_journal.hpp), keyed by index =
// iteration * particles + particle, that lets an interrupted swarm resume: because the swarm is
// deterministic given the costs, replaying it with the recorded costs reproduces the same
// positions, and only missing points are evaluated. A recorded position that differs from the
// replayed one (same fingerprint, different objective, box, seed or options: the fingerprint
// should cover all of them) is a ResultsFileError.

// Columns of a journal file for a d-dimensional swarm: cost, x0, ..., x{d-1}.
std::vector<std::string> pso_journal_columns(int dimension);
// The swarm's journal in `results` (constructed with pso_journal_columns(d); not owned, must
// outlive the swarm; pass flush_every = particles to write once per iteration).
EvaluationJournal pso_journal(ResumableResults& results);

// If interrupted before the initial swarm is complete there is no result: best_x is empty,
// best_cost = failure_cost, history is empty and iterations_done = -1.
struct PsoResult {
  Eigen::VectorXd best_x;       // g after the last completed iteration
  double best_cost = 0;         // its cost (finite: failure_cost if every evaluation failed)
  std::vector<double> history;  // best cost after iteration 0, 1, ..., iterations_done
  int iterations_done = 0;      // update iterations completed (history.size() - 1)
  long evaluations = 0;         // objective calls made by this run
  long reused = 0;              // costs taken from the journal instead
  long failed = 0;              // non-finite costs (evaluated or reused)
  Outcome status = Outcome::completed;  // interrupted: signal, interrupted() or callback
};

// Minimises f over the box [lo, hi] (same size d >= 1, lo < hi, finite). Honours
// gait::interrupted(): no new evaluations start, an incomplete iteration is discarded (its
// evaluated points stay in the journal), and the result of the last completed iteration is
// returned with status interrupted. Throws ParameterError for bad options or box.
PsoResult minimize_pso(const PsoObjective& f, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                       const PsoOptions& options = {}, const PsoCallback& callback = {},
                       EvaluationJournal* journal = nullptr);

}  // namespace gait
