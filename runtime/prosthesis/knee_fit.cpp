#include "runtime/prosthesis/knee_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "runtime/prosthesis/knee_fit_stages.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/evaluation_journal.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

namespace knee_fit_detail {

// Step of a parameter's value, relative to its scale (the value, or the fit_range width), in the
// difference quotients of the sensitivity right-hand side.
constexpr double kSensitivityStep = 3e-4;

// The fit's simulations, numbered in the (deterministic) order the fit asks for them: the grid
// first, then the start, then 1 + p per Ceres evaluation (the base and one per free parameter),
// then each profile side and the landscape in ranges of their own. With a journal each one is
// looked up first and recorded after it ran, so a resumed fit replays the same numbers.
class KneeRuns {
 public:
  KneeRuns(const std::vector<const ProsthesisExperiment*>& e, const std::vector<FreeParameter>& free,
           const KneeFitOptions& o, const std::vector<double>& target, const std::vector<char>& in_window,
           bool from_nested)
      : e_(e), free_(free), o_(o), target_(target), in_window_(in_window) {
    if (o.journal_path.empty()) return;
    std::string config = "fit_knee v2; free";
    for (const FreeParameter& f : free)
      config += " " + f.t.name + " from " + format_field(f.start) + " in [" + format_field(f.lower) + ", " +
                format_field(f.upper) + "]";
    config += "; cycles " + std::to_string(o.cycles) + "; iterations " + std::to_string(o.max_iterations) + "/" +
              std::to_string(o.profile_max_iterations) + "; step " + format_field(o.relative_step) + "; grid " +
              std::to_string(o.grid_points) + " x " + format_field(o.grid_span) + "; derivatives " +
              (o.sensitivities ? "sensitivities" : "differences") + "; target";
    if (o.phase_window != std::make_pair(0.0, 1.0))
      config = "window " + format_field(o.phase_window.first) + " to " + format_field(o.phase_window.second) + "; " + config;
    if (from_nested) config = "also from the nested k, c optimum; " + config;  // its run takes a number
    for (double v : target) config += " " + format_field(v);
    for (const ProsthesisExperiment* x : e) config += "; " + x->fingerprint();
    std::vector<std::string> columns;
    for (const FreeParameter& f : free) columns.push_back(f.t.name);
    columns.push_back("ok");
    for (std::size_t i = 0; i < target.size(); ++i) columns.push_back("knee_" + std::to_string(i));
    // Rows are a few kB (the knee curves) and the file is rewritten on each flush: every 8 runs
    // keeps a long fit's journal writes small; an interrupted fit flushes before it returns.
    journal_file_ = std::make_unique<ResumableResults>(o.journal_path, "fit_knee v2 " + fingerprint_hash(config),
                                                       columns, o.journal_overwrite, 8);
    // The free parameters' values lead each row: the decision vector.
    journal_ = std::make_unique<EvaluationJournal>(*journal_file_, 0, free.size(), "delete the journal to start afresh");
  }

  // The knee curves of run `index` (all experiments' last cycles, concatenated) at the values of
  // the free parameters; nullopt if a simulation failed (journaled as such) or the fit was
  // interrupted before it started (not journaled: rerun, it is simulated then).
  std::optional<std::vector<double>> knee(long index, const std::vector<double>& values) {
    std::vector<std::string> given;
    for (double v : values) given.push_back(format_field(v));
    if (const auto f = journal_ ? journal_->replay(index, values) : std::nullopt) {
      ++reused;
      if ((*f)[values.size()] != "1") return std::nullopt;
      std::vector<double> knee;
      for (std::size_t i = values.size() + 1; i < f->size(); ++i) knee.push_back(std::stod((*f)[i]));
      return knee;
    }
    if (o_.run.stopped()) return std::nullopt;
    ParameterValues named;
    for (std::size_t i = 0; i < values.size(); ++i) named.push_back({free_[i].t.name, values[i]});
    std::vector<double> knee;
    bool ok = true;
    for (const ProsthesisExperiment* e : e_) {
      const ProsthesisRun run = e->simulate(named, o_.cycles, 200);
      if (!run.ok()) {
        ok = false;
        break;
      }
      knee.insert(knee.end(), run.knee_model.begin(), run.knee_model.end());
    }
    count_simulation();
    if (ok) outside_window_as_target(knee);
    if (journal_) {
      std::vector<std::string> f = given;
      f.push_back(ok ? "1" : "0");
      for (std::size_t i = 0; i < knee.size() && ok; ++i) f.push_back(format_field(knee[i]));
      while (f.size() < journal_file_->columns().size()) f.push_back("nan");
      journal_->record(index, f);
    }
    if (!ok) return std::nullopt;
    return knee;
  }
  // The knee curves at u and their derivatives with respect to u (one column per free parameter)
  // by CVODES forward sensitivities; not journaled (a resumed fit simulates these again, to the
  // same numbers). nullopt if a simulation failed or the fit was interrupted.
  std::optional<std::pair<std::vector<double>, std::vector<std::vector<double>>>> knee_and_jacobian(
      const std::vector<double>& u) {
    if (o_.run.stopped()) return std::nullopt;
    ParameterValues named, steps;
    std::vector<double> chain;  // d value / d u
    for (std::size_t i = 0; i < u.size(); ++i) {
      const FreeParameter& f = free_[i];
      const double value = f.value(u[i]);
      const double scale = f.log_scale ? value : f.upper - f.lower;
      named.push_back({f.t.name, value});
      // The sensitivity right-hand side's difference quotient: sqrt(rtol)-sized steps, as CVODES'
      // own DQ takes; 1e-7 of the value let the mount's sensitivity error test collapse the step.
      const double h = kSensitivityStep * scale;
      steps.push_back({f.t.name, value + h <= f.upper ? h : -h});  // inside the fit_range
      chain.push_back(scale);
    }
    std::pair<std::vector<double>, std::vector<std::vector<double>>> out;
    out.second.assign(u.size(), {});
    for (const ProsthesisExperiment* e : e_) {
      std::vector<std::vector<double>> d;
      const ProsthesisRun run = e->simulate_with_derivatives(named, steps, o_.cycles, 200, d);
      if (!run.ok()) return std::nullopt;
      out.first.insert(out.first.end(), run.knee_model.begin(), run.knee_model.end());
      for (std::size_t i = 0; i < u.size(); ++i)
        for (double v : d[i]) out.second[i].push_back(v * chain[i]);
    }
    outside_window_as_target(out.first);
    for (std::size_t r = 0; r < in_window_.size(); ++r)
      if (!in_window_[r])
        for (auto& column : out.second) column[r] = 0;
    count_simulation();
    return out;
  }

  std::optional<std::vector<double>> knee_at_u(long index, const std::vector<double>& u) {
    std::vector<double> values;
    for (std::size_t i = 0; i < u.size(); ++i) values.push_back(free_[i].value(u[i]));
    return knee(index, values);
  }
  void flush() {
    if (journal_) journal_->flush();
  }

  std::atomic<int> simulated{0}, reused{0};

 private:
  // Samples outside the fitted phase window take the target's value: their residual and its
  // derivatives are zero, so they do not count (KneeFitOptions::phase_window).
  void outside_window_as_target(std::vector<double>& knee) const {
    for (std::size_t r = 0; r < in_window_.size() && r < knee.size(); ++r)
      if (!in_window_[r]) knee[r] = target_[r];
  }
  void count_simulation() {
    const int count = ++simulated;
    if (o_.on_simulation) {
      std::lock_guard<std::mutex> lock(callback_mutex_);
      o_.on_simulation(count);
    }
  }

  const std::vector<const ProsthesisExperiment*>& e_;
  const std::vector<FreeParameter>& free_;
  const KneeFitOptions& o_;
  const std::vector<double>& target_;
  const std::vector<char>& in_window_;
  std::unique_ptr<ResumableResults> journal_file_;
  std::unique_ptr<EvaluationJournal> journal_;
  std::mutex callback_mutex_;
};

// Residuals knee_model - target over p one-value parameter blocks (the fitted coordinates u), so
// that a profile can hold one of them constant; Ceres asks for no Jacobian of a constant block and
// none is simulated. Failed simulations make Ceres' evaluation fail (it then shortens the step)
// instead of feeding it non-finite numbers.
class KneeCost : public ceres::CostFunction {
 public:
  KneeCost(KneeRuns& runs, long* next_index, const std::vector<FreeParameter>& free, const KneeFitOptions& o,
           const std::vector<double>& target, unsigned threads)
      : runs_(runs), next_index_(next_index), free_(free), o_(o), target_(target), threads_(threads),
        p_(static_cast<int>(free.size())) {
    set_num_residuals(static_cast<int>(target.size()));
    for (int i = 0; i < p_; ++i) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    std::vector<double> u(p_);
    for (int i = 0; i < p_; ++i) u[i] = params[i][0];
    std::vector<int> runs = {0};  // 0: the base; 1 + i: u_i + step
    for (int i = 0; jacobians && i < p_; ++i)
      if (jacobians[i]) runs.push_back(1 + i);
    std::vector<std::vector<double>> knees(p_ + 1);
    std::vector<char> ok(p_ + 1, 0);
    const long first = *next_index_;
    *next_index_ += 1 + p_;  // 1 + p numbers per evaluation, used or not: the numbering stays fixed
    // Ceres often asks twice for the same point (a candidate with its Jacobian, then the accepted
    // point's residuals, then its Jacobian again): curves already simulated at this point are
    // reused. The simulation is deterministic, so a reused curve is the one a rerun would give,
    // to the bit; the index numbering above is unaffected (a reused run leaves its number unused).
    Known& known = known_at(u);
    if (o_.sensitivities && runs.size() > 1) {  // the Jacobian from one run with sensitivities
      if (!known.jacobian) {
        auto with = runs_.knee_and_jacobian(u);
        if (!with) return false;
        if (!known.curve[0]) known.curve[0] = std::move(with->first);
        known.jacobian = std::move(with->second);
      }
      const std::size_t n = target_.size();
      for (std::size_t i = 0; i < n; ++i) residuals[i] = (*known.curve[0])[i] - target_[i];
      for (int r : runs)
        if (r > 0) std::copy(known.jacobian->at(r - 1).begin(), known.jacobian->at(r - 1).end(), jacobians[r - 1]);
      return true;
    }
    std::vector<int> missing;
    for (int r : runs) {
      if (known.curve[r]) {
        knees[r] = *known.curve[r];
        ok[r] = 1;
      } else {
        missing.push_back(r);
      }
    }
    // Forward differences, backward at the upper bound (the fit_range holds every simulation).
    std::vector<double> step(p_);
    for (int i = 0; i < p_; ++i) step[i] = u[i] + o_.relative_step <= free_[i].u_upper() ? o_.relative_step : -o_.relative_step;
    parallel_for(missing.size(), threads_, [&](std::size_t job) {
      const int r = missing[job];
      std::vector<double> shifted = u;
      if (r > 0) shifted[r - 1] += step[r - 1];
      if (auto knee = runs_.knee_at_u(first + r, shifted)) {
        knees[r] = std::move(*knee);
        ok[r] = 1;
      }
    });
    for (int r : missing)
      if (ok[r]) known.curve[r] = knees[r];
    for (int r : runs)
      if (!ok[r]) return false;
    const std::size_t n = target_.size();
    for (std::size_t i = 0; i < n; ++i) residuals[i] = knees[0][i] - target_[i];
    for (int r : runs)
      if (r > 0)
        for (std::size_t i = 0; i < n; ++i) jacobians[r - 1][i] = (knees[r][i] - knees[0][i]) / step[r - 1];
    return true;
  }

 private:
  // The curves simulated at one point u: base and one per perturbed parameter.
  struct Known {
    std::vector<double> u;
    std::vector<std::optional<std::vector<double>>> curve;
    std::optional<std::vector<std::vector<double>>> jacobian;  // d curve / d u_i (sensitivities)
  };
  Known& known_at(const std::vector<double>& u) const {
    for (Known& k : known_)
      if (k.u == u) return k;
    if (known_.size() == 8) known_.pop_front();  // Ceres returns to recent points only
    known_.push_back(Known{u, std::vector<std::optional<std::vector<double>>>(p_ + 1), std::nullopt});
    return known_.back();
  }

  KneeRuns& runs_;
  long* next_index_;  // Ceres evaluates serially (num_threads 1)
  const std::vector<FreeParameter>& free_;
  mutable std::deque<Known> known_;
  const KneeFitOptions& o_;
  const std::vector<double>& target_;
  unsigned threads_;
  int p_;
};

// The cost and path history, and on a terminal a progress line over the iteration budget (the ETA
// is that of the whole budget; Levenberg-Marquardt usually stops earlier).
class Progress : public ceres::IterationCallback {
 public:
  Progress(const RunOptions& run, int max_iterations, const std::vector<FreeParameter>& free, const std::vector<double>& u,
           std::vector<double>& history, std::vector<std::vector<double>>& path)
      : run_(run), free_(free), u_(u), history_(history), path_(path),
        line_(run.progress ? std::make_unique<ProgressReporter>("fit: iteration", max_iterations) : nullptr) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    history_.push_back(s.cost);
    std::vector<double> values;
    for (std::size_t i = 0; i < free_.size(); ++i) values.push_back(free_[i].value(u_[i]));
    path_.push_back(values);
    if (line_ && s.iteration > 0) {
      char detail[64];
      std::snprintf(detail, sizeof detail, "cost %.6g", s.cost);
      line_->advance(1, detail);
    }
    return run_.stopped() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const RunOptions& run_;
  const std::vector<FreeParameter>& free_;
  const std::vector<double>& u_;  // the parameter blocks (updated every iteration)
  std::vector<double>& history_;
  std::vector<std::vector<double>>& path_;
  std::unique_ptr<ProgressReporter> line_;
};

struct Solved {
  std::vector<double> u;
  double cost = INFINITY;
  ceres::Solver::Summary summary;
};

// Levenberg-Marquardt from u over the free parameters, those of `fixed` held at their value.
Solved solve(KneeCost& cost, const std::vector<FreeParameter>& free, std::vector<double> u,
             const std::vector<bool>& fixed, int max_iterations, ceres::IterationCallback* callback = nullptr,
             std::vector<double>* live_u = nullptr) {
  const int p = static_cast<int>(free.size());
  std::vector<double>& x = live_u ? *live_u : u;
  x = u;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // its cache serves the covariance after the fit
  ceres::Problem problem(po);
  std::vector<double*> blocks;
  for (int i = 0; i < p; ++i) blocks.push_back(&x[i]);
  problem.AddResidualBlock(&cost, nullptr, blocks);
  for (int i = 0; i < p; ++i) {
    problem.SetParameterLowerBound(&x[i], 0, free[i].u_lower());
    problem.SetParameterUpperBound(&x[i], 0, free[i].u_upper());
    if (fixed[i]) problem.SetParameterBlockConstant(&x[i]);
  }
  Solved s;
  ceres::Solver::Options so;
  so.max_num_iterations = max_iterations;
  so.linear_solver_type = ceres::DENSE_QR;
  // The simulation is accurate to about 1e-7 relative (CVODE tolerances): tighter stopping
  // criteria only chase integration noise.
  so.function_tolerance = 1e-6;
  so.parameter_tolerance = 1e-5;
  so.logging_type = ceres::SILENT;
  if (callback) {
    so.callbacks.push_back(callback);
    so.update_state_every_iteration = true;
  }
  ceres::Solve(so, &problem, &s.summary);
  s.u = x;
  s.cost = s.summary.final_cost;
  return s;
}

double sum_of_squares(const std::vector<double>& knee, const std::vector<double>& target) {
  double s = 0;
  for (std::size_t i = 0; i < target.size(); ++i) s += (knee[i] - target[i]) * (knee[i] - target[i]);
  return s;
}

std::string number(double v, const std::string& unit) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g %s", v, unit.c_str());
  return b;
}

// ---- the fit's inputs ----

void check_fit_options(const std::vector<const ProsthesisExperiment*>& experiments, const KneeFitOptions& o) {
  if (experiments.empty()) throw ParameterError("fit_knee: no measured cycle to fit");
  if (o.free.empty()) throw ParameterError("fit_knee: no free parameter (--free)");
  check_range("--max-iterations", o.max_iterations, 0, 10000);
  kDrivenCyclesRange.check("--cycles (simulated cycles per evaluation)", o.cycles);
  check_range("relative finite-difference step", o.relative_step, 1e-10, 0.1);
}

// The free parameters, their ranges (prosthesis.yaml fit_range) and starts.
std::vector<FreeParameter> free_parameters(const ProsthesisExperiment& experiment, const KneeFitOptions& o) {
  std::vector<FreeParameter> free;
  for (const std::string& name : o.free) {
    FreeParameter f;
    f.t = experiment.tunable(name);
    for (const FreeParameter& g : free)
      if (g.t.name == f.t.name) throw ParameterError("fit_knee: '" + name + "' is free twice");
    if (!f.t.fit_range)
      throw ParameterError(f.t.where + ": " + f.t.name + " has no fit_range: give it one in the parameter folder's "
                           "prosthesis.yaml, e.g. " + f.t.name + ": {value: " + format_field(f.t.value) + ", unit: " +
                           f.t.unit + ", fit_range: [lower, upper]}");
    f.lower = f.t.fit_range->first;
    f.upper = f.t.fit_range->second;
    f.log_scale = f.lower > 0;
    auto given = o.start.find(name);
    if (given == o.start.end()) given = o.start.find(f.t.name);
    f.start = given != o.start.end() ? given->second : f.t.value;
    check_range("start of " + f.t.name + " [" + f.t.unit + "] (its fit_range, " + f.t.where + ")", f.start, f.lower,
                f.upper);
    free.push_back(f);
  }
  return free;
}

KneeFit::KneeFit(const std::vector<const ProsthesisExperiment*>& e, const KneeFitOptions& options,
                 std::vector<std::vector<double>> cycle_targets)
    : experiments(e), o(options), targets(std::move(cycle_targets)) {
  check_fit_options(experiments, o);
  if (targets.empty())
    for (const ProsthesisExperiment* x : experiments) targets.push_back(x->cycle().column("knee_angle"));
  if (targets.size() != experiments.size())
    throw ParameterError("fit_knee: " + std::to_string(targets.size()) + " knee targets for " +
                         std::to_string(experiments.size()) + " cycles");
  for (std::size_t c = 0; c < experiments.size(); ++c) {
    if (targets[c].size() != experiments[c]->cycle().t.size())
      throw ParameterError("knee target has " + std::to_string(targets[c].size()) + " samples, the cycle has " +
                           std::to_string(experiments[c]->cycle().t.size()));
    target.insert(target.end(), targets[c].begin(), targets[c].end());
    cycle_end.push_back(target.size());
  }
  free = free_parameters(*experiments.front(), o);
  p = static_cast<int>(free.size());
  // The samples inside the fitted phase window.
  check_range("start of the fitted phase window", o.phase_window.first, 0.0, 1.0);
  check_range("end of the fitted phase window", o.phase_window.second, o.phase_window.first + 0.05, 1.0);
  for (const ProsthesisExperiment* x : experiments) {
    std::size_t count = 0;
    for (double t : x->cycle().t) {
      const double phase = t / x->cycle().period();
      in_window.push_back(phase >= o.phase_window.first - 1e-12 && phase <= o.phase_window.second + 1e-12);
      count += in_window.back();
    }
    window_count.push_back(count);
  }
  n = target.size();
  for (std::size_t c : window_count) n_fit += c;
  if (n_fit <= static_cast<std::size_t>(p)) throw ParameterError("fit_knee: fewer knee samples (in the fitted window) than free parameters");
  // A fit with more free parameters than k and c must never end worse than the nested k, c fit:
  // that fit's optimum, the others at their starts, is a start of this one as well.
  k_name = experiments.front()->tunable("k").name, c_name = experiments.front()->tunable("c").name;
  const auto is_free = [&](const std::string& name) {
    return std::any_of(free.begin(), free.end(), [&](const FreeParameter& f) { return f.t.name == name; });
  };
  from_nested = o.start_from_nested && p > 2 && is_free(k_name) && is_free(c_name);
  t0 = std::chrono::steady_clock::now();
  runs = std::make_unique<KneeRuns>(experiments, free, o, target, in_window, from_nested);
  for (const FreeParameter& f : free) u.push_back(f.u(f.start));
}

KneeFit::~KneeFit() = default;

std::optional<std::vector<double>> KneeFit::knee_at_u(long index, const std::vector<double>& x) {
  return runs->knee_at_u(index, x);
}

double KneeFit::sse(long index, const std::vector<double>& x) {
  const auto knee = runs->knee_at_u(index, x);
  return knee ? sum_of_squares(*knee, target) : static_cast<double>(INFINITY);
}

Refit KneeFit::refit(const std::vector<double>& x, const std::vector<bool>& fixed, long& index) {
  KneeCost cost_function(*runs, &index, free, o, target, 1);
  const Solved s = solve(cost_function, free, x, fixed, o.profile_max_iterations);
  return {s.u, s.cost, s.summary.IsSolutionUsable()};
}

// What an interrupted fit returns: the starts as its parameters, the simulations so far (journaled).
KneeFitResult interrupted_result(KneeFit& fit, KneeFitResult& result) {
  fit.runs->flush();
  result.interrupted = true;
  result.parameters.clear();
  for (const FreeParameter& f : fit.free) {
    FittedParameter unfitted;
    unfitted.name = f.t.name, unfitted.unit = f.t.unit, unfitted.value = unfitted.start = f.start;
    result.parameters.push_back(unfitted);
  }
  result.simulations = fit.runs->simulated.load();
  result.reused_simulations = fit.runs->reused.load();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - fit.t0).count();
  return result;
}

// ---- the starts ----

// The nested fit of k and c alone (the others at their starts, no journal); its optimum by name in
// `optimum`. False: it was interrupted.
bool fit_nested_k_c(const KneeFit& fit, KneeFitResult& result, std::map<std::string, double>& optimum) {
  KneeFitOptions nested = fit.o;
  nested.free = {fit.k_name, fit.c_name};
  nested.profiles = false, nested.landscape_points = 0, nested.journal_path.clear();
  nested.start_from_nested = false;
  for (const FreeParameter& f : fit.free) nested.start[f.t.name] = f.start;
  if (fit.o.run.progress)
    std::fprintf(stderr, "fit: the nested fit of %s and %s first\n", fit.k_name.c_str(), fit.c_name.c_str());
  const KneeFitResult inner = fit_knee(fit.experiments, nested, fit.targets);
  if (inner.interrupted) return false;
  for (const FittedParameter& f : inner.parameters) optimum[f.name] = f.value;
  result.nested_rms_deg = inner.rms_deg;
  result.simulations_nested = inner.simulations;
  return true;
}

// The start grid's simulations: grid_points^d over the first d = min(3, p) free parameters
// (KneeFitOptions::grid_points; 0 when it is disabled).
long start_grid_runs(const KneeFitOptions& o, int p) {
  const int g = o.grid_points > 1 ? o.grid_points : 0;
  long runs = g > 1 ? 1 : 0;
  for (int d = 0; d < std::min(3, p) && g > 1; ++d) runs *= g;
  return runs;
}

// Grid point `index` of the start grid (the last grid parameter varies fastest), the others at u:
// log-spaced over [start / grid_span, start * grid_span] for a log parameter, evenly over the
// fit_range for the others.
std::vector<double> start_grid_point(const KneeFit& fit, long index) {
  const int g = fit.o.grid_points, dims = std::min(3, fit.p);
  std::vector<double> x = fit.u;
  for (int d = dims - 1; d >= 0; --d, index /= g) {
    const FreeParameter& f = fit.free[d];
    const int i = static_cast<int>(index % g);
    const double v = f.log_scale ? f.start * std::pow(fit.o.grid_span, -1.0 + 2.0 * i / (g - 1))
                                 : f.lower + (f.upper - f.lower) * i / (g - 1);
    x[d] = f.u(std::min(f.upper, std::max(f.lower, v)));
  }
  return x;
}

// The start grid (in parallel, simulations 0 .. runs - 1; the start itself is simulation `runs`):
// fit.u becomes its best point, `start_cost` its sum of squares. False: interrupted.
bool fit_start_grid(KneeFit& fit, long runs, double& start_cost) {
  const KneeFitOptions& o = fit.o;
  std::unique_ptr<ProgressReporter> line = o.run.progress ? std::make_unique<ProgressReporter>("fit: start grid", runs) : nullptr;
  const std::vector<double> costs = parallel_map<double>(runs, o.run.threads, [&](std::size_t index) {
    const double cost = fit.sse(static_cast<long>(index), start_grid_point(fit, static_cast<long>(index)));
    if (line) line->advance();
    return cost;
  });
  line.reset();
  double best = fit.sse(runs, fit.u);
  if (o.run.stopped()) return false;
  std::vector<double> best_u = fit.u;
  for (long index = 0; index < runs; ++index)
    if (costs[index] < best) {
      best = costs[index];
      best_u = start_grid_point(fit, index);
    }
  fit.u = best_u;
  start_cost = best;
  if (o.run.progress) {
    std::string at;
    for (int i = 0; i < std::min(3, fit.p); ++i)
      at += (i ? ", " : "") + fit.free[i].t.name + " = " + number(fit.free[i].value(fit.u[i]), fit.free[i].t.unit);
    std::fprintf(stderr, "fit: grid of %ld simulations, best start %s\n", runs, at.c_str());
  }
  return true;
}

// The nested optimum as the other start: the refinement starts from the better one, so it ends
// no worse than either (Levenberg-Marquardt accepts only steps that lower the cost). False:
// interrupted.
bool start_from_nested_optimum(KneeFit& fit, const std::map<std::string, double>& optimum, long& next_index,
                               double start_cost) {
  if (std::isnan(start_cost)) start_cost = fit.sse(next_index++, fit.u);
  std::vector<double> x = fit.u;
  for (int i = 0; i < fit.p; ++i) {
    const FreeParameter& f = fit.free[i];
    const auto it = optimum.find(f.t.name);
    if (it != optimum.end()) x[i] = f.u(std::min(f.upper, std::max(f.lower, it->second)));
  }
  if (fit.sse(next_index++, x) < start_cost) fit.u = x;
  return !fit.o.run.stopped();
}

// ---- the refinement and its uncertainty ----

// Levenberg-Marquardt from fit.u over all free parameters; fit.u and fit.cost become the fit's.
// False: interrupted.
bool fit_levenberg_marquardt(KneeFit& fit, KneeCost& cost_function, KneeFitResult& result) {
  const KneeFitOptions& o = fit.o;
  std::vector<double> live_u;
  Progress progress(o.run, o.max_iterations, fit.free, live_u, result.cost_history, result.path);
  const Solved s = solve(cost_function, fit.free, fit.u, std::vector<bool>(fit.p, false), o.max_iterations, &progress, &live_u);
  if (o.run.stopped()) return false;
  fit.u = s.u;
  fit.cost = s.cost;
  result.report = s.summary.BriefReport();
  result.converged = s.summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(s.summary.iterations.size()) - 1;
  for (std::size_t i = 0; i < fit.free.size(); ++i) {
    const FreeParameter& f = fit.free[i];
    FittedParameter r;
    r.name = f.t.name, r.unit = f.t.unit, r.start = f.start, r.lower = f.lower, r.upper = f.upper;
    r.log_scale = f.log_scale;
    r.value = f.value(fit.u[i]);
    result.parameters.push_back(r);
  }
  return true;
}

// Standard errors and correlations: s^2 (J'J)^-1 over the parameters not at a bound (J from the
// refinement's cost function at the fit; its cache holds the curves simulated there). Sets
// fit.s2, fit.se_u, fit.final_residuals and each parameter's at_bound and std_error.
void fit_covariance(KneeFit& fit, KneeCost& cost_function, KneeFitResult& result) {
  const int p = fit.p;
  const std::size_t n = fit.n;
  fit.s2 = 2 * fit.cost / static_cast<double>(fit.n_fit - p);
  fit.se_u.assign(p, NAN);
  fit.final_residuals.assign(n, NAN);
  result.correlation.assign(p, std::vector<double>(p, NAN));
  std::vector<std::vector<double>> columns(p, std::vector<double>(n));
  std::vector<double*> jac(p);
  std::vector<const double*> par(p);
  for (int i = 0; i < p; ++i) jac[i] = columns[i].data(), par[i] = &fit.u[i];
  const bool have_jacobian = cost_function.Evaluate(par.data(), fit.final_residuals.data(), jac.data());
  std::vector<int> inside;  // parameters not at a bound
  for (int i = 0; i < p; ++i) {
    const double tol = 1e-6 * (fit.free[i].u_upper() - fit.free[i].u_lower());
    result.parameters[i].at_bound = fit.u[i] - fit.free[i].u_lower() < tol || fit.free[i].u_upper() - fit.u[i] < tol;
    if (!result.parameters[i].at_bound) inside.push_back(i);
  }
  const int m = static_cast<int>(inside.size());
  if (have_jacobian && m > 0) {
    Eigen::MatrixXd J(n, m);
    for (int a = 0; a < m; ++a)
      for (std::size_t r = 0; r < n; ++r) J(r, a) = columns[inside[a]][r];
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J.transpose() * J);
    const Eigen::VectorXd lambda = eig.eigenvalues();
    const Eigen::MatrixXd V = eig.eigenvectors();
    const double largest = lambda.maxCoeff();
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(m, m);
    std::vector<bool> determined(m, largest > 0);
    for (int k = 0; k < m; ++k) {
      if (largest > 0 && lambda(k) > 1e-10 * largest) {
        cov += V.col(k) * V.col(k).transpose() * (fit.s2 / lambda(k));
      } else {
        for (int a = 0; a < m; ++a)
          if (V(a, k) * V(a, k) > 1e-6) determined[a] = false;  // it has a share of a flat direction
      }
    }
    for (int a = 0; a < m; ++a)
      if (determined[a]) fit.se_u[inside[a]] = std::sqrt(cov(a, a));
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        if (determined[a] && determined[b])
          result.correlation[inside[a]][inside[b]] = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
  }
  for (int i = 0; i < p; ++i) {
    const FreeParameter& f = fit.free[i];
    result.parameters[i].std_error = f.log_scale ? result.parameters[i].value * fit.se_u[i] : fit.se_u[i] * (f.upper - f.lower);
  }
}

// ---- validation and report ----

// The runs at the fitted values, the per-cycle RMS and the held-out cycle's run and RMS.
void fit_validation(const KneeFit& fit, const ProsthesisExperiment* validation, KneeFitResult& result) {
  const ParameterValues fitted = result.values();
  for (const ProsthesisExperiment* e : fit.experiments) result.best.push_back(e->simulate(fitted, fit.o.cycles));
  std::size_t begin = 0;
  for (std::size_t e = 0; e < fit.cycle_end.size(); ++e) {
    double s = 0;
    for (std::size_t r = begin; r < fit.cycle_end[e]; ++r) s += fit.final_residuals[r] * fit.final_residuals[r];
    result.rms_per_cycle.push_back(std::sqrt(s / fit.window_count[e]) * 180 / M_PI);
    begin = fit.cycle_end[e];
  }
  if (validation) {
    result.validation = validation->simulate(fitted, fit.o.cycles);
    if (result.validation.ok()) result.validation_rms_deg = result.validation.rms_deg;
  }
}

// The result's summary: the hydraulic constants (fitted or fixed), the RMS, the simulation counts
// (the final runs included) and the wall time.
void fit_report(const KneeFit& fit, const ProsthesisExperiment* validation, KneeFitResult& result) {
  const TunableParameter k = fit.experiments.front()->tunable("k"), c = fit.experiments.front()->tunable("c");
  result.k = k.value, result.c = c.value;
  for (const FittedParameter& r : result.parameters) {
    if (r.name == k.name) result.k = r.value, result.se_k = r.std_error;
    if (r.name == c.name) result.c = r.value, result.se_c = r.std_error;
  }
  result.c_over_k = result.c / result.k;
  result.rms_deg = fit.rms_deg(2 * fit.cost);
  result.simulations = fit.runs->simulated.load() + static_cast<int>(fit.experiments.size()) + (validation ? 1 : 0);
  result.reused_simulations = fit.runs->reused.load();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - fit.t0).count();
}

}  // namespace knee_fit_detail

using namespace knee_fit_detail;

ParameterValues KneeFitResult::values() const {
  ParameterValues v;
  for (const FittedParameter& p : parameters) v.push_back({p.name, p.value});
  return v;
}

void set_knee_start(const ProsthesisExperiment& experiment, std::optional<double> k, std::optional<double> c,
                    KneeFitOptions& options) {
  for (const auto& [alias, given] : {std::pair{"k", k}, std::pair{"c", c}}) {
    const TunableParameter t = experiment.tunable(alias);
    if (given) options.start[alias] = *given;
    else if (!options.start.count(t.name)) options.start[alias] = 0.5 * t.value;
  }
}

KneeFitResult fit_knee(const ProsthesisExperiment& experiment, const KneeFitOptions& options, std::vector<double> target) {
  std::vector<std::vector<double>> targets;
  if (!target.empty()) targets.push_back(std::move(target));
  return fit_knee(std::vector<const ProsthesisExperiment*>{&experiment}, options, targets);
}

// The stages in order; each returns false when the fit was interrupted (then the result says so).
KneeFitResult fit_knee(const std::vector<const ProsthesisExperiment*>& experiments, const KneeFitOptions& o,
                       std::vector<std::vector<double>> targets, const ProsthesisExperiment* validation) {
  KneeFit fit(experiments, o, std::move(targets));
  KneeFitResult result;
  std::map<std::string, double> nested_optimum;  // by name; empty: no nested fit
  if (fit.from_nested && !fit_nested_k_c(fit, result, nested_optimum)) return interrupted_result(fit, result);
  const long grid_runs = start_grid_runs(o, fit.p);
  double start_cost = NAN;  // of fit.u, once known (the grid's best)
  if (grid_runs > 0 && !fit_start_grid(fit, grid_runs, start_cost)) return interrupted_result(fit, result);
  long next_index = grid_runs + 1;  // the simulations after the grid and the start
  if (!nested_optimum.empty() && !start_from_nested_optimum(fit, nested_optimum, next_index, start_cost))
    return interrupted_result(fit, result);
  KneeCost cost_function(*fit.runs, &next_index, fit.free, o, fit.target, o.run.threads);
  if (!fit_levenberg_marquardt(fit, cost_function, result)) return interrupted_result(fit, result);
  fit_covariance(fit, cost_function, result);
  if (o.profiles && !fit_profile_intervals(fit, result)) return interrupted_result(fit, result);
  fit_verdicts(fit, result);
  if (o.landscape_points > 1 && fit.p >= 2 && !fit_cost_landscape(fit, result)) return interrupted_result(fit, result);
  fit.runs->flush();
  fit_validation(fit, validation, result);
  fit_report(fit, validation, result);
  return result;
}

}  // namespace gait
