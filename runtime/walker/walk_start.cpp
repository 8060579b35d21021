#include "runtime/walker/walk_start.hpp"

#include <cmath>
#include <sstream>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/walker/eta_file.hpp"

namespace gait {

WalkStart choose_walk_start(const CoupledGaitModel& model, WalkStartOptions o) {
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
  if (o.cpg_phase) s.settings.cpg_phase = kCpgPhaseRange.check("--cpg-phase", *o.cpg_phase);
  else if (file_phase != -1) s.settings.cpg_phase = kCpgPhaseRange.check(o.eta_file + ": cpg_phase", file_phase);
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

Eq18Vector parse_eta_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      throw ParameterError("--eta: '" + item + "' is not a number");
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos) throw ParameterError("--eta: '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != 10) throw ParameterError("--eta needs 10 comma-separated numbers (Eq. 18), got " + std::to_string(v.size()));
  Eq18Vector eta;
  for (int i = 0; i < 10; ++i) {
    if (!std::isfinite(v[i])) throw ParameterError(std::string("--eta: entry ") + eq18_names()[i] + " is not finite");
    eta[i] = v[i];
  }
  return eta;
}

}  // namespace gait
