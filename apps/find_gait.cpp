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
// evaluation, for resuming after Ctrl-C). Progress on stderr (runtime/presentation/gait_finder_report.hpp: the files).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/reference_options.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/gait_finder_report.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/gait_finder.hpp"

using namespace gait;

namespace {

struct FindGaitOptions {
  PsoOptions pso;
  std::string out = "out/gait", params, cpg_file = "cpg_human.yaml", start_file, start_state_file, model_name = "prosthesis";
  int max_strides = 200, settle = 8, refine_iterations = 30;
  std::optional<double> cpg_phase;
  KneeConstantOptions knee;
  bool central = false, difference_jacobian = false;
  ReferenceOptions reference;
};

void add_find_gait_options(CLI::App& app, FindGaitOptions& o) {
  o.pso.run.threads = 0;
  app.add_option("--particles", o.pso.particles, "swarm size (paper: 30)");
  app.add_option("--iterations", o.pso.iterations, "PSO iterations (paper: 30)");
  app.add_option("--inertia", o.pso.inertia, "PSO inertia w");
  app.add_option("--c1", o.pso.c1, "PSO cognitive coefficient");
  app.add_option("--c2", o.pso.c2, "PSO social coefficient");
  app.add_option("--seed", o.pso.seed, "random seed (same seed, same result, any thread count)");
  app.add_option("--threads", o.pso.run.threads, "threads (0: all cores)");
  app.add_option("--max-strides", o.max_strides, "cap of the long run from the fixed point");
  app.add_flag("--central", o.central, "central differences for the stability Jacobian (implies --difference-jacobian)");
  app.add_flag("--difference-jacobian", o.difference_jacobian,
               "the stability Jacobian by differences of the stride map (Eq. 20, 47 strides) instead of the monodromy of one "
               "stride with forward sensitivities");
  app.add_option("--params", o.params, "parameter folder");
  app.add_option("--out", o.out, "output folder");
  app.add_option("--cpg", o.cpg_file, "CPG parameter file in the parameter folder (default cpg_human.yaml; cpg_walk.yaml: the earlier walking network)");
  app.add_option("--cpg-phase", o.cpg_phase,
                 "CPG phase the map resets to at heel strike, in [0, 1) (default: the --start file's, else params/walk.yaml)");
  app.add_option("--start", o.start_file, "Eq. (18) JSON file ({\"eta\": [...], \"cpg_phase\": p}) iterated --settle times as a second candidate");
  add_prosthesis_model_options(app, o.model_name);
  o.knee.add_to(app);
  app.add_option("--start-state", o.start_state_file,
                 "full state on the section ({\"names\", \"y\"}, e.g. another run's fixed_point_state.json) as a candidate, "
                 "iterated --settle times: continuation from a neighbouring parameter value");
  app.add_option("--settle", o.settle, "iterations of the full-state map from --start before refining");
  app.add_option("--refine-iterations", o.refine_iterations, "Levenberg-Marquardt iterations of the refinement");
  add_reference_options(app, o.reference);
}

// Every swarm evaluation goes to the journal, so an interrupted search (Ctrl-C) resumes where it
// stopped when rerun with the same options; this is what the journal must have been written for.
std::string journal_fingerprint(const FindGaitOptions& o, double cpg_phase, const std::string& subject_file) {
  const PsoOptions& pso = o.pso;
  return "find_gait v2 particles=" + std::to_string(pso.particles) + " iterations=" + std::to_string(pso.iterations) +
         " seed=" + std::to_string(pso.seed) + " w=" + format_field(pso.inertia) + " c1=" + format_field(pso.c1) +
         " c2=" + format_field(pso.c2) + " params=" + (o.params.empty() ? "default" : o.params) + " cpg=" + o.cpg_file +
         " phase=" + format_field(cpg_phase) + " k=" + format_field(o.knee.stiffness.value_or(0)) +
         " c=" + format_field(o.knee.damping.value_or(-1)) +
         " inputs=" + inputs_fingerprint({o.params.empty() ? default_params_dir() : o.params}) +
         (subject_file.empty() ? "" : " model=" + o.model_name + " subject=" + inputs_fingerprint({subject_file}));
}

// The search's options from the command line, every input read and checked (ParameterError).
GaitFinderOptions gait_finder_options(FindGaitOptions& o) {
  if (o.pso.particles < 0 || (o.pso.particles == 0 && o.start_file.empty() && o.start_state_file.empty()))
    throw ParameterError("--particles must be positive (0 only with --start or --start-state)");
  kSettleIteratesRange.check("--settle", o.settle);
  const std::string subject_file = resolve_reference(o.reference);
  load_measured_gait(o.reference.reference);  // a bad reference is refused before the search
  GaitFinderOptions fo;
  fo.map.model.params_dir = o.params;
  fo.map.model.cpg_file = o.cpg_file;
  fo.map.model.prosthesis_model = o.model_name;
  fo.map.model.body = subject_body_option(subject_file, o.model_name, o.params);
  o.knee.apply(fo.map.model);
  double file_phase = -1;
  if (!o.start_file.empty()) fo.start_eta = read_eta_file(o.start_file, &file_phase), fo.start_label = "start " + o.start_file;
  // The CPG phase of the reset at heel strike (PoincareMap: the model's walk settings).
  WalkSettings ws = CoupledGaitModel(fo.map.model).walk_settings();
  if (o.cpg_phase) ws.cpg_phase = kCpgPhaseRange.check("--cpg-phase", *o.cpg_phase);
  else if (file_phase != -1) ws.cpg_phase = kCpgPhaseRange.check(o.start_file + ": cpg_phase", file_phase);
  fo.map.model.walk_settings = std::make_shared<const WalkSettings>(ws);
  fo.swarm = o.pso;
  fo.journal_path = o.out + "/swarm_journal.csv";
  fo.journal_fingerprint = journal_fingerprint(o, ws.cpg_phase, subject_file);
  if (!o.start_state_file.empty()) {
    fo.start_state = read_state_file(o.start_state_file, CoupledGaitModel(fo.map.model));
    fo.start_state_label = "state " + o.start_state_file;
  }
  fo.settle = o.settle;
  fo.refine_iterations = o.refine_iterations;
  fo.central = o.central;
  fo.monodromy = !(o.central || o.difference_jacobian);
  fo.max_strides = o.max_strides;
  return fo;
}

int run_find_gait(FindGaitOptions& o) {
  InterruptGuard guard;
  const GaitFinderOptions fo = gait_finder_options(o);
  ensure_directory(o.out);  // every input checked: a refusal writes nothing
  const GaitFinderResult found = find_periodic_gait(fo);
  if (found.outcome == Outcome::interrupted) {
    if (!found.message.empty()) std::fprintf(stderr, "find_gait: %s\n", found.message.c_str());
    return exit_interrupted;
  }
  write_gait_finder_histories(fo, found, o.out);
  if (found.outcome == Outcome::invalid_start) {
    std::fprintf(stderr, "find_gait: %s\n", found.message.c_str());
    return exit_fall;
  }
  write_gait_finder_report(fo, found, o.reference.reference, o.out);
  print_gait_finder_summary(found);
  return found.stability.fixed.converged ? exit_ok : exit_error;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Find and judge a periodic gait of the coupled model (PSO + Ceres + eigenvalues)"};
  use_command_line_conventions(app);
  FindGaitOptions options;
  add_find_gait_options(app, options);
  if (const auto status = parse_command_line(app, argc, argv)) return *status;
  return run_app([&] { return run_find_gait(options); });
}
