// walk: the coupled heterogeneous model (healthy limb driven by the Matsuoka CPG + passive
// four-bar prosthesis, seed paper section 3.3, FIGURE 7) walking from an Eq. (18) initial state.
//
//   walk --strides 20 --out out/walk      # the human-like periodic gait (params/human_gait_state.json)
//   walk --eta-file params/human_gait_start.json --strides 20   # the search's start for it
//   walk --cpg cpg_walk.yaml --eta-file params/walk_best_eta.json --no-healthy-joint-limits   # the earlier gait
//   walk --paper-g --strides 5 --out out/walk                # the paper's optimal particle g
//   walk --eta -0.22,0.38,0.02,0.04,-0.01,-0.13,-1.9,0.63,0.62,0.14 --out out/walk
//   walk --eta-file eta.json --out out/walk   # {"eta": [10 numbers], "cpg_phase": p} or [10 numbers]
//   walk --state-file out/gait/fixed_point_state.json --strides 100   # a full state (find_gait's fixed point)
//   walk --subject person.subject.yaml --strides 5   # the body of a person (height, body_mass; Winter's table)
//   walk --reference out/amputees/TF19 --model prosthesis_single_axis   # against an amputee's record pair
//
// Simulates N strides (prosthetic heel strike to prosthetic heel strike) or until a fall, and
// writes into --out: trajectory.csv (coordinates, rates, joint angles, torques, contact forces,
// cylinder, CPG outputs and states), steps.csv (steps and strides), summary.json (strides walked,
// speed, stride time, outcome), snapshots.png (stick figures over one gait cycle),
// joint_angles.png (healthy knee and hip over the gait cycle against the measured data),
// animation.html (the walk in a browser: stick figure, ground reactions, joint angles) and, with
// --opensim, coordinates.mot and ground_reactions.sto (the motion for OpenSim).
//
// Exit status: 0 N strides walked, 2 bad input (named), 3 fall or stall before N strides,
// 4 CVODE failure, 5 singular linkage, 6 non-finite state (named); outputs are written in every case
// after the simulation started, the trajectory marked partial (trajectory.meta.json) when the walk ended early.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/reference_options.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/walk_outputs.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/shared_files.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/named_gait.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/walker/walk_start.hpp"

using namespace gait;

namespace {

struct WalkOptions {
  WalkStartOptions start;  // --eta-file, --state-file, --paper-g, --cpg-phase
  std::string eta_text, out = "out/walk", params_dir, cpg_file = "cpg_human.yaml", model_name = "prosthesis";
  bool no_healthy_limits = false;
  int strides = 5;
  KneeConstantOptions knee;
  bool quiet = false, opensim = false;
  ReferenceOptions reference;
  std::string gait_name;
};

void add_walk_options(CLI::App& app, WalkOptions& o) {
  add_reference_options(app, o.reference);
  app.add_option("--eta", o.eta_text, "Eq. (18) vector: a1,a2,a1-a11,a2-a22,b1 and their rates (10 numbers)");
  app.add_flag("--paper-g", o.start.paper_g, "start from the paper's optimal particle g (section 3.3) instead of the default gait");
  app.add_flag("--no-healthy-joint-limits", o.no_healthy_limits,
               "without the healthy knee and ankle stops of params/healthy_joints.yaml (the model before MODEL.md added them)");
  app.add_option("--eta-file", o.start.eta_file, "JSON file with the Eq. (18) vector ([10 numbers] or {\"eta\": [...], \"cpg_phase\": p})");
  app.add_option("--state-file", o.start.state_file, "JSON file with a full state {\"names\": [...], \"y\": [...]} (find_gait's fixed_point_state.json); CPG state included (default, without --eta, --eta-file or --paper-g: params/human_gait_state.json with cpg_human.yaml)");
  app.add_option("--strides", o.strides, "strides to walk (prosthetic heel strike to prosthetic heel strike)");
  app.add_option("--out", o.out, "output folder");
  app.add_option("--params", o.params_dir, "parameter folder (default: the project's params/)");
  app.add_option("--cpg-phase", o.start.cpg_phase, "initial CPG phase in [0, 1) (default: the eta file's cpg_phase, else params/walk.yaml cpg_initial_phase)");
  app.add_option("--cpg", o.cpg_file, "CPG parameter file in the parameter folder (default cpg_human.yaml, the human-like gait search's; cpg_walk.yaml: the earlier walking network; cpg.yaml: fitted to the measured gait)");
  add_prosthesis_model_options(app, o.model_name, " (a model other than prosthesis starts from params/human_gait_start.json)");
  o.knee.add_to(app);
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
  add_opensim_option(app, o.opensim);
  app.add_option("--gait", o.gait_name,
                 "a named gait of params/gaits (human: the default; amputee_tf19: TF19's): its model, parameter folder, "
                 "CPG, periodic state and reference record, each unless given");
}

// --gait NAME: the named gait's model, parameter folder, CPG, periodic state and reference, each
// unless given on the command line.
void apply_named_gait(const CLI::App& app, WalkOptions& o) {
  if (o.gait_name.empty()) return;
  const NamedGait g = load_named_gait(o.gait_name);
  if (!app.count("--model")) o.model_name = g.model;
  if (!app.count("--params")) o.params_dir = g.params_dir;
  if (!app.count("--cpg")) o.cpg_file = g.cpg_file;
  if (!app.count("--state-file") && o.eta_text.empty() && o.start.eta_file.empty() && !o.start.paper_g) o.start.state_file = g.state_file;
  if (o.reference.reference.pair.empty() && !o.reference.data->count() && !g.reference.empty()) o.reference.reference.pair = g.reference;
}

CoupledGaitOptions walk_model_options(const WalkOptions& o, const std::string& subject_file) {
  CoupledGaitOptions mo;
  mo.params_dir = o.params_dir;
  mo.prosthesis_model = o.model_name;
  o.knee.apply(mo);
  mo.cpg_file = o.cpg_file;
  mo.healthy_joint_limits = !o.no_healthy_limits;
  mo.body = subject_body_option(subject_file, o.model_name, o.params_dir);
  return mo;
}

// Exit status: 0 all strides walked, 3 fall or stall, 5 singular linkage, 6 non-finite state,
// 4 any other end (a CVODE failure).
int walk_exit_status(Outcome outcome) {
  if (outcome == Outcome::completed) return exit_ok;
  if (outcome == Outcome::fall || outcome == Outcome::stalled) return exit_fall;
  if (outcome == Outcome::singular_constraint) return exit_singular;
  if (outcome == Outcome::non_finite) return exit_non_finite;
  return exit_solver_failure;
}

int run_walk(const CLI::App& app, WalkOptions& o, const std::string& command) {
  kWalkStridesRange.check("--strides", o.strides);
  apply_named_gait(app, o);
  const std::string subject_file = resolve_reference(o.reference);
  const CoupledGaitModel model(walk_model_options(o, subject_file));
  if (model.body() && !o.quiet) std::fprintf(stderr, "walk: %s\n", model.body()->describe().c_str());
  if (!o.eta_text.empty()) o.start.eta = parse_eta_list(o.eta_text);
  o.start.params_dir = o.params_dir;
  const WalkStart start = choose_walk_start(model, o.start);
  const std::string source = display_path(start.source);  // as the shared folder names it
  if (!o.quiet) {
    if (start.full_state)
      std::fprintf(stderr, "walk: full state from %s, %d strides\n", source.c_str(), o.strides);
    else
      std::fprintf(stderr, "walk: eta from %s, CPG phase %.4f (CPG period %.4f s), %d strides; completion residual %.1e m\n",
                   source.c_str(), start.settings.cpg_phase, start.cpg_period, o.strides, start.completion_residual);
  }
  load_measured_gait(o.reference.reference);  // a bad reference is refused before the simulation
  ensure_directory(o.out);
  WalkResult w = simulate_walk(model, start.y0, o.strides, start.settings, [&](const WalkProgress& p) {
    if (!o.quiet)
      std::fprintf(stderr, "walk: t = %.2f s, %d stride(s), hip at x = %.3f m, y = %.3f m\n", p.t, p.strides, p.hip_x, p.hip_y);
  });
  // Without --gait and without a start of the user's, the walk starts from the human gait's state.
  const bool default_start = o.start.state_file.empty() && o.eta_text.empty() && o.start.eta_file.empty() && !o.start.paper_g &&
                             o.model_name == "prosthesis";
  const WalkDescription d{source, o.cpg_file, o.model_name, !o.gait_name.empty() ? o.gait_name : default_start ? "human" : "",
                          o.strides, !o.start.state_file.empty(), o.opensim, command};
  const GaitQuality quality = write_walk_outputs(model, start, w, d, o.reference.reference, o.out);
  print_walk_summary(w, o.strides, quality);
  if (!w.message.empty()) std::fprintf(stderr, "walk: %s\n", w.message.c_str());
  return walk_exit_status(w.outcome);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Simulate the coupled healthy-limb + prosthesis model walking from an Eq. (18) initial state"};
  use_command_line_conventions(app);
  WalkOptions options;
  add_walk_options(app, options);
  if (const auto status = parse_command_line(app, argc, argv)) return *status;
  return run_app([&] { return run_walk(app, options, command_line_text(argc, argv)); });
}
