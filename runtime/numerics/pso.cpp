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

EvaluationJournal pso_journal(ResumableResults& results) {
  // cost, then the position: the decision vector from column 1 on.
  return EvaluationJournal(results, 1, results.columns().size() - 1,
                           "the fingerprint does not cover a changed objective, box, seed or option");
}

namespace {

void check_pso_problem(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const PsoOptions& o) {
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
}

// The swarm of Eq. (19): positions, velocities, each particle's best and the swarm's best g.
class Swarm {
 public:
  Swarm(const PsoObjective& f, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const PsoOptions& o,
        EvaluationJournal* journal)
      : f_(f), lo_(lo), hi_(hi), o_(o), journal_(journal), P_(o.particles), d_(lo.size()), range_(hi - lo),
        vmax_(o.velocity_clamp * range_), rng_(o.seed), x_(P_), v_(P_, Eigen::VectorXd::Zero(d_)), pbest_(P_),
        cost_(P_), pcost_(P_) {
    for (int i = 0; i < P_; ++i) {  // the initial swarm, uniform in the box
      x_[i].resize(d_);
      for (Eigen::Index j = 0; j < d_; ++j) x_[i][j] = lo_[j] + uniform01(rng_) * range_[j];
    }
  }

  // Costs of the current positions; false if interrupted before all were known. Journaled
  // particles are not evaluated again; the others are shared out over threads or MPI ranks
  // (runtime/support/distributed.hpp), and rank 0's costs go to every rank so that all move the
  // swarm alike.
  bool evaluate(int iteration) {
    auto journal_index = [&](long i) { return static_cast<long>(iteration) * P_ + i; };
    std::vector<long> todo;
    for (int i = 0; i < P_; ++i) {
      std::optional<std::vector<std::string>> recorded;
      if (journal_) recorded = journal_->replay(journal_index(i), std::vector<double>(x_[i].data(), x_[i].data() + d_));
      if (recorded) {
        ++reused_;
        cost_[i] = std::strtod((*recorded)[0].c_str(), nullptr);  // reads nan/inf back too
      } else {
        todo.push_back(i);
      }
    }
    bool complete = false;
    try {
      complete = distributed_for(
          todo, o_.run.threads,
          [&](long i) -> std::optional<std::string> {
            BytePacker b;
            b.put(f_(x_[i]));
            return std::move(b.bytes());
          },
          [&](long i, std::string&& bytes) {
            const double c = ByteReader(bytes).get_double();
            ++evaluations_;
            if (journal_) {
              std::vector<double> row{c};
              row.insert(row.end(), x_[i].data(), x_[i].data() + d_);
              journal_->record(journal_index(i), row);
            }
            cost_[i] = c;
          },
          o_.run.stop);
    } catch (...) {
      if (journal_) journal_->flush();  // keep what was evaluated
      throw;
    }
    if (journal_) journal_->flush();
    BytePacker costs;
    costs.put(cost_);
    broadcast_from_root(costs.bytes());
    cost_ = ByteReader(costs.bytes()).get_doubles();
    for (double& c : cost_)
      if (!std::isfinite(c)) {  // Eq. (17) costs are >= 0; a failed stride must never win or poison g
        ++failed_;
        c = o_.failure_cost;
      }
    return complete;
  }

  // After the initial swarm's costs: each particle's best is itself, g the lowest.
  void start_bests(PsoResult& result) {
    int best = 0;
    for (int i = 0; i < P_; ++i) {
      pbest_[i] = x_[i];
      pcost_[i] = cost_[i];
      if (cost_[i] < cost_[best]) best = i;
    }
    result.best_x = x_[best];
    result.best_cost = cost_[best];
  }

  // Eq. (19), all random numbers drawn here on the calling thread.
  void move(const Eigen::VectorXd& g) {
    for (int i = 0; i < P_; ++i) {
      for (Eigen::Index j = 0; j < d_; ++j) {
        double r1 = uniform01(rng_), r2 = uniform01(rng_);
        double vij = o_.inertia * v_[i][j] + o_.c1 * r1 * (pbest_[i][j] - x_[i][j]) + o_.c2 * r2 * (g[j] - x_[i][j]);
        if (o_.velocity_clamp > 0) vij = std::clamp(vij, -vmax_[j], vmax_[j]);
        double xij = x_[i][j] + vij;
        if (o_.clamp_positions && (xij < lo_[j] || xij > hi_[j])) {
          xij = std::clamp(xij, lo_[j], hi_[j]);
          vij = 0;  // absorbing wall: do not keep pushing against the box
        }
        v_[i][j] = vij;
        x_[i][j] = xij;
      }
    }
  }

  // Synchronous update in particle order: independent of evaluation order and thread count.
  void update_bests(PsoResult& result) {
    for (int i = 0; i < P_; ++i) {
      if (cost_[i] < pcost_[i]) {
        pcost_[i] = cost_[i];
        pbest_[i] = x_[i];
      }
      if (cost_[i] < result.best_cost) {
        result.best_cost = cost_[i];
        result.best_x = x_[i];
      }
    }
  }

  bool report(const PsoCallback& callback, int iteration, const PsoResult& result) const {
    if (!callback) return true;
    PsoIteration info{iteration, result.best_cost, result.best_x, x_, cost_, evaluations_.load()};
    return callback(info);
  }

  PsoResult& finish(PsoResult& result, Outcome status) const {
    result.status = status;
    result.evaluations = evaluations_.load();
    result.reused = reused_.load();
    result.failed = failed_.load();
    result.iterations_done = static_cast<int>(result.history.size()) - 1;
    return result;
  }

 private:
  const PsoObjective& f_;
  const Eigen::VectorXd &lo_, &hi_;
  const PsoOptions& o_;
  EvaluationJournal* journal_;
  const int P_;
  const Eigen::Index d_;
  const Eigen::VectorXd range_, vmax_;
  std::mt19937_64 rng_;
  std::vector<Eigen::VectorXd> x_, v_, pbest_;
  std::vector<double> cost_, pcost_;
  std::atomic<long> evaluations_{0}, reused_{0}, failed_{0};
};

}  // namespace

PsoResult minimize_pso(const PsoObjective& f, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                       const PsoOptions& o, const PsoCallback& callback, EvaluationJournal* journal) {
  check_pso_problem(lo, hi, o);
  Swarm swarm(f, lo, hi, o, journal);
  PsoResult result;
  if (!swarm.evaluate(0)) {
    // Interrupted before the initial swarm was complete: there is no result (see the header).
    result.best_x.resize(0);
    result.best_cost = o.failure_cost;
    return swarm.finish(result, Outcome::interrupted);
  }
  swarm.start_bests(result);
  result.history.push_back(result.best_cost);
  if (!swarm.report(callback, 0, result)) return swarm.finish(result, Outcome::interrupted);
  for (int it = 1; it <= o.iterations; ++it) {
    if (agreed_by_root(o.run.stopped())) return swarm.finish(result, Outcome::interrupted);
    swarm.move(result.best_x);
    if (!swarm.evaluate(it)) return swarm.finish(result, Outcome::interrupted);  // discard the partial iteration
    swarm.update_bests(result);
    result.history.push_back(result.best_cost);
    if (!swarm.report(callback, it, result)) return swarm.finish(result, Outcome::interrupted);
  }
  return swarm.finish(result, Outcome::completed);
}

}  // namespace gait
