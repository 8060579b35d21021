#include "runtime/presentation/period_sweep_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "runtime/presentation/plot.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"

namespace gait {

namespace {

std::string axis_label(SweepParameter p, const PeriodSweepSettings& settings) {
  std::string s = parameter_name(p);
  const std::string unit = parameter_unit(p, settings);
  return unit == "1" ? s : s + " [" + unit + "]";
}

std::string format_short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string period_label(int period) {
  if (period < 0) return "failed / unbounded";
  if (period == 0) return "no period <= max";
  return "period " + std::to_string(period);
}

TimeseriesPoint parse_timeseries_point(const std::string& text) {
  TimeseriesPoint s;
  s.text = text;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw ParameterError("--timeseries '" + text + "': expected name=value[:name=value], e.g. k=14000");
    const SweepParameter p = parse_sweep_parameter(item.substr(0, eq));
    char* end = nullptr;
    const std::string value = item.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw ParameterError("--timeseries '" + text + "': bad value '" + value + "'");
    s.overrides.push_back({p, v});
    s.label += std::string(s.label.empty() ? "" : "_") + parameter_name(p) + format_short(v);
  }
  if (s.overrides.empty()) throw ParameterError("--timeseries: empty point");
  return s;
}

namespace {

// The rows of a grid that bifurcation.png shows: up to six, spread over the second axis (row 0
// for a 1-D sweep).
std::vector<int> shown_rows(const PeriodSweepSettings& s) {
  if (!s.axis2) return {0};
  std::vector<int> rows;
  const int n2 = s.axis2->points, shown = std::min(n2, 6);
  for (int r = 0; r < shown; ++r) rows.push_back(shown == 1 ? 0 : (r * (n2 - 1)) / (shown - 1));
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return rows;
}

// The first axis' range with a margin, for every panel of bifurcation.png.
std::pair<double, double> padded_range(const SweepAxis& axis) {
  const double lo = std::min(axis.from, axis.to), hi = std::max(axis.from, axis.to);
  const double pad = hi > lo ? 0.02 * (hi - lo) : std::max(1e-6, 0.01 * std::abs(lo));
  return {lo - pad, hi + pad};
}

// One panel of section samples (component 0 knee angle, 2 foot angle) of grid row `row`, one
// series per period class.
Figure section_panel(const PeriodSweepSettings& s, const std::vector<SweepPoint>& points, int row, int component,
                     const std::string& what) {
  const double lo = std::min(s.axis.from, s.axis.to);
  std::map<int, Series> by_period;
  for (const SweepPoint& p : points) {
    if (p.i2 != row) continue;
    // gnuplot has 8 line colours: periods >= 5 share the last one (the CSV has them apart).
    const int period = p.bounded ? std::min(p.period, 5) : -1;
    Series& ser = by_period[period];
    if (ser.label.empty())
      ser = {period < 5 ? period_label(period) : "period 5.." + std::to_string(s.period.max_period), {}, {}, "points"};
    for (const auto& v : p.section)
      if (std::isfinite(v[component])) ser.x.push_back(p.value1), ser.y.push_back(v[component]);
  }
  Figure f;
  f.title = "Stroboscopic section (t = (j + " + format_short(s.section_phase) + ") T, j = " + std::to_string(s.transient) +
            ".." + std::to_string(s.transient + s.n_samples() - 1) + "): " + what;
  if (s.axis2) f.title += ", " + std::string(parameter_name(s.axis2->parameter)) + " = " + format_short(s.axis2->value(row));
  f.xlabel = axis_label(s.axis.parameter, s);
  f.ylabel = what;
  f.xrange = padded_range(s.axis);
  // Same colour for the same period in every figure: one series per class in a fixed order
  // (failed, none, 1, 2, ...); classes without points get an unlabelled point outside the range.
  double ylo = INFINITY, yhi = -INFINITY;
  for (auto& [period, ser] : by_period)
    for (double y : ser.y) ylo = std::min(ylo, y), yhi = std::max(yhi, y);
  if (!(ylo <= yhi)) ylo = 0, yhi = 1;
  const double ypad = yhi > ylo ? 0.05 * (yhi - ylo) : 0.5;
  // Headroom above the samples for the legend (one line per period class, top right).
  f.yrange = std::make_pair(ylo - ypad, yhi + ypad + 0.7 * (yhi - ylo + 2 * ypad));
  const Series placeholder{"", {lo}, {yhi + 1e3 * (yhi - ylo + 1)}, "points"};
  for (int period = -1; period <= std::min(s.period.max_period, 5); ++period) {
    auto it = by_period.find(period);
    if (it != by_period.end() && !it->second.x.empty()) f.series.push_back(it->second);
    else f.series.push_back(placeholder);
    if (period == 2) f.series.push_back(placeholder);  // skip gnuplot's pale yellow for period 3
  }
  f.height = 380;
  return f;
}

// The last panel: the detected period against parameter 1, one line per shown row.
Figure period_panel(const PeriodSweepSettings& s, const std::vector<SweepPoint>& points, const std::vector<int>& rows) {
  Figure pf;
  pf.title = "Detected period (0 = none up to " + std::to_string(s.period.max_period) + ", -1 = failed); tolerance " +
             format_short(s.period.tolerance) + " in units of 1 deg, 10 deg/s, 1 deg";
  pf.xlabel = axis_label(s.axis.parameter, s);
  pf.ylabel = "period [driving cycles]";
  pf.xrange = padded_range(s.axis);
  pf.yrange = std::make_pair(-1.5, s.period.max_period + 0.5);
  for (int row : rows) {
    Series ser{s.axis2 ? std::string(parameter_name(s.axis2->parameter)) + " = " + format_short(s.axis2->value(row)) : "",
               {}, {}, "linespoints"};
    for (const SweepPoint& p : points)
      if (p.i2 == row) ser.x.push_back(p.value1), ser.y.push_back(p.bounded ? p.period : -1);
    if (!ser.x.empty()) pf.series.push_back(ser);
  }
  if (pf.series.empty()) pf.series.push_back({"", {std::min(s.axis.from, s.axis.to)}, {0}, "dots"});
  pf.height = 300;
  return pf;
}

}  // namespace

void write_bifurcation_figure(const PeriodSweep& sweep, const std::vector<SweepPoint>& points, const std::string& path) {
  const PeriodSweepSettings& s = sweep.settings();
  const std::vector<int> rows = shown_rows(s);
  std::vector<Figure> panels;
  for (int row : rows) panels.push_back(section_panel(s, points, row, 0, "knee angle [deg]"));
  if (!s.axis2) panels.push_back(section_panel(s, points, 0, 2, "foot angle b2 [deg]"));
  panels.push_back(period_panel(s, points, rows));
  write_png(panels, path);
}

void write_period_map(const PeriodSweep& sweep, const std::vector<SweepPoint>& points, const std::string& path) {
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
  write_heatmap_png("Detected period of the stroboscopic section (0 = none up to " + std::to_string(s.period.max_period) +
                        ", 4 = 4 or more, blank = failed)",
                    axis_label(s.axis.parameter, s), axis_label(s.axis2->parameter, s), x, y, v, "period [driving cycles]",
                    path);
}

namespace {

nlohmann::json point_json(const SweepPoint& p) {
  nlohmann::json j;
  j["k_N_per_m"] = p.parameters.k;
  j["c_N_s_per_m"] = p.parameters.c;
  j["hip_y_scale"] = p.parameters.drive.hip_y_scale;
  j["thigh_scale"] = p.parameters.drive.thigh_scale;
  j["hip_y_offset_m"] = p.hip_y_offset;
  j["outcome"] = outcome_name(p.outcome);
  j["period"] = p.period;
  j["bounded"] = p.bounded;
  j["spread"] = std::isfinite(p.spread) ? nlohmann::json(p.spread) : nlohmann::json(nullptr);
  j["rms_knee_deg_vs_measured"] = std::isfinite(p.rms_deg) ? nlohmann::json(p.rms_deg) : nlohmann::json(nullptr);
  if (!p.message.empty()) j["message"] = p.message;
  return j;
}

// "counts" and "parameter_extent_by_period": points per period class and the first parameter's
// extent in each.
void add_period_counts(const std::vector<SweepPoint>& points, nlohmann::json& j) {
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
}

}  // namespace

nlohmann::json sweep_summary_json(const PeriodSweep& sweep, const std::vector<SweepPoint>& points) {
  const auto& s = sweep.settings();
  nlohmann::json j;
  j["fingerprint"] = sweep.fingerprint();
  j["experiment"] = sweep.base_experiment().describe();
  j["parameter"] = parameter_name(s.axis.parameter);
  j["parameter_unit"] = parameter_unit(s.axis.parameter, s);
  if (s.axis2) {
    j["parameter2"] = parameter_name(s.axis2->parameter);
    j["parameter2_unit"] = parameter_unit(s.axis2->parameter, s);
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
  add_period_counts(points, j);
  nlohmann::json ranges = nlohmann::json::array();
  for (const PeriodRange& r : period_ranges(points)) {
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

namespace {

constexpr double kDegrees = 180 / M_PI;

// timeseries_<label>.csv: from t0 on, the trajectory's rows and the section times (is_section = 1)
// in time order, knee angle, knee rate and foot angle interpolated; `knee` and `marks` get the knee
// angle over t / T of the rows and of the section samples.
void write_timeseries_csv(const PeriodSweep& sweep, const TimeseriesPoint& spec, const PointParameters& par,
                          const SweepPoint& pt, const Trajectory& tr, double t0, const std::string& out, Series& knee,
                          Series& marks) {
  const auto& s = sweep.settings();
  const double T = sweep.base_experiment().period();
  const int kc = tr.column("knee2"), fc = tr.column("b2"), rc = tr.column("knee2_rate");
  const double t_last = tr.rows.back()[0];
  const std::string csv_path = out + "/timeseries_" + spec.label + ".csv";
  std::ostringstream note;
  note << sweep.base_experiment().describe() << "; point " << spec.text << ": k = " << par.k << " " << s.stiffness_unit
       << ", c = " << par.c << " " << s.damping_unit << ", hip_y_scale " << par.drive.hip_y_scale << ", thigh_scale " << par.drive.thigh_scale << ", hip_y_offset "
       << pt.hip_y_offset << " m; outcome " << outcome_name(pt.outcome) << ", detected period " << pt.period << " (spread " << pt.spread << ")";
  write_csv_metadata(csv_path, {{"note", note.str()},
                                {"is_section", "rows with is_section = 1 are the stroboscopic samples t = (j + " +
                                                   format_field(s.section_phase) + ") T"}});
  AtomicFile csv(csv_path);
  csv.stream() << "t_s,t_over_T,knee_deg,knee_rate_deg_s,foot_deg,is_section\n";
  csv.stream().precision(8);
  std::vector<std::pair<double, bool>> times;
  for (const auto& row : tr.rows)
    if (row[0] >= t0 - 1e-9) times.push_back({row[0], false});
  for (int j = 0; (j + s.section_phase) * T <= t_last + 1e-9; ++j)
    if ((j + s.section_phase) * T >= t0 - 1e-9) times.push_back({(j + s.section_phase) * T, true});
  std::stable_sort(times.begin(), times.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, is_section] : times) {
    const double kv = tr.interpolate(kc, t) * kDegrees;
    csv.stream() << t << "," << t / T << "," << kv << "," << tr.interpolate(rc, t) * kDegrees << ","
                 << tr.interpolate(fc, t) * kDegrees << "," << (is_section ? 1 : 0) << "\n";
    (is_section ? marks : knee).x.push_back(t / T);
    (is_section ? marks : knee).y.push_back(kv);
  }
  csv.commit();
}

// timeseries_<label>.png: the knee angle with the section samples, and the section knee angle per
// cycle over the whole run.
void write_timeseries_figure(const PeriodSweep& sweep, const TimeseriesPoint& spec, const PointParameters& par,
                             const SweepPoint& pt, const Trajectory& tr, const Series& knee, const Series& marks,
                             const std::string& out) {
  const auto& s = sweep.settings();
  const double T = sweep.base_experiment().period();
  const int kc = tr.column("knee2");
  const double t_last = tr.rows.back()[0];
  Figure f1;
  char title[512];
  std::snprintf(title, sizeof title, "Knee angle at %s: %s, spread %.2g (c = %.4g %s, hip offset %.2f mm)",
                spec.text.c_str(), pt.bounded ? period_label(pt.period).c_str() : (std::string("failed: ") + outcome_name(pt.outcome)).c_str(),
                pt.spread, par.c, s.damping_unit.c_str(), pt.hip_y_offset * 1000);
  f1.title = title;
  f1.xlabel = "time / driving period T";
  f1.ylabel = "knee angle [deg]";
  f1.series = {knee};
  if (!marks.x.empty()) f1.series.push_back(marks);
  f1.height = 420;
  Figure f2;
  f2.title = "Section knee angle per cycle, transient included (period detected on j >= " + std::to_string(s.transient) + ")";
  f2.xlabel = "cycle j";
  f2.ylabel = "knee angle at t = (j + phase) T [deg]";
  Series all{"section samples", {}, {}, "linespoints"};
  for (int j = 0; (j + s.section_phase) * T <= t_last + 1e-9; ++j) {
    all.x.push_back(j);
    all.y.push_back(tr.interpolate(kc, (j + s.section_phase) * T) * kDegrees);
  }
  f2.series = {all};
  f2.height = 300;
  write_png(std::vector<Figure>{f1, f2}, out + "/timeseries_" + spec.label + ".png");
}

}  // namespace

nlohmann::json write_timeseries(const PeriodSweep& sweep, const TimeseriesPoint& spec, int last_cycles, const std::string& out) {
  const PointParameters par = sweep.parameters(spec.overrides);
  ProsthesisRun run;
  SweepPoint pt = sweep.evaluate(par, &run);
  nlohmann::json info = point_json(pt);
  info["label"] = spec.label;
  info["spec"] = spec.text;
  std::vector<double> spreads;
  for (double v : pt.spreads) spreads.push_back(std::isfinite(v) ? v : -1);
  info["spreads_n1_up"] = spreads;
  const Trajectory& tr = run.sim.trajectory;
  if (tr.rows.empty()) return info;
  const double T = sweep.base_experiment().period();
  const int cycles_done = static_cast<int>(std::floor(tr.rows.back()[0] / T + 1e-9));
  const double t0 = std::max(0.0, (cycles_done - last_cycles) * T);
  Series knee{"knee angle", {}, {}, "lines"}, marks{"section samples", {}, {}, "points"};
  write_timeseries_csv(sweep, spec, par, pt, tr, t0, out, knee, marks);
  write_timeseries_figure(sweep, spec, par, pt, tr, knee, marks, out);
  return info;
}

bool write_timeseries_all(const PeriodSweep& sweep, const std::vector<TimeseriesPoint>& points, int last_cycles,
                          const std::string& out, unsigned threads, std::vector<nlohmann::json>& entries) {
  entries.assign(points.size(), nlohmann::json());
  return parallel_for(
      points.size(), threads, [&](std::size_t i) { entries[i] = write_timeseries(sweep, points[i], last_cycles, out); },
      interrupted);
}

void print_period_table(const PeriodSweepSettings& settings, const std::vector<SweepPoint>& points,
                        const std::vector<nlohmann::json>& timeseries) {
  for (const PeriodRange& r : period_ranges(points)) {
    if (settings.axis2) std::printf("%s = %-10.6g ", parameter_name(settings.axis2->parameter), r.value2);
    std::printf("%-22s %s %.6g .. %.6g (%d points)\n", period_label(r.period).c_str(), parameter_name(settings.axis.parameter),
                r.from, r.to, r.points);
  }
  for (const auto& j : timeseries)
    std::printf("timeseries %s: %s, spread %s, outcome %s\n", j["spec"].get<std::string>().c_str(),
                j["bounded"].get<bool>() ? period_label(j["period"].get<int>()).c_str() : "failed", j["spread"].dump().c_str(),
                j["outcome"].get<std::string>().c_str());
}

}  // namespace gait
