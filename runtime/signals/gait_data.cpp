#include "runtime/signals/gait_data.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "runtime/signals/csv_table.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/support/shared_files.hpp"

namespace gait {

const std::vector<std::string> kRequiredGaitColumns = {"t", "hip_x", "hip_y", "thigh_angle",
                                                       "knee_angle"};

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Linear interpolation of samples (t, v) at time s, with t strictly increasing and
// t.front() <= s <= t.back(). The heel strikes fall between the 100 Hz samples, so the cycle
// ends are interpolated rather than snapped to the nearest sample (up to 5 ms away).
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double s) {
  auto hi = std::upper_bound(t.begin(), t.end(), s);
  if (hi == t.end()) return v.back();
  if (hi == t.begin()) return v.front();
  const std::size_t j = static_cast<std::size_t>(hi - t.begin());
  const double w = (s - t[j - 1]) / (t[j] - t[j - 1]);
  return (1 - w) * v[j - 1] + w * v[j];
}

std::string format_time(double t) {
  std::ostringstream os;
  os.precision(6);
  os << t;
  return os.str();
}

}  // namespace

const std::vector<double>& GaitRecord::column(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw DataError("'" + source + "' has no column '" + name + "'");
  return it->second;
}

GaitRecord load_gait_csv(const std::string& path) { return load_record_csv(path, kRequiredGaitColumns); }

GaitRecord load_record_csv(const std::string& path, const std::vector<std::string>& required) {
  const CsvTable table = read_csv_table(path);
  for (const auto& name : required) column_index(table, path, name);
  column_index(table, path, "t");

  GaitRecord record;
  record.source = path;
  record.columns = table.header;
  record.lines = table.lines;
  std::vector<std::vector<double>*> out;
  for (const auto& name : table.header) {
    auto& column = record.values[name];
    column.reserve(table.rows.size());
    out.push_back(&column);
  }
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (std::size_t c = 0; c < table.header.size(); ++c)
      out[c]->push_back(parse_number(table.rows[r][c], path, table.lines[r], table.header[c]));
  }
  const auto& t = record.values.at("t");
  for (std::size_t r = 1; r < t.size(); ++r) {
    if (!(t[r] > t[r - 1])) {
      throw DataError(where(path, table.lines[r], "t") + ": time " + format_time(t[r]) +
                      " s does not increase (previous row " + format_time(t[r - 1]) + " s)");
    }
  }
  return record;
}

GaitEvents load_gait_events(const std::string& path, const std::string& method) {
  const CsvTable table = read_csv_table(path);
  const std::size_t i_event = column_index(table, path, "event");
  const std::size_t i_t = column_index(table, path, "t");
  const std::size_t i_method = column_index(table, path, "method");

  GaitEvents events;
  events.source = path;
  events.method = method;
  std::set<std::string> methods;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const int line = table.lines[r];
    const std::string& kind = row[i_event];
    if (kind != "heel_strike" && kind != "toe_off")
      throw DataError(where(path, line, "event") + ": '" + kind +
                      "' is neither heel_strike nor toe_off");
    const double t = parse_number(row[i_t], path, line, "t");
    methods.insert(row[i_method]);
    if (row[i_method] != method) continue;
    (kind == "heel_strike" ? events.heel_strikes : events.toe_offs).push_back(t);
  }
  // The default method names the force plate's events; a file with one method only (a record
  // imported from time-normalised strides has its own, "record") is read by that method.
  if (events.heel_strikes.empty() && method == kDefaultEventMethod && methods.size() == 1)
    return load_gait_events(path, *methods.begin());
  if (events.heel_strikes.empty()) {
    std::string known;
    for (const auto& m : methods) known += (known.empty() ? "" : ", ") + m;
    throw DataError("'" + path + "' has no heel strikes for method '" + method +
                    "' (methods in the file: " + known + ")");
  }
  std::sort(events.heel_strikes.begin(), events.heel_strikes.end());
  std::sort(events.toe_offs.begin(), events.toe_offs.end());
  return events;
}

std::string default_gait_csv_path() { return shared_file("data/gait_primary.csv"); }

std::string default_gait_forces_path() { return shared_file("data/gait_primary_extra.csv"); }

std::string default_gait_events_path() {
  return shared_file("data/gait_primary_events.csv");
}

const std::vector<double>& GaitCycle::column(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw DataError(describe() + " has no column '" + name + "'");
  return it->second;
}

std::string GaitCycle::describe() const {
  return "'" + display_path(source) + "' cycle [" + format_time(t_start) + ", " + format_time(t_end) + "] s";
}

CycleOptions cycle_options_for(const GaitRecord& record, const ParameterSet& subject) {
  CycleOptions o;
  if (record.has("hip_x_ground")) return o;  // the belt speed is not used
  if (!subject.has("belt_speed"))
    throw DataError("'" + record.source + "' has no hip_x_ground column, so " + subject.source() +
                    " needs belt_speed [m/s] (0 for an overground record whose hip_x progresses)");
  o.belt_speed = subject.get_nonnegative("belt_speed", "m/s");
  return o;
}

double walking_speed(const GaitCycle& cycle) {
  return (cycle.hip_x_ground.back() - cycle.hip_x_ground.front()) / (cycle.t.back() - cycle.t.front());
}

GaitCycle extract_cycle(const GaitRecord& record, double t_start, double t_end,
                        const CycleOptions& options) {
  check_range("hip_y closure tolerance [m]", options.hip_y_closure_tolerance, 0, 1);
  check_range("angle closure tolerance [rad]", options.angle_closure_tolerance, 0, 3.2);
  check_range("belt speed [m/s]", options.belt_speed, 0, 10);
  const auto& t = record.t();
  if (!(t_start < t_end) || t_start < t.front() || t_end > t.back()) {
    throw DataError("'" + record.source + "': cycle [" + format_time(t_start) + ", " +
                    format_time(t_end) + "] s is empty or outside the record [" +
                    format_time(t.front()) + ", " + format_time(t.back()) + "] s");
  }

  GaitCycle cycle;
  cycle.source = record.source;
  cycle.t_start = t_start;
  cycle.t_end = t_end;
  const auto first = std::lower_bound(t.begin(), t.end(), t_start) - t.begin();
  const auto last = std::upper_bound(t.begin(), t.end(), t_end) - t.begin();  // one past
  for (auto i = first; i < last; ++i) {
    cycle.t.push_back(t[i] - t_start);
    cycle.lines.push_back(record.lines[i]);
  }
  if (cycle.t.size() < 2)
    throw DataError(cycle.describe() + " holds fewer than 2 samples");
  for (const auto& name : record.columns) {
    const auto& v = record.column(name);
    cycle.values[name].assign(v.begin() + first, v.begin() + last);
    cycle.closure[name] = interpolate(t, v, t_end) - interpolate(t, v, t_start);
  }

  if (record.has("hip_x_ground")) {
    cycle.hip_x_ground = cycle.values.at("hip_x_ground");
    cycle.hip_x_ground_origin = "column hip_x_ground";
  } else {
    const auto& hip_x = cycle.values.at("hip_x");
    for (std::size_t i = 0; i < cycle.t.size(); ++i)
      cycle.hip_x_ground.push_back(hip_x[i] + options.belt_speed * (cycle.t[i] + t_start));
    cycle.hip_x_ground_origin = "hip_x + " + format_time(options.belt_speed) + " m/s * t";
  }

  // Repeating the cycle (MODEL.md item 1) joins its end to its start; a large jump there would
  // be a kick to the driven prosthesis that the measured motion does not contain.
  struct Check {
    const char* column;
    double tolerance;
    double display_factor;
    const char* unit;
  };
  const Check checks[] = {{"hip_y", options.hip_y_closure_tolerance, 100.0, "cm"},
                          {"thigh_angle", options.angle_closure_tolerance, kRadToDeg, "deg"},
                          {"knee_angle", options.angle_closure_tolerance, kRadToDeg, "deg"}};
  for (const auto& c : checks) {
    const double closure = cycle.closure.at(c.column);
    if (std::abs(closure) > c.tolerance) {
      std::ostringstream os;
      os.precision(4);
      os << cycle.describe() << ", column '" << c.column << "': not periodic, end minus start = "
         << closure * c.display_factor << " " << c.unit << ", tolerance "
         << c.tolerance * c.display_factor << " " << c.unit;
      throw DataError(os.str());
    }
  }
  return cycle;
}

GaitCycle extract_cycle(const GaitRecord& record, const GaitEvents& events, int cycle,
                        const CycleOptions& options) {
  const auto& hs = events.heel_strikes;
  if (cycle < 1 || static_cast<std::size_t>(cycle) >= hs.size()) {
    throw DataError("'" + events.source + "': method '" + events.method + "' has " +
                    std::to_string(hs.size()) + " heel strikes, so no cycle " +
                    std::to_string(cycle) + " (cycles are numbered from 1)");
  }
  const double t0 = hs[cycle - 1];
  const double t1 = hs[cycle];
  GaitCycle result;
  try {
    result = extract_cycle(record, t0, t1, options);
  } catch (const DataError& e) {
    // The record is periodic between true heel strikes; a cycle that does not close is more often
    // a heel strike of the events file out of place than a broken record, so both are named.
    std::ostringstream os;
    os << "'" << events.source << "': the heel strikes at " << t0 << " and " << t1 << " s (method '" << events.method
       << "', cycle " << cycle << ") do not delimit a gait cycle of the record: " << e.what()
       << " (check that file's heel strikes, or the record)";
    throw DataError(os.str());
  }
  result.event_method = events.method;
  for (double to : events.toe_offs) {
    if (to > t0 && to < t1) {
      result.toe_off = to - t0;
      break;
    }
  }
  return result;
}

}  // namespace gait
