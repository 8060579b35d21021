#include "runtime/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "model_descriptor.hpp"

namespace gait {

ParameterSet ParameterSet::load(const std::string& path) {
  ParameterSet set;
  set.source_ = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParameterError(path + ": cannot open parameter file");
  } catch (const YAML::Exception& e) {
    throw ParameterError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ParameterError(path + ": expected a mapping of name: {value, unit}");
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node& node = kv.second;
    const int line = node.Mark().line + 1;
    auto fail = [&](const std::string& msg) {
      throw ParameterError(path + ":" + std::to_string(line) + ": parameter '" + name + "': " + msg);
    };
    if (!node.IsMap() || !node["value"] || !node["unit"]) fail("expected {value: <number>, unit: <unit>}");
    for (const auto& field : node) {
      const std::string key = field.first.as<std::string>();
      if (key != "value" && key != "unit" && key != "note" && key != "fit_range")
        fail("unknown field '" + key + "' (value, unit, note, fit_range)");
    }
    Entry e;
    try {
      e.value = node["value"].as<double>();
    } catch (const YAML::Exception&) {
      fail("value '" + node["value"].as<std::string>("?") + "' is not a number");
    }
    if (!std::isfinite(e.value)) fail("value is not finite");
    e.unit = node["unit"].as<std::string>();
    e.line = line;
    if (const YAML::Node range = node["fit_range"]) {
      double lo = NAN, hi = NAN;
      try {
        if (range.IsSequence() && range.size() == 2) lo = range[0].as<double>(), hi = range[1].as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
        fail("fit_range must be [lower, upper] with finite lower < upper");
      if (e.value < lo || e.value > hi) {
        std::ostringstream os;
        os << "value " << e.value << " is outside its fit_range [" << lo << ", " << hi << "]";
        fail(os.str());
      }
      e.fit_range = std::make_pair(lo, hi);
    }
    set.entries_[name] = e;
  }
  return set;
}

std::string ParameterSet::where(const Entry& e) const {
  return e.line > 0 ? source_ + ":" + std::to_string(e.line) : source_;
}

const ParameterSet::Entry& ParameterSet::entry(const std::string& name, const std::string& unit) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw ParameterError(source_ + ": missing parameter '" + name + "' [" + unit + "]");
  if (it->second.unit != unit)
    throw ParameterError(where(it->second) + ": parameter '" + name + "' has unit '" + it->second.unit +
                         "', expected '" + unit + "'");
  return it->second;
}

double ParameterSet::get(const std::string& name, const std::string& unit) const {
  return entry(name, unit).value;
}

double ParameterSet::get_positive(const std::string& name, const std::string& unit) const {
  const Entry& e = entry(name, unit);
  if (!(e.value > 0)) {
    std::ostringstream os;
    os << where(e) << ": parameter '" << name << "' = " << e.value << " must be > 0";
    throw ParameterError(os.str());
  }
  return e.value;
}

double ParameterSet::get_nonnegative(const std::string& name, const std::string& unit) const {
  const Entry& e = entry(name, unit);
  if (!(e.value >= 0)) {
    std::ostringstream os;
    os << where(e) << ": parameter '" << name << "' = " << e.value << " must be >= 0";
    throw ParameterError(os.str());
  }
  return e.value;
}

void ParameterSet::set(const std::string& name, double value, const std::string& unit) {
  if (!std::isfinite(value)) throw ParameterError("parameter '" + name + "' set to a non-finite value");
  auto it = entries_.find(name);
  if (it != entries_.end() && it->second.unit == unit) {
    it->second.value = value;
    return;
  }
  Entry e;
  e.value = value;
  e.unit = unit;
  entries_[name] = e;
}

const std::string& ParameterSet::unit(const std::string& name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw ParameterError(source_ + ": missing parameter '" + name + "'");
  return it->second.unit;
}

std::optional<std::pair<double, double>> ParameterSet::fit_range(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? std::nullopt : it->second.fit_range;
}

std::string ParameterSet::where(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? source_ : where(it->second);
}

std::vector<std::string> ParameterSet::names() const {
  std::vector<std::string> out;
  for (const auto& kv : entries_) out.push_back(kv.first);
  return out;
}

std::string default_params_dir() {
  if (const char* env = std::getenv("GAIT_PARAMS_DIR")) return env;
  return std::string(GAIT_SOURCE_DIR) + "/params";
}

int ParameterSet::line(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? 0 : it->second.line;
}

const std::vector<std::string>& known_parameter_names(const std::string& file) {
  // What the solver, the force elements and the analyses read from each file of a parameter
  // folder (the bundled params/ holds every one: test ParameterFiles.TheBundledFilesHoldEveryKnownName).
  static const std::map<std::string, std::vector<std::string>> names{
      {"contact.yaml",
       {"contact_stiffness", "contact_damping", "friction_coefficient", "smoothing_normal", "smoothing_friction",
        "allow_adhesion"}},
      {"prosthesis.yaml",
       {"hydraulic_stiffness", "hydraulic_damping", "hydraulic_rest_length", "knee_stop_angle", "knee_stop_stiffness",
        "knee_stop_damping", "ankle_stiffness", "ankle_damping", "ankle_neutral", "ankle_range_lower",
        "ankle_range_upper", "ankle_stop_stiffness", "ankle_stop_damping", "stop_damping_depth"}},
      {"solver.yaml",
       {"relative_tolerance", "absolute_tolerance", "max_step", "max_steps", "baumgarte_alpha", "baumgarte_beta",
        "project_constraints", "projection_tolerance", "fall_hip_height", "analytic_jacobian", "eigen_linear_solver",
        "own_vector_arithmetic", "jacobian_max_age", "newton_convergence_coefficient",
        "fixed_point_relative_tolerance", "fixed_point_absolute_tolerance", "swarm_relative_tolerance",
        "swarm_absolute_tolerance"}},
      {"walk.yaml",
       {"contact_force_scale", "cpg_initial_phase", "min_swing_time", "max_stride_time", "output_dt", "chunk",
        "min_stride_length", "max_initial_penetration", "min_step_reach"}},
      {"healthy_joints.yaml",
       {"knee_stop_angle", "knee_stop_stiffness", "knee_stop_damping", "ankle_range_lower", "ankle_range_upper",
        "ankle_stop_stiffness", "ankle_stop_damping", "stop_damping_depth"}},
      {"gait_quality.yaml",
       {"phase_points", "contact_threshold", "target_thigh_rms", "target_knee_rms", "target_ankle_rms",
        "target_healthy_knee_min", "target_prosthetic_knee_peak_min", "target_grf_peak", "target_grf_rms",
        "target_contact_phases", "target_stance_share_tolerance", "target_speed_min", "target_speed_max"}},
      {"gait_search.yaml",
       {"strides_per_evaluation", "max_time_per_stride", "weight_force", "weight_force_peak", "weight_contact_phases",
        "weight_hyperextension", "weight_prosthetic_swing", "weight_speed", "weight_periodicity",
        "weight_stance_share", "fall_cost", "fall_cost_per_stride"}},
  };
  static const std::vector<std::string> none;
  auto it = names.find(file);
  return it == names.end() ? none : it->second;
}

ParameterSet load_params(const std::string& dir, const std::string& file) {
  ParameterSet set = ParameterSet::load(dir + "/" + file);
  const std::vector<std::string>& known = known_parameter_names(file);
  if (known.empty()) return set;
  // prosthesis.yaml may also give any parameter of the prosthesis description (a geometry change
  // without regeneration, or a fit_range for fit_knee --free): MultibodySystem::apply_parameters.
  const gait_generated::ModelDescriptor* model = file == "prosthesis.yaml" ? gait_generated::find_model("prosthesis") : nullptr;
  auto in_model = [&](const std::string& name) {
    for (int k = 0; model && k < model->n_params; ++k)
      if (name == model->param_names[k]) return true;
    return false;
  };
  for (const std::string& name : set.names()) {
    if (std::find(known.begin(), known.end(), name) != known.end() || in_model(name)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    // A misspelt name would otherwise be ignored while the value it was meant to change acts.
    throw ParameterError(set.source() + ":" + std::to_string(set.line(name)) + ": unknown parameter '" + name + "' (" +
                         file + " holds " + list + (model ? ", and the parameters of models/prosthesis.yaml" : "") + ")");
  }
  return set;
}

double check_range(const std::string& what, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream os;
    os << what << " = " << value << " is outside the allowed range [" << lo << ", " << hi << "]";
    throw ParameterError(os.str());
  }
  return value;
}

}  // namespace gait
