// The files of a parameter folder and the names each may hold (runtime/parameters.hpp,
// load_params). Apart from parameters.cpp, the YAML reader, because prosthesis.yaml may also give
// the prosthesis description's parameters, whose names come from the generated model registry.
#include <algorithm>
#include <map>

#include "model_descriptor.hpp"
#include "runtime/parameters.hpp"

namespace gait {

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

}  // namespace gait
