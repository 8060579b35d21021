#include "runtime/numerics/cmaes_search.hpp"

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <numeric>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>

#include "runtime/support/distributed.hpp"
#include "runtime/support/evaluation_journal.hpp"
#include "runtime/support/parallel_map.hpp"

namespace gait {

namespace {

constexpr long kIslandStride = 10000000;  // journal index = island * kIslandStride + evaluation

struct SearchContext {
  std::function<double(const std::vector<double>&, std::vector<double>&)> evaluate;
  std::vector<double> lower, upper;
  EvaluationJournal* journal = nullptr;
  int extra = 0;
  std::vector<long> counters;  // per island; each island is evaluated by one thread only
  std::vector<long> island_evaluations, island_resumed;  // per island, likewise
  std::atomic<long> evaluations{0}, resumed{0};          // this process's, for its progress lines

  std::vector<double> to_x(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) x[i] = lower[i] + std::clamp(u[i], 0.0, 1.0) * (upper[i] - lower[i]);
    return x;
  }

  double cost(int island, const std::vector<double>& u) {
    const long index = island * kIslandStride + counters[island]++;
    const std::vector<double> x = to_x(u);
    ++evaluations;
    ++island_evaluations[island];
    if (const auto recorded = journal->replay(index, x)) {
      ++resumed;
      ++island_resumed[island];
      return std::stod((*recorded)[0]);
    }
    std::vector<double> extra_values(extra, 0.0);
    double c = evaluate(x, extra_values);
    if (!std::isfinite(c)) c = 1e300;
    std::vector<double> row{c};
    row.insert(row.end(), extra_values.begin(), extra_values.end());
    row.insert(row.end(), x.begin(), x.end());
    // Rank 0 records every evaluation as it is made, whichever rank runs the island
    // (runtime/support/distributed.hpp; in one process this records at once).
    EvaluationJournal::send(index, row);
    return c;
  }
};

// pagmo's user-defined problem: the unit cube, one objective.
struct UnitCubeProblem {
  std::shared_ptr<SearchContext> context;
  int island = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const { return {context->cost(island, u)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const std::size_t n = context->lower.size();
    return {pagmo::vector_double(n, 0.0), pagmo::vector_double(n, 1.0)};
  }
};

}  // namespace

std::vector<std::string> cmaes_journal_columns(int n, const std::vector<std::string>& extra) {
  std::vector<std::string> c{"cost"};
  c.insert(c.end(), extra.begin(), extra.end());
  for (int i = 0; i < n; ++i) c.push_back("x" + std::to_string(i));
  return c;
}

namespace {

// The unit-cube start u0 of the search; throws std::invalid_argument for inconsistent inputs.
std::vector<double> checked_unit_start(const std::vector<double>& lower, const std::vector<double>& upper,
                                       const std::vector<double>& start, const CmaesOptions& o) {
  const std::size_t n = lower.size();
  if (n == 0 || upper.size() != n || start.size() != n) throw std::invalid_argument("minimize_cmaes: bounds and start sizes differ");
  if (o.islands < 1 || o.population < 5 || o.generations < 1 || !(o.sigma0 > 0) || !(o.start_spread >= 0))
    throw std::invalid_argument("minimize_cmaes: islands >= 1, population >= 5, generations >= 1, sigma0 > 0 needed");
  std::vector<double> u0(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lower[i] < upper[i])) throw std::invalid_argument("minimize_cmaes: lower bound not below upper in entry " + std::to_string(i));
    u0[i] = std::clamp((start[i] - lower[i]) / (upper[i] - lower[i]), 0.0, 1.0);
  }
  return u0;
}

// The independent CMA-ES runs (islands) of one search and what each ended with.
class IslandRuns {
 public:
  IslandRuns(std::shared_ptr<SearchContext> ctx, std::vector<double> u0, const CmaesOptions& o,
             const std::function<void(const std::string&)>& progress)
      : ctx_(std::move(ctx)), u0_(std::move(u0)), o_(o), progress_(progress), best_u_(o.islands),
        best_f_(o.islands, INFINITY), status_(o.islands, Outcome::completed), history_(o.islands),
        t0_(std::chrono::steady_clock::now()) {}

  // One island: the initial population (the start and points spread around it, seeded, so
  // reproducible), then pagmo's CMA-ES generation by generation until done or stopped.
  void run(std::size_t island) {
    const unsigned seed = o_.seed + static_cast<unsigned>(island);
    pagmo::problem prob{UnitCubeProblem{ctx_, static_cast<int>(island)}};
    pagmo::population pop{prob, 0u, seed};
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    pop.push_back(u0_);
    for (int k = 1; k < o_.population; ++k) {
      pagmo::vector_double u = u0_;
      for (double& v : u) v = std::clamp(v + o_.start_spread * normal(rng), 0.0, 1.0);
      pop.push_back(u);
    }
    note_best(island, pop);
    pagmo::cmaes algorithm(1, -1, -1, -1, -1, o_.sigma0, 1e-12, 1e-12, /*memory=*/true, /*force_bounds=*/true, seed);
    for (int g = 1; g <= o_.generations; ++g) {
      if (o_.run.stopped()) {
        status_[island] = Outcome::interrupted;
        return;
      }
      pop = algorithm.evolve(pop);
      note_best(island, pop);
      report_generation(island, g);
    }
  }

  // An island's outcome as bytes (it comes back from the thread or MPI rank that ran it).
  void pack(BytePacker& b, long i) const {
    b.put(static_cast<std::int64_t>(status_[i] == Outcome::interrupted));
    b.put(best_f_[i]);
    b.put(best_u_[i]);
    b.put(history_[i]);
    b.put(static_cast<std::int64_t>(ctx_->island_evaluations[i]));
    b.put(static_cast<std::int64_t>(ctx_->island_resumed[i]));
  }
  void unpack(ByteReader& r, long i) {
    status_[i] = r.get_int() ? Outcome::interrupted : Outcome::completed;
    best_f_[i] = r.get_double();
    best_u_[i] = r.get_doubles();
    history_[i] = r.get_doubles();
    ctx_->island_evaluations[i] = static_cast<long>(r.get_int());
    ctx_->island_resumed[i] = static_cast<long>(r.get_int());
  }

  // The best island's point, every island's history and the counts.
  CmaesResult result() const {
    CmaesResult result;
    result.history = history_;
    for (int i = 0; i < o_.islands; ++i) {
      if (status_[i] == Outcome::interrupted) result.status = Outcome::interrupted;
      if (result.best_island < 0 || best_f_[i] < result.best_cost) result.best_cost = best_f_[i], result.best_island = i;
    }
    result.best_x = ctx_->to_x(best_u_[result.best_island]);
    result.evaluations = std::accumulate(ctx_->island_evaluations.begin(), ctx_->island_evaluations.end(), 0L);
    result.resumed = std::accumulate(ctx_->island_resumed.begin(), ctx_->island_resumed.end(), 0L);
    return result;
  }

 private:
  void note_best(std::size_t island, const pagmo::population& pop) {
    const auto& f = pop.champion_f();
    if (f[0] < best_f_[island]) best_f_[island] = f[0], best_u_[island] = pop.champion_x();
    history_[island].push_back(best_f_[island]);
  }

  void report_generation(std::size_t island, int g) {
    const int done = ++generations_done_;
    if (!progress_) return;
    const int total_generations = o_.islands * o_.generations;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double eta = elapsed / done * (total_generations - done);
    char line[256];
    std::snprintf(line, sizeof line, "search: run %zu generation %d/%d, best cost %.5g, %ld evaluations (%ld from the journal), elapsed %.0f s, ETA %.0f s",
                  island, g, o_.generations, best_f_[island], ctx_->evaluations.load(), ctx_->resumed.load(), elapsed, eta);
    std::lock_guard<std::mutex> lock(print_mutex_);
    progress_(line);
  }

  std::shared_ptr<SearchContext> ctx_;
  const std::vector<double> u0_;
  const CmaesOptions& o_;
  const std::function<void(const std::string&)>& progress_;
  std::vector<pagmo::vector_double> best_u_;
  std::vector<double> best_f_;
  std::vector<Outcome> status_;
  std::vector<std::vector<double>> history_;
  std::mutex print_mutex_;
  std::atomic<int> generations_done_{0};
  const std::chrono::steady_clock::time_point t0_;
};

}  // namespace

CmaesResult minimize_cmaes(const std::function<double(const std::vector<double>&, std::vector<double>&)>& evaluate,
                           const std::vector<double>& lower, const std::vector<double>& upper,
                           const std::vector<double>& start, const CmaesOptions& o, ResumableResults& journal_file,
                           int extra_columns, const std::function<void(const std::string&)>& progress) {
  std::vector<double> u0 = checked_unit_start(lower, upper, start, o);
  // cost, the extra fields, then the decision vector.
  EvaluationJournal journal(journal_file, 1 + static_cast<std::size_t>(extra_columns), lower.size(),
                            "the journal is of another search (use a fresh output folder)");
  auto ctx = std::make_shared<SearchContext>();
  ctx->evaluate = evaluate;
  ctx->lower = lower;
  ctx->upper = upper;
  ctx->journal = &journal;
  ctx->extra = extra_columns;
  ctx->counters.assign(o.islands, 0);
  ctx->island_evaluations.assign(o.islands, 0);
  ctx->island_resumed.assign(o.islands, 0);
  IslandRuns runs(ctx, std::move(u0), o, progress);
  // The islands are the items: one thread or MPI rank runs each (runtime/support/distributed.hpp);
  // an island's outcome comes back as bytes, and its evaluations are journaled on rank 0 as they go.
  std::vector<long> islands(o.islands);
  for (int i = 0; i < o.islands; ++i) islands[i] = i;
  try {
    distributed_for(
        islands, std::min<unsigned>(resolve_thread_count(o.run.threads), o.islands),
        [&](long island) -> std::optional<std::string> {
          runs.run(static_cast<std::size_t>(island));
          BytePacker b;
          runs.pack(b, island);
          return std::move(b.bytes());
        },
        [&](long island, std::string&& bytes) {
          ByteReader r(bytes);
          runs.unpack(r, island);
        },
        {}, journal.receiver());
  } catch (...) {
    journal.flush();
    throw;
  }
  journal.flush();
  // Every rank goes on with rank 0's islands.
  BytePacker all;
  for (long i : islands) runs.pack(all, i);
  broadcast_from_root(all.bytes());
  ByteReader r(all.bytes());
  for (long i : islands) runs.unpack(r, i);
  return runs.result();
}

}  // namespace gait
