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
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

#include "runtime/interface/exit_status.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/interface/reference_options.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/numerics/cmaes_search.hpp"
#include "runtime/walker/gait_search.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/presentation/plot.hpp"

using namespace gait;

namespace {

const std::vector<std::string> kJournalExtra = {"strides", "periodicity", "thigh_rms_deg", "knee_rms_deg",
                                                "ankle_rms_deg", "force_rms_bw", "force_peak_healthy_bw",
                                                "force_peak_prosthetic_bw", "contact_phases_healthy",
                                                "contact_phases_prosthetic", "healthy_knee_min_deg",
                                                "prosthetic_knee_peak_deg", "speed_m_s"};

void write_convergence(const CmaesResult& r, int population, const std::string& stem) {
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Search the CPG constants and the start for a human-like periodic gait (CMA-ES)"};
  gait::use_command_line_conventions(app);
  CmaesOptions cmaes;
  std::string out = "out/human_gait", params, cpg_file = "cpg_walk.yaml", start_file, space_file = "gait_search_space.yaml";
  bool fresh = false;
  ReferenceOptions reference_options;
  MeasuredGaitSources& reference = reference_options.reference;
  std::string model_name = "prosthesis";
  app.add_option("--generations", cmaes.generations, "CMA-ES generations per run");
  app.add_option("--population", cmaes.population, "CMA-ES population (lambda) per run");
  app.add_option("--runs", cmaes.islands, "independent CMA-ES runs (one per thread)");
  app.add_option("--sigma", cmaes.sigma0, "initial step as a fraction of each parameter's range");
  app.add_option("--seed", cmaes.seed, "seed of the first run (run i: seed + i)");
  app.add_option("--threads", cmaes.run.threads, "threads (0: all cores; the result does not depend on it)");
  app.add_option("--params", params, "parameter folder (gait_search.yaml, gait_search_space.yaml, gait_quality.yaml, ...)");
  app.add_option("--cpg", cpg_file, "base CPG file: a name in the parameter folder or a path (the constants not searched over, and the start's)");
  app.add_option("--start", start_file, "Eq. (18) start {\"eta\": [...], \"cpg_phase\": p} (default params/walk_best_eta.json)");
  app.add_option("--space", space_file, "the decision vector with its bounds: a file of the parameter folder or a path (default gait_search_space.yaml)");
  app.add_option("--out", out, "output folder");
  app.add_flag("--fresh", fresh, "discard an existing journal of another configuration");
  add_prosthesis_model_options(app, model_name);
  add_reference_options(app, reference_options);
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return run_app([&] {
    InterruptGuard guard;
    const std::string dir = params.empty() ? default_params_dir() : params;
    if (start_file.empty()) start_file = dir + "/walk_best_eta.json";
    const std::string subject_file = resolve_reference(reference_options);
    GaitSearchSettings settings = GaitSearchSettings::from_files(dir, space_file);
    settings.cpg_file = cpg_file;
    settings.prosthesis_model = model_name;
    settings.body = subject_body_option(subject_file, model_name, dir);
    if (settings.body) std::fprintf(stderr, "search_gait: %s\n", settings.body->describe().c_str());
    double phase = -1;
    settings.start_eta = read_eta_file(start_file, &phase);
    if (phase != -1) settings.start_phase = check_range(start_file + ": cpg_phase", phase, 0, 0.999999);
    reference.phases = gait_quality_settings(dir, !reference.pair.empty()).phases;
    const GaitSearchProblem problem(settings, load_measured_gait(reference));
    ensure_directory(out);

    const std::string fingerprint =
        "search_gait v1 runs=" + std::to_string(cmaes.islands) + " population=" + std::to_string(cmaes.population) +
        " generations=" + std::to_string(cmaes.generations) + " sigma=" + format_field(cmaes.sigma0) +
        " seed=" + std::to_string(cmaes.seed) + " cpg=" + cpg_file + " cycle=" + std::to_string(reference.cycle) +
        " events=" + reference.event_method +
        " inputs=" + inputs_fingerprint({dir, problem.cpg_path(), space_file, start_file, reference.kinematics, reference.events, reference.forces, reference.subject}) +
        (subject_file.empty() && reference.pair.empty() && model_name == "prosthesis"
             ? ""
             : " model=" + model_name + " subject=" + inputs_fingerprint({subject_file}) + " pair=" + reference.pair +
                   (reference.pair.empty() ? ""
                                           : " pair_inputs=" + inputs_fingerprint({reference.pair + ".csv", reference.pair + "_events.csv",
                                                                                   reference.pair + ".subject.yaml", reference.pair + "_sound.csv",
                                                                                   reference.pair + "_sound_events.csv",
                                                                                   reference.pair + "_sound.subject.yaml"})));
    ResumableResults journal(out + "/search_journal.csv", fingerprint,
                             cmaes_journal_columns(problem.dimension(), kJournalExtra), fresh,
                             static_cast<std::size_t>(cmaes.population), "--fresh");
    if (journal.resumed())
      std::fprintf(stderr, "search_gait: resuming: %zu evaluations in %s\n", journal.resumed(), journal.path().c_str());
    std::fprintf(stderr, "search_gait: %d free parameters, %d run(s) x %d generations x %d, %d strides per evaluation, on %s\n",
                 problem.dimension(), cmaes.islands, cmaes.generations, cmaes.population, settings.strides,
                 workers_description(std::min<unsigned>(resolve_thread_count(cmaes.run.threads), cmaes.islands)).c_str());
    const auto t0 = std::chrono::steady_clock::now();
    const CmaesResult r = minimize_cmaes(
        [&](const std::vector<double>& x, std::vector<double>& extra) {
          const GaitEvaluation e = problem.evaluate(x);
          const GaitQuality& q = e.quality;
          extra = {double(e.strides), e.periodicity, q.thigh_rms, q.knee_rms, q.ankle_rms, q.force_rms,
                   q.force_peak_healthy, q.force_peak_prosthetic, double(q.contact_phases_healthy),
                   double(q.contact_phases_prosthetic), q.healthy_knee_min, q.prosthetic_knee_peak, q.speed};
          if (!q.ok)
            for (std::size_t i = 2; i < extra.size(); ++i) extra[i] = NAN;
          return e.cost;
        },
        problem.lower(), problem.upper(), problem.start(), cmaes, journal, static_cast<int>(kJournalExtra.size()),
        [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.status == Outcome::interrupted) {
      std::fprintf(stderr, "search_gait: interrupted; rerun the same command to resume from %s\n", journal.path().c_str());
      return static_cast<int>(exit_interrupted);
    }
    write_convergence(r, cmaes.population, out + "/convergence");

    // The best decision vector: its CPG file, its start, and its walk judged.
    const std::vector<double>& x = r.best_x;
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

    nlohmann::json j;
    j["optimiser"] = {{"algorithm", "CMA-ES (pagmo2 cmaes, memory, force_bounds), unit-cube scaling"},
                      {"runs", cmaes.islands}, {"population", cmaes.population}, {"generations", cmaes.generations},
                      {"sigma0", cmaes.sigma0}, {"seed", cmaes.seed}};
    j["free"] = nlohmann::json::array();
    for (std::size_t i = 0; i < settings.free.size(); ++i)
      j["free"].push_back({{"name", settings.free[i].name}, {"unit", settings.free[i].unit},
                           {"lower", settings.free[i].lower}, {"upper", settings.free[i].upper},
                           {"start", problem.start()[i]}, {"best", x[i]}});
    j["best_cost"] = r.best_cost;
    j["model"] = model_name;
    j["body"] = settings.body ? settings.body->to_json() : nlohmann::json("default (models/healthy.yaml, MODEL.md 'Body parameters')");
    j["best_run"] = r.best_island;
    j["best_walk"] = {{"outcome", gait::outcome_name(best.outcome)}, {"message", best.message}, {"strides", best.strides}, {"periodicity", best.periodicity},
                      {"all_targets_met", best.quality.all_targets_met()}};
    j["start_cost"] = problem.evaluate(problem.start()).cost;
    j["evaluations"] = r.evaluations;
    j["evaluations_from_journal"] = r.resumed;
    j["wall_seconds"] = wall;
    std::string cmd;
    for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
    j["command"] = cmd;
    write_file_atomic(out + "/report.json", j.dump(2) + "\n");
    std::printf("search_gait: best cost %.4g (start %.4g) after %ld evaluations in %.0f s (%ld from the journal); "
                "thigh %.1f, knee %.1f, ankle %.1f deg RMS; GRF peaks %.2f / %.2f BW; contact phases %d / %d; "
                "speed %.3f m/s; %s\n",
                r.best_cost, j["start_cost"].get<double>(), r.evaluations, wall, r.resumed, best.quality.thigh_rms,
                best.quality.knee_rms, best.quality.ankle_rms, best.quality.force_peak_healthy,
                best.quality.force_peak_prosthetic, best.quality.contact_phases_healthy,
                best.quality.contact_phases_prosthetic, best.quality.speed,
                best.quality.all_targets_met() ? "all targets met" : "targets missed");
    return 0;
  });
}
