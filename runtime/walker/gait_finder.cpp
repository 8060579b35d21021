#include "runtime/walker/gait_finder.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "runtime/support/distributed.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

double GaitCandidate::cost() const { return settled.costs.empty() ? INFINITY : settled.costs.back(); }

namespace {

// 1. The particle swarm (Eq. 19) on P at the swarm's tolerances, journaled.
void run_swarm(const GaitFinderOptions& o, const PoincareMap& P, GaitFinderResult& r) {
  using clock = std::chrono::steady_clock;
  const PsoOptions& pso = o.swarm;
  const PoincareMap swarm_map(swarm_map_options(o.map));  // solver.yaml swarm_*_tolerance
  Eigen::VectorXd lo, hi;
  paper_search_box(lo, hi);
  ResumableResults journal_file(o.journal_path, o.journal_fingerprint, pso_journal_columns(10), false,
                                static_cast<std::size_t>(pso.particles));
  EvaluationJournal journal = pso_journal(journal_file);
  const auto t0 = clock::now();
  // On a terminal: the particles evaluated (the initial swarm and each iteration), the best cost,
  // elapsed time and ETA.
  ProgressReporter swarm_line("swarm: particle", static_cast<std::size_t>(pso.particles) * (pso.iterations + 1));
  r.swarm = minimize_pso(
      [&](const Eigen::VectorXd& x) {
        const double f = swarm_map.cost(to_eta(x));
        swarm_line.advance();
        return f;
      },
      lo, hi, pso,
      [&](const PsoIteration& it) {
        char detail[64];
        std::snprintf(detail, sizeof detail, "iteration %d, best cost %.6g", it.iteration, it.best_cost);
        // The count so far includes the particles evaluated on other MPI ranks and those read
        // from the journal (the cost function counts only this process's evaluations).
        const std::size_t so_far = static_cast<std::size_t>(it.iteration + 1) * static_cast<std::size_t>(pso.particles);
        swarm_line.advance(so_far > swarm_line.done() ? so_far - swarm_line.done() : 0, detail);
        return true;
      },
      &journal);
  journal_file.flush();
  if (r.swarm.status == Outcome::interrupted) return;
  r.swarm_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  std::fprintf(stderr, "find_gait: swarm: %ld evaluations (%ld read from the journal) in %.1f s on %s\n",
               r.swarm.evaluations, r.swarm.reused, r.swarm_seconds,
               workers_description(resolve_thread_count(pso.run.threads)).c_str());
  // The paper's unscaled |P(eta) - eta| at the swarm's best, for comparison with f_min = 1.448.
  r.at_swarm_best = P(to_eta(r.swarm.best_x));
  r.unscaled_cost = r.at_swarm_best.ok() ? (to_vector(r.at_swarm_best.eta_next) - r.swarm.best_x).norm() : NAN;
}

}  // namespace

GaitFinderResult find_periodic_gait(const GaitFinderOptions& o) {
  GaitFinderResult r;
  const PoincareMap P(o.map);
  if (o.swarm.particles > 0) {
    run_swarm(o, P, r);
    if (r.swarm.status == Outcome::interrupted) {
      r.outcome = Outcome::interrupted;
      r.message = "interrupted; rerun the same command to resume from " + o.journal_path;
      return r;
    }
  }

  // 2. Onto the full state. The 10 numbers of Eq. (18) do not determine the future (see
  // StrideStateMap); the refinement, the stability and the long run use the full-state map F on
  // the section's 46 independent coordinates, with the CPG carried, not reset. Candidates: the
  // swarm's best and the starts, each simulated to its first prosthetic heel strike; from a
  // start, F is iterated `settle` times (an attracting orbit pulls the iterates in).
  const StrideStateMap F(fixed_point_map_options(o.map));
  r.section_names = F.names();
  if (o.swarm.particles > 0)
    r.candidates.push_back({"swarm best", settle(F, F.from_eq18(to_eta(r.swarm.best_x)), 0, "swarm best")});
  if (o.start_eta) r.candidates.push_back({o.start_label, settle(F, F.from_eq18(*o.start_eta), o.settle, "start")});
  if (!o.start_state.empty())
    r.candidates.push_back({o.start_state_label, settle(F, F.coordinates(o.start_state), o.settle, "start state")});
  if (o.swarm.run.stopped()) {
    r.outcome = Outcome::interrupted;
    return r;
  }
  for (int c = 0; c < static_cast<int>(r.candidates.size()); ++c)
    if (r.candidates[c].settled.s.size() && (r.best < 0 || r.candidates[c].cost() < r.candidates[r.best].cost())) r.best = c;
  if (r.best < 0) {
    r.outcome = Outcome::invalid_start;
    r.message = "no candidate reaches a second prosthetic heel strike:";
    for (const auto& c : r.candidates) r.message += " " + c.source + ": " + c.settled.message + ";";
    return r;
  }
  std::fprintf(stderr, "find_gait: refining from the %s (cost %.4g)\n", r.candidates[r.best].source.c_str(),
               r.candidates[r.best].cost());

  // 3. Ceres refinement of F(s) = s; 4. stability: the Jacobian of F there and its eigenvalues.
  GaitStabilityOptions go;
  go.run.threads = o.swarm.run.threads;
  go.run.stop = o.swarm.run.stop;
  go.refine_iterations = o.refine_iterations;
  go.central = o.central;
  go.monodromy = o.monodromy;
  r.stability = refine_and_judge(F, r.candidates[r.best].settled.s, go);
  if (r.stability.fixed.outcome == Outcome::interrupted) {
    r.outcome = Outcome::interrupted;
    return r;
  }

  // 5. The long run: the continuous model (no resets) walking from the fixed point.
  std::string why;
  if (!F.state(r.stability.fixed_point, r.fixed_point_state, &why))
    throw std::runtime_error("fixed point off the section: " + why);
  r.model = P.model();  // o.map's model, already built
  const CoupledGaitModel& model = *r.model;
  ProgressReporter long_run_line("long run: stride", static_cast<std::size_t>(o.max_strides));
  r.long_run = simulate_walk(model, r.fixed_point_state, o.max_strides, model.walk_settings(), [&](const WalkProgress& p) {
    const std::size_t strides_now = static_cast<std::size_t>(std::max(0, p.strides));
    char detail[48];
    std::snprintf(detail, sizeof detail, "t = %.0f s", p.t);
    long_run_line.advance(strides_now > long_run_line.done() ? strides_now - long_run_line.done() : 0, detail);
  });
  long_run_line.finish();
  return r;
}

}  // namespace gait
