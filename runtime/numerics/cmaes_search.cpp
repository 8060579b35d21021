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
#include "runtime/support/parallel_map.hpp"

namespace gait {

namespace {

constexpr long kIslandStride = 10000000;  // journal index = island * kIslandStride + evaluation

struct SearchContext {
  std::function<double(const std::vector<double>&, std::vector<double>&)> evaluate;
  std::vector<double> lower, upper;
  ResumableResults* journal = nullptr;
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
    if (journal->done(index)) {
      const std::vector<std::string> f = journal->fields(index);
      for (std::size_t i = 0; i < x.size(); ++i)
        if (f[1 + extra + i] != format_field(x[i]))
          throw ResultsFileError(journal->path() + ": evaluation " + std::to_string(index) +
                                 " was of another decision vector: the journal is of another search (use a fresh output folder)");
      ++resumed;
      ++island_resumed[island];
      return std::stod(f[0]);
    }
    std::vector<double> extra_values(extra, 0.0);
    double c = evaluate(x, extra_values);
    if (!std::isfinite(c)) c = 1e300;
    std::vector<double> row{c};
    row.insert(row.end(), extra_values.begin(), extra_values.end());
    row.insert(row.end(), x.begin(), x.end());
    // Rank 0 records every evaluation as it is made, whichever rank runs the island
    // (runtime/support/distributed.hpp; in one process this records at once).
    BytePacker record;
    record.put(static_cast<std::int64_t>(index));
    record.put(row);
    report_to_root(record.bytes());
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

CmaesResult minimize_cmaes(const std::function<double(const std::vector<double>&, std::vector<double>&)>& evaluate,
                           const std::vector<double>& lower, const std::vector<double>& upper,
                           const std::vector<double>& start, const CmaesOptions& o, ResumableResults& journal,
                           int extra_columns, const std::function<void(const std::string&)>& progress) {
  const std::size_t n = lower.size();
  if (n == 0 || upper.size() != n || start.size() != n) throw std::invalid_argument("minimize_cmaes: bounds and start sizes differ");
  if (o.islands < 1 || o.population < 5 || o.generations < 1 || !(o.sigma0 > 0) || !(o.start_spread >= 0))
    throw std::invalid_argument("minimize_cmaes: islands >= 1, population >= 5, generations >= 1, sigma0 > 0 needed");
  auto ctx = std::make_shared<SearchContext>();
  ctx->evaluate = evaluate;
  ctx->lower = lower;
  ctx->upper = upper;
  ctx->journal = &journal;
  ctx->extra = extra_columns;
  ctx->counters.assign(o.islands, 0);
  std::vector<double> u0(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lower[i] < upper[i])) throw std::invalid_argument("minimize_cmaes: lower bound not below upper in entry " + std::to_string(i));
    u0[i] = std::clamp((start[i] - lower[i]) / (upper[i] - lower[i]), 0.0, 1.0);
  }

  CmaesResult result;
  result.history.assign(o.islands, {});
  std::vector<pagmo::vector_double> best_u(o.islands);
  std::vector<double> best_f(o.islands, INFINITY);
  std::vector<Outcome> status(o.islands, Outcome::completed);
  std::mutex print_mutex;
  std::atomic<int> generations_done{0};
  const auto t0 = std::chrono::steady_clock::now();
  const int total_generations = o.islands * o.generations;

  ctx->island_evaluations.assign(o.islands, 0);
  ctx->island_resumed.assign(o.islands, 0);
  // The islands are the items: one thread or MPI rank runs each (runtime/support/distributed.hpp); an
  // island's outcome comes back as bytes, and its evaluations are journaled on rank 0 as they go.
  auto run_island = [&](std::size_t island) {
    const unsigned seed = o.seed + static_cast<unsigned>(island);
    pagmo::problem prob{UnitCubeProblem{ctx, static_cast<int>(island)}};
    pagmo::population pop{prob, 0u, seed};
    // The initial population: the start and points spread around it (seeded, so reproducible).
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    pop.push_back(u0);
    for (int k = 1; k < o.population; ++k) {
      pagmo::vector_double u = u0;
      for (double& v : u) v = std::clamp(v + o.start_spread * normal(rng), 0.0, 1.0);
      pop.push_back(u);
    }
    auto note_best = [&] {
      const auto& f = pop.champion_f();
      if (f[0] < best_f[island]) best_f[island] = f[0], best_u[island] = pop.champion_x();
      result.history[island].push_back(best_f[island]);
    };
    note_best();
    pagmo::cmaes algorithm(1, -1, -1, -1, -1, o.sigma0, 1e-12, 1e-12, /*memory=*/true, /*force_bounds=*/true, seed);
    for (int g = 1; g <= o.generations; ++g) {
      if (o.run.stopped()) {
        status[island] = Outcome::interrupted;
        return;
      }
      pop = algorithm.evolve(pop);
      note_best();
      const int done = ++generations_done;
      if (progress) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = elapsed / done * (total_generations - done);
        char line[256];
        std::snprintf(line, sizeof line, "search: run %zu generation %d/%d, best cost %.5g, %ld evaluations (%ld from the journal), elapsed %.0f s, ETA %.0f s",
                      island, g, o.generations, best_f[island], ctx->evaluations.load(), ctx->resumed.load(), elapsed, eta);
        std::lock_guard<std::mutex> lock(print_mutex);
        progress(line);
      }
    }
  };
  std::vector<long> islands(o.islands);
  for (int i = 0; i < o.islands; ++i) islands[i] = i;
  auto pack_island = [&](BytePacker& b, long i) {
    b.put(static_cast<std::int64_t>(status[i] == Outcome::interrupted));
    b.put(best_f[i]);
    b.put(best_u[i]);
    b.put(result.history[i]);
    b.put(static_cast<std::int64_t>(ctx->island_evaluations[i]));
    b.put(static_cast<std::int64_t>(ctx->island_resumed[i]));
  };
  auto unpack_island = [&](ByteReader& r, long i) {
    status[i] = r.get_int() ? Outcome::interrupted : Outcome::completed;
    best_f[i] = r.get_double();
    best_u[i] = r.get_doubles();
    result.history[i] = r.get_doubles();
    ctx->island_evaluations[i] = static_cast<long>(r.get_int());
    ctx->island_resumed[i] = static_cast<long>(r.get_int());
  };
  try {
    distributed_for(
        islands, std::min<unsigned>(resolve_thread_count(o.run.threads), o.islands),
        [&](long island) -> std::optional<std::string> {
          run_island(static_cast<std::size_t>(island));
          BytePacker b;
          pack_island(b, island);
          return std::move(b.bytes());
        },
        [&](long island, std::string&& bytes) {
          ByteReader r(bytes);
          unpack_island(r, island);
        },
        {},
        [&](std::string&& bytes) {
          ByteReader r(bytes);
          const long index = static_cast<long>(r.get_int());
          journal.record(index, r.get_doubles());
        });
  } catch (...) {
    journal.flush();
    throw;
  }
  journal.flush();
  // Every rank goes on with rank 0's islands.
  BytePacker all;
  for (long i : islands) pack_island(all, i);
  broadcast_from_root(all.bytes());
  ByteReader r(all.bytes());
  for (long i : islands) unpack_island(r, i);
  for (int i = 0; i < o.islands; ++i) {
    if (status[i] == Outcome::interrupted) result.status = Outcome::interrupted;
    if (result.best_island < 0 || best_f[i] < result.best_cost) result.best_cost = best_f[i], result.best_island = i;
  }
  result.best_x = ctx->to_x(best_u[result.best_island]);
  result.evaluations = std::accumulate(ctx->island_evaluations.begin(), ctx->island_evaluations.end(), 0L);
  result.resumed = std::accumulate(ctx->island_resumed.begin(), ctx->island_resumed.end(), 0L);
  return result;
}

}  // namespace gait
