#include "runtime/presentation/knee_fit_report.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "runtime/presentation/knee_comparison.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/signals/knee_features.hpp"
#include "runtime/support/atomic_file.hpp"

namespace gait {

namespace {

// NaN (not defined) as JSON null.
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// printf's output as a string.
__attribute__((format(printf, 1, 2))) std::string printed(const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  std::string s(static_cast<std::size_t>(std::vsnprintf(nullptr, 0, format, args)), '\0');
  std::vsnprintf(s.data(), s.size() + 1, format, again);
  va_end(again);
  va_end(args);
  return s;
}

// Per free parameter: its value, start, range, standard error, verdict and (with profiles) its
// 95 % interval.
nlohmann::json fitted_parameters_json(const KneeFitResult& r, bool profiles) {
  nlohmann::json parameters;
  for (const FittedParameter& p : r.parameters) {
    nlohmann::json e = {{"value", p.value},
                        {"unit", p.unit},
                        {"start", p.start},
                        {"fit_range", {p.lower, p.upper}},
                        {"log_scale", p.log_scale},
                        {"at_bound", p.at_bound},
                        {"identified", p.identified},
                        {"verdict", p.verdict}};
    if (std::isfinite(p.std_error)) e["std_error"] = p.std_error;
    if (profiles) {
      e["interval_95"] = {{"lower", number_or_null(p.interval_lower)}, {"upper", number_or_null(p.interval_upper)}};
      e["interval_end_is_jump"] = {{"lower", p.lower_end_is_jump}, {"upper", p.upper_end_is_jump}};
    }
    parameters[p.name] = e;
  }
  return parameters;
}

nlohmann::json correlation_json(const KneeFitResult& r) {
  nlohmann::json names = nlohmann::json::array(), matrix = nlohmann::json::array();
  for (std::size_t a = 0; a < r.parameters.size(); ++a) {
    names.push_back(r.parameters[a].name);
    nlohmann::json row = nlohmann::json::array();
    for (double v : r.correlation[a]) row.push_back(number_or_null(v));
    matrix.push_back(row);
  }
  return {{"parameters", names}, {"matrix", matrix}};
}

// The stance flexion and swing peak of the fitted and the measured knee of a run.
nlohmann::json knee_features_json(const ProsthesisRun& run, int cycle) {
  const KneeFeatures model = knee_features(run.cycle_phase, run.knee_model, kKneeStanceEnd),
                     measured = knee_features(run.cycle_phase, run.knee_measured, kKneeStanceEnd);
  const auto features = [](const KneeFeatures& f) {
    return nlohmann::json{{"stance_max_deg", f.stance_max_deg}, {"swing_peak_deg", f.swing_peak_deg},
                          {"swing_peak_percent", 100 * f.swing_peak_phase}};
  };
  return {{"stance_share", kKneeStanceEnd}, {"model", features(model)}, {"measured", features(measured)}, {"cycle", cycle}};
}

// The figures' label: the fit's window (when not the whole cycle) and its values.
std::string knee_fit_label(const KneeFitStudy& study) {
  const std::pair<double, double> w = study.fit.phase_window;
  std::string label = w == std::make_pair(0.0, 1.0)
                          ? std::string("fit:")
                          : "fit over " + std::to_string(static_cast<int>(std::lround(100 * w.first))) + "-" +
                                std::to_string(static_cast<int>(std::lround(100 * w.second))) + " %:";
  for (const FittedParameter& p : study.result.parameters) {
    char v[96];
    std::snprintf(v, sizeof v, "%s %s = %.4g %s", &p == &study.result.parameters.front() ? "" : ",", p.name.c_str(),
                  p.value, p.unit.c_str());
    label += v;
  }
  return label;
}

// A log parameter over more than a factor 3 is drawn on a log axis (a narrower one would show no
// tick labels there).
bool wide(const FittedParameter& p, const std::vector<double>& grid) { return p.log_scale && grid.back() > 3 * grid.front(); }

}  // namespace

nlohmann::json knee_fit_json(const KneeFitStudy& study) {
  const KneeFitResult& r = study.result;
  const KneeFitOptions& fit = study.fit;
  const ProsthesisExperimentOptions& options = study.experiment;
  nlohmann::json j;
  j["parameters"] = fitted_parameters_json(r, fit.profiles);
  j["correlation"] = correlation_json(r);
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
  for (std::size_t i = 0; i < study.cycles.fitted.size(); ++i)
    per_cycle.push_back({{"cycle", study.cycles.fitted[i]}, {"rms_deg", r.rms_per_cycle[i]}});
  j["fitted_cycles"] = per_cycle;
  if (!r.lower_minimum.empty()) {
    nlohmann::json lower;
    for (std::size_t i = 0; i < r.parameters.size(); ++i) lower[r.parameters[i].name] = r.lower_minimum[i];
    j["lower_minimum"] = {{"values", lower}, {"rms_deg", r.lower_minimum_rms_deg}};
  }
  if (study.held_out)
    j["validation"] = {{"cycle", study.cycles.validation}, {"rms_deg", number_or_null(r.validation_rms_deg)},
                       {"outcome", r.validation.ok() ? "completed" : r.validation.sim.message}};
  if (std::isfinite(r.nested_rms_deg))
    j["nested_fit"] = {{"free", "k, c"}, {"rms_deg", r.nested_rms_deg}, {"simulations", r.simulations_nested}};
  j["knee_features"] = knee_features_json(r.best.front(), study.cycles.fitted.front());
  j["simulations"] = r.simulations;
  j["reused_simulations"] = r.reused_simulations;
  j["iterations"] = r.iterations;
  j["wall_seconds"] = r.wall_seconds;
  j["converged"] = r.converged;
  j["ceres"] = r.report;
  j["derivatives"] = fit.sensitivities ? "CVODES forward sensitivities" : "forward differences";
  j["cost_history"] = r.cost_history;
  j["path"] = r.path;
  const ProsthesisExperiment& first = *study.fitted.front();
  j["matching"] = {{"description", first.describe()},
                   {"hip_y_offset_m", first.hip_y_offset()},
                   {"leg_length_scale", first.leg_length_scale()},
                   {"hip_y_scale", options.drive.hip_y_scale},
                   {"cycles_per_evaluation", fit.cycles}};
  j["model"] = options.model;
  if (options.model == "prosthesis") j["paper"] = {{"k_N_per_m", 20400}, {"c_over_k_s", 0.05}};
  return j;
}

void write_knee_fit_landscape(const std::string& out, const KneeFitResult& r) {
  const KneeFitLandscape& l = r.landscape;
  const FittedParameter &px = r.parameters[l.x], &py = r.parameters[l.y];
  {
    AtomicFile csv(out + "/fit_landscape.csv");
    csv.stream() << px.name << "_" << px.unit << "," << py.name << "_" << py.unit << ",rms_deg\n";
    csv.stream().precision(10);
    for (std::size_t j = 0; j < l.ys.size(); ++j)
      for (std::size_t i = 0; i < l.xs.size(); ++i) csv.stream() << l.xs[i] << "," << l.ys[j] << "," << l.rms_deg[j][i] << "\n";
    csv.commit();
  }
  Series path{"fit's path (start of refinement to end)", {}, {}, "linespoints"};
  for (const auto& v : r.path) path.x.push_back(v[l.x]), path.y.push_back(v[l.y]);
  Series end{"fitted", {px.value}, {py.value}, "points"};
  char title[256];
  std::snprintf(title, sizeof title, "Knee-angle RMS [deg] over %s and %s (correlation %.2f), others at the fit",
                px.name.c_str(), py.name.c_str(), r.correlation[l.x][l.y]);
  write_heatmap_png(title, px.name + " [" + px.unit + "]", py.name + " [" + py.unit + "]", l.xs, l.ys, l.rms_deg,
                    "RMS [deg]", out + "/fit_landscape.png", 900, 700, {path, end}, wide(px, l.xs), wide(py, l.ys));
}

void write_knee_fit_report(const std::string& out, const KneeFitStudy& study) {
  const KneeFitResult& r = study.result;
  const std::vector<int>& cycles = study.cycles.fitted;
  write_file_atomic(out + "/fit.json", knee_fit_json(study).dump(2) + "\n");
  const std::string label = knee_fit_label(study);
  for (std::size_t i = 0; i < study.fitted.size(); ++i)
    write_knee_comparison(out, i ? "fit_cycle" + std::to_string(cycles[i]) : "fit", r.best[i], *study.fitted[i],
                          label + " (cycle " + std::to_string(cycles[i]) + ")", r.rms_per_cycle[i]);
  if (study.held_out && r.validation.ok())
    write_knee_comparison(out, "validation", r.validation, *study.held_out,
                          label + " (held-out cycle " + std::to_string(study.cycles.validation) + ")", r.validation_rms_deg);
  if (!r.landscape.xs.empty()) write_knee_fit_landscape(out, r);
}

std::string knee_fit_summary(const KneeFitStudy& study) {
  const KneeFitResult& r = study.result;
  std::string s;
  for (const FittedParameter& p : r.parameters) {
    s += printed("%s = %.6g", p.name.c_str(), p.value);
    if (std::isfinite(p.std_error)) s += printed(" +- %.3g", p.std_error);
    s += printed(" %s: %s\n", p.unit.c_str(), p.verdict.c_str());
  }
  if (!r.lower_minimum.empty()) {
    std::string start;
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
      char v[96];
      std::snprintf(v, sizeof v, "%s%s=%.6g", i ? "," : "", r.parameters[i].name.c_str(), r.lower_minimum[i]);
      start += v;
    }
    s += printed("fit_knee: this is a local minimum: a profile found RMS %.3f deg; rerun with --start %s\n",
                 r.lower_minimum_rms_deg, start.c_str());
  }
  std::string cycles;
  for (int c : study.cycles.fitted) cycles += (cycles.empty() ? "" : ",") + std::to_string(c);
  s += printed("RMS %.3f deg over cycle(s) %s", r.rms_deg, cycles.c_str());
  if (study.held_out) s += printed(", %.3f deg on held-out cycle %d", r.validation_rms_deg, study.cycles.validation);
  return s + printed("; %d simulations, %d iterations, %.2f s\n", r.simulations, r.iterations, r.wall_seconds);
}

}  // namespace gait
