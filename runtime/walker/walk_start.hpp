// Where a walk starts (apps/walk and the Python module's walk): a full state from a file (the
// default: <params>/human_gait_state.json, the human-like periodic gait), or an Eq. (18) vector
// (given, from a file, or the paper's optimal particle g) completed to a state with the CPG on
// its limit cycle at the chosen phase.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"

namespace gait {

struct WalkStartOptions {
  std::optional<Eq18Vector> eta;  // an Eq. (18) vector given directly
  std::string eta_file;           // {"eta": [...], "cpg_phase": p} or [10 numbers]
  std::string state_file;         // {"names": [...], "y": [...]}
  bool paper_g = false;           // the paper's optimal particle g (section 3.3)
  std::optional<double> cpg_phase;  // kCpgPhaseRange; none: the eta file's, else the model's walk settings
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
WalkStart choose_walk_start(const CoupledGaitModel& model, WalkStartOptions o);

// The Eq. (18) vector of `text`, 10 comma-separated finite numbers (walk --eta); ParameterError
// naming the entry otherwise.
Eq18Vector parse_eta_list(const std::string& text);

}  // namespace gait
