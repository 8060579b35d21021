#include "runtime/walker/gait_stability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>

#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

namespace {
// The options with <prefix>_relative_tolerance and <prefix>_absolute_tolerance of solver.yaml, the
// absolute one for every component: at the fixed-point tolerances the walker's rate tolerance
// scaled down alike (3e-9) leaves 6e-8 of noise in the map, above its 1e-8 goal.
PoincareOptions with_tolerances(PoincareOptions options, const std::string& prefix) {
  const std::string dir = options.model.params_dir.empty() ? default_params_dir() : options.model.params_dir;
  const ParameterSet solver_file = load_params(dir, "solver.yaml");
  SolverOptions o = options.model.solver_options ? *options.model.solver_options : SolverOptions::from(solver_file);
  o.use_tolerances(solver_file, prefix);
  // Differences of the map (the refinement's Jacobian, the difference stability Jacobian) need a
  // map smooth in its start to far below its tolerance: the full Newton matrix, whose iteration
  // ends well inside the convergence test. With the internal states off it (a modified Newton
  // ending nearer the test's bound) the Hopf-driven rod's multipliers by central differences
  // moved by 4e-5 (test_gait_stability, RefineAndJudge.AHopfDrivenRod...), against 1e-6 with it.
  if (prefix == "fixed_point") o.internal_states_in_newton_matrix = true;
  options.model.solver_options = std::make_shared<const SolverOptions>(o);
  return options;
}
}  // namespace

PoincareOptions fixed_point_map_options(PoincareOptions options) { return with_tolerances(options, "fixed_point"); }

PoincareOptions swarm_map_options(PoincareOptions options) { return with_tolerances(options, "swarm"); }

SectionMap section_map(const StrideStateMap& F, unsigned threads) {
  const auto monodromy = [&F, threads](const Eigen::VectorXd& s) {
    const StateMapJacobian m = F.monodromy(s, threads);
    MapJacobian j;
    j.ok = m.ok;
    j.message = m.message;
    j.evaluations = StrideStateMap::kMonodromyGroups;
    if (m.value.ok()) j.px = m.value.s_next;
    if (m.ok) j.J = m.J;
    return j;
  };
  return {[&F](const Eigen::VectorXd& s) { return F(s); }, F.scales(), F.perturbations(), monodromy};
}

SettleResult settle(const StrideStateMap& F, const Eigen::VectorXd& start, int iterates, const std::string& label) {
  return settle(section_map(F), start, iterates, label);
}

GaitStability refine_and_judge(const StrideStateMap& F, const Eigen::VectorXd& start, const GaitStabilityOptions& o) {
  return refine_and_judge(section_map(F, o.run.threads), start, o);
}

SettleResult settle(const StrideStateMap& F, const StateMapResult& start, int iterates, const std::string& label) {
  if (start.ok()) return settle(F, start.s_next, iterates, label);
  SettleResult out;
  out.message = std::string(outcome_name(start.outcome)) + " reaching the section: " + start.message;
  return out;
}

SettleResult settle(const SectionMap& F, const Eigen::VectorXd& start, int iterates, const std::string& label) {
  SettleResult out;
  const Eigen::VectorXd& S = F.scales;
  Eigen::VectorXd s = start;
  for (int i = 0; i <= iterates; ++i) {
    if (interrupted()) {
      out.message = "interrupted";
      break;
    }
    const StateMapResult next = F.map(s);
    if (!next.ok()) {
      out.message = std::string(outcome_name(next.outcome)) + " at iterate " + std::to_string(i) + ": " + next.message;
      break;
    }
    const double f = (next.s_next - s).cwiseProduct(S).norm();
    if (!label.empty())
      std::fprintf(stderr, "%s: iterate %d of F, cost %.6g, stride %.4f s, %.3f m\n", label.c_str(), i, f,
                   next.stride_time, next.hip_advance);
    out.costs.push_back(f);
    out.stride_times.push_back(next.stride_time);
    out.stride_lengths.push_back(next.hip_advance);
    out.s = s;
    if (i < iterates) s = next.s_next;
  }
  return out;
}

namespace {
// The stability Jacobian by differences of F with Eq. 20's perturbations, in parallel, with a
// progress line.
MapJacobian difference_jacobian(const PointMap& map, const SectionMap& F, const Eigen::VectorXd& x,
                                const GaitStabilityOptions& o);
}  // namespace

GaitStability refine_and_judge(const SectionMap& F, const Eigen::VectorXd& start, const GaitStabilityOptions& o) {
  GaitStability g;
  const bool by_monodromy = o.monodromy && static_cast<bool>(F.jacobian);  // both Jacobians from it
  std::mutex log_mutex;
  const PointMap map = [&](const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    const StateMapResult r = F.map(x);
    if (!r.ok()) {
      if (o.run.progress) {
        std::lock_guard<std::mutex> lock(log_mutex);
        std::fprintf(stderr, "stride map failed (%s): %s\n", outcome_name(r.outcome), r.message.c_str());
      }
      return false;
    }
    px = r.s_next;
    return true;
  };
  FixedPointOptions fp;
  fp.scales = F.scales.cwiseInverse();  // r = S (F - s): angles in rad, rates in units of 10 rad/s
  fp.scheme = DifferenceScheme::forward;
  fp.steps = F.perturbations;           // Eq. (20)
  if (by_monodromy) fp.jacobian = F.jacobian;  // one stride with sensitivities, not 47
  std::optional<MapJacobian> chord;            // the start's Jacobian, for every iteration (o.chord_jacobian)
  if (by_monodromy && o.chord_jacobian)
    fp.jacobian = [&](const Eigen::VectorXd& x) {
      if (!chord || !chord->ok) chord = F.jacobian(x);  // Ceres asks for Jacobians one at a time
      return *chord;
    };
  fp.run = o.run;  // its threads and stop (the refinement prints nothing itself)
  fp.residual_tolerance = o.residual_tolerance;
  fp.max_iterations = o.refine_iterations;
  std::unique_ptr<ProgressReporter> refine_line =
      o.run.progress && o.refine_iterations > 0 ? std::make_unique<ProgressReporter>("refinement: iteration", o.refine_iterations) : nullptr;
  if (refine_line)
    fp.on_iteration = [&](int, double residual) {
      char detail[64];
      std::snprintf(detail, sizeof detail, "scaled residual %.3g", residual);
      refine_line->advance(1, detail);
    };
  g.fixed = refine_fixed_point(map, start, fp);
  refine_line.reset();
  if (o.run.progress)
    std::fprintf(stderr, "refinement: %s, scaled residual %.3g after %d iterations, %ld map evaluations, %.1f s\n",
                 g.fixed.message.c_str(), g.fixed.scaled_residual_norm, g.fixed.iterations, g.fixed.map_evaluations,
                 g.fixed.wall_seconds);
  // The chord's linear rate fails where the Jacobian changes fast (near a fold): there the
  // refinement goes on from its best point with a new Jacobian at every iteration.
  if (chord && !g.fixed.converged && g.fixed.outcome == Outcome::completed) {
    fp.jacobian = F.jacobian;
    fp.on_iteration = {};  // its progress line is gone
    const FixedPointResult chord_result = g.fixed;
    g.fixed = refine_fixed_point(map, chord_result.x.size() ? chord_result.x : start, fp);
    g.fixed.iterations += chord_result.iterations;
    g.fixed.map_evaluations += chord_result.map_evaluations;
    g.fixed.wall_seconds += chord_result.wall_seconds;
    if (o.run.progress)
      std::fprintf(stderr, "refinement with a new Jacobian at every iteration: %s, scaled residual %.3g\n",
                   g.fixed.message.c_str(), g.fixed.scaled_residual_norm);
  }
  g.fixed_point = g.fixed.x.size() ? g.fixed.x : start;
  if (g.fixed.outcome == Outcome::interrupted) return g;
  const auto t0 = std::chrono::steady_clock::now();
  if (by_monodromy) {
    if (o.run.progress) std::fprintf(stderr, "stability Jacobian: one stride with %ld sensitivities...\n", static_cast<long>(F.perturbations.size()));
    g.jacobian = F.jacobian(g.fixed_point);
  } else {
    g.jacobian = difference_jacobian(map, F, g.fixed_point, o);
  }
  g.jacobian_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (g.jacobian.ok) g.eigen = analyse_eigenvalues(g.jacobian.J);
  if (o.run.progress)
    std::fprintf(stderr, "stability: %s (%s, %zu backward columns), largest |eigenvalue| %.4g\n",
                 g.jacobian.ok ? "Jacobian ok" : g.jacobian.message.c_str(),
                 by_monodromy ? "monodromy" : "differences", g.jacobian.backward_components.size(),
                 g.eigen.largest_modulus);
  return g;
}

namespace {
MapJacobian difference_jacobian(const PointMap& map, const SectionMap& F, const Eigen::VectorXd& x,
                                const GaitStabilityOptions& o) {
  // A perturbed stride that CVODE gives up on (seen a few times: "too much work" while the healthy
  // heel alone carries the body late in the prosthetic swing) costs a backward difference for
  // that column instead of the whole analysis; the columns are reported (backward_components).
  const long columns = F.perturbations.size();
  std::unique_ptr<ProgressReporter> jacobian_line =
      o.run.progress ? std::make_unique<ProgressReporter>("stability Jacobian: stride", (o.central ? 2 * columns : columns) + 1) : nullptr;
  const PointMap counted = [&](const Eigen::VectorXd& point, Eigen::VectorXd& px) {
    const bool ok = map(point, px);
    if (jacobian_line) jacobian_line->advance();
    return ok;
  };
  return map_jacobian(counted, x, F.perturbations, o.central ? DifferenceScheme::central : DifferenceScheme::forward,
                      o.run.threads, /*backward_on_failure=*/true);
}
}  // namespace

}  // namespace gait
