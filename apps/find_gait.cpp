// find_gait: search for a periodic gait of the coupled model (paper section 3.3, Eqs. 16-20):
// particle swarm over the 10 numbers of Eq. (18) in the paper's box minimising
// f = |S (P(eta) - eta)| (Eq. 17, runtime/walker/poincare_map.hpp), Ceres refinement of P(eta) = eta,
// the Jacobian of P by finite differences (1e-5 on angles, 1e-4 on rates, Eq. 20), its
// eigenvalues, and iterating P from the fixed point counting strides until a failure.
//
//   find_gait --particles 30 --iterations 30 --seed 1 --out out/gait
//
//   find_gait --start params/walk_best_eta.json --settle 30 --out out/gait
//
// --start adds a second candidate: an Eq. (18) state (for example the walker's best start) from
// which P is iterated --settle times; an attracting fixed point pulls these iterates in, and the
// refinement starts from whichever of the swarm's best and the settled point has the lower cost.
// --particles 0 skips the swarm (then --start is required). --subject FILE builds the model with
// a person's body (runtime/walker/subject_body.hpp), --reference DIR/CODE judges the long run
// against an amputee's record pair (runtime/interface/reference_options.hpp).
//
// Writes <out>/report.json, convergence.csv/png (swarm), settle.csv/png (the iterates from
// --start), eigenvalues.png, fixed_point_state.json (for walk --state-file), gait_quality.json and
// its figures (the long run's last cycle against the measured one) and swarm_journal.csv (every
// evaluation, for resuming after Ctrl-C). Progress on stderr.
#include <CLI/CLI.hpp>

#include <optional>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/interface/reference_options.hpp"
#include "runtime/numerics/fixed_point.hpp"
#include "runtime/walker/gait_finder.hpp"
#include "runtime/walker/gait_quality.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/walker/poincare_map.hpp"
#include "runtime/numerics/pso.hpp"
#include "runtime/support/resumable_results.hpp"

namespace {

// <stem>.csv (index, cost) and <stem>.png (log scale) of a cost history.
void write_history(const std::string& stem, const std::string& title, const std::string& xlabel,
                   const std::string& cost_label, const std::vector<double>& costs) {
  gait::AtomicFile csv(stem + ".csv");
  csv.stream() << xlabel << ",cost\n";
  gait::Series s{cost_label, {}, {}, "linespoints"};
  for (std::size_t i = 0; i < costs.size(); ++i) {
    csv.stream() << i << "," << gait::format_field(costs[i]) << "\n";
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(costs[i]);
  }
  csv.commit();
  gait::Figure fig;
  fig.title = title;
  fig.xlabel = xlabel;
  fig.ylabel = cost_label;
  fig.logy = true;
  fig.series = {s};
  gait::write_png(fig, stem + ".png");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Find and judge a periodic gait of the coupled model (PSO + Ceres + eigenvalues)"};
  gait::use_command_line_conventions(app);
  gait::PsoOptions pso;
  pso.run.threads = 0;
  std::string out = "out/gait", params, cpg_file = "cpg_human.yaml", start_file, start_state_file;
  int max_strides = 200, settle = 8, refine_iterations = 30;
  double cpg_phase = -1;
  std::optional<double> hydraulic_k, hydraulic_c;  // default: the constants file's
  bool central = false, difference_jacobian = false;
  app.add_option("--particles", pso.particles, "swarm size (paper: 30)");
  app.add_option("--iterations", pso.iterations, "PSO iterations (paper: 30)");
  app.add_option("--inertia", pso.inertia, "PSO inertia w");
  app.add_option("--c1", pso.c1, "PSO cognitive coefficient");
  app.add_option("--c2", pso.c2, "PSO social coefficient");
  app.add_option("--seed", pso.seed, "random seed (same seed, same result, any thread count)");
  app.add_option("--threads", pso.run.threads, "threads (0: all cores)");
  app.add_option("--max-strides", max_strides, "cap of the long run from the fixed point");
  app.add_flag("--central", central, "central differences for the stability Jacobian (implies --difference-jacobian)");
  app.add_flag("--difference-jacobian", difference_jacobian,
               "the stability Jacobian by differences of the stride map (Eq. 20, 47 strides) instead of the monodromy of one "
               "stride with forward sensitivities");
  app.add_option("--params", params, "parameter folder");
  app.add_option("--out", out, "output folder");
  app.add_option("--cpg", cpg_file, "CPG parameter file in the parameter folder (default cpg_human.yaml; cpg_walk.yaml: the earlier walking network)");
  app.add_option("--cpg-phase", cpg_phase,
                 "CPG phase the map resets to at heel strike, in [0, 1) (default: the --start file's, else params/walk.yaml)");
  app.add_option("--start", start_file, "Eq. (18) JSON file ({\"eta\": [...], \"cpg_phase\": p}) iterated --settle times as a second candidate");
  std::string model_name = "prosthesis";
  gait::add_prosthesis_model_options(app, model_name);
  app.add_option("--k", hydraulic_k, "knee stiffness (four-bar: hydraulic k [N/m]; default: the constants file's)");
  app.add_option("--c", hydraulic_c, "knee damping (four-bar: hydraulic c [N s/m]; default: the constants file's)");
  app.add_option("--start-state", start_state_file,
                 "full state on the section ({\"names\", \"y\"}, e.g. another run's fixed_point_state.json) as a candidate, "
                 "iterated --settle times: continuation from a neighbouring parameter value");
  app.add_option("--settle", settle, "iterations of the full-state map from --start before refining");
  app.add_option("--refine-iterations", refine_iterations, "Levenberg-Marquardt iterations of the refinement");
  gait::ReferenceOptions reference;
  gait::add_reference_options(app, reference);
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return gait::run_app([&] {
    gait::InterruptGuard guard;
    if (pso.particles < 0 || (pso.particles == 0 && start_file.empty() && start_state_file.empty()))
      throw gait::ParameterError("--particles must be positive (0 only with --start or --start-state)");
    if (settle < 0) throw gait::ParameterError("--settle must be >= 0");
    const std::string subject_file = gait::resolve_reference(reference);
    gait::load_measured_gait(reference.reference);  // a bad reference is refused before the search
    gait::PoincareOptions map_options;
    map_options.model.params_dir = params;
    map_options.model.cpg_file = cpg_file;
    map_options.model.prosthesis_model = model_name;
    map_options.model.body = gait::subject_body_option(subject_file, model_name, params);
    if (hydraulic_k) map_options.model.hydraulic_stiffness = gait::checked_knee_stiffness("--k", *hydraulic_k);
    if (hydraulic_c) map_options.model.hydraulic_damping = gait::checked_knee_damping("--c", *hydraulic_c);
    gait::Eq18Vector start_eta{};
    double file_phase = -1;
    if (!start_file.empty()) start_eta = gait::read_eta_file(start_file, &file_phase);
    {
      // The CPG phase of the reset at heel strike (PoincareMap: the model's walk settings).
      gait::WalkSettings ws = gait::CoupledGaitModel(map_options.model).walk_settings();
      if (cpg_phase != -1) ws.cpg_phase = gait::check_range("--cpg-phase", cpg_phase, 0, 0.999999);
      else if (file_phase != -1) ws.cpg_phase = gait::check_range(start_file + ": cpg_phase", file_phase, 0, 0.999999);
      map_options.model.walk_settings = std::make_shared<const gait::WalkSettings>(ws);
    }
    gait::GaitFinderOptions fo;
    fo.map = map_options;
    fo.swarm = pso;
    fo.journal_path = out + "/swarm_journal.csv";
    // Every swarm evaluation goes to the journal, so an interrupted search (Ctrl-C) resumes where
    // it stopped when rerun with the same options.
    fo.journal_fingerprint = "find_gait v2 particles=" + std::to_string(pso.particles) +
                             " iterations=" + std::to_string(pso.iterations) + " seed=" + std::to_string(pso.seed) +
                             " w=" + gait::format_field(pso.inertia) + " c1=" + gait::format_field(pso.c1) +
                             " c2=" + gait::format_field(pso.c2) + " params=" + (params.empty() ? "default" : params) +
                             " cpg=" + cpg_file + " phase=" + gait::format_field(map_options.model.walk_settings->cpg_phase) +
                             " k=" + gait::format_field(hydraulic_k.value_or(0)) + " c=" + gait::format_field(hydraulic_c.value_or(-1)) +
                             " inputs=" + gait::inputs_fingerprint({params.empty() ? gait::default_params_dir() : params}) +
                             (subject_file.empty() ? "" : " model=" + model_name + " subject=" + gait::inputs_fingerprint({subject_file}));
    if (!start_file.empty()) fo.start_eta = start_eta, fo.start_label = "start " + start_file;
    if (!start_state_file.empty()) {
      fo.start_state = gait::read_state_file(start_state_file, gait::CoupledGaitModel(map_options.model));
      fo.start_state_label = "state " + start_state_file;
    }
    gait::ensure_directory(out);  // every input checked: a refusal writes nothing
    fo.settle = settle;
    fo.refine_iterations = refine_iterations;
    fo.central = central;
    fo.monodromy = !(central || difference_jacobian);
    fo.max_strides = max_strides;
    const gait::GaitFinderResult found = gait::find_periodic_gait(fo);
    if (found.outcome == gait::Outcome::interrupted) {
      if (!found.message.empty()) std::fprintf(stderr, "find_gait: %s\n", found.message.c_str());
      return static_cast<int>(gait::exit_interrupted);
    }
    const gait::PsoResult& swarm = found.swarm;
    const double swarm_s = found.swarm_seconds, unscaled = found.unscaled_cost;
    const gait::MapResult& at_best = found.at_swarm_best;
    const std::vector<gait::GaitCandidate>& candidates = found.candidates;
    if (pso.particles > 0)
      write_history(out + "/convergence", "Particle swarm: best cost per iteration (cf. paper FIGURE 8)", "iteration",
                    "f = |S (P(eta) - eta)| (Eq. 17)", swarm.history);
    if (!candidates.empty() && candidates.back().source != "swarm best" && candidates.back().settled.costs.size() > 1)
      write_history(out + "/settle", "Full-state stride map F iterated from the " + candidates.back().source, "iterate",
                    "|S (F(s) - s)|, 46 section coordinates", candidates.back().settled.costs);
    if (found.outcome == gait::Outcome::invalid_start) {
      std::fprintf(stderr, "find_gait: %s\n", found.message.c_str());
      return static_cast<int>(gait::exit_fall);
    }
    const gait::GaitCandidate* best = &candidates[found.best];
    const gait::GaitStability& g = found.stability;
    const gait::FixedPointResult& fixed = g.fixed;
    const gait::MapJacobian& J = g.jacobian;
    const gait::EigenAnalysis& eig = g.eigen;
    const Eigen::VectorXd& star = g.fixed_point;
    if (J.ok) {
      char title[160];
      std::snprintf(title, sizeof title, "Eigenvalues of the stride map at the fixed point (largest modulus %.3f; paper 5.94)",
                    eig.largest_modulus);
      gait::write_eigenvalue_figure(eig, title, out + "/eigenvalues.png");
    }
    const std::vector<double>& y_star = found.fixed_point_state;
    const std::vector<std::string>& section_names = found.section_names;
    const gait::CoupledGaitModel& model = *found.model;
    const gait::WalkResult& walk = found.long_run;
    const int strides = static_cast<int>(walk.gait.strides.size());
    const std::string long_run_end = std::string(gait::outcome_name(walk.outcome)) + (walk.message.empty() ? "" : ": " + walk.message);
    // How human-like the gait is: the long run's last complete cycle against the reference record.
    const gait::GaitQuality quality = gait::report_gait_quality(model, walk, reference.reference, out);
    {
      nlohmann::json st;
      st["note"] = "Full state of the coupled model at the prosthetic heel strike of the fixed point (x = 0); "
                   "walk --state-file this_file simulates from it";
      st["names"] = model.state_names();
      st["y"] = y_star;
      st["section_coordinates"] = std::vector<double>(star.data(), star.data() + star.size());
      st["section_names"] = section_names;
      gait::write_file_atomic(out + "/fixed_point_state.json", st.dump(2) + "\n");
    }

    nlohmann::json j;
    j["swarm"] = {{"particles", pso.particles}, {"iterations", pso.iterations}, {"seed", pso.seed},
                  {"inertia", pso.inertia}, {"c1", pso.c1}, {"c2", pso.c2}, {"best_cost", swarm.best_cost},
                  {"best_eta", std::vector<double>(swarm.best_x.data(), swarm.best_x.data() + swarm.best_x.size())},
                  {"evaluations", swarm.evaluations}, {"wall_seconds", swarm_s},
                  {"unscaled_cost", unscaled}, {"stride_time_s", at_best.stride_time},
                  {"hip_advance_m", at_best.hip_advance}};
    std::vector<double> hist;
    for (double h : swarm.history) hist.push_back(h);
    j["swarm"]["history"] = hist;
    j["candidates"] = nlohmann::json::array();
    for (const auto& c : candidates)
      j["candidates"].push_back({{"source", c.source}, {"cost", std::isfinite(c.cost()) ? nlohmann::json(c.cost()) : nlohmann::json()},
                                 {"cost_per_iterate", c.settled.costs}, {"stride_times_s", c.settled.stride_times},
                                 {"message", c.settled.message}});
    j["refinement"] = {{"map", "full-state stride map F (46 section coordinates, CPG carried)"},
                       {"from", best->source}, {"status", fixed.message},
                       {"converged", fixed.converged},
                       {"scaled_residual_norm", fixed.scaled_residual_norm}, {"residual_norm", fixed.residual_norm},
                       {"iterations", fixed.iterations}, {"map_evaluations", fixed.map_evaluations},
                       {"wall_seconds", fixed.wall_seconds}, {"section_names", section_names},
                       {"fixed_point", std::vector<double>(star.data(), star.data() + star.size())}};
    std::vector<std::vector<double>> eigenvalues;
    for (int i = 0; i < eig.eigenvalues.size(); ++i) eigenvalues.push_back({eig.eigenvalues[i].real(), eig.eigenvalues[i].imag()});
    std::vector<std::string> backward;
    for (int c : J.backward_components) backward.push_back(section_names[c]);
    j["stability"] = {{"jacobian_ok", J.ok}, {"message", J.message}, {"backward_difference_columns", backward}, {"eigenvalues_re_im", eigenvalues},
                      {"largest_modulus", eig.largest_modulus}, {"stable", eig.stable},
                      {"scheme", central ? "central differences" : difference_jacobian ? "forward differences" : "monodromy (forward sensitivities)"},
                      {"map_evaluations", J.evaluations},
                      {"wall_seconds", g.jacobian_seconds}};
    j["long_run"] = {{"model", "continuous, no resets"}, {"strides", strides}, {"cap", max_strides},
                     {"ended", long_run_end}, {"mean_speed_m_s", walk.gait.mean_speed},
                     {"mean_stride_time_s", walk.gait.mean_stride_time}, {"wall_seconds", walk.wall_seconds},
                     {"gait_quality", "gait_quality.json (last cycle of the long run)"},
                     {"all_quality_targets_met", quality.all_targets_met()}};
    j["body"] = model.body() ? model.body()->to_json() : nlohmann::json("default (models/healthy.yaml, MODEL.md 'Body parameters')");
    j["paper"] = {{"f_min", 1.448}, {"largest_modulus", 5.94}, {"strides_before_fall", 5}};
    j["cost_definition"] = "swarm: f = |S (P(eta) - eta)| over Eq. (18)'s 10 numbers, S = 1 on angles [rad], 0.1 s on rates "
                           "[rad/s], CPG reset at heel strike; refinement: |S (F(s) - s)| over the 46 section coordinates, "
                           "S = 1 on angles and CPG states, 0.1 s on rates";
    gait::write_file_atomic(out + "/report.json", j.dump(2) + "\n");
    std::printf("swarm best f = %.4g scaled, %.4g unscaled (paper 1.448); refined from the %s: scaled residual %.3g after "
                "%d iterations (%s); largest |eigenvalue| %.4g (paper 5.94); the continuous model walks %d strides from the "
                "fixed point (%s)\n",
                swarm.best_cost, unscaled, best->source.c_str(), fixed.scaled_residual_norm, fixed.iterations,
                fixed.converged ? "converged" : "not converged", eig.largest_modulus,
                strides, long_run_end.c_str());
    if (!fixed.converged) return static_cast<int>(gait::exit_error);
    return 0;
  });
}
