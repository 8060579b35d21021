// The NSGA-II search (runtime/numerics/multi_objective.hpp): it reaches known Pareto fronts on a
// small budget; it is pagmo's nsga2 run generation by generation, the same run as one evolve of all
// generations; it is deterministic however a batch is evaluated; it checks its inputs and its
// evaluator by name and stops when asked. Then the Pareto utilities on hand-computed sets.
#include <gtest/gtest.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "runtime/numerics/multi_objective.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"

using namespace gait;

namespace {

using Points = std::vector<std::vector<double>>;
using PointObjectives = std::vector<double> (*)(const std::vector<double>&);

// f1 = |x|^2, f2 = |x - (2, 0, ...)|^2: the front is the segment from the origin to (2, 0, ...),
// f = (t^2, (2 - t)^2) for t in [0, 2], f1 over [0, 4].
std::vector<double> two_spheres(const std::vector<double>& x) {
  double f1 = 0, f2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) f1 += x[i] * x[i], f2 += std::pow(x[i] - (i == 0 ? 2.0 : 0.0), 2);
  return {f1, f2};
}

// ZDT1 (Zitzler, Deb and Thiele 2000) on [0, 1]^n: the front is f2 = 1 - sqrt(f1), f1 in [0, 1],
// where x2 = ... = xn = 0.
std::vector<double> zdt1(const std::vector<double>& x) {
  double tail = 0;
  for (std::size_t i = 1; i < x.size(); ++i) tail += x[i];
  const double g = 1 + 9 * tail / double(x.size() - 1);
  return {x[0], g * (1 - std::sqrt(x[0] / g))};
}

// The smallest distance in objective space from f to a front given as a curve c(u), u in [0, 1],
// sampled finely (sampling error below 1e-4 for the curves here).
template <class Curve>
double distance_to_curve(const std::vector<double>& f, Curve c) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 20000; ++k) {
    const std::vector<double> p = c(k / 20000.0);
    best = std::min(best, std::hypot(f[0] - p[0], f[1] - p[1]));
  }
  return best;
}
double distance_to_two_spheres_front(const std::vector<double>& f) {
  return distance_to_curve(f, [](double u) { return std::vector<double>{4 * u * u, 4 * (1 - u) * (1 - u)}; });
}
double distance_to_zdt1_front(const std::vector<double>& f) {
  return distance_to_curve(f, [](double u) { return std::vector<double>{u * u, 1 - u}; });  // f1 = u^2: even steps near f1 = 0
}

// One decision after the other on the calling thread; records the batch sizes if asked.
BatchObjectives serial(PointObjectives f, std::vector<std::size_t>* batch_sizes = nullptr) {
  return [f, batch_sizes](const Points& decisions) {
    if (batch_sizes) batch_sizes->push_back(decisions.size());
    Points out;
    for (const auto& x : decisions) out.push_back(f(x));
    return out;
  };
}

// The batch on 3 threads, its decisions handed out in a shuffled order (another each batch).
BatchObjectives parallel_shuffled(PointObjectives f) {
  auto shuffler = std::make_shared<std::mt19937>(99);
  return [f, shuffler](const Points& decisions) {
    std::vector<std::size_t> order(decisions.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), *shuffler);
    Points out(decisions.size());
    parallel_for(decisions.size(), 3, [&](std::size_t k) { out[order[k]] = f(decisions[order[k]]); });
    return out;
  };
}

Nsga2Options options(int population, int generations, unsigned seed) {
  Nsga2Options o;
  o.population = population, o.generations = generations, o.seed = seed;
  return o;
}

Points decisions_of(const std::vector<Evaluation>& evaluations) {
  Points out;
  for (const auto& e : evaluations) out.push_back(e.decision);
  return out;
}

// The message of the exception `run` throws as E ("" if none).
template <class E, class Fn>
std::string message_of(Fn run) {
  try {
    run();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

const std::vector<double> kLower2{-5, -5}, kUpper2{5, 5};

}  // namespace

namespace {

// How a final population's front compares with the analytic one (sampled at 2001 points): the
// largest distance of its points (of those with f1 >= f1_from), I_eps+(front, analytic) (how far
// it falls short of covering the whole analytic front), and the share of the analytic f1 extent
// [0, f1_end] it spans.
struct FrontFit {
  double worst_distance = 0, epsilon = 0, extent = 0;
};
template <class Distance, class Curve>
FrontFit fit_of(const Nsga2Result& r, Distance distance, Curve curve, double f1_end, double f1_from = -INFINITY) {
  const Points f = objectives_of(r.population);
  Points front, analytic;
  for (std::size_t i : non_dominated(f)) front.push_back(f[i]);
  for (int k = 0; k <= 2000; ++k) analytic.push_back(curve(k / 2000.0));
  FrontFit fit;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : front) {
    if (p[0] >= f1_from) fit.worst_distance = std::max(fit.worst_distance, distance(p));
    lo = std::min(lo, p[0]), hi = std::max(hi, p[0]);
  }
  fit.epsilon = additive_epsilon(front, analytic);
  fit.extent = (std::min(hi, f1_end) - std::max(lo, 0.0)) / f1_end;
  return fit;
}

std::vector<double> two_spheres_curve(double u) { return {4 * u * u, 4 * (1 - u) * (1 - u)}; }
std::vector<double> zdt1_curve(double u) { return {u * u, 1 - u}; }

}  // namespace

// Seeds 1-10 of a 40 x 30 budget here; the bounds hold with a margin for seeds 1-60 (their worst
// there in the comments). The initial random populations (generations = 0) of those seeds all
// fail the epsilon bound (I_eps+ >= 0.93 for the two spheres, >= 0.42 for ZDT1).
TEST(Nsga2, TwoSpheresIn2DReachTheSegmentFrontAndSpreadOverIt) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Nsga2Result r = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(40, 30, seed));
    ASSERT_EQ(r.evaluations.size(), 40u * 31u);
    const FrontFit fit = fit_of(r, distance_to_two_spheres_front, two_spheres_curve, 4);
    EXPECT_LT(fit.worst_distance, 0.2) << "seed " << seed;  // 5 % of the f1 extent; worst 0.133
    EXPECT_LT(fit.epsilon, 0.2) << "seed " << seed;         // worst 0.146
    EXPECT_GT(fit.extent, 0.9) << "seed " << seed;          // worst 0.974
  }
}

// ZDT1's front is vertical at f1 -> 0: there a point far above it stays non-dominated by having
// the least f1, and NSGA-II keeps that extreme (its crowding distance is infinite), up to 0.6 above
// the front in seeds 1-60; the distance bound is for the points with f1 >= 0.01.
TEST(Nsga2, Zdt1With3ParametersReachesItsFrontAndSpreadsOverIt) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Nsga2Result r = minimize_nsga2(serial(zdt1), 2, {0, 0, 0}, {1, 1, 1}, options(40, 30, seed));
    const FrontFit fit = fit_of(r, distance_to_zdt1_front, zdt1_curve, 1, 0.01);
    EXPECT_LT(fit.worst_distance, 0.04) << "seed " << seed;  // worst 0.019
    EXPECT_LT(fit.epsilon, 0.2) << "seed " << seed;          // worst 0.129
    EXPECT_GT(fit.extent, 0.7) << "seed " << seed;           // worst 0.759
  }
}

namespace {

// pagmo alone, for the comparison below: the same objectives, bounds and batches.
struct TwoSpheresProblem {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return two_spheres(x); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {kLower2, kUpper2}; }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};
struct TwoSpheresBatches {
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    pagmo::vector_double out;
    for (std::size_t i = 0; i < dvs.size(); i += p.get_nx()) {
      const auto f = two_spheres({dvs.begin() + i, dvs.begin() + i + p.get_nx()});
      out.insert(out.end(), f.begin(), f.end());
    }
    return out;
  }
};

pagmo::nsga2 nsga2_as_minimize_nsga2_builds_it(unsigned generations, const Nsga2Options& o) {
  pagmo::nsga2 a(generations, o.crossover_probability, o.crossover_distribution, 1.0 / 2, o.mutation_distribution,
                 nsga2_algorithm_seed(o.seed));
  a.set_bfe(pagmo::bfe{TwoSpheresBatches{}});
  return a;
}

}  // namespace

TEST(Nsga2, IsPagmosInitialPopulationAndOneEvolveOfAllGenerations) {
  const Nsga2Options o = options(16, 12, 5);
  const Nsga2Result r = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, o);
  const pagmo::problem problem{TwoSpheresProblem{}};
  const pagmo::population start(problem, TwoSpheresBatches{}, 16u, o.seed);
  const Points evaluated = decisions_of(r.evaluations);
  EXPECT_EQ(Points(evaluated.begin(), evaluated.begin() + 16), start.get_x());

  // One evolve of 12 generations: the same final population, bit for bit.
  const pagmo::population end = pagmo::algorithm{nsga2_as_minimize_nsga2_builds_it(12, o)}.evolve(start);
  EXPECT_EQ(decisions_of(r.population), end.get_x());
  EXPECT_EQ(objectives_of(r.population), end.get_f());

  // Why one evolve: evolving one generation per call gives another run, whether the algorithm is
  // kept (its random engine continues, but each evolve starts its parents' shuffles from the
  // identity) or made afresh each generation (its engine restarts too: a third run).
  pagmo::population kept = start, fresh = start;
  const pagmo::algorithm one_generation{nsga2_as_minimize_nsga2_builds_it(1, o)};
  for (int g = 0; g < 12; ++g) {
    kept = one_generation.evolve(kept);
    fresh = pagmo::algorithm{nsga2_as_minimize_nsga2_builds_it(1, o)}.evolve(fresh);
  }
  EXPECT_NE(kept.get_x(), end.get_x());
  EXPECT_NE(fresh.get_x(), end.get_x());
  EXPECT_NE(fresh.get_x(), kept.get_x());
}

TEST(Nsga2, TheSameSeedGivesTheSameDecisionsHoweverABatchIsEvaluated) {
  const Nsga2Options o = options(20, 8, 3);
  const Nsga2Result a = minimize_nsga2(serial(zdt1), 2, {0, 0, 0}, {1, 1, 1}, o);
  const Nsga2Result b = minimize_nsga2(serial(zdt1), 2, {0, 0, 0}, {1, 1, 1}, o);
  const Nsga2Result threads = minimize_nsga2(parallel_shuffled(zdt1), 2, {0, 0, 0}, {1, 1, 1}, o);
  ASSERT_EQ(a.evaluations.size(), 20u * 9u);
  EXPECT_EQ(decisions_of(a.evaluations), decisions_of(b.evaluations));
  EXPECT_EQ(decisions_of(a.evaluations), decisions_of(threads.evaluations));
  EXPECT_EQ(objectives_of(a.evaluations), objectives_of(threads.evaluations));
  EXPECT_EQ(decisions_of(a.population), decisions_of(threads.population));

  const Nsga2Result other = minimize_nsga2(serial(zdt1), 2, {0, 0, 0}, {1, 1, 1}, options(20, 8, 4));
  ASSERT_EQ(other.evaluations.size(), a.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i)
    EXPECT_NE(a.evaluations[i].decision, other.evaluations[i].decision) << "evaluation " << i;
}

TEST(Nsga2, EvaluatesOneBatchPerGenerationAndReportsEach) {
  std::vector<std::size_t> batch_sizes;
  std::vector<int> generations_seen;
  Points last_objectives;
  const Nsga2Result r = minimize_nsga2(serial(two_spheres, &batch_sizes), 2, kLower2, kUpper2, options(12, 5, 2), {}, {},
                                       [&](int g, const Points& f) {
                                         generations_seen.push_back(g);
                                         EXPECT_EQ(f.size(), 12u);
                                         last_objectives = f;
                                       });
  EXPECT_EQ(batch_sizes, std::vector<std::size_t>(6, 12));  // the initial population, then 5 generations' offspring
  EXPECT_EQ(generations_seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(r.generations_done, 5);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(last_objectives, objectives_of(r.population));
  // Every final member is one of the evaluations (pagmo keeps the evaluated values).
  for (const auto& member : r.population)
    EXPECT_TRUE(std::any_of(r.evaluations.begin(), r.evaluations.end(), [&](const Evaluation& e) {
      return e.decision == member.decision && e.objectives == member.objectives;
    }));
}

TEST(Nsga2, InitialDecisionsLeadTheFirstBatchAndTheRestArePagmosDraws) {
  const Points initial{{0.5, -1}, {-5, 5}};  // the second on the bounds' corner
  const Nsga2Result r = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(8, 2, 7), initial);
  const Points batch = decisions_of(r.evaluations);
  EXPECT_EQ(batch[0], initial[0]);
  EXPECT_EQ(batch[1], initial[1]);
  const pagmo::population pagmo_start(pagmo::problem{TwoSpheresProblem{}}, TwoSpheresBatches{}, 8u, 7u);
  for (std::size_t i = 2; i < 8; ++i) EXPECT_EQ(batch[i], pagmo_start.get_x()[i - 2]) << "decision " << i;
}

TEST(Nsga2, RefusesBadInputsAndABrokenEvaluatorByName) {
  const auto run = [](int population, const Points& initial = {}) {
    return [=] { minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(population, 2, 1), initial); };
  };
  EXPECT_NE(message_of<ParameterError>(run(6)).find("population 6"), std::string::npos);
  EXPECT_NE(message_of<ParameterError>(run(10)).find("population 10"), std::string::npos);
  EXPECT_NE(message_of<ParameterError>(run(8, {{0, 0}, {5.5, 0}})).find("initial decision 1: parameter 0 = 5.5"), std::string::npos);
  EXPECT_NE(message_of<ParameterError>(run(8, {{0, 0, 0}})).find("initial decision 0 has 3 parameters"), std::string::npos);
  EXPECT_NE(message_of<ParameterError>(run(8, Points(9, {0, 0}))).find("9 initial decisions"), std::string::npos);
  EXPECT_NE(message_of<ParameterError>([] { minimize_nsga2(serial(two_spheres), 2, {-5, 1}, {5, 1}, options(8, 2, 1)); })
                .find("of parameter 1"),
            std::string::npos);
  EXPECT_NE(message_of<ParameterError>([] { minimize_nsga2(serial(two_spheres), 1, kLower2, kUpper2, options(8, 2, 1)); })
                .find("objective_count 1"),
            std::string::npos);

  const auto with = [](BatchObjectives broken) {
    return [=] { minimize_nsga2(broken, 2, kLower2, kUpper2, options(8, 2, 1)); };
  };
  const BatchObjectives one_short = [](const Points& d) { return Points(d.size() - 1, {0, 0}); };
  const BatchObjectives three_each = [](const Points& d) { return Points(d.size(), {0, 0, 0}); };
  const BatchObjectives a_nan = [](const Points& d) {
    Points f(d.size(), {0, 0});
    f[3][1] = std::nan("");
    return f;
  };
  EXPECT_NE(message_of<std::invalid_argument>(with(one_short)).find("returned 7 objective vectors for a batch of 8"), std::string::npos);
  EXPECT_NE(message_of<std::invalid_argument>(with(three_each)).find("3 objectives for decision 0"), std::string::npos);
  EXPECT_NE(message_of<std::invalid_argument>(with(a_nan)).find("non-finite objective 1 (nan) for decision 3"), std::string::npos);
}

TEST(Nsga2, StopsBeforeTheGenerationAfterTheStopTurnsTrue) {
  int last_generation = -1;
  const auto track = [&](int g, const Points&) { last_generation = g; };
  const auto after_3 = [&] { return last_generation >= 3; };
  const Nsga2Result r = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(8, 10, 1), {}, after_3, track);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.generations_done, 3);
  EXPECT_EQ(last_generation, 3);
  EXPECT_EQ(r.evaluations.size(), 8u * 4u);
  // The first three generations are those of an unstopped run.
  const Nsga2Result whole = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(8, 10, 1));
  const Points unstopped = decisions_of(whole.evaluations);
  EXPECT_EQ(decisions_of(r.evaluations), Points(unstopped.begin(), unstopped.begin() + 32));

  // The stopped run's population (recomputed outside pagmo) is that of a run of 3 generations.
  const Nsga2Result three = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(8, 3, 1));
  EXPECT_EQ(decisions_of(r.population), decisions_of(three.population));
  EXPECT_EQ(objectives_of(r.population), objectives_of(three.population));

  const Nsga2Result at_once = minimize_nsga2(serial(two_spheres), 2, kLower2, kUpper2, options(8, 10, 1), {}, [] { return true; });
  EXPECT_TRUE(at_once.stopped);
  EXPECT_EQ(at_once.generations_done, 0);
  EXPECT_EQ(at_once.evaluations.size(), 8u);
  EXPECT_EQ(at_once.population.size(), 8u);
}

TEST(ParetoUtilities, NonDominatedKeepsEqualCopiesAndDropsDominatedPoints) {
  // (3, 3) is dominated by (2, 2), (1, 5) by (1, 4); the two (2, 2) are kept.
  EXPECT_EQ(non_dominated({{1, 4}, {2, 2}, {3, 3}, {2, 2}, {4, 1}, {1, 5}, {0.5, 6}}), (std::vector<std::size_t>{0, 1, 3, 4, 6}));
  // Three objectives: (1, 2, 2) dominates (1, 2, 3) and (2, 2, 3); (2, 1, 3) dominates (2, 2, 3).
  EXPECT_EQ(non_dominated({{1, 2, 3}, {2, 1, 3}, {2, 2, 3}, {1, 2, 2}}), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(non_dominated({{7, 7}}), std::vector<std::size_t>{0});
  EXPECT_TRUE(non_dominated({}).empty());
  EXPECT_THROW(non_dominated({{1, 2}, {1, 2, 3}}), std::invalid_argument);
}

TEST(ParetoUtilities, AdditiveEpsilonOnHandComputedSets) {
  const Points A{{1, 3}, {2, 2}, {3, 1}};
  EXPECT_EQ(additive_epsilon(A, A), 0.0);
  Points shifted = A;  // worse by 0.25 in every objective (exact in binary)
  for (auto& p : shifted)
    for (double& v : p) v += 0.25;
  EXPECT_EQ(additive_epsilon(A, shifted), -0.25);
  EXPECT_EQ(additive_epsilon(shifted, A), 0.25);
  // The max over objectives, and the asymmetry.
  EXPECT_EQ(additive_epsilon({{0, 0}}, {{1, 2}}), -1.0);
  EXPECT_EQ(additive_epsilon({{1, 2}}, {{0, 0}}), 2.0);
  // max over b of min over a: (2, 2) needs 1 from either point of {(1, 3), (3, 1)}; (1.5, 3.5) needs -0.5.
  EXPECT_EQ(additive_epsilon({{1, 3}, {3, 1}}, {{2, 2}, {1.5, 3.5}}), 1.0);
  // and the other way: (1, 3) is covered by (1.5, 3.5) with 0.5, (3, 1) by (2, 2) with 1.
  EXPECT_EQ(additive_epsilon({{2, 2}, {1.5, 3.5}}, {{1, 3}, {3, 1}}), 1.0);
  EXPECT_EQ(additive_epsilon({{2, 2}, {1.5, 3.5}}, {{1, 3}}), 0.5);
  EXPECT_THROW(additive_epsilon({}, A), std::invalid_argument);
  EXPECT_THROW(additive_epsilon({{1, 2, 3}}, A), std::invalid_argument);
}

TEST(ParetoUtilities, NormalisedMapsTheBoxToTheUnitSquare) {
  const ObjectiveBox box = objective_box({{0, 20}, {4, 10}, {2, 15}});
  EXPECT_EQ(box.lower, (std::vector<double>{0, 10}));
  EXPECT_EQ(box.upper, (std::vector<double>{4, 20}));
  EXPECT_EQ(normalised({{1, 15}, {4, 10}, {6, 0}}, box), (Points{{0.25, 0.5}, {1, 0}, {1.5, -1}}));
  EXPECT_EQ(normalised({{1, 3}, {2, 3}}, objective_box({{1, 3}, {2, 3}})), (Points{{0, 0}, {1, 0}}));  // a constant objective: 0
  EXPECT_THROW(normalised({{1, 1}}, ObjectiveBox{{0, 2}, {1, 1}}), std::invalid_argument);
}

TEST(ParetoUtilities, CompromisePointIsNearestTheIdealOnTheNormalisedFront) {
  // Normalised by (4, 10): (0.25, 0.4) at 0.2225 (squared), (0.75, 0.1) at 0.5725, the ends at 1.
  EXPECT_EQ(compromise_point({{0, 10}, {1, 4}, {3, 1}, {4, 0}}), 1u);
  // The same points reordered: the same point.
  EXPECT_EQ(compromise_point({{4, 0}, {3, 1}, {0, 10}, {1, 4}}), 3u);
  // A tie, both at 0.3125: the lower index.
  EXPECT_EQ(compromise_point({{0, 1}, {0.5, 0.25}, {0.25, 0.5}, {1, 0}}), 1u);
  // A constant objective contributes nothing: the smallest first objective.
  EXPECT_EQ(compromise_point({{2, 5}, {0, 5}, {1, 5}}), 1u);
  EXPECT_EQ(compromise_point({{3, 3}}), 0u);
  EXPECT_THROW(compromise_point({}), std::invalid_argument);
}
