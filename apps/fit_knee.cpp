// fit_knee: fit the prosthesis to the measured knee angle (paper section 3.2: the hydraulic
// stiffness k and damping c, k = 20400 N/m, c/k = 0.05; --free fits any constant of
// prosthesis.yaml or parameter of the prosthesis description that has a fit_range there, such as
// the cylinder's mount offsets). Writes <out>/fit.json (per free parameter its value, standard
// error, 95 % profile interval, at_bound and verdict; the correlation matrix; the RMS per fitted
// cycle and on a held-out cycle; simulations, wall time, the model matching), fit.csv and fit.png
// (fitted curve over the measured one), validation.csv/png (the held-out cycle) and
// fit_landscape.csv/png (the RMS over the two most correlated free parameters, with the fit's
// path). Every simulation goes to <out>/fit_journal.csv: a fit stopped with Ctrl-C (exit status
// 130) resumes from it when the same command is run again (a journal of another configuration is
// replaced, with a message).
//
//   fit_knee --k-start 10200 --c-start 510 --out out/fit
//   fit_knee --free k,c,cylinder_lower_offset --out out/fit_mount
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>

#include "runtime/interface/exit_status.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/knee_comparison.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/signals/knee_features.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/support/resumable_results.hpp"

namespace {

// NaN (not defined) as JSON null.
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The number of heel-strike-to-heel-strike cycles of the record's events.
int measured_cycles(const gait::ProsthesisExperimentOptions& o) {
  const std::string events = o.events_csv.empty() ? gait::default_gait_events_path() : o.events_csv;
  return static_cast<int>(gait::load_gait_events(events, o.events_method).heel_strikes.size()) - 1;
}

// A log parameter over more than a factor 3 is drawn on a log axis (a narrower one would show no
// tick labels there).
bool wide(const gait::FittedParameter& p, const std::vector<double>& grid) {
  return p.log_scale && grid.back() > 3 * grid.front();
}

void write_landscape(const std::string& out, const gait::KneeFitResult& r) {
  const gait::KneeFitLandscape& l = r.landscape;
  const gait::FittedParameter &px = r.parameters[l.x], &py = r.parameters[l.y];
  {
    gait::AtomicFile csv(out + "/fit_landscape.csv");
    csv.stream() << px.name << "_" << px.unit << "," << py.name << "_" << py.unit << ",rms_deg\n";
    csv.stream().precision(10);
    for (std::size_t j = 0; j < l.ys.size(); ++j)
      for (std::size_t i = 0; i < l.xs.size(); ++i) csv.stream() << l.xs[i] << "," << l.ys[j] << "," << l.rms_deg[j][i] << "\n";
    csv.commit();
  }
  gait::Series path{"fit's path (start of refinement to end)", {}, {}, "linespoints"};
  for (const auto& v : r.path) path.x.push_back(v[l.x]), path.y.push_back(v[l.y]);
  gait::Series end{"fitted", {px.value}, {py.value}, "points"};
  char title[256];
  std::snprintf(title, sizeof title, "Knee-angle RMS [deg] over %s and %s (correlation %.2f), others at the fit",
                px.name.c_str(), py.name.c_str(), r.correlation[l.x][l.y]);
  gait::write_heatmap_png(title, px.name + " [" + px.unit + "]", py.name + " [" + py.unit + "]", l.xs, l.ys, l.rms_deg,
                          "RMS [deg]", out + "/fit_landscape.png", 900, 700, {path, end}, wide(px, l.xs), wide(py, l.ys));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fit the prosthesis (hydraulic k and c, or any --free parameters) to the measured knee angle (Ceres)"};
  gait::use_command_line_conventions(app);
  gait::ProsthesisExperimentOptions options;
  gait::KneeFitOptions fit;
  std::string out = "out/fit";
  std::vector<std::string> starts, fit_cycles;
  std::optional<double> k_start, c_start;  // default: half the parameter file's k and c (the paper's start: 10200, 510)
  int validation_cycle = -1;
  gait::add_experiment_options(app, options);
  app.add_option("--free", fit.free,
                 "free parameters, comma-separated: k, c or any name of prosthesis.yaml or of the prosthesis "
                 "description with a fit_range in prosthesis.yaml (e.g. k,c,cylinder_lower_offset)")
      ->delimiter(',');
  app.add_option("--k-start", k_start, "start value of k (four-bar: [N/m]; default: half the parameter file's k)");
  app.add_option("--c-start", c_start, "start value of c (four-bar: [N s/m]; default: half the parameter file's c)");
  app.add_option("--start", starts, "start values of other free parameters, name=value,... (default: their file values)")
      ->delimiter(',');
  app.add_option("--fit-cycles", fit_cycles, "measured cycles fitted together, comma-separated (default: --cycle)")
      ->delimiter(',');
  app.add_option("--validation-cycle", validation_cycle,
                 "held-out measured cycle whose RMS is reported (default: another cycle of the record, if any; 0: none)");
  app.add_option("--cycles", fit.cycles, "simulated cycles per evaluation; the last is compared");
  app.add_option("--max-iterations", fit.max_iterations, "Levenberg-Marquardt iterations");
  app.add_option("--landscape", fit.landscape_points, "n x n cost landscape over the two most correlated parameters (0: none)")
      ->default_val(11);
  app.add_flag("--sensitivities", fit.sensitivities,
               "Levenberg-Marquardt's Jacobian from CVODES forward sensitivities (one run) instead of forward differences");
  bool no_profiles = false;
  std::vector<double> window;
  app.add_option("--fit-window", window,
                 "the part of the cycle fitted, from,to in % of the cycle from heel strike (default 0,100; e.g. 60,100: "
                 "the swing alone)")
      ->delimiter(',')
      ->expected(2);
  app.add_flag("--no-profiles", no_profiles, "skip the 95 % profile intervals (standard errors only)");
  app.add_option("--threads", fit.run.threads, "threads for the simulations (0: all cores)");
  app.add_option("--out", out, "output folder");
  bool fresh = false;
  app.add_flag("--fresh", fresh, "start afresh: ignore and replace <out>/fit_journal.csv (a journal of another configuration is replaced anyway)");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  if (!window.empty()) fit.phase_window = {window[0] / 100, window[1] / 100};
  return gait::run_app([&] {
    fit.profiles = !no_profiles;
    fit.start.clear();
    for (const std::string& item : starts) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw gait::ParameterError("--start: '" + item + "' is not name=value");
      double value = NAN;
      if (!CLI::detail::lexical_cast(item.substr(eq + 1), value))
        throw gait::ParameterError("--start: '" + item + "' has no number after '='");
      fit.start[item.substr(0, eq)] = value;
    }
    // The measured cycles: fitted ones and the held-out one (a bad number is bad input, status 2).
    std::vector<int> cycles;
    for (const std::string& c : fit_cycles) {
      int cycle = 0;
      if (!CLI::detail::lexical_cast(c, cycle)) throw gait::ParameterError("--fit-cycles: '" + c + "' is not a cycle number");
      cycles.push_back(cycle);
    }
    const std::string cycle_option = cycles.empty() ? "--cycle" : "--fit-cycles";
    if (cycles.empty()) cycles.push_back(options.cycle);
    const int available = measured_cycles(options);
    for (int c : cycles)
      gait::check_range(cycle_option + " (the record's events have " + std::to_string(available) + " cycles)", c, 1, available);
    gait::check_range("--cycles (simulated cycles per evaluation)", fit.cycles, 1, 10000);
    if (validation_cycle < 0) {  // the first cycle of the record that is not fitted
      validation_cycle = 0;
      for (int c = 1; c <= available && !validation_cycle; ++c)
        if (std::find(cycles.begin(), cycles.end(), c) == cycles.end()) validation_cycle = c;
    } else if (validation_cycle > 0) {
      gait::check_range("--validation-cycle (the record's events have " + std::to_string(available) + " cycles)",
                        validation_cycle, 1, available);
    }

    gait::InterruptGuard guard;
    fit.journal_path = out + "/fit_journal.csv";
    fit.journal_overwrite = fresh;
    std::vector<std::unique_ptr<gait::ProsthesisExperiment>> experiments;
    std::vector<const gait::ProsthesisExperiment*> fitted;
    for (int c : cycles) {
      gait::ProsthesisExperimentOptions o = options;
      o.cycle = c;
      experiments.push_back(std::make_unique<gait::ProsthesisExperiment>(o));
      fitted.push_back(experiments.back().get());
      std::fprintf(stderr, "fit_knee: %s\n", fitted.back()->describe().c_str());
    }
    std::unique_ptr<gait::ProsthesisExperiment> held_out;
    if (validation_cycle > 0) {
      gait::ProsthesisExperimentOptions o = options;
      o.cycle = validation_cycle;
      held_out = std::make_unique<gait::ProsthesisExperiment>(o);
      std::fprintf(stderr, "fit_knee: validation on %s\n", held_out->describe().c_str());
    }
    gait::set_knee_start(*fitted.front(), k_start, c_start, fit);  // --start by the file's name wins
    // A start value for a parameter that is not free would be ignored silently.
    for (const auto& s : fit.start) {
      if (s.first == "k" || s.first == "c") continue;  // --k-start, --c-start always have a value
      bool used = false;
      for (const std::string& f : fit.free) used = used || fitted.front()->tunable(f).name == fitted.front()->tunable(s.first).name;
      if (!used) throw gait::ParameterError("--start: '" + s.first + "' is not a free parameter (--free " + CLI::detail::join(fit.free) + ")");
    }
    gait::ensure_directory(out);  // every input checked: a refusal writes nothing
    gait::KneeFitResult r;
    try {
      r = gait::fit_knee(fitted, fit, {}, held_out.get());
    } catch (const gait::ResultsFileError& e) {
      // A journal of another configuration (changed data, parameters or options): a fit is
      // seconds, not hours, so start afresh rather than refuse, and say so.
      std::fprintf(stderr, "fit_knee: %s\nfit_knee: starting afresh, replacing %s\n", e.what(), fit.journal_path.c_str());
      fit.journal_overwrite = true;
      r = gait::fit_knee(fitted, fit, {}, held_out.get());
    }
    if (r.interrupted) {
      std::fprintf(stderr, "fit_knee: interrupted after %d simulations (%d reused); rerun the same command to resume from %s\n",
                   r.simulations, r.reused_simulations, fit.journal_path.c_str());
      return static_cast<int>(gait::exit_interrupted);
    }
    for (const gait::ProsthesisRun& run : r.best)
      if (!run.ok()) {
        std::cerr << "fit_knee: the simulation at the fitted values failed: " << run.sim.message << "\n";
        return gait::exit_code(run.sim.outcome);
      }

    nlohmann::json j;
    nlohmann::json parameters;
    for (const gait::FittedParameter& p : r.parameters) {
      nlohmann::json e = {{"value", p.value},
                          {"unit", p.unit},
                          {"start", p.start},
                          {"fit_range", {p.lower, p.upper}},
                          {"log_scale", p.log_scale},
                          {"at_bound", p.at_bound},
                          {"identified", p.identified},
                          {"verdict", p.verdict}};
      if (std::isfinite(p.std_error)) e["std_error"] = p.std_error;
      if (fit.profiles) {
        e["interval_95"] = {{"lower", number_or_null(p.interval_lower)}, {"upper", number_or_null(p.interval_upper)}};
        e["interval_end_is_jump"] = {{"lower", p.lower_end_is_jump}, {"upper", p.upper_end_is_jump}};
      }
      parameters[p.name] = e;
    }
    j["parameters"] = parameters;
    nlohmann::json names = nlohmann::json::array(), matrix = nlohmann::json::array();
    for (std::size_t a = 0; a < r.parameters.size(); ++a) {
      names.push_back(r.parameters[a].name);
      nlohmann::json row = nlohmann::json::array();
      for (double v : r.correlation[a]) row.push_back(number_or_null(v));
      matrix.push_back(row);
    }
    j["correlation"] = {{"parameters", names}, {"matrix", matrix}};
    if (options.model == "prosthesis") {  // the four-bar's hydraulic cylinder (the paper's k, c)
      j["k_N_per_m"] = r.k;
      j["c_N_s_per_m"] = r.c;
      j["c_over_k_s"] = r.c_over_k;
      j["se_k_N_per_m"] = number_or_null(r.se_k);
      j["se_c_N_s_per_m"] = number_or_null(r.se_c);
    }
    j["rms_deg"] = r.rms_deg;
    j["fit_window_percent"] = {100 * fit.phase_window.first, 100 * fit.phase_window.second};
    nlohmann::json per_cycle = nlohmann::json::array();
    for (std::size_t i = 0; i < cycles.size(); ++i) per_cycle.push_back({{"cycle", cycles[i]}, {"rms_deg", r.rms_per_cycle[i]}});
    j["fitted_cycles"] = per_cycle;
    if (!r.lower_minimum.empty()) {
      nlohmann::json lower;
      for (std::size_t i = 0; i < r.parameters.size(); ++i) lower[r.parameters[i].name] = r.lower_minimum[i];
      j["lower_minimum"] = {{"values", lower}, {"rms_deg", r.lower_minimum_rms_deg}};
    }
    if (held_out)
      j["validation"] = {{"cycle", validation_cycle}, {"rms_deg", number_or_null(r.validation_rms_deg)},
                         {"outcome", r.validation.ok() ? "completed" : r.validation.sim.message}};
    if (std::isfinite(r.nested_rms_deg))
      j["nested_fit"] = {{"free", "k, c"}, {"rms_deg", r.nested_rms_deg},
                         {"simulations", r.simulations_nested}};
    {
      const gait::ProsthesisRun& run = r.best.front();
      const gait::KneeFeatures model = gait::knee_features(run.cycle_phase, run.knee_model, gait::kKneeStanceEnd),
                               measured = gait::knee_features(run.cycle_phase, run.knee_measured, gait::kKneeStanceEnd);
      const auto features = [](const gait::KneeFeatures& f) {
        return nlohmann::json{{"stance_max_deg", f.stance_max_deg}, {"swing_peak_deg", f.swing_peak_deg},
                              {"swing_peak_percent", 100 * f.swing_peak_phase}};
      };
      j["knee_features"] = {{"stance_share", gait::kKneeStanceEnd}, {"model", features(model)}, {"measured", features(measured)},
                            {"cycle", cycles.front()}};
    }
    j["simulations"] = r.simulations;
    j["reused_simulations"] = r.reused_simulations;
    j["iterations"] = r.iterations;
    j["wall_seconds"] = r.wall_seconds;
    j["converged"] = r.converged;
    j["ceres"] = r.report;
    j["derivatives"] = fit.sensitivities ? "CVODES forward sensitivities" : "forward differences";
    j["cost_history"] = r.cost_history;
    j["path"] = r.path;
    j["matching"] = {{"description", fitted.front()->describe()},
                     {"hip_y_offset_m", fitted.front()->hip_y_offset()},
                     {"leg_length_scale", fitted.front()->leg_length_scale()},
                     {"hip_y_scale", options.drive.hip_y_scale},
                     {"cycles_per_evaluation", fit.cycles}};
    j["model"] = options.model;
    if (options.model == "prosthesis") j["paper"] = {{"k_N_per_m", 20400}, {"c_over_k_s", 0.05}};
    gait::write_file_atomic(out + "/fit.json", j.dump(2) + "\n");

    std::string label = fit.phase_window == std::make_pair(0.0, 1.0)
                            ? std::string("fit:")
                            : "fit over " + std::to_string(static_cast<int>(std::lround(100 * fit.phase_window.first))) + "-" +
                                  std::to_string(static_cast<int>(std::lround(100 * fit.phase_window.second))) + " %:";
    for (const gait::FittedParameter& p : r.parameters) {
      char v[96];
      std::snprintf(v, sizeof v, "%s %s = %.4g %s", &p == &r.parameters.front() ? "" : ",", p.name.c_str(), p.value,
                    p.unit.c_str());
      label += v;
    }
    for (std::size_t i = 0; i < fitted.size(); ++i)
      gait::write_knee_comparison(out, i ? "fit_cycle" + std::to_string(cycles[i]) : "fit", r.best[i], *fitted[i],
                                  label + " (cycle " + std::to_string(cycles[i]) + ")", r.rms_per_cycle[i]);
    if (held_out && r.validation.ok())
      gait::write_knee_comparison(out, "validation", r.validation, *held_out,
                                  label + " (held-out cycle " + std::to_string(validation_cycle) + ")", r.validation_rms_deg);
    if (!r.landscape.xs.empty()) write_landscape(out, r);

    for (const gait::FittedParameter& p : r.parameters) {
      std::printf("%s = %.6g", p.name.c_str(), p.value);
      if (std::isfinite(p.std_error)) std::printf(" +- %.3g", p.std_error);
      std::printf(" %s: %s\n", p.unit.c_str(), p.verdict.c_str());
    }
    if (!r.lower_minimum.empty()) {
      std::string start;
      for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        char v[96];
        std::snprintf(v, sizeof v, "%s%s=%.6g", i ? "," : "", r.parameters[i].name.c_str(), r.lower_minimum[i]);
        start += v;
      }
      std::printf("fit_knee: this is a local minimum: a profile found RMS %.3f deg; rerun with --start %s\n",
                  r.lower_minimum_rms_deg, start.c_str());
    }
    std::printf("RMS %.3f deg over cycle(s) %s", r.rms_deg, CLI::detail::join(cycles).c_str());
    if (held_out) std::printf(", %.3f deg on held-out cycle %d", r.validation_rms_deg, validation_cycle);
    std::printf("; %d simulations, %d iterations, %.2f s\n", r.simulations, r.iterations, r.wall_seconds);
    return 0;
  });
}
