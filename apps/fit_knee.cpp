// fit_knee: fit the prosthesis to the measured knee angle (paper section 3.2: the hydraulic
// stiffness k and damping c, k = 20400 N/m, c/k = 0.05; --free fits any constant of
// prosthesis.yaml or parameter of the prosthesis description that has a fit_range there, such as
// the cylinder's mount offsets). Writes <out>/fit.json (per free parameter its value, standard
// error, 95 % profile interval, at_bound and verdict; the correlation matrix; the RMS per fitted
// cycle and on a held-out cycle; simulations, wall time, the model matching), fit.csv and fit.png
// (fitted curve over the measured one), validation.csv/png (the held-out cycle) and
// fit_landscape.csv/png (the RMS over the two most correlated free parameters, with the fit's
// path): runtime/presentation/knee_fit_report.hpp. Every simulation goes to
// <out>/fit_journal.csv: a fit stopped with Ctrl-C (exit status 130) resumes from it when the
// same command is run again (a journal of another configuration is replaced, with a message).
//
//   fit_knee --k-start 10200 --c-start 510 --out out/fit
//   fit_knee --free k,c,cylinder_lower_offset --out out/fit_mount
#include <CLI/CLI.hpp>

#include <optional>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/knee_fit_report.hpp"
#include "runtime/prosthesis/knee_fit_study.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/interrupt.hpp"

namespace {

// The command line as given.
struct FitKneeArguments {
  gait::ProsthesisExperimentOptions experiment;
  gait::KneeFitOptions fit;
  std::string out = "out/fit";
  std::vector<std::string> starts, fit_cycles;
  std::optional<double> k_start, c_start;  // default: half the parameter file's k and c (the paper's start: 10200, 510)
  int validation_cycle = -1;
  std::vector<double> window;
  bool no_profiles = false, fresh = false;
};

void add_fit_options(CLI::App& app, FitKneeArguments& a) {
  gait::add_experiment_options(app, a.experiment);
  app.add_option("--free", a.fit.free,
                 "free parameters, comma-separated: k, c or any name of prosthesis.yaml or of the prosthesis "
                 "description with a fit_range in prosthesis.yaml (e.g. k,c,cylinder_lower_offset)")
      ->delimiter(',');
  app.add_option("--k-start", a.k_start, "start value of k (four-bar: [N/m]; default: half the parameter file's k)");
  app.add_option("--c-start", a.c_start, "start value of c (four-bar: [N s/m]; default: half the parameter file's c)");
  app.add_option("--start", a.starts, "start values of other free parameters, name=value,... (default: their file values)")
      ->delimiter(',');
  app.add_option("--fit-cycles", a.fit_cycles, "measured cycles fitted together, comma-separated (default: --cycle)")
      ->delimiter(',');
  app.add_option("--validation-cycle", a.validation_cycle,
                 "held-out measured cycle whose RMS is reported (default: another cycle of the record, if any; 0: none)");
  app.add_option("--cycles", a.fit.cycles, "simulated cycles per evaluation; the last is compared");
  app.add_option("--max-iterations", a.fit.max_iterations, "Levenberg-Marquardt iterations");
  app.add_option("--landscape", a.fit.landscape_points, "n x n cost landscape over the two most correlated parameters (0: none)")
      ->default_val(11);
  app.add_flag("--sensitivities", a.fit.sensitivities,
               "Levenberg-Marquardt's Jacobian from CVODES forward sensitivities (one run) instead of forward differences");
  app.add_option("--fit-window", a.window,
                 "the part of the cycle fitted, from,to in % of the cycle from heel strike (default 0,100; e.g. 60,100: "
                 "the swing alone)")
      ->delimiter(',')
      ->expected(2);
  app.add_flag("--no-profiles", a.no_profiles, "skip the 95 % profile intervals (standard errors only)");
  app.add_option("--threads", a.fit.run.threads, "threads for the simulations (0: all cores)");
  app.add_option("--out", a.out, "output folder");
  app.add_flag("--fresh", a.fresh, "start afresh: ignore and replace <out>/fit_journal.csv (a journal of another configuration is replaced anyway)");
}

// --start name=value,... as start values by name (they replace the options' default starts).
std::map<std::string, double> parse_starts(const std::vector<std::string>& starts) {
  std::map<std::string, double> start;
  for (const std::string& item : starts) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw gait::ParameterError("--start: '" + item + "' is not name=value");
    double value = NAN;
    if (!CLI::detail::lexical_cast(item.substr(eq + 1), value))
      throw gait::ParameterError("--start: '" + item + "' has no number after '='");
    start[item.substr(0, eq)] = value;
  }
  return start;
}

// --fit-cycles as cycle numbers (a bad number is bad input, status 2).
std::vector<int> parse_cycles(const std::vector<std::string>& fit_cycles) {
  std::vector<int> cycles;
  for (const std::string& c : fit_cycles) {
    int cycle = 0;
    if (!CLI::detail::lexical_cast(c, cycle)) throw gait::ParameterError("--fit-cycles: '" + c + "' is not a cycle number");
    cycles.push_back(cycle);
  }
  return cycles;
}

// The fit, from the checked arguments to the written report; the exit status.
int fit_knee(FitKneeArguments& a) {
  a.fit.profiles = !a.no_profiles;
  a.fit.start = parse_starts(a.starts);
  gait::KneeFitCycles cycles = gait::fitted_knee_cycles(a.experiment, parse_cycles(a.fit_cycles));
  gait::kDrivenCyclesRange.check("--cycles (simulated cycles per evaluation)", a.fit.cycles);
  gait::choose_validation_cycle(cycles, a.validation_cycle);
  gait::InterruptGuard guard;
  a.fit.journal_path = a.out + "/fit_journal.csv";
  a.fit.journal_overwrite = a.fresh;
  const auto announce = [](const gait::ProsthesisExperiment& e, bool held_out) {
    std::fprintf(stderr, "fit_knee: %s%s\n", held_out ? "validation on " : "", e.describe().c_str());
  };
  gait::KneeFitStudy study = gait::knee_fit_study(a.experiment, cycles, a.fit, a.k_start, a.c_start, {}, announce);
  gait::ensure_directory(a.out);  // every input checked: a refusal writes nothing
  gait::run_knee_fit(study);
  const gait::KneeFitResult& r = study.result;
  if (r.interrupted) {
    std::fprintf(stderr, "fit_knee: interrupted after %d simulations (%d reused); rerun the same command to resume from %s\n",
                 r.simulations, r.reused_simulations, study.fit.journal_path.c_str());
    return static_cast<int>(gait::exit_interrupted);
  }
  for (const gait::ProsthesisRun& run : r.best)
    if (!run.ok()) {
      std::cerr << "fit_knee: the simulation at the fitted values failed: " << run.sim.message << "\n";
      return gait::exit_code(run.sim.outcome);
    }
  gait::write_knee_fit_report(a.out, study);
  std::fputs(gait::knee_fit_summary(study).c_str(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fit the prosthesis (hydraulic k and c, or any --free parameters) to the measured knee angle (Ceres)"};
  gait::use_command_line_conventions(app);
  FitKneeArguments arguments;
  add_fit_options(app, arguments);
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  if (!arguments.window.empty()) arguments.fit.phase_window = {arguments.window[0] / 100, arguments.window[1] / 100};
  return gait::run_app([&] { return fit_knee(arguments); });
}
