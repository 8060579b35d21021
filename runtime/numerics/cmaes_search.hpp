// Box-bounded minimisation by CMA-ES (pagmo2's cmaes, Hansen 2006), journaled and parallel, for
// searches whose every evaluation is a simulation (the human-like gait search, apps/search_gait).
//
//   * the search runs in the unit cube (each coordinate scaled to its bounds), so one step size
//     suits parameters of any unit;
//   * `islands` independent CMA-ES runs (seeds seed, seed + 1, ...) from the start point, one per
//     thread: pagmo's cmaes evaluates a generation one individual at a time, so the parallelism is
//     across runs; each run depends only on its seed, so the result is the same for any number of
//     threads;
//   * every evaluation goes to the journal (ResumableResults, index = island x 10^7 + evaluation
//     number, with its decision vector), so an interrupted search resumes: the runs replay their
//     (deterministic) sequence and take the journaled costs instead of simulating again;
//   * progress after each generation of each run: generation, best cost, evaluations, ETA.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "runtime/support/interrupt.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

struct CmaesOptions {
  int islands = 2;             // independent runs
  int population = 16;         // lambda, per run and generation
  int generations = 50;        // per run
  double sigma0 = 0.15;        // initial step, as a fraction of each parameter's range
  double start_spread = 0.02;  // the initial population: the start and normal points this far around it (unit cube)
  unsigned seed = 1;
  RunOptions run;              // threads: 0 = all cores (never more than islands); stop: Ctrl-C
};

struct CmaesResult {
  Outcome status = Outcome::completed;
  std::vector<double> best_x;
  double best_cost = 0;
  int best_island = -1;
  long evaluations = 0;        // this process's new evaluations plus those taken from the journal
  long resumed = 0;            // of which taken from the journal
  // best cost so far after each generation, per island ([island][generation]; entry 0 = initial population)
  std::vector<std::vector<double>> history;
};

// Journal columns for a search of dimension n: cost, extra columns, then x0 ... x(n-1).
std::vector<std::string> cmaes_journal_columns(int n, const std::vector<std::string>& extra);

// Minimises cost(x) over [lower, upper] from `start`. `evaluate` returns the cost and fills the
// extra journal fields (as many as `extra` columns of the journal); it must be thread safe and
// deterministic. `progress` (optional) gets one line per generation of each island.
CmaesResult minimize_cmaes(const std::function<double(const std::vector<double>&, std::vector<double>& extra)>& evaluate,
                           const std::vector<double>& lower, const std::vector<double>& upper,
                           const std::vector<double>& start, const CmaesOptions& options, ResumableResults& journal,
                           int extra_columns, const std::function<void(const std::string&)>& progress = {});

}  // namespace gait
