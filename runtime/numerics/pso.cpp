#include "runtime/numerics/pso.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>

#include "runtime/support/distributed.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {
namespace {

// Top 53 bits -> [0, 1). std::uniform_real_distribution is implementation-defined; this is not.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<std::string> pso_journal_columns(int dimension) {
  std::vector<std::string> c{"cost"};
  for (int j = 0; j < dimension; ++j) c.push_back("x" + std::to_string(j));
  return c;
}

PsoJournal pso_journal(ResumableResults& results) {
  PsoJournal j;
  j.lookup = [&results](long index, const Eigen::VectorXd& x) -> std::optional<double> {
    if (!results.done(index)) return std::nullopt;
    std::vector<std::string> f = results.fields(index);
    if (f.size() != static_cast<std::size_t>(x.size()) + 1)
      throw ResultsFileError("PSO journal '" + results.path() + "' has " +
                             std::to_string(f.size() - 1) + " coordinates, the swarm " +
                             std::to_string(x.size()));
    for (Eigen::Index k = 0; k < x.size(); ++k)
      if (f[k + 1] != format_field(x[k]))
        throw ResultsFileError("PSO journal '" + results.path() + "' point " +
                               std::to_string(index) + " was recorded at another position (" +
                               f[k + 1] + " vs " + format_field(x[k]) + " in x" +
                               std::to_string(k) +
                               "): the fingerprint does not cover a changed "
                               "objective, box, seed or option");
    return std::strtod(f[0].c_str(), nullptr);  // reads nan/inf back too
  };
  j.record = [&results](long index, const Eigen::VectorXd& x, double cost) {
    std::vector<double> v{cost};
    v.insert(v.end(), x.data(), x.data() + x.size());
    results.record(index, v);
  };
  j.flush = [&results] { results.flush(); };
  return j;
}

PsoResult minimize_pso(const PsoObjective& f, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                       const PsoOptions& o, const PsoCallback& callback,
                       const PsoJournal* journal) {
  check_range("PSO particles", o.particles, 1, 1e7);
  check_range("PSO iterations", o.iterations, 0, 1e9);
  check_range("PSO inertia w", o.inertia, 0, 2);
  check_range("PSO c1", o.c1, 0, 10);
  check_range("PSO c2", o.c2, 0, 10);
  check_range("PSO velocity_clamp", o.velocity_clamp, 0, 1e6);
  check_range("PSO failure_cost", o.failure_cost, -1e308, 1e308);
  if (lo.size() == 0 || lo.size() != hi.size())
    throw ParameterError("PSO box: lower and upper bounds must have the same size >= 1 (got " +
                         std::to_string(lo.size()) + " and " + std::to_string(hi.size()) + ")");
  for (Eigen::Index j = 0; j < lo.size(); ++j) {
    check_range("PSO box lower bound " + std::to_string(j), lo[j], -1e300, 1e300);
    check_range("PSO box upper bound " + std::to_string(j), hi[j], -1e300, 1e300);
    if (!(lo[j] < hi[j]))
      throw ParameterError("PSO box component " + std::to_string(j) + ": lower bound " +
                           std::to_string(lo[j]) + " is not below upper bound " +
                           std::to_string(hi[j]));
  }

  const int P = o.particles;
  const Eigen::Index d = lo.size();
  const Eigen::VectorXd range = hi - lo;
  const Eigen::VectorXd vmax = o.velocity_clamp * range;
  std::mt19937_64 rng(o.seed);

  std::vector<Eigen::VectorXd> x(P), v(P, Eigen::VectorXd::Zero(d)), pbest(P);
  std::vector<double> cost(P), pcost(P);
  for (int i = 0; i < P; ++i) {
    x[i].resize(d);
    for (Eigen::Index j = 0; j < d; ++j) x[i][j] = lo[j] + uniform01(rng) * range[j];
  }

  PsoResult result;
  std::atomic<long> evaluations{0}, reused{0}, failed{0};

  // Costs of the current positions; false if interrupted before all were known. Journaled
  // particles are not evaluated again; the others are shared out over threads or MPI ranks
  // (runtime/support/distributed.hpp), and rank 0's costs go to every rank so that all move the swarm alike.
  auto evaluate_swarm = [&](int iteration) {
    auto journal_index = [&](long i) { return static_cast<long>(iteration) * P + i; };
    std::vector<long> todo;
    for (int i = 0; i < P; ++i) {
      std::optional<double> c;
      if (journal && journal->lookup) c = journal->lookup(journal_index(i), x[i]);
      if (c) {
        ++reused;
        cost[i] = *c;
      } else {
        todo.push_back(i);
      }
    }
    bool complete = false;
    try {
      complete = distributed_for(
          todo, o.run.threads,
          [&](long i) -> std::optional<std::string> {
            BytePacker b;
            b.put(f(x[i]));
            return std::move(b.bytes());
          },
          [&](long i, std::string&& bytes) {
            const double c = ByteReader(bytes).get_double();
            ++evaluations;
            if (journal && journal->record) journal->record(journal_index(i), x[i], c);
            cost[i] = c;
          },
          o.run.stop);
    } catch (...) {
      if (journal && journal->flush) journal->flush();  // keep what was evaluated
      throw;
    }
    if (journal && journal->flush) journal->flush();
    BytePacker costs;
    costs.put(cost);
    broadcast_from_root(costs.bytes());
    cost = ByteReader(costs.bytes()).get_doubles();
    for (double& c : cost)
      if (!std::isfinite(c)) {  // Eq. (17) costs are >= 0; a failed stride must never win or poison g
        ++failed;
        c = o.failure_cost;
      }
    return complete;
  };

  auto finish = [&](Outcome status) {
    result.status = status;
    result.evaluations = evaluations.load();
    result.reused = reused.load();
    result.failed = failed.load();
    result.iterations_done = static_cast<int>(result.history.size()) - 1;
    return result;
  };
  auto report = [&](int iteration) {
    if (!callback) return true;
    PsoIteration info{iteration, result.best_cost, result.best_x, x, cost, evaluations.load()};
    return callback(info);
  };

  if (!evaluate_swarm(0)) {
    // Interrupted before the initial swarm was complete: there is no result (see the header).
    result.best_x.resize(0);
    result.best_cost = o.failure_cost;
    return finish(Outcome::interrupted);
  }
  int best = 0;
  for (int i = 0; i < P; ++i) {
    pbest[i] = x[i];
    pcost[i] = cost[i];
    if (cost[i] < cost[best]) best = i;
  }
  result.best_x = x[best];
  result.best_cost = cost[best];
  result.history.push_back(result.best_cost);
  if (!report(0)) return finish(Outcome::interrupted);

  for (int it = 1; it <= o.iterations; ++it) {
    if (agreed_by_root(o.run.stopped())) return finish(Outcome::interrupted);
    // Eq. (19), all random numbers drawn here on the calling thread.
    for (int i = 0; i < P; ++i) {
      for (Eigen::Index j = 0; j < d; ++j) {
        double r1 = uniform01(rng), r2 = uniform01(rng);
        double vij = o.inertia * v[i][j] + o.c1 * r1 * (pbest[i][j] - x[i][j]) +
                     o.c2 * r2 * (result.best_x[j] - x[i][j]);
        if (o.velocity_clamp > 0) vij = std::clamp(vij, -vmax[j], vmax[j]);
        double xij = x[i][j] + vij;
        if (o.clamp_positions && (xij < lo[j] || xij > hi[j])) {
          xij = std::clamp(xij, lo[j], hi[j]);
          vij = 0;  // absorbing wall: do not keep pushing against the box
        }
        v[i][j] = vij;
        x[i][j] = xij;
      }
    }
    if (!evaluate_swarm(it))
      return finish(Outcome::interrupted);  // discard the partial iteration
    // Synchronous update in particle order: independent of evaluation order and thread count.
    for (int i = 0; i < P; ++i) {
      if (cost[i] < pcost[i]) {
        pcost[i] = cost[i];
        pbest[i] = x[i];
      }
      if (cost[i] < result.best_cost) {
        result.best_cost = cost[i];
        result.best_x = x[i];
      }
    }
    result.history.push_back(result.best_cost);
    if (!report(it)) return finish(Outcome::interrupted);
  }
  return finish(Outcome::completed);
}

}  // namespace gait
