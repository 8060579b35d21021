#include "runtime/presentation/design_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/presentation/animation_page.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

std::string designs_csv(const DesignStudyResult& result, const std::vector<DesignRecord>& records,
                        const std::vector<std::size_t>& pareto, long recommended) {
  std::ostringstream csv;
  csv << "index";
  for (const DesignParameter& p : result.parameters) csv << "," << p.name;
  csv << ",path,start_design,outcome,converged,scaled_residual,largest_modulus,walk_speed,stride_time,violation";
  for (const DesignObjective& o : design_objectives()) csv << "," << o.name;
  csv << ",pareto,recommended\n";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const DesignRecord& r = records[i];
    csv << r.index;
    for (double v : r.values) csv << "," << format_field(v);
    csv << "," << design_path_name(r.path) << "," << r.start_design << "," << r.outcome << "," << (r.converged ? 1 : 0);
    for (double v : {r.scaled_residual, r.largest_modulus, r.walk_speed, r.stride_time, r.violation}) csv << "," << format_field(v);
    for (double v : r.objectives) csv << "," << format_field(v);
    const bool in_pareto = std::find(pareto.begin(), pareto.end(), i) != pareto.end();
    csv << "," << (in_pareto ? 1 : 0) << "," << (static_cast<long>(i) == recommended ? 1 : 0) << "\n";
  }
  return csv.str();
}

namespace {

nlohmann::json named_values(const std::vector<std::string>& names, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size(); ++i) j[names[i]] = std::isfinite(values[i]) ? nlohmann::json(values[i]) : nlohmann::json();
  return j;
}

std::vector<std::string> objective_names() {
  std::vector<std::string> n;
  for (const DesignObjective& o : design_objectives()) n.push_back(o.name);
  return n;
}

nlohmann::json design_json(const DesignStudyResult& result, const DesignRecord& r) {
  std::vector<std::string> names;
  for (const DesignParameter& p : result.parameters) names.push_back(p.name);
  return {{"index", r.index},
          {"parameters", named_values(names, r.values)},
          {"objectives", named_values(objective_names(), r.objectives)},
          {"outcome", r.outcome},
          {"feasible", r.feasible()},
          {"converged", r.converged},
          {"scaled_residual", r.scaled_residual},
          {"largest_modulus", r.largest_modulus},
          {"walk_speed_m_s", r.walk_speed},
          {"stride_time_s", r.stride_time},
          {"path", design_path_name(r.path)},
          {"start_design", r.start_design}};
}

// The recommended design against the current one: each objective and parameter, both values,
// the difference and the relative change.
nlohmann::json change_json(const DesignStudyResult& result, const DesignRecord& current, const DesignRecord& best) {
  nlohmann::json change = {{"objectives", nlohmann::json::object()}, {"parameters", nlohmann::json::object()}};
  const auto entry = [](double was, double is) {
    return nlohmann::json{{"current", was}, {"recommended", is}, {"difference", is - was},
                          {"relative", was != 0 ? (is - was) / std::abs(was) : NAN}};
  };
  for (std::size_t j = 0; j < design_objectives().size(); ++j)
    change["objectives"][design_objectives()[j].name] = entry(current.objectives[j], best.objectives[j]);
  for (std::size_t j = 0; j < result.parameters.size(); ++j)
    change["parameters"][result.parameters[j].name] = entry(current.values[j], best.values[j]);
  return change;
}

nlohmann::json outcome_counts(const std::vector<DesignRecord>& records) {
  std::map<std::string, int> counts;
  int stable = 0;
  for (const DesignRecord& r : records) {
    ++counts[r.outcome];
    if (r.converged && r.largest_modulus < 1) ++stable;
  }
  return {{"counts", counts},
          {"converged_and_stable", stable},
          {"converged_and_stable_share", records.empty() ? 0.0 : static_cast<double>(stable) / static_cast<double>(records.size())}};
}

// Mean and total wall time of one design's evaluation (on its thread or rank), by the path that
// gave its gait, from the journal (designs replayed from an earlier run keep that run's times).
nlohmann::json seconds_by_path(const std::vector<DesignRecord>& records) {
  std::map<std::string, std::pair<double, int>> by;
  for (const DesignRecord& r : records)
    if (std::isfinite(r.seconds)) by[design_path_name(r.path)].first += r.seconds, ++by[design_path_name(r.path)].second;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [path, sum] : by) j[path] = {{"designs", sum.second}, {"mean_seconds", sum.first / sum.second}, {"total_seconds", sum.first}};
  return j;
}

nlohmann::json study_json(const DesignStudyResult& result, const std::string& command) {
  const DesignStudySettings& s = result.evaluator->settings();
  nlohmann::json j;
  j["command"] = command;
  j["designs"] = result.designs.size();
  j["generations"] = result.generations;
  j["population"] = s.population;
  j["evaluated_by_this_run"] = result.evaluated;
  j["taken_from_the_journal"] = result.replayed;
  j["interrupted"] = result.interrupted;
  j["wall_seconds"] = result.wall_seconds;
  j["search_wall_seconds"] = result.search_seconds;  // the current setting and the search, without the grid
  j["seconds_per_evaluated_design"] = result.evaluated > 0 ? result.wall_seconds / static_cast<double>(result.evaluated) : NAN;
  j["evaluation_seconds_by_path"] = seconds_by_path(result.designs);
  j["parameters"] = nlohmann::json::array();
  for (const DesignParameter& p : result.parameters)
    j["parameters"].push_back({{"name", p.name}, {"unit", p.unit}, {"current", p.current}, {"lower", p.lower},
                               {"upper", p.upper}, {"searched_in", p.log_scale ? "log" : "linear"}});
  j["objectives"] = nlohmann::json::array();
  for (const DesignObjective& o : design_objectives())
    j["objectives"].push_back({{"name", o.name}, {"unit", o.unit}, {"description", o.description}});
  j["constraints"] = {{"scaled_residual_below", s.residual_max},
                      {"largest_modulus_at_most", s.largest_modulus_max},
                      {"speed_within", s.speed_tolerance},
                      {"subject_speed_m_s", result.subject_speed},
                      {"reference", result.evaluator->measured().description}};
  j["rule"] = "the compromise point of the Pareto designs that dominate the current setting (no objective worse, one "
              "better), or of the whole feasible Pareto set when none does: the design nearest the ideal point, each "
              "objective normalised to [0, 1] over those designs";
  j["recommended_dominates_current"] = result.recommended_dominates_current;
  return j;
}

// The walk of a design and its gait-quality report in `dir`; the walk's animation page.
AnimationPage report_design_gait(const DesignStudyResult& result, const DesignRecord& r, const std::string& dir,
                                 nlohmann::json& quality) {
  const DesignEvaluator& e = *result.evaluator;
  const DesignEvaluator::Walked w = e.walk(r);
  ensure_directory(dir);
  const nlohmann::json q = gait_quality_json(w.quality, e.measured());
  write_file_atomic(dir + "/gait_quality.json", q.dump(2) + "\n");
  if (gnuplot_available()) write_gait_quality_figures(w.quality, e.measured(), dir + "/gait_quality");
  quality = {{"file", dir.substr(dir.find_last_of('/') + 1) + "/gait_quality.json"},
             {"targets", q.value("targets", nlohmann::json())},
             {"walk", {{"strides", w.walk.gait.strides.size()}, {"outcome", outcome_name(w.walk.outcome)},
                       {"seconds", w.walk.run.trajectory.rows.empty() ? 0.0 : w.walk.run.trajectory.rows.back()[0]}}}};
  const CoupledGaitModel model(e.space().model_at(r.values));
  AnimationPage page = trajectory_animation(model.system(), w.walk.run.trajectory, "", "");
  // The knees only under the figures: all joints of two walkers are too many curves to read.
  page.curves.erase(std::remove_if(page.curves.begin(), page.curves.end(),
                                   [](const AnimationCurve& c) { return c.name.find("knee") == std::string::npos; }),
                    page.curves.end());
  return page;
}

Series points_of(const std::string& label, const std::vector<DesignRecord>& rs, const std::vector<std::size_t>& which,
                 std::size_t a, std::size_t b, const std::string& style, const std::string& colour) {
  Series s{label, {}, {}, {style, colour}};
  for (std::size_t i : which) s.x.push_back(rs[i].objectives[a]), s.y.push_back(rs[i].objectives[b]);
  return s;
}

// pareto.png: every pair of objectives.
void write_pareto_figure(const DesignStudyResult& result, const std::string& path) {
  std::vector<std::size_t> feasible;
  for (std::size_t i = 0; i < result.designs.size(); ++i)
    if (result.designs[i].feasible()) feasible.push_back(i);
  if (feasible.empty()) return;
  const auto& obj = design_objectives();
  std::vector<Figure> panels;
  for (std::size_t a = 0; a < obj.size(); ++a)
    for (std::size_t b = a + 1; b < obj.size(); ++b) {
      Figure f;
      f.xlabel = std::string(obj[a].name) + " [" + obj[a].unit + "]";
      f.ylabel = std::string(obj[b].name) + " [" + obj[b].unit + "]";
      f.series = {points_of("feasible", result.designs, feasible, a, b, "points", "#bbbbbb"),
                  points_of("Pareto set", result.designs, result.pareto, a, b, "points", "#009e73")};
      if (!result.grid_pareto.empty())
        f.series.push_back(points_of("grid's Pareto set", result.grid, result.grid_pareto, a, b, "squares", "#0072b2"));
      if (result.designs[0].feasible()) f.series.push_back(points_of("current", result.designs, {0}, a, b, "rings", "black"));
      if (result.recommended >= 0)
        f.series.push_back(points_of("recommended", result.designs, {static_cast<std::size_t>(result.recommended)}, a, b,
                                     "stars", "#d55e00"));
      f.width = 620, f.height = 430;
      f.key = "outside bottom center horizontal maxrows 2";
      panels.push_back(f);
    }
  panels.front().title = std::to_string(result.designs.size()) + " designs, " + std::to_string(feasible.size()) +
                         " feasible, " + std::to_string(result.pareto.size()) + " on the Pareto set of the five objectives";
  write_png(panels, 2, path);
}

// design_map.png: the designs over the first two free parameters, one series per outcome.
void write_design_map(const DesignStudyResult& result, const std::string& path) {
  if (result.parameters.size() < 2) return;
  const auto axis = [&](std::size_t j, double v) { return result.parameters[j].log_scale ? std::log10(v) : v; };
  const auto label = [&](std::size_t j) {
    const DesignParameter& p = result.parameters[j];
    return p.log_scale ? "log10 " + p.name + " [" + p.unit + "]" : p.name + " [" + p.unit + "]";
  };
  // One colour per outcome (Okabe-Ito), the study's designs as points, the grid's as squares.
  static const std::map<std::string, std::string> colour = {
      {"feasible", "#009e73"}, {"speed", "#0072b2"},  {"low_margin", "#56b4e9"}, {"unstable", "#d55e00"},
      {"not_periodic", "#cc79a7"}, {"no_cycle", "#999999"}, {"fell", "#e69f00"}, {"lost", "#000000"}};
  std::map<std::string, Series> by_outcome;
  const auto add = [&](const std::vector<DesignRecord>& rs, const std::string& prefix, const std::string& style) {
    for (const DesignRecord& r : rs) {
      Series& s = by_outcome[prefix + r.outcome];
      s.label = prefix + r.outcome;
      s.style = {style, colour.count(r.outcome) ? colour.at(r.outcome) : "#999999"};
      s.x.push_back(axis(0, r.values[0]));
      s.y.push_back(axis(1, r.values[1]));
    }
  };
  add(result.designs, "", "points");
  add(result.grid, "grid: ", "squares");
  Figure f;
  f.title = "where the gaits are found and lost (" + std::to_string(result.designs.size()) + " designs" +
            (result.grid.empty() ? "" : ", " + std::to_string(result.grid.size()) + " on the grid") + ")";
  f.xlabel = label(0);
  f.ylabel = label(1);
  f.xrange = std::make_pair(axis(0, result.parameters[0].lower), axis(0, result.parameters[0].upper));  // the search box
  f.yrange = std::make_pair(axis(1, result.parameters[1].lower), axis(1, result.parameters[1].upper));
  for (auto& [name, s] : by_outcome) f.series.push_back(s);
  f.series.push_back(
      {"current setting", {axis(0, result.designs[0].values[0])}, {axis(1, result.designs[0].values[1])}, {"rings", "black"}});
  if (result.recommended >= 0) {
    const DesignRecord& r = result.designs[static_cast<std::size_t>(result.recommended)];
    f.series.push_back({"recommended", {axis(0, r.values[0])}, {axis(1, r.values[1])}, {"stars", "#d55e00"}});
  }
  f.key = "outside right top";
  f.width = 1100;
  f.height = 650;
  write_png(f, path);
}

nlohmann::json comparison_json(const DesignStudyResult& result) {
  const DesignComparison& c = result.comparison;
  return {{"grid_points", result.grid.size()},
          {"grid_feasible", std::count_if(result.grid.begin(), result.grid.end(), [](const DesignRecord& r) { return r.feasible(); })},
          {"grid_pareto_size", result.grid_pareto.size()},
          {"study_pareto_size", result.pareto.size()},
          {"epsilon_study_over_grid", c.epsilon_study_over_grid},
          {"epsilon_grid_over_study", c.epsilon_grid_over_study},
          {"median_grid_resolution", c.median_resolution},
          {"grid_pareto_points_beyond_their_resolution", c.grid_points_beyond},
          {"study_pareto_points_beyond_their_cells_resolution", c.study_points_beyond},
          {"worst_excess_over_resolution", c.worst_excess},
          {"agree_within_resolution", c.agree},
          {"normalisation", "each objective scaled to [0, 1] over the grid's feasible designs"},
          {"rule", "each Pareto point of one set weakly dominated by a Pareto point of the other shifted by at most the "
                   "grid's resolution there: the largest normalised objective change between the grid design and its "
                   "feasible neighbours (the study's points: the largest over the corners of their grid cell)"},
          {"indicator", "additive epsilon (Zitzler et al. 2003): I(A, B) = max over b of min over a of max_i (a_i - b_i)"}};
}

}  // namespace

void write_design_study_report(const DesignStudyResult& result, const std::string& out, const std::string& command) {
  write_file_atomic(out + "/designs.csv", designs_csv(result, result.designs, result.pareto, result.recommended));
  if (!result.grid.empty()) write_file_atomic(out + "/grid.csv", designs_csv(result, result.grid, result.grid_pareto, -1));
  nlohmann::json report = study_json(result, command);
  report["outcomes"] = outcome_counts(result.designs);
  const DesignRecord& current = result.designs.at(0);
  report["current"] = design_json(result, current);
  AnimationPage current_page, recommended_page;
  if (current.has_gait()) current_page = report_design_gait(result, current, out + "/current", report["current"]["gait_quality"]);
  report["pareto_set"] = result.pareto;
  report["recommended"] = nullptr;
  if (result.recommended >= 0) {
    const DesignRecord& best = result.designs[static_cast<std::size_t>(result.recommended)];
    report["recommended"] = design_json(result, best);
    recommended_page = report_design_gait(result, best, out + "/recommended", report["recommended"]["gait_quality"]);
    if (current.feasible() || current.has_gait()) report["recommended"]["change_against_current"] = change_json(result, current, best);
  }
  if (!result.grid.empty()) {
    report["brute_force"] = comparison_json(result);
    report["grid_outcomes"] = outcome_counts(result.grid);
  }
  write_file_atomic(out + "/report.json", report.dump(2) + "\n");
  if (!current_page.t.empty() && !recommended_page.t.empty())
    write_animation_page(side_by_side({{"current", current_page}, {"recommended", recommended_page}}, 1.2,
                                      "the recommended setting (right) beside the current one (left)",
                                      "each walks in place at its own speed; design " + std::to_string(result.recommended)),
                         out + "/animation.html");
  if (gnuplot_available()) {
    write_pareto_figure(result, out + "/pareto.png");
    write_design_map(result, out + "/design_map.png");
  }
}

}  // namespace gait
