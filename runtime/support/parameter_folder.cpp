// The files of a parameter folder and the names each may hold (runtime/support/parameters.hpp,
// load_params). Apart from parameters.cpp, the YAML reader, because a model's constants file
// (prosthesis.yaml, healthy_joints.yaml) holds the names its description's passive elements give,
// and may give the description's parameters: both come from the generated model registry.
#include <algorithm>
#include <map>

#include "model_descriptor.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

namespace {
// The constants file of a model with passive elements: <model>.yaml for a knee (a description
// with a knee_fit section: a prosthesis), <model>_joints.yaml for a limb whose passive elements
// are only its joints' limits (healthy_joints.yaml).
std::string constants_file(const gait_generated::ModelDescriptor& model) {
  const bool knee = model.knee_stiffness[0] != '\0';
  return std::string(model.name) + (knee ? ".yaml" : "_joints.yaml");
}

// The generated model whose passive elements' constants `file` holds, or null.
const gait_generated::ModelDescriptor* constants_model(const std::string& file) {
  for (int m = 0; m < gait_generated::n_models; ++m) {
    const gait_generated::ModelDescriptor* model = gait_generated::all_models[m];
    if (model->n_passive_elements > 0 && constants_file(*model) == file) return model;
  }
  return nullptr;
}
}  // namespace

const std::vector<std::string>& known_parameter_names(const std::string& file) {
  // What the solver, the force elements and the analyses read from each file of a parameter
  // folder (the bundled params/ holds every one: test ParameterFiles.TheBundledFilesHoldEveryKnownName).
  static const std::map<std::string, std::vector<std::string>> names = [] {
    std::map<std::string, std::vector<std::string>> table{
      {"contact.yaml",
       {"contact_stiffness", "contact_damping", "friction_coefficient", "smoothing_normal", "smoothing_friction",
        "allow_adhesion"}},
      {"solver.yaml",
       {"relative_tolerance", "absolute_tolerance", "max_step", "max_steps", "baumgarte_alpha", "baumgarte_beta",
        "project_constraints", "projection_tolerance", "fall_hip_height", "analytic_jacobian", "eigen_linear_solver",
        "own_vector_arithmetic", "jacobian_max_age", "newton_convergence_coefficient", "max_newton_iterations",
        "internal_states_in_newton_matrix", "max_order", "stability_limit_detection", "linear_setup_max_age",
        "linear_setup_gamma_change", "walker_absolute_tolerance", "walker_rate_absolute_tolerance",
        "walker_internal_absolute_tolerance",
        "walker_sensitivity_tolerance_factor",
        "fixed_point_relative_tolerance", "fixed_point_absolute_tolerance", "swarm_relative_tolerance",
        "swarm_absolute_tolerance"}},
      {"walk.yaml",
       {"contact_force_scale", "cpg_initial_phase", "min_swing_time", "max_stride_time", "output_dt", "chunk",
        "min_stride_length", "max_initial_penetration", "min_step_reach"}},
      {"gait_quality.yaml",
       {"phase_points", "contact_threshold", "target_thigh_rms", "target_knee_rms", "target_ankle_rms",
        "target_healthy_knee_min", "target_prosthetic_knee_peak_min", "target_grf_peak", "target_grf_rms",
        "target_contact_phases", "target_stance_share_tolerance", "target_speed_min", "target_speed_max"}},
      {"anthropometry.yaml",
       {"reference_height", "reference_body_mass", "trunk_mass_fraction", "thigh_length_fraction",
        "shank_length_fraction", "foot_length_fraction", "thigh_mass_fraction", "shank_mass_fraction",
        "foot_mass_fraction", "thigh_com_fraction", "shank_com_fraction", "thigh_gyration_fraction",
        "shank_gyration_fraction", "foot_gyration_fraction", "stump_mass", "stump_com", "stump_inertia", "height_min",
        "height_max", "body_mass_min", "body_mass_max"}},
      {"stride_import.yaml",
       {"ankle_height_per_height", "heel_share", "hip_harmonics", "contralateral_search_min", "contralateral_search_max",
        "stance_penetration"}},
      {"gait_quality_amputee.yaml",
       {"target_sound_thigh_rms", "target_sound_knee_rms", "target_sound_ankle_rms", "target_prosthetic_thigh_rms",
        "target_prosthetic_knee_rms", "target_prosthetic_knee_stance_max", "prosthetic_stance_window",
        "target_speed_tolerance", "target_grf_peak", "target_contact_phases"}},
      {"gait_search_amputee.yaml", {"weight_prosthetic_thigh", "weight_prosthetic_knee", "weight_prosthetic_knee_stance"}},
      {"gait_search.yaml",
       {"strides_per_evaluation", "max_time_per_stride", "weight_force", "weight_force_peak", "weight_contact_phases",
        "weight_hyperextension", "weight_prosthetic_swing", "weight_speed", "weight_periodicity",
        "weight_stance_share", "fall_cost", "fall_cost_per_stride"}},
  };
    // A model's constants file: the names its description's passive elements give.
    for (int m = 0; m < gait_generated::n_models; ++m) {
      const gait_generated::ModelDescriptor& model = *gait_generated::all_models[m];
      if (model.n_passive_elements == 0) continue;
      std::vector<std::string>& list = table[constants_file(model)];
      for (int i = 0; i < model.passive_element_offsets[model.n_passive_elements]; ++i)
        if (std::string(model.passive_element_fields[i]) != "load_point" &&  // a point, not a constant
            std::find(list.begin(), list.end(), model.passive_element_parameters[i]) == list.end())
          list.push_back(model.passive_element_parameters[i]);
    }
    return table;
  }();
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
  const gait_generated::ModelDescriptor* model = file == "healthy_joints.yaml" ? nullptr : constants_model(file);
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
                         file + " holds " + list + (model ? ", and the parameters of " + std::string(model->source) : "") + ")");
  }
  return set;
}

}  // namespace gait
