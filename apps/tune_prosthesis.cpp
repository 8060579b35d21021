// tune_prosthesis: design by simulation. Which settings of the prosthesis (the knee's k, c, a
// mount) would make this person walk best? A multi-objective search (pagmo's NSGA-II) over the
// knee's free settings, each design's periodic gait continued from its nearest evaluated
// neighbour with the person's CPG fixed, judged by the gait objectives and constraints of
// runtime/design/design_evaluation.hpp; the study is runtime/design/design_study.hpp.
//
//   tune_prosthesis --gait amputee_tf19 --designs 200 --out out/tune_tf19
//   tune_prosthesis --gait amputee_tf19 --designs 40 --grid 8 --out out/tune_tf19_check   # brute-force check
//
// Writes <out>/designs.csv, pareto.png, design_map.png, report.json (with `recommended`),
// current/ and recommended/ gait-quality reports and animation.html
// (runtime/presentation/design_report.hpp). Every design is journaled (<out>/design_journal.csv):
// Ctrl-C and the same command resumes. Threads, or MPI ranks under mpirun, give the same designs.csv.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "runtime/design/design_study.hpp"
#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/design_report.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/support/interrupt.hpp"

using namespace gait;

namespace {

struct TuneOptions {
  std::string gait = "amputee_tf19", subject, model, out = "out/tune_prosthesis", settings;
  std::vector<std::string> free, ranges;
  int designs = 200, grid = 0;
  unsigned seed = 1, threads = 0;
  bool overwrite = false;
};

void add_tune_options(CLI::App& app, TuneOptions& o) {
  app.add_option("--gait", o.gait, "the named gait of the subject at its current setting (params/gaits: amputee_tf19, human)");
  app.add_option("--subject", o.subject, "the person's subject file (default: the gait's reference record's)");
  app.add_option("--model", o.model, "the knee description (default: the gait's; a built-in name or PATH.yaml)");
  app.add_option("--free", o.free,
                 "free design parameters, comma-separated: k, c or names of the knee's constants file with a fit_range "
                 "(default: k, c and the four-bar's cylinder_lower_offset)")
      ->delimiter(',');
  app.add_option("--range", o.ranges, "a free parameter's search range NAME=LOWER:UPPER inside its fit_range (repeatable)");
  app.add_option("--designs", o.designs, "designs the search evaluates (a multiple of the population; the current setting is one more)");
  app.add_option("--grid", o.grid, "also evaluate an N x N grid of the two free parameters and compare the Pareto sets");
  app.add_option("--seed", o.seed, "NSGA-II's seed");
  app.add_option("--threads", o.threads, "threads (0: all cores); under mpirun the ranks share the designs instead");
  app.add_option("--settings", o.settings, "the study's settings file (default: the project's params/design_study.yaml)");
  app.add_flag("--overwrite", o.overwrite, "replace journals of another study in --out instead of refusing them");
  app.add_option("--out", o.out, "output folder");
}

std::pair<std::string, std::pair<double, double>> parse_range(const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos)
    throw ParameterError("--range '" + text + "': expected NAME=LOWER:UPPER");
  try {
    std::size_t a = 0, b = 0;
    const std::string lo = text.substr(eq + 1, colon - eq - 1), hi = text.substr(colon + 1);
    const double lower = std::stod(lo, &a), upper = std::stod(hi, &b);
    if (a != lo.size() || b != hi.size()) throw std::invalid_argument("trailing text");
    return {text.substr(0, eq), {lower, upper}};
  } catch (const std::exception&) {
    throw ParameterError("--range '" + text + "': LOWER and UPPER must be numbers");
  }
}

int run_tune(TuneOptions& o, const std::string& command) {
  DesignStudyOptions study = named_gait_study(o.gait, o.subject, o.model);
  study.free = o.free;
  for (const std::string& r : o.ranges) study.ranges.push_back(parse_range(r));
  study.designs = o.designs;
  study.grid = o.grid;
  study.seed = o.seed;
  study.threads = o.threads;
  study.settings_file = o.settings;
  study.overwrite = o.overwrite;
  study.out = o.out;
  ensure_directory(o.out);
  InterruptGuard guard;
  std::fprintf(stderr, "tune_prosthesis: gait %s, %d designs and the current setting on %s\n", o.gait.c_str(), o.designs,
               workers_description(o.threads).c_str());
  const DesignStudyResult result = run_design_study(study);
  if (result.interrupted) {
    std::fprintf(stderr, "tune_prosthesis: interrupted; rerun the same command to resume from %s/design_journal.csv\n", o.out.c_str());
    return static_cast<int>(exit_interrupted);
  }
  write_design_study_report(result, o.out, command);
  std::printf("tune_prosthesis: %zu designs (%ld simulated now, %ld from the journal) in %.1f s; %zu on the feasible Pareto set; ",
              result.designs.size(), result.evaluated, result.replayed, result.wall_seconds, result.pareto.size());
  if (result.recommended < 0) std::printf("no feasible design to recommend\n");
  else std::printf("recommended design %ld (report %s/report.json)\n", result.recommended, o.out.c_str());
  if (!result.grid.empty())
    std::printf("tune_prosthesis: brute force on %zu grid designs: epsilon %.3g (study over grid) / %.3g (grid over study), "
                "median grid resolution %.3g; %zu grid and %zu study Pareto points beyond their resolution: %s\n",
                result.grid.size(), result.comparison.epsilon_study_over_grid, result.comparison.epsilon_grid_over_study,
                result.comparison.median_resolution, result.comparison.grid_points_beyond, result.comparison.study_points_beyond,
                result.comparison.agree ? "the fronts agree" : "the fronts differ");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Design by simulation: the prosthesis settings that make a person walk best (NSGA-II over the knee's settings)"};
  gait::use_command_line_conventions(app);
  TuneOptions options;
  add_tune_options(app, options);
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  std::string command = "tune_prosthesis";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  return run_app([&] { return run_tune(options, command); });
}
