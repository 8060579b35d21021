#include "runtime/presentation/gait_search_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "runtime/presentation/plot.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

void write_gait_search_convergence(const CmaesResult& r, int population, const std::string& stem) {
  AtomicFile csv(stem + ".csv");
  csv.stream() << "run,generation,evaluations,best_cost\n";
  Figure f;
  f.title = "Human-like gait search: best cost per generation (CMA-ES, each run from the same start)";
  f.xlabel = "evaluations of the run";
  f.ylabel = "best cost so far (runtime/walker/gait_search.hpp)";
  // Log scale when the cost falls by more than a factor of 3 (a search from a poor start); a
  // refining stage's few per cent would be a flat line on it.
  double lowest = INFINITY, highest = 0;
  for (const auto& run : r.history)
    for (double c : run)
      if (std::isfinite(c)) lowest = std::min(lowest, c), highest = std::max(highest, c);
  f.logy = lowest > 0 && highest > 3 * lowest;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    Series s{"run " + std::to_string(i), {}, {}, "lines"};
    for (std::size_t g = 0; g < r.history[i].size(); ++g) {
      const double evals = static_cast<double>((g + 1) * population);
      csv.stream() << i << "," << g << "," << evals << "," << format_field(r.history[i][g]) << "\n";
      s.x.push_back(evals), s.y.push_back(r.history[i][g]);
    }
    f.series.push_back(s);
  }
  csv.commit();
  if (gnuplot_available()) write_png(f, stem + ".png");
}

GaitEvaluation write_gait_search_best(const GaitSearchProblem& problem, const std::vector<double>& x, const std::string& out) {
  write_file_atomic(out + "/cpg_human.yaml",
                    problem.cpg_file_text(x, "# The CPG found by the human-like gait search (apps/search_gait, " + out +
                                                 "/report.json); the constants it searched over are marked in their notes.\n"));
  const std::string contact = problem.contact_file_text(
      x, "# Contact constants found by the human-like gait search together with the CPG (apps/search_gait, " + out +
             "/report.json): fitted through the walker to the measured vertical force.\n");
  if (!contact.empty()) write_file_atomic(out + "/contact_walk.yaml", contact);
  nlohmann::json start;
  const Eq18Vector eta = problem.eta(x);
  start["note"] = "Eq. (18) start and CPG phase of the human-like gait search's best decision vector (with cpg_human.yaml)";
  start["eta"] = std::vector<double>(eta.begin(), eta.end());
  start["cpg_phase"] = problem.phase(x);
  write_file_atomic(out + "/best_start.json", start.dump(2) + "\n");
  const GaitEvaluation best = problem.evaluate(x);
  write_file_atomic(out + "/gait_quality.json", gait_quality_json(best.quality, problem.measured()).dump(2) + "\n");
  if (gnuplot_available()) write_gait_quality_figures(best.quality, problem.measured(), out + "/gait_quality");
  return best;
}

double write_gait_search_report(const GaitSearchProblem& problem, const GaitSearchRun& run, const std::string& out) {
  const GaitSearchSettings& settings = problem.settings();
  const CmaesOptions& cmaes = run.cmaes;
  const CmaesResult& r = run.result;
  nlohmann::json j;
  j["optimiser"] = {{"algorithm", "CMA-ES (pagmo2 cmaes, memory, force_bounds), unit-cube scaling"},
                    {"runs", cmaes.islands}, {"population", cmaes.population}, {"generations", cmaes.generations},
                    {"sigma0", cmaes.sigma0}, {"seed", cmaes.seed}};
  j["free"] = nlohmann::json::array();
  for (std::size_t i = 0; i < settings.free.size(); ++i)
    j["free"].push_back({{"name", settings.free[i].name}, {"unit", settings.free[i].unit},
                         {"lower", settings.free[i].lower}, {"upper", settings.free[i].upper},
                         {"start", problem.start()[i]}, {"best", r.best_x[i]}});
  j["best_cost"] = r.best_cost;
  j["model"] = run.model;
  j["body"] = body_json(settings.body.get());
  j["best_run"] = r.best_island;
  j["best_walk"] = {{"outcome", outcome_name(run.best.outcome)}, {"message", run.best.message}, {"strides", run.best.strides},
                    {"periodicity", run.best.periodicity}, {"all_targets_met", run.best.quality.all_targets_met()}};
  const double start_cost = problem.evaluate(problem.start()).cost;
  j["start_cost"] = start_cost;
  j["evaluations"] = r.evaluations;
  j["evaluations_from_journal"] = r.resumed;
  j["wall_seconds"] = run.wall_seconds;
  j["command"] = run.command;
  write_file_atomic(out + "/report.json", j.dump(2) + "\n");
  return start_cost;
}

void print_gait_search_summary(const GaitSearchRun& run, double start_cost) {
  const GaitQuality& q = run.best.quality;
  std::printf("search_gait: best cost %.4g (start %.4g) after %ld evaluations in %.0f s (%ld from the journal); "
              "thigh %.1f, knee %.1f, ankle %.1f deg RMS; GRF peaks %.2f / %.2f BW; contact phases %d / %d; "
              "speed %.3f m/s; %s\n",
              run.result.best_cost, start_cost, run.result.evaluations, run.wall_seconds, run.result.resumed, q.thigh_rms,
              q.knee_rms, q.ankle_rms, q.force_peak_healthy, q.force_peak_prosthetic, q.contact_phases_healthy,
              q.contact_phases_prosthetic, q.speed, q.all_targets_met() ? "all targets met" : "targets missed");
}

}  // namespace gait
