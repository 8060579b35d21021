#include "runtime/presentation/gait_finder_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "runtime/presentation/plot.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {
namespace {

// <stem>.csv (index, cost) and <stem>.png (log scale) of a cost history.
void write_history(const std::string& stem, const std::string& title, const std::string& xlabel,
                   const std::string& cost_label, const std::vector<double>& costs) {
  AtomicFile csv(stem + ".csv");
  csv.stream() << xlabel << ",cost\n";
  Series s{cost_label, {}, {}, "linespoints"};
  for (std::size_t i = 0; i < costs.size(); ++i) {
    csv.stream() << i << "," << format_field(costs[i]) << "\n";
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(costs[i]);
  }
  csv.commit();
  Figure fig;
  fig.title = title;
  fig.xlabel = xlabel;
  fig.ylabel = cost_label;
  fig.logy = true;
  fig.series = {s};
  write_png(fig, stem + ".png");
}

std::string long_run_end(const WalkResult& walk) {
  return std::string(outcome_name(walk.outcome)) + (walk.message.empty() ? "" : ": " + walk.message);
}

// fixed_point_state.json: the full state at the fixed point, for walk --state-file.
void write_fixed_point_state(const GaitFinderResult& found, const std::string& path) {
  const Eigen::VectorXd& star = found.stability.fixed_point;
  nlohmann::json st;
  st["note"] = "Full state of the coupled model at the prosthetic heel strike of the fixed point (x = 0); "
               "walk --state-file this_file simulates from it";
  st["names"] = found.model->state_names();
  st["y"] = found.fixed_point_state;
  st["section_coordinates"] = std::vector<double>(star.data(), star.data() + star.size());
  st["section_names"] = found.section_names;
  write_file_atomic(path, st.dump(2) + "\n");
}

nlohmann::json swarm_json(const PsoOptions& pso, const GaitFinderResult& found) {
  const PsoResult& swarm = found.swarm;
  nlohmann::json j = {{"particles", pso.particles}, {"iterations", pso.iterations}, {"seed", pso.seed},
                      {"inertia", pso.inertia}, {"c1", pso.c1}, {"c2", pso.c2}, {"best_cost", swarm.best_cost},
                      {"best_eta", std::vector<double>(swarm.best_x.data(), swarm.best_x.data() + swarm.best_x.size())},
                      {"evaluations", swarm.evaluations}, {"wall_seconds", found.swarm_seconds},
                      {"unscaled_cost", found.unscaled_cost}, {"stride_time_s", found.at_swarm_best.stride_time},
                      {"hip_advance_m", found.at_swarm_best.hip_advance}};
  std::vector<double> hist;
  for (double h : swarm.history) hist.push_back(h);
  j["history"] = hist;
  return j;
}

nlohmann::json refinement_json(const GaitFinderResult& found) {
  const FixedPointResult& fixed = found.stability.fixed;
  const Eigen::VectorXd& star = found.stability.fixed_point;
  return {{"map", "full-state stride map F (46 section coordinates, CPG carried)"},
          {"from", found.candidates[found.best].source}, {"status", fixed.message},
          {"converged", fixed.converged},
          {"scaled_residual_norm", fixed.scaled_residual_norm}, {"residual_norm", fixed.residual_norm},
          {"iterations", fixed.iterations}, {"map_evaluations", fixed.map_evaluations},
          {"wall_seconds", fixed.wall_seconds}, {"section_names", found.section_names},
          {"fixed_point", std::vector<double>(star.data(), star.data() + star.size())}};
}

nlohmann::json stability_json(const GaitFinderOptions& options, const GaitFinderResult& found) {
  const MapJacobian& J = found.stability.jacobian;
  const EigenAnalysis& eig = found.stability.eigen;
  std::vector<std::vector<double>> eigenvalues;
  for (int i = 0; i < eig.eigenvalues.size(); ++i) eigenvalues.push_back({eig.eigenvalues[i].real(), eig.eigenvalues[i].imag()});
  std::vector<std::string> backward;
  for (int c : J.backward_components) backward.push_back(found.section_names[c]);
  return {{"jacobian_ok", J.ok}, {"message", J.message}, {"backward_difference_columns", backward}, {"eigenvalues_re_im", eigenvalues},
          {"largest_modulus", eig.largest_modulus}, {"stable", eig.stable},
          {"scheme", options.central ? "central differences" : !options.monodromy ? "forward differences" : "monodromy (forward sensitivities)"},
          {"map_evaluations", J.evaluations},
          {"wall_seconds", found.stability.jacobian_seconds}};
}

nlohmann::json report_json(const GaitFinderOptions& options, const GaitFinderResult& found, const GaitQuality& quality) {
  const WalkResult& walk = found.long_run;
  nlohmann::json j;
  j["swarm"] = swarm_json(options.swarm, found);
  j["candidates"] = nlohmann::json::array();
  for (const auto& c : found.candidates)
    j["candidates"].push_back({{"source", c.source}, {"cost", std::isfinite(c.cost()) ? nlohmann::json(c.cost()) : nlohmann::json()},
                               {"cost_per_iterate", c.settled.costs}, {"stride_times_s", c.settled.stride_times},
                               {"message", c.settled.message}});
  j["refinement"] = refinement_json(found);
  j["stability"] = stability_json(options, found);
  j["long_run"] = {{"model", "continuous, no resets"}, {"strides", static_cast<int>(walk.gait.strides.size())},
                   {"cap", options.max_strides}, {"ended", long_run_end(walk)}, {"mean_speed_m_s", walk.gait.mean_speed},
                   {"mean_stride_time_s", walk.gait.mean_stride_time}, {"wall_seconds", walk.wall_seconds},
                   {"gait_quality", "gait_quality.json (last cycle of the long run)"},
                   {"all_quality_targets_met", quality.all_targets_met()}};
  const CoupledGaitModel& model = *found.model;
  j["body"] = body_json(model.body());
  j["paper"] = {{"f_min", 1.448}, {"largest_modulus", 5.94}, {"strides_before_fall", 5}};
  j["cost_definition"] = "swarm: f = |S (P(eta) - eta)| over Eq. (18)'s 10 numbers, S = 1 on angles [rad], 0.1 s on rates "
                         "[rad/s], CPG reset at heel strike; refinement: |S (F(s) - s)| over the 46 section coordinates, "
                         "S = 1 on angles and CPG states, 0.1 s on rates";
  return j;
}

}  // namespace

void write_gait_finder_histories(const GaitFinderOptions& options, const GaitFinderResult& found, const std::string& out) {
  const std::vector<GaitCandidate>& candidates = found.candidates;
  if (options.swarm.particles > 0)
    write_history(out + "/convergence", "Particle swarm: best cost per iteration (cf. paper FIGURE 8)", "iteration",
                  "f = |S (P(eta) - eta)| (Eq. 17)", found.swarm.history);
  if (!candidates.empty() && candidates.back().source != "swarm best" && candidates.back().settled.costs.size() > 1)
    write_history(out + "/settle", "Full-state stride map F iterated from the " + candidates.back().source, "iterate",
                  "|S (F(s) - s)|, 46 section coordinates", candidates.back().settled.costs);
}

void write_gait_finder_report(const GaitFinderOptions& options, const GaitFinderResult& found,
                              const MeasuredGaitSources& reference, const std::string& out) {
  const EigenAnalysis& eig = found.stability.eigen;
  if (found.stability.jacobian.ok) {
    char title[160];
    std::snprintf(title, sizeof title, "Eigenvalues of the stride map at the fixed point (largest modulus %.3f; paper 5.94)",
                  eig.largest_modulus);
    write_eigenvalue_figure(eig, title, out + "/eigenvalues.png");
  }
  // How human-like the gait is: the long run's last complete cycle against the reference record.
  const GaitQuality quality = report_gait_quality(*found.model, found.long_run, reference, out);
  write_fixed_point_state(found, out + "/fixed_point_state.json");
  write_file_atomic(out + "/report.json", report_json(options, found, quality).dump(2) + "\n");
}

void print_gait_finder_summary(const GaitFinderResult& found) {
  const FixedPointResult& fixed = found.stability.fixed;
  std::printf("swarm best f = %.4g scaled, %.4g unscaled (paper 1.448); refined from the %s: scaled residual %.3g after "
              "%d iterations (%s); largest |eigenvalue| %.4g (paper 5.94); the continuous model walks %d strides from the "
              "fixed point (%s)\n",
              found.swarm.best_cost, found.unscaled_cost, found.candidates[found.best].source.c_str(),
              fixed.scaled_residual_norm, fixed.iterations, fixed.converged ? "converged" : "not converged",
              found.stability.eigen.largest_modulus, static_cast<int>(found.long_run.gait.strides.size()),
              long_run_end(found.long_run).c_str());
}

}  // namespace gait
