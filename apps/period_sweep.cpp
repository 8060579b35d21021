// period_sweep: period of the driven prosthesis's response over a range of one parameter (or a
// grid of two), paper section 3.2, FIGURES 5-6. Per point: `cycles` driving cycles, the
// first `transient` dropped, the stroboscopic section (knee angle, knee rate, foot angle once per
// cycle) and its period (runtime/prosthesis/period_sweep.hpp for the definitions and the tolerance).
//
//   period_sweep --param k --from 20400 --to 12000 --points 60 --out out/period_sweep
//   period_sweep --param k --from 20400 --to 8000 --points 40 --param2 hip_y_scale --from2 1.0
//                --to2 1.1 --points2 5 --out out/grid
//   period_sweep ... --timeseries k=14000,k=14000:hip_y_scale=1.06
//
// Writes into --out:
//   sweep.csv           one line per point (resumable: rerun the same command after Ctrl-C)
//   bifurcation.png     section samples against the first parameter, coloured by detected period,
//                       and the period itself
//   period_map.png      detected period over the grid (2-D sweeps)
//   timeseries_<label>.png/.csv  knee angle over the last cycles of chosen points, section marked
//   summary.json        settings, counts and the parameter ranges of each period
//
// Exit status: 0 ok (failed simulations are points of the sweep, not errors), 1 error, 2 bad input,
// 130 interrupted (the finished points are kept in sweep.csv; the same command resumes).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/prosthesis/period_sweep.hpp"
#include "runtime/presentation/plot.hpp"

namespace {

using gait::SweepParameter;
using gait::SweepPoint;

std::string axis_label(SweepParameter p, const gait::PeriodSweepSettings& settings) {
  std::string s = gait::parameter_name(p);
  const std::string unit = gait::parameter_unit(p, settings);
  return unit == "1" ? s : s + " [" + unit + "]";
}

std::string period_label(int period) {
  if (period < 0) return "failed / unbounded";
  if (period == 0) return "no period <= max";
  return "period " + std::to_string(period);
}

std::string format_short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// "k=14000:hip_y_scale=1.06" -> overrides; label for file names "k14000_hip_y_scale1.06".
struct SeriesSpec {
  std::string text, label;
  std::vector<std::pair<SweepParameter, double>> overrides;
};

SeriesSpec parse_spec(const std::string& text) {
  SeriesSpec s;
  s.text = text;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw gait::ParameterError("--timeseries '" + text + "': expected name=value[:name=value], e.g. k=14000");
    const SweepParameter p = gait::parse_sweep_parameter(item.substr(0, eq));
    char* end = nullptr;
    const std::string value = item.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw gait::ParameterError("--timeseries '" + text + "': bad value '" + value + "'");
    s.overrides.push_back({p, v});
    s.label += std::string(s.label.empty() ? "" : "_") + gait::parameter_name(p) + format_short(v);
  }
  if (s.overrides.empty()) throw gait::ParameterError("--timeseries: empty point");
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// bifurcation.png: section knee angle (and foot angle) samples against parameter 1, one series per
// detected period; a last panel with the period. For a grid, one knee panel per (chosen) row.
void write_bifurcation(const gait::PeriodSweep& sweep, const std::vector<SweepPoint>& points, const std::string& path) {
  const auto& s = sweep.settings();
  const std::string xlabel = axis_label(s.axis.parameter, s);
  std::vector<int> rows;
  if (s.axis2) {
    const int n2 = s.axis2->points, shown = std::min(n2, 6);
    for (int r = 0; r < shown; ++r) rows.push_back(shown == 1 ? 0 : (r * (n2 - 1)) / (shown - 1));
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  } else {
    rows = {0};
  }
  const double lo = std::min(s.axis.from, s.axis.to), hi = std::max(s.axis.from, s.axis.to);
  const double pad = hi > lo ? 0.02 * (hi - lo) : std::max(1e-6, 0.01 * std::abs(lo));
  std::vector<gait::Figure> panels;
  auto sample_panel = [&](int row, int component, const std::string& what) {
    std::map<int, gait::Series> by_period;
    for (const SweepPoint& p : points) {
      if (p.i2 != row) continue;
      // gnuplot has 8 line colours: periods >= 5 share the last one (the CSV has them apart).
      const int period = p.bounded ? std::min(p.period, 5) : -1;
      gait::Series& ser = by_period[period];
      if (ser.label.empty())
        ser = {period < 5 ? period_label(period) : "period 5.." + std::to_string(s.period.max_period), {}, {}, "points"};
      for (const auto& v : p.section)
        if (std::isfinite(v[component])) ser.x.push_back(p.value1), ser.y.push_back(v[component]);
    }
    gait::Figure f;
    f.title = "Stroboscopic section (t = (j + " + format_short(s.section_phase) + ") T, j = " +
              std::to_string(s.transient) + ".." + std::to_string(s.transient + s.n_samples() - 1) + "): " + what;
    if (s.axis2) f.title += ", " + std::string(gait::parameter_name(s.axis2->parameter)) + " = " + format_short(s.axis2->value(row));
    f.xlabel = xlabel;
    f.ylabel = what;
    f.xrange = std::make_pair(lo - pad, hi + pad);
    // Same colour for the same period in every figure: one series per class in a fixed order
    // (failed, none, 1, 2, ...); classes without points get an unlabelled point outside the range.
    double ylo = INFINITY, yhi = -INFINITY;
    for (auto& [period, ser] : by_period)
      for (double y : ser.y) ylo = std::min(ylo, y), yhi = std::max(yhi, y);
    if (!(ylo <= yhi)) ylo = 0, yhi = 1;
    const double ypad = yhi > ylo ? 0.05 * (yhi - ylo) : 0.5;
    // Headroom above the samples for the legend (one line per period class, top right).
    f.yrange = std::make_pair(ylo - ypad, yhi + ypad + 0.7 * (yhi - ylo + 2 * ypad));
    const gait::Series placeholder{"", {lo}, {yhi + 1e3 * (yhi - ylo + 1)}, "points"};
    for (int period = -1; period <= std::min(s.period.max_period, 5); ++period) {
      auto it = by_period.find(period);
      if (it != by_period.end() && !it->second.x.empty()) f.series.push_back(it->second);
      else f.series.push_back(placeholder);
      if (period == 2) f.series.push_back(placeholder);  // skip gnuplot's pale yellow for period 3
    }
    f.height = 380;
    panels.push_back(f);
  };
  for (int row : rows) sample_panel(row, 0, "knee angle [deg]");
  if (!s.axis2) sample_panel(0, 2, "foot angle b2 [deg]");
  gait::Figure pf;
  pf.title = "Detected period (0 = none up to " + std::to_string(s.period.max_period) + ", -1 = failed); tolerance " +
             format_short(s.period.tolerance) + " in units of 1 deg, 10 deg/s, 1 deg";
  pf.xlabel = xlabel;
  pf.ylabel = "period [driving cycles]";
  pf.xrange = std::make_pair(lo - pad, hi + pad);
  pf.yrange = std::make_pair(-1.5, s.period.max_period + 0.5);
  for (int row : rows) {
    gait::Series ser{s.axis2 ? std::string(gait::parameter_name(s.axis2->parameter)) + " = " + format_short(s.axis2->value(row)) : "",
                     {}, {}, "linespoints"};
    for (const SweepPoint& p : points)
      if (p.i2 == row) ser.x.push_back(p.value1), ser.y.push_back(p.bounded ? p.period : -1);
    if (!ser.x.empty()) pf.series.push_back(ser);
  }
  if (pf.series.empty()) pf.series.push_back({"", {lo}, {0}, "dots"});
  pf.height = 300;
  panels.push_back(pf);
  gait::write_png(panels, path);
}

// period_map.png for a grid: period per cell (-1 failed, NaN missing). Axes sorted increasing.
void write_period_map(const gait::PeriodSweep& sweep, const std::vector<SweepPoint>& points, const std::string& path) {
  const auto& s = sweep.settings();
  const int n1 = s.axis.points, n2 = s.axis2->points;
  if (n1 < 2 || n2 < 2) return;
  std::vector<int> o1(n1), o2(n2);
  for (int i = 0; i < n1; ++i) o1[i] = s.axis.from <= s.axis.to ? i : n1 - 1 - i;
  for (int i = 0; i < n2; ++i) o2[i] = s.axis2->from <= s.axis2->to ? i : n2 - 1 - i;
  std::vector<double> x(n1), y(n2);
  for (int i = 0; i < n1; ++i) x[i] = s.axis.value(o1[i]);
  for (int j = 0; j < n2; ++j) y[j] = s.axis2->value(o2[j]);
  std::vector<std::vector<double>> v(n2, std::vector<double>(n1, NAN));
  std::vector<int> pos1(n1), pos2(n2);
  for (int i = 0; i < n1; ++i) pos1[o1[i]] = i;
  for (int j = 0; j < n2; ++j) pos2[o2[j]] = j;
  // Five classes on the colour map's five anchor colours (the map is continuous, so neighbouring
  // integers would look alike over a wider range): none, 1, 2, 3, >= 4; failed cells stay blank.
  for (const SweepPoint& p : points)
    v[pos2[p.i2]][pos1[p.i1]] = p.bounded ? std::min(p.period, 4) : NAN;
  gait::write_heatmap_png("Detected period of the stroboscopic section (0 = none up to " +
                              std::to_string(s.period.max_period) + ", 4 = 4 or more, blank = failed)",
                          axis_label(s.axis.parameter, s), axis_label(s.axis2->parameter, s), x, y, v,
                          "period [driving cycles]", path);
}

nlohmann::json point_json(const SweepPoint& p) {
  nlohmann::json j;
  j["k_N_per_m"] = p.parameters.k;
  j["c_N_s_per_m"] = p.parameters.c;
  j["hip_y_scale"] = p.parameters.drive.hip_y_scale;
  j["thigh_scale"] = p.parameters.drive.thigh_scale;
  j["hip_y_offset_m"] = p.hip_y_offset;
  j["outcome"] = gait::outcome_name(p.outcome);
  j["period"] = p.period;
  j["bounded"] = p.bounded;
  j["spread"] = std::isfinite(p.spread) ? nlohmann::json(p.spread) : nlohmann::json(nullptr);
  j["rms_knee_deg_vs_measured"] = std::isfinite(p.rms_deg) ? nlohmann::json(p.rms_deg) : nlohmann::json(nullptr);
  if (!p.message.empty()) j["message"] = p.message;
  return j;
}

nlohmann::json summary_json(const gait::PeriodSweep& sweep, const std::vector<SweepPoint>& points) {
  const auto& s = sweep.settings();
  nlohmann::json j;
  j["fingerprint"] = sweep.fingerprint();
  j["experiment"] = sweep.base_experiment().describe();
  j["parameter"] = gait::parameter_name(s.axis.parameter);
  j["parameter_unit"] = gait::parameter_unit(s.axis.parameter, s);
  if (s.axis2) {
    j["parameter2"] = gait::parameter_name(s.axis2->parameter);
    j["parameter2_unit"] = gait::parameter_unit(s.axis2->parameter, s);
  }
  j["points"] = sweep.size();
  j["recorded"] = points.size();
  j["period_definition"] = {
      {"section", "t = (j + phase) T, (knee angle, knee rate, foot angle b2), j after the transient"},
      {"phase", s.section_phase},
      {"cycles", s.cycles},
      {"transient", s.transient},
      {"samples", s.n_samples()},
      {"scales_deg_degps_deg", {s.scales[0] * 180 / M_PI, s.scales[1] * 180 / M_PI, s.scales[2] * 180 / M_PI}},
      {"tolerance", s.period.tolerance},
      {"max_period", s.period.max_period},
      {"min_repetitions", s.period.min_repetitions}};
  std::map<std::string, int> counts;
  std::map<int, std::pair<double, double>> extent;
  std::map<int, int> extent_points;
  for (const SweepPoint& p : points) {
    const int period = p.bounded ? p.period : -1;
    counts[period < 0 ? "failed" : std::to_string(period)]++;
    auto it = extent.find(period);
    if (it == extent.end()) extent[period] = {p.value1, p.value1};
    else it->second = {std::min(it->second.first, p.value1), std::max(it->second.second, p.value1)};
    extent_points[period]++;
  }
  j["counts"] = counts;
  nlohmann::json by = nlohmann::json::object();
  for (const auto& [period, e] : extent)
    by[period < 0 ? "failed" : std::to_string(period)] = {{"min", e.first}, {"max", e.second}, {"points", extent_points[period]}};
  j["parameter_extent_by_period"] = by;
  nlohmann::json ranges = nlohmann::json::array();
  for (const gait::PeriodRange& r : gait::period_ranges(points)) {
    nlohmann::json e = {{"period", r.period}, {"from", r.from}, {"to", r.to}, {"points", r.points}};
    if (s.axis2) e["value2"] = r.value2;
    ranges.push_back(e);
  }
  j["ranges"] = ranges;
  nlohmann::json failed = nlohmann::json::array();
  for (const SweepPoint& p : points)
    if (!p.bounded) {
      nlohmann::json e = point_json(p);
      e["index"] = p.index;
      failed.push_back(e);
    }
  j["failed_points"] = failed;
  return j;
}

// timeseries_<label>.csv/png: the knee angle over the last `last_cycles` cycles, the section points
// marked, and the section knee angle over all cycles (transient included).
nlohmann::json write_timeseries(const gait::PeriodSweep& sweep, const SeriesSpec& spec, int last_cycles,
                                const std::string& out) {
  const auto& s = sweep.settings();
  const gait::PointParameters par = sweep.parameters(spec.overrides);
  gait::ProsthesisRun run;
  SweepPoint pt = sweep.evaluate(par, &run);
  nlohmann::json info = point_json(pt);
  info["label"] = spec.label;
  info["spec"] = spec.text;
  std::vector<double> spreads;
  for (double v : pt.spreads) spreads.push_back(std::isfinite(v) ? v : -1);
  info["spreads_n1_up"] = spreads;
  const gait::Trajectory& tr = run.sim.trajectory;
  if (tr.rows.empty()) return info;
  const double T = sweep.base_experiment().period();
  const int kc = tr.column("knee2"), fc = tr.column("b2"), rc = tr.column("knee2_rate");
  const double t_last = tr.rows.back()[0];
  const int cycles_done = static_cast<int>(std::floor(t_last / T + 1e-9));
  const double t0 = std::max(0.0, (cycles_done - last_cycles) * T);
  constexpr double deg = 180 / M_PI;

  const std::string csv_path = out + "/timeseries_" + spec.label + ".csv";
  std::ostringstream note;
  note << sweep.base_experiment().describe() << "; point " << spec.text << ": k = " << par.k << " " << s.stiffness_unit
       << ", c = " << par.c << " " << s.damping_unit << ", hip_y_scale " << par.drive.hip_y_scale << ", thigh_scale " << par.drive.thigh_scale << ", hip_y_offset "
       << pt.hip_y_offset << " m; outcome " << gait::outcome_name(pt.outcome) << ", detected period " << pt.period << " (spread " << pt.spread << ")";
  gait::write_csv_metadata(csv_path, {{"note", note.str()},
                                      {"is_section", "rows with is_section = 1 are the stroboscopic samples t = (j + " +
                                                         gait::format_field(s.section_phase) + ") T"}});
  gait::AtomicFile csv(csv_path);
  csv.stream() << "t_s,t_over_T,knee_deg,knee_rate_deg_s,foot_deg,is_section\n";
  csv.stream().precision(8);
  gait::Series knee{"knee angle", {}, {}, "lines"}, marks{"section samples", {}, {}, "points"};
  std::vector<std::pair<double, bool>> times;
  for (const auto& row : tr.rows)
    if (row[0] >= t0 - 1e-9) times.push_back({row[0], false});
  for (int j = 0; (j + s.section_phase) * T <= t_last + 1e-9; ++j)
    if ((j + s.section_phase) * T >= t0 - 1e-9) times.push_back({(j + s.section_phase) * T, true});
  std::stable_sort(times.begin(), times.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, is_section] : times) {
    const double kv = tr.interpolate(kc, t) * deg;
    csv.stream() << t << "," << t / T << "," << kv << "," << tr.interpolate(rc, t) * deg << ","
                 << tr.interpolate(fc, t) * deg << "," << (is_section ? 1 : 0) << "\n";
    (is_section ? marks : knee).x.push_back(t / T);
    (is_section ? marks : knee).y.push_back(kv);
  }
  csv.commit();

  gait::Figure f1;
  char title[512];
  std::snprintf(title, sizeof title, "Knee angle at %s: %s, spread %.2g (c = %.4g %s, hip offset %.2f mm)",
                spec.text.c_str(), pt.bounded ? period_label(pt.period).c_str() : (std::string("failed: ") + gait::outcome_name(pt.outcome)).c_str(),
                pt.spread, par.c, s.damping_unit.c_str(), pt.hip_y_offset * 1000);
  f1.title = title;
  f1.xlabel = "time / driving period T";
  f1.ylabel = "knee angle [deg]";
  f1.series = {knee};
  if (!marks.x.empty()) f1.series.push_back(marks);
  f1.height = 420;
  gait::Figure f2;
  f2.title = "Section knee angle per cycle, transient included (period detected on j >= " + std::to_string(s.transient) + ")";
  f2.xlabel = "cycle j";
  f2.ylabel = "knee angle at t = (j + phase) T [deg]";
  gait::Series all{"section samples", {}, {}, "linespoints"};
  for (int j = 0; (j + s.section_phase) * T <= t_last + 1e-9; ++j) {
    all.x.push_back(j);
    all.y.push_back(tr.interpolate(kc, (j + s.section_phase) * T) * deg);
  }
  f2.series = {all};
  f2.height = 300;
  gait::write_png(std::vector<gait::Figure>{f1, f2}, out + "/timeseries_" + spec.label + ".png");
  return info;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Period of the driven prosthesis's response over a parameter range (paper FIGURES 5-6)"};
  gait::use_command_line_conventions(app);
  gait::ProsthesisExperimentOptions options;
  gait::PeriodSweepSettings settings;
  std::string param = "k", param2, out = "out/period_sweep", timeseries;
  double from = 20400, to = 12000, from2 = NAN, to2 = NAN, c_fixed = NAN;
  int points = 60, points2 = 5, ts_cycles = 8;
  unsigned threads = 0;
  bool overwrite = false, no_figures = false;
  gait::add_experiment_options(app, options);
  app.add_option("--param", param, "swept parameter: k, c, c_over_k (c/k), hip_y_scale, thigh_scale, hip_y_offset");
  app.add_option("--from", from, "first value of --param");
  app.add_option("--to", to, "last value of --param");
  app.add_option("--points", points, "number of values of --param (linear spacing)");
  app.add_option("--param2", param2, "second swept parameter (2-D grid)");
  app.add_option("--from2", from2, "first value of --param2");
  app.add_option("--to2", to2, "last value of --param2");
  app.add_option("--points2", points2, "number of values of --param2");
  app.add_option("--k", settings.k, "hydraulic stiffness [N/m] when k is not swept (default: the parameter folder's prosthesis.yaml)");
  app.add_option("--c-over-k", settings.c_over_k, "damping follows k: c = ratio * k [s] (paper: 0.05)");
  app.add_option("--c", c_fixed, "fixed damping [N s/m] instead of c = ratio * k");
  app.add_option("--cycles", settings.cycles, "driving cycles per point");
  app.add_option("--transient", settings.transient, "cycles dropped before the section is sampled");
  app.add_option("--section-phase", settings.section_phase, "section at t = (j + phase) T, phase in [0, 1)");
  app.add_option("--tolerance", settings.period.tolerance, "period tolerance, in units of 1 deg, 10 deg/s, 1 deg");
  app.add_option("--max-period", settings.period.max_period, "largest period searched");
  app.add_option("--rows-per-cycle", settings.output_per_cycle, "trajectory rows per cycle");
  app.add_option("--threads", threads, "worker threads (0 = all cores)");
  app.add_option("--out", out, "output folder");
  app.add_option("--timeseries", timeseries, "points for knee time series, e.g. k=14000,k=14000:hip_y_scale=1.06");
  app.add_option("--timeseries-cycles", ts_cycles, "cycles shown in the time series");
  app.add_flag("--overwrite", overwrite, "replace a sweep.csv of another configuration");
  app.add_flag("--no-figures", no_figures, "write sweep.csv and summary.json only");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return gait::run_app([&] {
    settings.axis = {gait::parse_sweep_parameter(param), from, to, points};
    if (!param2.empty()) {
      if (std::isnan(from2) || std::isnan(to2)) throw gait::ParameterError("--param2 needs --from2 and --to2");
      settings.axis2 = gait::SweepAxis{gait::parse_sweep_parameter(param2), from2, to2, points2};
    }
    settings.c = c_fixed;
    if (app.count("--k")) gait::checked_knee_stiffness("--k", settings.k);
    if (app.count("--c")) gait::checked_knee_damping("--c", c_fixed);
    std::vector<SeriesSpec> specs;
    for (const std::string& t : split(timeseries, ',')) specs.push_back(parse_spec(t));
    gait::check_range("--timeseries-cycles", ts_cycles, 1, 1000);
    const gait::PeriodSweep sweep(options, settings);  // checks the settings and the record
    gait::ensure_directory(out);
    std::fprintf(stderr, "period_sweep: %s\nperiod_sweep: %s\n", sweep.base_experiment().describe().c_str(),
                 sweep.settings().describe().c_str());
    const unsigned n_threads = gait::resolve_thread_count(threads);
    gait::SweepRunResult result;
    {
      gait::InterruptGuard guard;
      gait::SweepRunOptions ro;
      ro.run.threads = n_threads;
      ro.overwrite = overwrite;
      ro.run.progress = true;
      result = sweep.run(out + "/sweep.csv", ro);
    }
    const auto& oc = result.outcome;
    std::fprintf(stderr, "period_sweep: %zu points computed in %.1f s (%.3f points/s, %s), %zu resumed from %s/sweep.csv\n",
                 oc.computed, result.seconds, oc.computed > 0 ? oc.computed / result.seconds : 0.0,
                 gait::workers_description(n_threads).c_str(), oc.skipped, out.c_str());
    if (oc.status == gait::Outcome::interrupted) {
      std::fprintf(stderr, "period_sweep: interrupted with %zu of %ld points done; run the same command to resume\n",
                   result.points.size(), sweep.size());
      return gait::interrupted_exit_code();
    }
    // Under MPI the other ranks have served their points; rank 0 writes the summary and figures.
    if (!gait::is_output_process()) return 0;
    nlohmann::json summary = summary_json(sweep, result.points);
    // Time series of chosen points (in parallel; not resumable, each is one simulation).
    std::vector<nlohmann::json> ts(specs.size());
    if (!specs.empty()) {
      gait::InterruptGuard guard;
      const bool all = gait::parallel_for(
          specs.size(), n_threads, [&](std::size_t i) { ts[i] = write_timeseries(sweep, specs[i], ts_cycles, out); },
          gait::interrupted);
      if (!all) {
        std::fprintf(stderr, "period_sweep: interrupted during the time series\n");
        return gait::interrupted_exit_code();
      }
    }
    summary["timeseries"] = ts;
    gait::write_file_atomic(out + "/summary.json", summary.dump(2) + "\n");
    if (!no_figures) {
      write_bifurcation(sweep, result.points, out + "/bifurcation.png");
      if (settings.axis2) write_period_map(sweep, result.points, out + "/period_map.png");
    }
    // A short table on stdout: the period ranges.
    for (const gait::PeriodRange& r : gait::period_ranges(result.points)) {
      if (settings.axis2) std::printf("%s = %-10.6g ", gait::parameter_name(settings.axis2->parameter), r.value2);
      std::printf("%-22s %s %.6g .. %.6g (%d points)\n", period_label(r.period).c_str(),
                  gait::parameter_name(settings.axis.parameter), r.from, r.to, r.points);
    }
    for (const auto& j : ts)
      std::printf("timeseries %s: %s, spread %s, outcome %s\n", j["spec"].get<std::string>().c_str(),
                  j["bounded"].get<bool>() ? period_label(j["period"].get<int>()).c_str() : "failed", j["spread"].dump().c_str(),
                  j["outcome"].get<std::string>().c_str());
    return 0;
  });
}
