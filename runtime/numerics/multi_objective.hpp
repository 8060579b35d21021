// Box-bounded multi-objective minimisation by NSGA-II (pagmo2's nsga2, Deb et al. 2002), for design
// studies whose every evaluation is a simulation of seconds (the prosthesis design study), and the
// Pareto utilities such a study reads its result with.
//
//   * evaluations come in batches: the initial population, then each generation's offspring (one
//     batch of `population` decisions each); the caller evaluates a batch as it likes (threads, MPI
//     ranks), so the search waits on one batch at a time instead of one simulation. pagmo sees the
//     batches through a user-defined batch fitness evaluator (pagmo::bfe), the only way its nsga2
//     evaluates offspring together;
//   * the search runs in the caller's bounds, not in a unit cube: pagmo's crossover (SBX) and
//     mutation (polynomial) already scale every step by the bounds, so a unit cube would change
//     nothing but the rounding, and would move `initial` decisions by a rounding error on the way
//     in and out. (SBX skips a coordinate whose parents differ by less than 1e-14 in absolute
//     terms; only a parameter whose whole range is below ~1e-8 would notice: rescale such a parameter.);
//   * the run depends only on the seed and the objectives' values: the same seed gives the same
//     decisions bit for bit however the batches are evaluated;
//   * the generations are one pagmo evolve, so the run is exactly pagmo's nsga2 of that many
//     generations from that initial population; `stop` and `progress` act between generations
//     from inside it, through the batch evaluator. (Evolving one generation per call would not
//     give that run: nsga2's random engine continues across calls, but each call starts its
//     parents' shuffles afresh from the identity permutation.);
//   * minimisation throughout; the Pareto utilities are pure functions of objective vectors.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

namespace gait {

struct Nsga2Options {
  int population = 20;                 // a multiple of 4, >= 8 (pagmo: >= 5 and a multiple of 4)
  int generations = 9;                 // budget: population * (generations + 1) evaluations
  unsigned seed = 1;                   // the initial population's and (derived from it) the algorithm's
  double crossover_probability = 0.95;  // in [0, 1)
  double crossover_distribution = 10;  // SBX's eta_c, in [1, 100]: larger keeps children nearer their parents
  double mutation_distribution = 20;   // polynomial mutation's eta_m, in [1, 100]
  // The mutation probability per coordinate is 1/n for n decision parameters (one change per child
  // on average), the usual choice.
};

// One objective evaluation: a decision (design parameters) and its objectives.
struct Evaluation {
  std::vector<double> decision, objectives;
};

struct Nsga2Result {
  std::vector<Evaluation> evaluations;  // every evaluation, in the order evaluated: batch after batch
  std::vector<Evaluation> population;   // the final population, in pagmo's order (stopped: the last complete generation's)
  int generations_done = 0;
  bool stopped = false;                 // `stop` returned true before the last generation
};

// Objectives for a batch of decisions: one vector per decision, in the batch's order, each of
// objective_count finite values (map a failed simulation to a finite penalty). The result must
// depend on the decisions only, not on the order or place they are evaluated in.
using BatchObjectives = std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>& decisions)>;

// Minimises objective_count >= 2 objectives over [lower, upper] (lower < upper in every entry).
// The first batch is `initial` (at most `population` decisions, each inside the bounds) followed
// by random decisions, those pagmo's population(problem, bfe, size, seed) draws, so that without
// `initial` the start is exactly pagmo's; then one batch of offspring per generation. `stop`
// (optional) is polled before each generation (not after the last): when it returns true the run
// ends there, with the population of the generation before. `progress` (optional) is called after
// the initial population (generation 0) and after each generation with the population's
// objectives. Both are called on the calling thread, as is `objectives`.
// Throws ParameterError for inconsistent options, bounds or initial decisions (naming the value),
// std::invalid_argument when the batch evaluator breaks its contract (a wrong count or length, a
// non-finite objective), and whatever the evaluator throws.
Nsga2Result minimize_nsga2(const BatchObjectives& objectives, std::size_t objective_count, const std::vector<double>& lower,
                           const std::vector<double>& upper, const Nsga2Options& options,
                           const std::vector<std::vector<double>>& initial = {}, const std::function<bool()>& stop = {},
                           const std::function<void(int generation, const std::vector<std::vector<double>>& population_objectives)>&
                               progress = {});

// The seed minimize_nsga2 gives pagmo's nsga2 for a run's seed (the initial population's): another
// stream, derived from it; for a comparison with pagmo run directly.
unsigned nsga2_algorithm_seed(unsigned seed);

// The objectives of a set of evaluations (e.g. a result's population), in their order.
std::vector<std::vector<double>> objectives_of(const std::vector<Evaluation>& evaluations);

// ---- Pareto utilities (minimisation; every point of a set has the same number of objectives,
// ---- std::invalid_argument otherwise)

// Indices, increasing, of the points no other point dominates (a dominates b: a <= b in every
// objective and < in one). Equal points do not dominate each other, so all copies of a
// non-dominated point are kept.
std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& objectives);
// Whether a dominates b in that sense (pagmo::pareto_dominance).
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

// Zitzler et al. (2003)'s additive epsilon indicator I_eps+(A, B) = max over b in B of min over a in
// A of max_i (a_i - b_i): the smallest amount by which A, shifted down, weakly dominates all of B.
// <= 0 when A weakly dominates B; I(A, A) = 0; not symmetric. A and B non-empty.
double additive_epsilon(const std::vector<std::vector<double>>& A, const std::vector<std::vector<double>>& B);

// The per-objective smallest and largest values of a non-empty set (its ideal and nadir points when
// the set is a front).
struct ObjectiveBox {
  std::vector<double> lower, upper;
};
ObjectiveBox objective_box(const std::vector<std::vector<double>>& points);

// Each objective mapped linearly from [lower_i, upper_i] to [0, 1] (values outside map outside), so
// that fronts are compared on one scale (e.g. by additive_epsilon over the box of their union). An
// objective with lower_i == upper_i maps to 0; lower_i > upper_i is an error.
std::vector<std::vector<double>> normalised(const std::vector<std::vector<double>>& points, const ObjectiveBox& box);

// The study's recommended design: the index of the point of a non-empty front nearest (Euclidean)
// to the ideal point once every objective is normalised to [0, 1] over the front (an objective
// constant over the front contributes 0). Ties go to the lowest index.
std::size_t compromise_point(const std::vector<std::vector<double>>& front);

}  // namespace gait
