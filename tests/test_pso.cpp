// Particle swarm optimisation (paper Eq. 19) on standard test functions, its thread-count
// independence, failure handling, interruption and resumption from a journal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>

#include "runtime/support/parameters.hpp"
#include "runtime/numerics/pso.hpp"
#include "runtime/support/resumable_results.hpp"

namespace {

double sphere(const Eigen::VectorXd& x) { return x.squaredNorm(); }

double rosenbrock(const Eigen::VectorXd& x) {
  double s = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return s;
}

Eigen::VectorXd box(double v, int d = 10) { return Eigen::VectorXd::Constant(d, v); }

bool identical(const gait::PsoResult& a, const gait::PsoResult& b) {
  return a.best_x == b.best_x && a.best_cost == b.best_cost && a.history == b.history;
}

TEST(Pso, Sphere10D) {
  // 30 particles (the paper's swarm) need ~150 iterations for 1e-6 on [-5.12, 5.12]^10 (all of
  // 20 seeds tried; worst 3.5e-8); 200 gives margin. With the paper's 30 iterations the best
  // cost is only ~0.05, which is why fixed points are refined with Ceres afterwards.
  gait::PsoOptions o;
  o.iterations = 200;
  gait::PsoResult r = gait::minimize_pso(sphere, box(-5.12), box(5.12), o);
  EXPECT_EQ(r.status, gait::Outcome::completed);
  EXPECT_LT(r.best_cost, 1e-6);
  EXPECT_LT(r.best_x.norm(), 1e-3);
  EXPECT_EQ(r.iterations_done, 200);
  ASSERT_EQ(r.history.size(), 201u);
  EXPECT_EQ(r.evaluations, 30L * 201);
  for (std::size_t k = 1; k < r.history.size(); ++k) EXPECT_LE(r.history[k], r.history[k - 1]);
  EXPECT_EQ(r.history.back(), r.best_cost);
  EXPECT_EQ(sphere(r.best_x), r.best_cost);
}

TEST(Pso, Rosenbrock10D) {
  // The valley of Rosenbrock needs a much larger budget: 100 particles x 5000 iterations
  // (5e5 evaluations) on [-5, 5]^10 reach < 1e-2 for 19 of seeds 1..20 (the other one stalls in
  // the local minimum near (-1, 1, ..., 1), f = 3.99); 60 x 5000 for 17 of 20, 40 x 3000 for 11.
  gait::PsoOptions o;
  o.particles = 100;
  o.iterations = 5000;
  o.seed = 1;
  gait::PsoResult r = gait::minimize_pso(rosenbrock, box(-5), box(5), o);
  EXPECT_LT(r.best_cost, 1e-2);
  EXPECT_LT((r.best_x - box(1)).cwiseAbs().maxCoeff(), 0.2);
}

TEST(Pso, SameSeedSameResultForAnyThreadCount) {
  gait::PsoOptions o;
  o.iterations = 100;
  o.seed = 42;
  o.run.threads = 1;
  gait::PsoResult one = gait::minimize_pso(rosenbrock, box(-5), box(5), o);
  o.run.threads = 2;
  gait::PsoResult two = gait::minimize_pso(rosenbrock, box(-5), box(5), o);
  o.run.threads = 0;
  gait::PsoResult all = gait::minimize_pso(rosenbrock, box(-5), box(5), o);
  EXPECT_TRUE(identical(one, two));
  EXPECT_TRUE(identical(one, all));
  EXPECT_EQ(one.evaluations, two.evaluations);

  o.seed = 43;
  gait::PsoResult other = gait::minimize_pso(rosenbrock, box(-5), box(5), o);
  EXPECT_NE(other.best_x, one.best_x);
  EXPECT_NE(other.history, one.history);
}

TEST(Pso, NonFiniteCostsNeverReachTheResult) {
  // A "simulation" that fails (NaN) for x0 > 0 or returns inf for x1 > 2; the minimum of the
  // valid region is at c.
  Eigen::VectorXd c = box(0.5, 4);
  c[0] = -1;
  std::atomic<long> calls{0};
  auto f = [&](const Eigen::VectorXd& x) {
    ++calls;
    if (x[0] > 0) return std::numeric_limits<double>::quiet_NaN();
    if (x[1] > 2) return std::numeric_limits<double>::infinity();
    return (x - c).squaredNorm();
  };
  gait::PsoOptions o;
  o.iterations = 100;
  o.run.threads = 2;
  gait::PsoResult r = gait::minimize_pso(f, box(-3, 4), box(3, 4), o);
  EXPECT_TRUE(std::isfinite(r.best_cost));
  EXPECT_LT(r.best_cost, 1e-4);
  EXPECT_LE(r.best_x[0], 0);
  EXPECT_GT(r.failed, 0);
  EXPECT_EQ(calls.load(), r.evaluations);
  for (double h : r.history) EXPECT_TRUE(std::isfinite(h));
  EXPECT_TRUE(r.best_x.allFinite());

  // Everything fails: the result is the finite failure cost, not NaN.
  gait::PsoOptions small;
  small.particles = 5;
  small.iterations = 3;
  gait::PsoResult all_fail = gait::minimize_pso([](const Eigen::VectorXd&) { return std::nan(""); },
                                                box(-1, 2), box(1, 2), small);
  EXPECT_EQ(all_fail.best_cost, small.failure_cost);
  EXPECT_EQ(all_fail.failed, 5 * 4);
  EXPECT_TRUE(all_fail.best_x.allFinite());
}

TEST(Pso, PositionsStayInTheBox) {
  // The unconstrained minimum (10, ...) lies outside the box: the swarm ends on the wall.
  gait::PsoOptions o;
  o.iterations = 50;
  bool inside = true;
  gait::PsoResult r =
      gait::minimize_pso([](const Eigen::VectorXd& x) { return (x - box(10, 3)).squaredNorm(); },
                         box(-1, 3), box(1, 3), o,
                         [&](const gait::PsoIteration& it) {
                           for (const auto& x : it.positions)
                             inside = inside && (x.array() >= -1).all() && (x.array() <= 1).all();
                           return true;
                         });
  EXPECT_TRUE(inside);
  EXPECT_NEAR(r.best_cost, 3 * 81.0, 1e-6);
}

TEST(Pso, CallbackAndInterruptStopTheSwarm) {
  gait::PsoOptions o;
  o.particles = 10;
  std::vector<int> seen;
  gait::PsoResult r =
      gait::minimize_pso(sphere, box(-1), box(1), o, [&](const gait::PsoIteration& it) {
        seen.push_back(it.iteration);
        EXPECT_EQ(it.evaluations, 10L * (it.iteration + 1));
        EXPECT_EQ(it.costs.size(), 10u);
        return it.iteration < 3;  // stop after iteration 3
      });
  EXPECT_EQ(r.status, gait::Outcome::interrupted);
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(r.iterations_done, 3);

  // A real SIGINT in the middle of iteration 4 (evaluations 40..49): that iteration is discarded.
  {
    gait::InterruptGuard guard;
    std::atomic<int> calls{0};
    gait::PsoResult s = gait::minimize_pso(
        [&](const Eigen::VectorXd& x) {
          if (++calls == 45) std::raise(SIGINT);
          return sphere(x);
        },
        box(-1), box(1), o);
    EXPECT_EQ(s.status, gait::Outcome::interrupted);
    EXPECT_EQ(s.iterations_done, 3);
    EXPECT_EQ(s.evaluations, 45);
    EXPECT_TRUE(std::isfinite(s.best_cost));
  }
  gait::clear_interrupt();
}

// The run options' stop predicate (RunOptions::stop, here not the process-wide Ctrl-C flag) ends
// the swarm like an interrupt, between iterations, without touching gait::interrupted().
TEST(Pso, TheRunOptionsStopPredicateEndsTheSwarm) {
  gait::PsoOptions o;
  o.particles = 10;
  std::atomic<int> calls{0};
  o.run.stop = [&] { return calls.load() >= 25; };  // during iteration 2 (evaluations 20..29)
  const gait::PsoResult r = gait::minimize_pso(
      [&](const Eigen::VectorXd& x) {
        ++calls;
        return sphere(x);
      },
      box(-1), box(1), o);
  EXPECT_EQ(r.status, gait::Outcome::interrupted);
  EXPECT_EQ(r.iterations_done, 1);
  EXPECT_FALSE(gait::interrupted());
}

TEST(Pso, ResumesFromJournalToTheSameResult) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gait_pso_journal_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "swarm.csv").string();
  std::filesystem::remove(path);

  gait::PsoOptions o;
  o.iterations = 20;
  o.seed = 7;
  const gait::PsoResult reference = gait::minimize_pso(rosenbrock, box(-5), box(5), o);
  const std::string fp = "rosenbrock10 seed 7 " + gait::fingerprint_hash("30x20 w0.7 c1.5 c1.5");
  const auto columns = gait::pso_journal_columns(10);

  std::atomic<long> calls{0};
  auto counted = [&](const Eigen::VectorXd& x) {
    if (++calls == 100) gait::request_interrupt();  // during iteration 3
    return rosenbrock(x);
  };
  long first = 0;
  {
    gait::ResumableResults journal_file(path, fp, columns, false, o.particles);
    gait::EvaluationJournal journal = gait::pso_journal(journal_file);
    o.run.threads = 2;
    gait::PsoResult partial = gait::minimize_pso(counted, box(-5), box(5), o, {}, &journal);
    EXPECT_EQ(partial.status, gait::Outcome::interrupted);
    EXPECT_EQ(partial.iterations_done, 2);
    first = partial.evaluations;
    EXPECT_GE(first, 100);
  }
  gait::clear_interrupt();
  {
    gait::ResumableResults journal_file(path, fp, columns, false, o.particles);
    EXPECT_EQ(journal_file.resumed(), static_cast<std::size_t>(first));
    gait::EvaluationJournal journal = gait::pso_journal(journal_file);
    o.run.threads = 1;
    gait::PsoResult resumed = gait::minimize_pso(counted, box(-5), box(5), o, {}, &journal);
    EXPECT_EQ(resumed.status, gait::Outcome::completed);
    EXPECT_TRUE(identical(resumed, reference));
    EXPECT_EQ(resumed.reused, first);
    EXPECT_EQ(resumed.evaluations + resumed.reused, 30L * 21);
  }
  // Every point was evaluated exactly once over both runs.
  EXPECT_EQ(calls.load(), 30L * 21);

  // The same journal under a different seed: the positions do not match, which is an error.
  {
    gait::ResumableResults journal_file(path, fp, columns, false, o.particles);
    gait::EvaluationJournal journal = gait::pso_journal(journal_file);
    o.seed = 8;
    EXPECT_THROW(gait::minimize_pso(rosenbrock, box(-5), box(5), o, {}, &journal),
                 gait::ResultsFileError);
  }
  std::filesystem::remove_all(dir);
}

TEST(Pso, RejectsBadOptions) {
  gait::PsoOptions o;
  o.particles = 0;
  EXPECT_THROW(gait::minimize_pso(sphere, box(-1), box(1), o), gait::ParameterError);
  EXPECT_THROW(gait::minimize_pso(sphere, box(1), box(-1)), gait::ParameterError);
  EXPECT_THROW(gait::minimize_pso(sphere, box(-1, 2), box(1, 3)), gait::ParameterError);
  Eigen::VectorXd hi = box(1);
  hi[3] = std::nan("");
  EXPECT_THROW(gait::minimize_pso(sphere, box(-1), hi), gait::ParameterError);
}

}  // namespace
