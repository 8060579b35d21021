// search_gait: a human-like gait of the coupled model. CMA-ES (pagmo2) over the CPG constants,
// the Eq. (18) start angles and the CPG's initial phase (params/gait_search_space.yaml), with the
// cost of runtime/walker/gait_search.hpp: joint-angle tracking of the measured cycle plus penalties for
// ground-reaction peaks, extra contact phases, healthy-knee hyperextension, a short prosthetic
// swing, a speed off the data's and a walk that is not period 1 (params/gait_search.yaml).
//
//   search_gait --generations 150 --out docs/results/human_gait/search
//   search_gait --reference out/amputees/TF19 --model prosthesis_single_axis ...   # both legs against a record pair
//   search_gait --cpg <earlier out>/cpg_human.yaml --start <earlier out>/best_start.json --sigma 0.06 ...
//   (then copy cpg_human.yaml into a parameter folder: find_gait --cpg cpg_human.yaml --start
//   <out>/best_start.json refines the periodic gait; README "A human-like gait")
//
// Writes into --out: search_journal.csv (every evaluation: an interrupted search resumes from it
// with the same command), convergence.csv/png (best cost per generation of each run),
// cpg_human.yaml (the CPG file with the best constants), contact_walk.yaml (when contact constants
// are free, --space), best_start.json (its Eq. 18 start and phase), report.json (search settings, cost, evaluations, wall time) and, from a walk of the best
// decision vector, gait_quality.json and its figures. Progress (generation, best cost, ETA) on
// stderr. Exit status: 0 done, 2 bad input, 130 interrupted (rerun to resume).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/reference_options.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/gait_search_report.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/gait_search_run.hpp"

using namespace gait;

namespace {

struct SearchGaitOptions {
  CmaesOptions cmaes;
  std::string out = "out/human_gait", params, cpg_file = "cpg_walk.yaml", start_file, space_file = "gait_search_space.yaml";
  bool fresh = false;
  ReferenceOptions reference;
  std::string model_name = "prosthesis";
};

void add_search_gait_options(CLI::App& app, SearchGaitOptions& o) {
  app.add_option("--generations", o.cmaes.generations, "CMA-ES generations per run");
  app.add_option("--population", o.cmaes.population, "CMA-ES population (lambda) per run");
  app.add_option("--runs", o.cmaes.islands, "independent CMA-ES runs (one per thread)");
  app.add_option("--sigma", o.cmaes.sigma0, "initial step as a fraction of each parameter's range");
  app.add_option("--seed", o.cmaes.seed, "seed of the first run (run i: seed + i)");
  app.add_option("--threads", o.cmaes.run.threads, "threads (0: all cores; the result does not depend on it)");
  app.add_option("--params", o.params, "parameter folder (gait_search.yaml, gait_search_space.yaml, gait_quality.yaml, ...)");
  app.add_option("--cpg", o.cpg_file, "base CPG file: a name in the parameter folder or a path (the constants not searched over, and the start's)");
  app.add_option("--start", o.start_file, "Eq. (18) start {\"eta\": [...], \"cpg_phase\": p} (default params/walk_best_eta.json)");
  app.add_option("--space", o.space_file, "the decision vector with its bounds: a file of the parameter folder or a path (default gait_search_space.yaml)");
  app.add_option("--out", o.out, "output folder");
  app.add_flag("--fresh", o.fresh, "discard an existing journal of another configuration");
  add_prosthesis_model_options(app, o.model_name);
  add_reference_options(app, o.reference);
}

// What the journal must have been written for: the search's settings and every input file's
// contents (a record pair's six files too).
std::string journal_fingerprint(const SearchGaitOptions& o, const std::string& dir, const GaitSearchProblem& problem,
                                const std::string& subject_file) {
  const CmaesOptions& cmaes = o.cmaes;
  const MeasuredGaitSources& reference = o.reference.reference;
  const std::string& pair = reference.pair;
  return "search_gait v1 runs=" + std::to_string(cmaes.islands) + " population=" + std::to_string(cmaes.population) +
         " generations=" + std::to_string(cmaes.generations) + " sigma=" + format_field(cmaes.sigma0) +
         " seed=" + std::to_string(cmaes.seed) + " cpg=" + o.cpg_file + " cycle=" + std::to_string(reference.cycle) +
         " events=" + reference.event_method +
         " inputs=" + inputs_fingerprint({dir, problem.cpg_path(), o.space_file, o.start_file, reference.kinematics, reference.events, reference.forces, reference.subject}) +
         (subject_file.empty() && pair.empty() && o.model_name == "prosthesis"
              ? ""
              : " model=" + o.model_name + " subject=" + inputs_fingerprint({subject_file}) + " pair=" + pair +
                    (pair.empty() ? ""
                                  : " pair_inputs=" + inputs_fingerprint({pair + ".csv", pair + "_events.csv", pair + ".subject.yaml",
                                                                          pair + "_sound.csv", pair + "_sound_events.csv",
                                                                          pair + "_sound.subject.yaml"})));
}

// The search's settings from the command line and the parameter folder `dir`, the start read.
GaitSearchSettings search_settings(SearchGaitOptions& o, const std::string& dir, const std::string& subject_file) {
  GaitSearchSettings settings = GaitSearchSettings::from_files(dir, o.space_file);
  settings.cpg_file = o.cpg_file;
  settings.prosthesis_model = o.model_name;
  settings.body = subject_body_option(subject_file, o.model_name, dir);
  if (settings.body) std::fprintf(stderr, "search_gait: %s\n", settings.body->describe().c_str());
  double phase = -1;
  settings.start_eta = read_eta_file(o.start_file, &phase);
  if (phase != -1) settings.start_phase = kCpgPhaseRange.check(o.start_file + ": cpg_phase", phase);
  o.reference.reference.phases = gait_quality_settings(dir, !o.reference.reference.pair.empty()).phases;
  return settings;
}

int run_search_gait(SearchGaitOptions& o, const std::string& command) {
  InterruptGuard guard;
  const std::string dir = o.params.empty() ? default_params_dir() : o.params;
  if (o.start_file.empty()) o.start_file = dir + "/walk_best_eta.json";
  const std::string subject_file = resolve_reference(o.reference);
  const GaitSearchSettings settings = search_settings(o, dir, subject_file);
  const GaitSearchProblem problem(settings, load_measured_gait(o.reference.reference));
  ensure_directory(o.out);
  ResumableResults journal(o.out + "/search_journal.csv", journal_fingerprint(o, dir, problem, subject_file),
                           cmaes_journal_columns(problem.dimension(), gait_search_journal_extra()), o.fresh,
                           static_cast<std::size_t>(o.cmaes.population), "--fresh");
  if (journal.resumed())
    std::fprintf(stderr, "search_gait: resuming: %zu evaluations in %s\n", journal.resumed(), journal.path().c_str());
  std::fprintf(stderr, "search_gait: %d free parameters, %d run(s) x %d generations x %d, %d strides per evaluation, on %s\n",
               problem.dimension(), o.cmaes.islands, o.cmaes.generations, o.cmaes.population, settings.strides,
               workers_description(std::min<unsigned>(resolve_thread_count(o.cmaes.run.threads), o.cmaes.islands)).c_str());
  const auto t0 = std::chrono::steady_clock::now();
  GaitSearchRun run{o.cmaes, run_gait_search(problem, o.cmaes, journal), {}, o.model_name, 0, command};
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (run.result.status == Outcome::interrupted) {
    std::fprintf(stderr, "search_gait: interrupted; rerun the same command to resume from %s\n", journal.path().c_str());
    return exit_interrupted;
  }
  write_gait_search_convergence(run.result, o.cmaes.population, o.out + "/convergence");
  // The best decision vector: its CPG file, its start, and its walk judged.
  run.best = write_gait_search_best(problem, run.result.best_x, o.out);
  print_gait_search_summary(run, write_gait_search_report(problem, run, o.out));
  return exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Search the CPG constants and the start for a human-like periodic gait (CMA-ES)"};
  use_command_line_conventions(app);
  SearchGaitOptions options;
  add_search_gait_options(app, options);
  if (const auto status = parse_command_line(app, argc, argv)) return *status;
  return run_app([&] { return run_search_gait(options, command_line_text(argc, argv)); });
}
