#include "runtime/walker/coupled_gait.hpp"

#include <algorithm>

namespace gait {

using gait_generated::find_model;

const std::vector<std::string>& coupled_coordinate_order() {
  static const std::vector<std::string> order = {"x", "y", "a1", "a2", "a11", "b1", "a22", "thA", "thB", "b2"};
  return order;
}

WalkSettings WalkSettings::from(const ParameterSet& s) {
  WalkSettings w;
  w.contact_force_scale = s.get_positive("contact_force_scale", "N");
  w.cpg_phase = kCpgPhaseRange.check(s.source() + ": parameter 'cpg_initial_phase'", s.get("cpg_initial_phase", "1"));
  w.min_swing_time = s.get_nonnegative("min_swing_time", "s");
  w.min_step_reach = s.get("min_step_reach", "m");
  w.max_stride_time = s.get_positive("max_stride_time", "s");
  w.min_stride_length = s.get_nonnegative("min_stride_length", "m");
  w.max_initial_penetration = s.get_nonnegative("max_initial_penetration", "m");
  w.output_dt = s.get_nonnegative("output_dt", "s");
  w.chunk = s.get_positive("chunk", "s");
  return w;
}

// ---- the model ----------------------------------------------------------------------------------

EventSpec CoupledGaitModel::fall_event() const {
  EventSpec fall{"fall", EventSpec::Kind::coordinate_value, system_->coord("y"), fall_hip_height_, -1, true};
  fall.failure = Outcome::fall;
  fall.failure_message = "fall (hip below " + std::to_string(fall_hip_height_) + " m)";
  return fall;
}

SolverOptions CoupledGaitModel::walking_solver_options(const std::string& params_dir) {
  return walking_solver_options(load_params(params_dir, "solver.yaml"));
}

SolverOptions CoupledGaitModel::walking_solver_options(const ParameterSet& solver_file) {
  SolverOptions o = SolverOptions::from(solver_file);
  o.use_tolerances(solver_file, "walker");
  return o;
}

CoupledGaitModel::CoupledGaitModel(const CoupledGaitOptions& o) {
  params_dir_ = o.params_dir.empty() ? default_params_dir() : o.params_dir;
  // z: the healthy subsystem's coordinates, then the prosthesis' new ones (the four-bar:
  // coupled_coordinate_order()).
  system_ = std::make_unique<MultibodySystem>(
      std::vector<const ModelDescriptor*>{find_model("healthy"), &prosthesis_model(o.prosthesis_model)});
  contact_ = ContactParameters::from(o.contact_parameters ? *o.contact_parameters : load_params(params_dir_, "contact.yaml"));
  walk_ = o.walk_settings ? *o.walk_settings : WalkSettings::from(load_params(params_dir_, "walk.yaml"));
  // solver.yaml, read once: the integrator's settings (unless given) and the fall's height.
  const ParameterSet solver_file = load_params(params_dir_, "solver.yaml");
  solver_ = o.solver_options ? *o.solver_options : walking_solver_options(solver_file);
  fall_hip_height_ = solver_file.get("fall_hip_height", "m");

  const ParameterSet prosthesis =
      o.prosthesis_parameters ? *o.prosthesis_parameters : prosthesis_constants(params_dir_, o.prosthesis_model);
  system_->apply_parameters(prosthesis);  // its description parameters (the cylinder's mounts), as the driven prosthesis does
  if (o.body) {
    if (o.body->prosthesis_model != o.prosthesis_model)
      throw ParameterError("the body of " + o.body->subject.source + " was fitted on the prosthesis '" +
                           o.body->prosthesis_model + "', not on '" + o.prosthesis_model + "'");
    o.body->apply(*system_);
    body_ = o.body;
  }
  ForceList forces = ground_contacts(*system_, foot_contact_points(*system_), contact_);
  for (auto& f : prosthesis_passive_elements(*system_, prosthesis, o.hydraulic_stiffness, o.hydraulic_damping))
    forces.push_back(f);
  const ModelDescriptor& knee = knee_model(*system_);
  const ParameterSet walked = with_knee_constants(knee, prosthesis, o.hydraulic_stiffness, o.hydraulic_damping);
  const auto constant = [&](const char* name) { return KneeConstant{name, walked.unit(name), walked.get(name, walked.unit(name))}; };
  knee_constants_ = {constant(knee.knee_stiffness), constant(knee.knee_damping)};
  if (o.healthy_joint_limits)
    for (auto& f : subsystem_passive_elements(*system_, "healthy", load_params(params_dir_, "healthy_joints.yaml")))
      forces.push_back(f);
  if (o.cpg_drive) {
    CpgDriveOptions d;
    const std::vector<FootPoints> foot = feet(*system_);  // healthy, prosthetic
    d.heels = {foot[0].heel, foot[1].heel};
    d.toes = {foot[0].toe, foot[1].toe};
    d.contact = contact_;
    d.contact_force_scale = walk_.contact_force_scale;
    drive_ = std::make_shared<CpgJointDrive>(
        *system_,
        o.cpg_parameters ? MatsuokaCpg::from_params(*o.cpg_parameters) : MatsuokaCpg::from_file(params_dir_ + "/" + o.cpg_file),
        d);
    forces.push_back(drive_);
    // The CPG starts on its own limit cycle at the walking phase (params/walk.yaml), so that
    // complete_eq18(model, eta) without an explicit CPG state starts a walk, not a transient.
    drive_->set_initial_state(drive_->limit_cycle_state(walk_.cpg_phase));
  }
  if (o.extra_forces)
    for (auto& f : o.extra_forces(*system_)) forces.push_back(f);
  dynamics_ = std::make_unique<ConstrainedDynamics>(*system_, forces, PrescribedMotion{}, solver_.stabilisation);
}

void CoupledGaitModel::set_cpg_initial_state(const std::vector<double>& s) {
  if (!drive_) throw std::logic_error("model has no CPG drive");
  drive_->set_initial_state(s);
}

double CoupledGaitModel::total_mass() const { return body_mass_of(*system_); }

int CoupledGaitModel::y_index(const std::string& coord) const {
  const int z = system_->coord(coord);
  const auto& f = dynamics_->free_coords();
  return static_cast<int>(std::find(f.begin(), f.end(), z) - f.begin());
}

std::vector<std::string> CoupledGaitModel::state_names() const {
  std::vector<std::string> names;
  for (const std::string prefix : {"", "d"})
    for (int z : dynamics_->free_coords()) names.push_back(prefix + system_->coord_names()[z]);
  const std::vector<std::string> cpg = drive_ ? cpg_state_names() : std::vector<std::string>{};
  for (int i = 0; i < dynamics_->n_internal(); ++i)
    names.push_back(i < static_cast<int>(cpg.size()) ? cpg[i] : "internal" + std::to_string(i));
  return names;
}

}  // namespace gait
