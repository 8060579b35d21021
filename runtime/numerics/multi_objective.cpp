#include "runtime/numerics/multi_objective.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/rng.hpp>
#include <pagmo/utils/generic.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "runtime/support/parameters.hpp"

namespace gait {

namespace {

using Points = std::vector<std::vector<double>>;

// Thrown by the batch evaluator when `stop` asks for it: the way out of pagmo's evolve between two
// generations. Never leaves minimize_nsga2.
struct StopRequested {};

// One search's state, shared by the problem and the batch evaluator that pagmo copies: the
// caller's evaluator, its contract checked, every evaluation recorded as it is made; and, once the
// initial population is in, the run generation by generation as seen from inside pagmo's single
// evolve (see offspring()).
struct SearchState {
  const BatchObjectives* objectives = nullptr;
  std::size_t objective_count = 0;
  const std::function<bool()>* stop = nullptr;
  const std::function<void(int, const Points&)>* progress = nullptr;
  std::vector<Evaluation> evaluations;
  bool in_generations = false;
  int generation = 0;           // the last generation completed
  Points population_x, population_f;  // the population after it, as nsga2 holds it

  Points evaluate(const Points& decisions) {
    Points f = (*objectives)(decisions);
    check_batch(decisions.size(), f);
    for (std::size_t i = 0; i < decisions.size(); ++i) evaluations.push_back({decisions[i], f[i]});
    return f;
  }

  std::vector<Evaluation> population() const {
    std::vector<Evaluation> out(population_x.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {population_x[i], population_f[i]};
    return out;
  }

  void begin_generations(const pagmo::population& initial) {
    population_x = initial.get_x(), population_f = initial.get_f();
    in_generations = true;
    if (*progress) (*progress)(0, population_f);
  }

  // One generation's offspring: `stop` is polled before they are evaluated (the previous
  // generation is complete then); after, the new population is the one nsga2 selects next, the
  // best N of the parents followed by the offspring by pagmo's select_best_N_mo (nsga2.cpp's own
  // step, recomputed here for `progress` and for a stopped run; the tests check it against the
  // population pagmo returns).
  Points offspring(const Points& decisions) {
    if (*stop && (*stop)()) throw StopRequested{};
    Points f = evaluate(decisions);
    Points all_x = population_x, all_f = population_f;
    all_x.insert(all_x.end(), decisions.begin(), decisions.end());
    all_f.insert(all_f.end(), f.begin(), f.end());
    const auto best = pagmo::select_best_N_mo(all_f, population_x.size());
    for (std::size_t i = 0; i < best.size(); ++i) population_x[i] = all_x[best[i]], population_f[i] = all_f[best[i]];
    ++generation;
    if (*progress) (*progress)(generation, population_f);
    return f;
  }

  // A wrong shape would be misread by pagmo as other decisions' objectives, a NaN would make its
  // non-dominated sorting meaningless: both stop the search, naming the offending entry.
  void check_batch(std::size_t batch_size, const Points& f) const {
    const std::string who = "minimize_nsga2: the batch evaluator returned ";
    if (f.size() != batch_size)
      throw std::invalid_argument(who + std::to_string(f.size()) + " objective vectors for a batch of " +
                                  std::to_string(batch_size) + " decisions");
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f[i].size() != objective_count)
        throw std::invalid_argument(who + std::to_string(f[i].size()) + " objectives for decision " + std::to_string(i) +
                                    " of its batch, objective_count is " + std::to_string(objective_count));
      for (std::size_t k = 0; k < f[i].size(); ++k)
        if (!std::isfinite(f[i][k]))
          throw std::invalid_argument(who + "a non-finite objective " + std::to_string(k) + " (" + std::to_string(f[i][k]) +
                                      ") for decision " + std::to_string(i) +
                                      " of its batch (map a failed evaluation to a finite penalty)");
    }
  }
};

// pagmo's flat batch layout (decision after decision) to one vector per decision, and back.
Points split(const pagmo::vector_double& flat, std::size_t width) {
  Points rows(flat.size() / width);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].assign(flat.begin() + i * width, flat.begin() + (i + 1) * width);
  return rows;
}

pagmo::vector_double joined(const Points& rows) {
  pagmo::vector_double flat;
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  return flat;
}

// pagmo's user-defined problem: the caller's box and objectives. nsga2 with a batch evaluator
// never calls fitness(); pagmo requires it, and it goes through the same state.
struct BoxProblem {
  std::shared_ptr<SearchState> state;
  std::vector<double> lower, upper;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return state->evaluate({x})[0]; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
  pagmo::vector_double::size_type get_nobj() const { return state->objective_count; }
};

// pagmo's user-defined batch fitness evaluator: a batch of decisions to the caller's evaluator,
// first the initial population's, then one generation's offspring per call.
struct CallerBatches {
  std::shared_ptr<SearchState> state;
  pagmo::vector_double operator()(const pagmo::problem& problem, const pagmo::vector_double& decisions) const {
    const Points x = split(decisions, problem.get_nx());
    return joined(state->in_generations ? state->offspring(x) : state->evaluate(x));
  }
  std::string get_name() const { return "the caller's batch evaluator"; }
};

std::string value_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void check_options(const Nsga2Options& o, std::size_t objective_count) {
  const std::string who = "minimize_nsga2: ";
  if (o.population < 8 || o.population % 4 != 0)
    throw ParameterError(who + "population " + std::to_string(o.population) + " must be a multiple of 4 and at least 8");
  if (o.generations < 0) throw ParameterError(who + "generations " + std::to_string(o.generations) + " must be >= 0");
  if (objective_count < 2)
    throw ParameterError(who + "objective_count " + std::to_string(objective_count) + ": NSGA-II needs at least 2 objectives");
  if (!(o.crossover_probability >= 0 && o.crossover_probability < 1))
    throw ParameterError(who + "crossover_probability " + value_text(o.crossover_probability) + " must be in [0, 1)");
  if (!(o.crossover_distribution >= 1 && o.crossover_distribution <= 100))
    throw ParameterError(who + "crossover_distribution " + value_text(o.crossover_distribution) + " must be in [1, 100]");
  if (!(o.mutation_distribution >= 1 && o.mutation_distribution <= 100))
    throw ParameterError(who + "mutation_distribution " + value_text(o.mutation_distribution) + " must be in [1, 100]");
}

void check_bounds(const std::vector<double>& lower, const std::vector<double>& upper) {
  if (lower.empty() || upper.size() != lower.size())
    throw ParameterError("minimize_nsga2: " + std::to_string(lower.size()) + " lower and " + std::to_string(upper.size()) +
                         " upper bounds (one each per decision parameter, at least one)");
  for (std::size_t i = 0; i < lower.size(); ++i)
    if (!(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i]))
      throw ParameterError("minimize_nsga2: bounds [" + value_text(lower[i]) + ", " + value_text(upper[i]) + "] of parameter " +
                           std::to_string(i) + ": finite and lower < upper needed");
}

void check_initial(const std::vector<std::vector<double>>& initial, const std::vector<double>& lower,
                   const std::vector<double>& upper, int population) {
  if (initial.size() > static_cast<std::size_t>(population))
    throw ParameterError("minimize_nsga2: " + std::to_string(initial.size()) + " initial decisions for a population of " +
                         std::to_string(population));
  for (std::size_t d = 0; d < initial.size(); ++d) {
    if (initial[d].size() != lower.size())
      throw ParameterError("minimize_nsga2: initial decision " + std::to_string(d) + " has " + std::to_string(initial[d].size()) +
                           " parameters, the bounds " + std::to_string(lower.size()));
    for (std::size_t i = 0; i < lower.size(); ++i)
      if (!(initial[d][i] >= lower[i] && initial[d][i] <= upper[i]))
        throw ParameterError("minimize_nsga2: initial decision " + std::to_string(d) + ": parameter " + std::to_string(i) + " = " +
                             value_text(initial[d][i]) + " is outside its bounds [" + value_text(lower[i]) + ", " +
                             value_text(upper[i]) + "]");
  }
}

// The initial population, evaluated in one batch: `initial`, then the random decisions pagmo's
// population(problem, bfe, size, seed) would draw (batch_random_decision_vector with the
// population's engine, std::mt19937 seeded by `seed`), of which the first size - |initial|.
pagmo::population initial_population(const pagmo::problem& problem, const pagmo::bfe& batches, int size, unsigned seed,
                                     const std::vector<std::vector<double>>& initial) {
  static_assert(std::is_same<pagmo::detail::random_engine_type, std::mt19937>::value,
                "the initial draws replicate pagmo's population engine");
  std::mt19937 engine(seed);
  const std::size_t random_count = static_cast<std::size_t>(size) - initial.size();
  std::vector<std::vector<double>> decisions = initial;
  for (auto& x : split(pagmo::batch_random_decision_vector(problem, random_count, engine), problem.get_nx()))
    decisions.push_back(std::move(x));
  const std::vector<std::vector<double>> f = split(batches(problem, joined(decisions)), problem.get_nf());
  pagmo::population pop(problem, 0u, seed);
  for (std::size_t i = 0; i < decisions.size(); ++i) pop.push_back(decisions[i], f[i]);
  return pop;
}

std::vector<Evaluation> population_evaluations(const pagmo::population& pop) {
  std::vector<Evaluation> out(pop.size());
  for (std::size_t i = 0; i < pop.size(); ++i) out[i] = {pop.get_x()[i], pop.get_f()[i]};
  return out;
}

}  // namespace

// Another stream than the initial population's (which the same seed would repeat number for
// number), yet a function of the one seed the caller gives.
unsigned nsga2_algorithm_seed(unsigned seed) {
  std::seed_seq sequence{seed, 0x6e736761u};  // "nsga"
  unsigned out[1];
  sequence.generate(out, out + 1);
  return out[0];
}

Nsga2Result minimize_nsga2(const BatchObjectives& objectives, std::size_t objective_count, const std::vector<double>& lower,
                           const std::vector<double>& upper, const Nsga2Options& o,
                           const std::vector<std::vector<double>>& initial, const std::function<bool()>& stop,
                           const std::function<void(int, const std::vector<std::vector<double>>&)>& progress) {
  check_options(o, objective_count);
  check_bounds(lower, upper);
  check_initial(initial, lower, upper, o.population);
  auto state = std::make_shared<SearchState>();
  state->objectives = &objectives, state->objective_count = objective_count;
  state->stop = &stop, state->progress = &progress;
  const pagmo::problem problem{BoxProblem{state, lower, upper}};
  const pagmo::bfe batches{CallerBatches{state}};

  pagmo::population pop = initial_population(problem, batches, o.population, o.seed, initial);
  state->begin_generations(pop);
  Nsga2Result result;
  // One evolve of all generations, stop and progress acting from inside it (SearchState::offspring):
  // evolving one generation per call would give another run, because nsga2's evolve starts its
  // parents' shuffles afresh from the identity at every call (its random engine does continue).
  if (o.generations > 0) {
    pagmo::nsga2 nsga2(static_cast<unsigned>(o.generations), o.crossover_probability, o.crossover_distribution,
                       1.0 / static_cast<double>(lower.size()), o.mutation_distribution, nsga2_algorithm_seed(o.seed));
    nsga2.set_bfe(batches);
    try {
      pop = pagmo::algorithm{nsga2}.evolve(pop);
    } catch (const StopRequested&) {
      result.stopped = true;
    }
  }
  result.generations_done = state->generation;
  result.evaluations = std::move(state->evaluations);
  // A completed run's population is pagmo's own; a stopped run's the last one recomputed.
  result.population = result.stopped ? state->population() : population_evaluations(pop);
  return result;
}

std::vector<std::vector<double>> objectives_of(const std::vector<Evaluation>& evaluations) {
  std::vector<std::vector<double>> out;
  out.reserve(evaluations.size());
  for (const auto& e : evaluations) out.push_back(e.objectives);
  return out;
}

namespace {

// Every point has the same number (>= 1) of objectives; `what` names the set in the message.
void check_points(const std::vector<std::vector<double>>& points, const std::string& what) {
  for (const auto& p : points)
    if (p.empty() || p.size() != points[0].size())
      throw std::invalid_argument(what + ": points with " + std::to_string(points[0].size()) + " and " +
                                  std::to_string(p.size()) + " objectives");
}

}  // namespace

std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& objectives) {
  check_points(objectives, "non_dominated");
  // pagmo's sorting needs two points at least; one point is its own front.
  if (objectives.size() < 2) return std::vector<std::size_t>(objectives.size(), 0);
  const auto sorting = pagmo::fast_non_dominated_sorting(objectives);  // kept: the fronts refer into it
  const auto& first_front = std::get<0>(sorting)[0];
  std::vector<std::size_t> front(first_front.begin(), first_front.end());
  std::sort(front.begin(), front.end());
  return front;
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b) { return pagmo::pareto_dominance(a, b); }

double additive_epsilon(const std::vector<std::vector<double>>& A, const std::vector<std::vector<double>>& B) {
  if (A.empty() || B.empty()) throw std::invalid_argument("additive_epsilon: an empty set");
  std::vector<std::vector<double>> both = A;
  both.insert(both.end(), B.begin(), B.end());
  check_points(both, "additive_epsilon");
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& b : B) {
    double nearest = std::numeric_limits<double>::infinity();  // the smallest shift for which some a covers b
    for (const auto& a : A) {
      double shift = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < a.size(); ++i) shift = std::max(shift, a[i] - b[i]);
      nearest = std::min(nearest, shift);
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

ObjectiveBox objective_box(const std::vector<std::vector<double>>& points) {
  if (points.empty()) throw std::invalid_argument("objective_box: an empty set");
  check_points(points, "objective_box");
  ObjectiveBox box{points[0], points[0]};
  for (const auto& p : points)
    for (std::size_t i = 0; i < p.size(); ++i) box.lower[i] = std::min(box.lower[i], p[i]), box.upper[i] = std::max(box.upper[i], p[i]);
  return box;
}

std::vector<std::vector<double>> normalised(const std::vector<std::vector<double>>& points, const ObjectiveBox& box) {
  check_points(points, "normalised");
  const std::size_t m = box.lower.size();
  if (box.upper.size() != m || (!points.empty() && points[0].size() != m))
    throw std::invalid_argument("normalised: the box and the points have different numbers of objectives");
  for (std::size_t i = 0; i < m; ++i)
    if (!(box.lower[i] <= box.upper[i]))
      throw std::invalid_argument("normalised: objective " + std::to_string(i) + "'s range [" + value_text(box.lower[i]) + ", " +
                                  value_text(box.upper[i]) + "] is reversed");
  std::vector<std::vector<double>> out = points;
  for (auto& p : out)
    for (std::size_t i = 0; i < m; ++i) {
      const double width = box.upper[i] - box.lower[i];
      p[i] = width > 0 ? (p[i] - box.lower[i]) / width : 0.0;
    }
  return out;
}

std::size_t compromise_point(const std::vector<std::vector<double>>& front) {
  if (front.empty()) throw std::invalid_argument("compromise_point: an empty front");
  // After normalising over the front its ideal point is the origin.
  const std::vector<std::vector<double>> unit = normalised(front, objective_box(front));
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < unit.size(); ++j) {
    double squared = 0;
    for (double v : unit[j]) squared += v * v;
    if (squared < best_distance) best_distance = squared, best = j;
  }
  return best;
}

}  // namespace gait
