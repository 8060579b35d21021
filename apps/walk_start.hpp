// Where a walk starts (apps/walk and the Python module's walk): a full state from a file (the
// default: <params>/human_gait_state.json, the human-like periodic gait), or an Eq. (18) vector
// (given, from a file, or the paper's optimal particle g) completed to a state with the CPG on
// its limit cycle at the chosen phase.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "apps/eta_file.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

struct WalkStartOptions {
  std::optional<Eq18Vector> eta;  // an Eq. (18) vector given directly
  std::string eta_file;           // {"eta": [...], "cpg_phase": p} or [10 numbers]
  std::string state_file;         // {"names": [...], "y": [...]}
  bool paper_g = false;           // the paper's optimal particle g (section 3.3)
  double cpg_phase = -1;          // [0, 1); -1: the eta file's, else the model's walk settings
  std::string params_dir;         // for the default state file
};

struct WalkStart {
  std::vector<double> y0;
  Eq18Vector eta{};               // of y0
  std::string source;             // where it came from, for notes and messages
  WalkSettings settings;          // the model's, with the chosen CPG phase
  double cpg_period = 0;          // s, of the CPG's limit cycle
  double completion_residual = 0; // m, of the Eq. (18) completion (0 for a full state)
  bool full_state = false;
};

// ParameterError for contradicting or out-of-range options, or a start that does not complete.
inline WalkStart choose_walk_start(const CoupledGaitModel& model, WalkStartOptions o) {
  if (o.eta.has_value() + !o.eta_file.empty() + !o.state_file.empty() + o.paper_g > 1)
    throw ParameterError("give one of --eta, --eta-file, --state-file and --paper-g");
  // The default start: the human-like periodic gait's full state, which is the four-bar's on the
  // default body; another knee or a person's body starts from that gait's Eq. (18) vector and CPG
  // phase (the completion puts the stance foot of that body on the ground).
  const std::string folder = o.params_dir.empty() ? default_params_dir() : o.params_dir;
  if (!o.eta && o.eta_file.empty() && o.state_file.empty() && !o.paper_g) {
    if (std::string(knee_model(model.system()).name) == "prosthesis" && !model.body()) o.state_file = folder + "/human_gait_state.json";
    else o.eta_file = folder + "/human_gait_start.json";
  }
  WalkStart s;
  s.eta = kPaperOptimalEta;
  s.source = "paper's optimal particle g (section 3.3)";
  if (o.eta) s.eta = *o.eta, s.source = "--eta";
  double file_phase = -1;
  if (!o.eta_file.empty()) s.eta = read_eta_file(o.eta_file, &file_phase), s.source = o.eta_file;
  s.settings = model.walk_settings();
  if (o.cpg_phase >= 0) s.settings.cpg_phase = check_range("--cpg-phase", o.cpg_phase, 0, 0.999999);
  else if (o.cpg_phase != -1) throw ParameterError("--cpg-phase must lie in [0, 1)");
  else if (file_phase != -1) s.settings.cpg_phase = check_range(o.eta_file + ": cpg_phase", file_phase, 0, 0.999999);
  const std::vector<double> cpg0 = model.drive()->limit_cycle_state(s.settings.cpg_phase, &s.cpg_period);
  if (!o.state_file.empty()) {
    s.y0 = read_state_file(o.state_file, model);
    s.eta = eq18_of_state(model, s.y0);
    s.source = o.state_file + " (full state)";
    s.full_state = true;
    return s;
  }
  const Completion c = complete_eq18(model, s.eta, 1e-12, cpg0);
  if (!c.ok) throw ParameterError("initial state from eta (" + s.source + "): " + c.message);
  s.y0 = c.y;
  s.completion_residual = c.position_residual;
  return s;
}

}  // namespace gait
