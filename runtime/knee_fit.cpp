#include "runtime/knee_fit.hpp"

#include <ceres/ceres.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "runtime/interrupt.hpp"
#include "runtime/parallel_map.hpp"
#include "runtime/resumable_results.hpp"

namespace gait {

namespace {

// The fit's simulations, numbered in the (deterministic) order the fit asks for them: the grid
// 0..g^2-1, the start g^2, then three per Ceres evaluation (base, +log k, +log c). With a journal
// each one is looked up first and recorded after it ran, so a resumed fit replays the same numbers.
class KneeRuns {
 public:
  KneeRuns(const ProsthesisExperiment& e, const KneeFitOptions& o, const std::vector<double>& target)
      : e_(e), o_(o) {
    if (o.journal_path.empty()) return;
    std::string config = "fit_knee v1; start " + format_field(o.k_start) + " " + format_field(o.c_start) + "; bounds " +
                         format_field(o.k_min) + " " + format_field(o.k_max) + " " + format_field(o.c_min) + " " +
                         format_field(o.c_max) + "; cycles " + std::to_string(o.cycles) + "; iterations " +
                         std::to_string(o.max_iterations) + "; step " + format_field(o.relative_step) + "; grid " +
                         std::to_string(o.grid_points) + " x " + format_field(o.grid_span) + "; target";
    for (double v : target) config += " " + format_field(v);
    std::vector<std::string> columns = {"k", "c", "ok"};
    for (std::size_t i = 0; i < target.size(); ++i) columns.push_back("knee_" + std::to_string(i));
    journal_ = std::make_unique<ResumableResults>(
        o.journal_path, "fit_knee v1 " + fingerprint_hash(config + "; " + e.fingerprint()), columns, o.journal_overwrite);
  }

  // Knee curve of run `index` at (k, c); nullopt if the simulation failed (journaled as such) or
  // the fit was interrupted before it started (not journaled: rerun, it is simulated then).
  std::optional<std::vector<double>> knee(long index, double k, double c) {
    if (journal_ && journal_->done(index)) {
      const std::vector<std::string> f = journal_->fields(index);
      if (f[0] != format_field(k) || f[1] != format_field(c))
        throw ResultsFileError(o_.journal_path + ": run " + std::to_string(index) + " was k = " + f[0] + ", c = " + f[1] +
                               ", this fit asks for k = " + format_field(k) + ", c = " + format_field(c) +
                               " (delete the journal to start afresh)");
      ++reused;
      if (f[2] != "1") return std::nullopt;
      std::vector<double> knee;
      for (std::size_t i = 3; i < f.size(); ++i) knee.push_back(std::stod(f[i]));
      return knee;
    }
    if (interrupted()) return std::nullopt;
    const ProsthesisRun run = e_.simulate(k, c, o_.cycles, 200);
    const int count = ++simulated;
    if (o_.on_simulation) {
      std::lock_guard<std::mutex> lock(callback_mutex_);
      o_.on_simulation(count);
    }
    if (journal_) {
      std::vector<std::string> f = {format_field(k), format_field(c), run.ok() ? "1" : "0"};
      for (std::size_t i = 0; i < run.knee_model.size() && run.ok(); ++i) f.push_back(format_field(run.knee_model[i]));
      while (f.size() < journal_->columns().size()) f.push_back("nan");
      journal_->record(index, f);
    }
    if (!run.ok()) return std::nullopt;
    return run.knee_model;
  }
  void flush() {
    if (journal_) journal_->flush();
  }

  std::atomic<int> simulated{0}, reused{0};

 private:
  const ProsthesisExperiment& e_;
  const KneeFitOptions& o_;
  std::unique_ptr<ResumableResults> journal_;
  std::mutex callback_mutex_;
};

// Residuals knee_model - target for parameters (log k, log c); failed simulations make Ceres'
// evaluation fail (it then shortens the step) instead of feeding it non-finite numbers.
class KneeCost : public ceres::CostFunction {
 public:
  KneeCost(KneeRuns& runs, long first_index, const KneeFitOptions& o, const std::vector<double>& target)
      : runs_(runs), next_index_(first_index), o_(o), target_(target) {
    set_num_residuals(static_cast<int>(target.size()));
    mutable_parameter_block_sizes()->push_back(2);
  }

  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const double lk = params[0][0], lc = params[0][1];
    const int runs = jacobians && jacobians[0] ? 3 : 1;
    std::vector<std::vector<double>> knees(runs);
    std::vector<char> ok(runs, 0);
    const long first = next_index_;
    next_index_ += 3;  // three numbers per evaluation, used or not: the numbering stays fixed
    // Ceres often asks twice for the same point (a candidate with its Jacobian, then the accepted
    // point's residuals, then its Jacobian again): curves already simulated at this point are
    // reused. The simulation is deterministic, so a reused curve is the one a rerun would give,
    // to the bit; the index numbering above is unaffected (a reused run leaves its number unused).
    Known& known = known_at(lk, lc);
    std::vector<std::size_t> missing;
    for (int i = 0; i < runs; ++i) {
      if (known.curve[i]) {
        knees[i] = *known.curve[i];
        ok[i] = 1;
      } else {
        missing.push_back(static_cast<std::size_t>(i));
      }
    }
    parallel_for(missing.size(), o_.threads, [&](std::size_t job) {
      const std::size_t i = missing[job];
      const double k = std::exp(lk + (i == 1 ? o_.relative_step : 0));
      const double c = std::exp(lc + (i == 2 ? o_.relative_step : 0));
      if (auto knee = runs_.knee(first + static_cast<long>(i), k, c)) {
        knees[i] = std::move(*knee);
        ok[i] = 1;
      }
    });
    for (std::size_t i : missing)
      if (ok[i]) known.curve[i] = knees[i];
    for (char f : ok)
      if (!f) return false;
    const std::size_t n = target_.size();
    for (std::size_t i = 0; i < n; ++i) residuals[i] = knees[0][i] - target_[i];
    if (runs == 3)
      for (std::size_t i = 0; i < n; ++i) {
        jacobians[0][2 * i] = (knees[1][i] - knees[0][i]) / o_.relative_step;
        jacobians[0][2 * i + 1] = (knees[2][i] - knees[0][i]) / o_.relative_step;
      }
    return true;
  }

 private:
  KneeRuns& runs_;
  // The curves simulated at one point (log k, log c): base, +log k, +log c.
  struct Known {
    double lk, lc;
    std::optional<std::vector<double>> curve[3];
  };
  Known& known_at(double lk, double lc) const {
    for (Known& k : known_)
      if (k.lk == lk && k.lc == lc) return k;
    if (known_.size() == 8) known_.pop_front();  // Ceres returns to recent points only
    known_.push_back(Known{lk, lc, {}});
    return known_.back();
  }

  mutable long next_index_;  // Ceres evaluates serially (num_threads 1)
  mutable std::deque<Known> known_;
  const KneeFitOptions& o_;
  const std::vector<double>& target_;
};

// The cost history, and on a terminal a progress line over the iteration budget (the ETA is that
// of the whole budget; Levenberg-Marquardt usually stops earlier).
class Progress : public ceres::IterationCallback {
 public:
  Progress(bool print, int max_iterations, std::vector<double>& history)
      : history_(history), line_(print ? std::make_unique<ProgressReporter>("fit: iteration", max_iterations) : nullptr) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    history_.push_back(s.cost);
    if (line_ && s.iteration > 0) {
      char detail[64];
      std::snprintf(detail, sizeof detail, "cost %.6g", s.cost);
      line_->advance(1, detail);
    }
    return interrupted() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<double>& history_;
  std::unique_ptr<ProgressReporter> line_;
};

}  // namespace

KneeFitResult fit_knee(const ProsthesisExperiment& experiment, const KneeFitOptions& o, std::vector<double> target) {
  check_range("k start [N/m]", o.k_start, o.k_min, o.k_max);
  check_range("c start [N s/m]", o.c_start, o.c_min, o.c_max);
  if (target.empty()) target = experiment.cycle().column("knee_angle");
  if (target.size() != experiment.cycle().t.size())
    throw ParameterError("knee target has " + std::to_string(target.size()) + " samples, the cycle has " +
                         std::to_string(experiment.cycle().t.size()));
  const auto t0 = std::chrono::steady_clock::now();
  KneeFitResult result;
  KneeRuns runs(experiment, o, target);
  const auto stop_interrupted = [&] {
    runs.flush();
    result.interrupted = true;
    result.k = o.k_start, result.c = o.c_start;
    result.simulations = runs.simulated.load();
    result.reused_simulations = runs.reused.load();
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  double x[2] = {std::log(o.k_start), std::log(o.c_start)};
  const int g = o.grid_points > 1 ? o.grid_points : 0;
  if (g > 1) {
    auto sse = [&](long index, double k, double c) {
      const auto knee = runs.knee(index, k, c);
      if (!knee) return static_cast<double>(INFINITY);
      double s = 0;
      for (std::size_t i = 0; i < target.size(); ++i) s += ((*knee)[i] - target[i]) * ((*knee)[i] - target[i]);
      return s;
    };
    auto node = [&](double start, int i, double lo, double hi) {
      const double v = start * std::pow(o.grid_span, -1.0 + 2.0 * i / (g - 1));
      return std::min(hi, std::max(lo, v));
    };
    std::unique_ptr<ProgressReporter> grid_line = o.progress ? std::make_unique<ProgressReporter>("fit: start grid", g * g) : nullptr;
    const std::vector<double> costs = parallel_map<double>(g * g, o.threads, [&](std::size_t idx) {
      const double cost = sse(static_cast<long>(idx), node(o.k_start, static_cast<int>(idx) / g, o.k_min, o.k_max),
                              node(o.c_start, static_cast<int>(idx) % g, o.c_min, o.c_max));
      if (grid_line) grid_line->advance();
      return cost;
    });
    grid_line.reset();
    double best = sse(g * g, o.k_start, o.c_start);
    if (interrupted()) return stop_interrupted();
    for (int idx = 0; idx < g * g; ++idx)
      if (costs[idx] < best) {
        best = costs[idx];
        x[0] = std::log(node(o.k_start, idx / g, o.k_min, o.k_max));
        x[1] = std::log(node(o.c_start, idx % g, o.c_min, o.c_max));
      }
    if (o.progress)
      std::fprintf(stderr, "fit: grid of %d simulations, best start k = %.0f N/m, c = %.0f N s/m\n", g * g,
                   std::exp(x[0]), std::exp(x[1]));
  }
  ceres::Problem problem;
  auto* cost = new KneeCost(runs, g * g + 1, o, target);
  problem.AddResidualBlock(cost, nullptr, x);
  problem.SetParameterLowerBound(x, 0, std::log(o.k_min));
  problem.SetParameterUpperBound(x, 0, std::log(o.k_max));
  problem.SetParameterLowerBound(x, 1, std::log(o.c_min));
  problem.SetParameterUpperBound(x, 1, std::log(o.c_max));
  ceres::Solver::Options so;
  so.max_num_iterations = o.max_iterations;
  so.linear_solver_type = ceres::DENSE_QR;
  // The simulation is accurate to about 1e-7 relative (CVODE tolerances): tighter stopping
  // criteria only chase integration noise.
  so.function_tolerance = 1e-6;
  so.parameter_tolerance = 1e-5;
  so.logging_type = ceres::SILENT;
  Progress progress(o.progress, o.max_iterations, result.cost_history);
  so.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (interrupted()) return stop_interrupted();
  result.report = summary.BriefReport();
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result.k = std::exp(x[0]);
  result.c = std::exp(x[1]);
  result.c_over_k = result.c / result.k;

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;  // pseudo-inverse if the problem is rank-deficient
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  result.se_k = result.se_c = NAN;
  const double dof = static_cast<double>(target.size()) - 2;
  if (covariance.Compute(blocks, &problem)) {
    double cov[4];
    covariance.GetCovarianceBlock(x, x, cov);
    const double s2 = 2 * summary.final_cost / dof;
    result.se_k = result.k * std::sqrt(cov[0] * s2);
    result.se_c = result.c * std::sqrt(cov[3] * s2);
  }
  runs.flush();
  result.best = experiment.simulate(result.k, result.c, o.cycles);
  result.rms_deg = std::sqrt(2 * summary.final_cost / target.size()) * 180 / M_PI;
  result.simulations = runs.simulated.load() + 1;
  result.reused_simulations = runs.reused.load();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace gait
