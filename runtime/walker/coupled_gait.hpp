// The coupled heterogeneous walking model (seed paper section 2.4 and 3.3, Eqs. 15-18):
//
//   * MultibodySystem of the generated subsystems healthy (x, y, a1, a2, a11, b1) and a prosthesis
//     description (the four-bar: x, y, a2, a22, thA, thB, b2) over their union z, Eq. (15);
//   * forces: ground contact at heel1, toe1, heel2, toe2 (params/contact.yaml), the passive
//     elements both descriptions declare (the four-bar: hydraulic cylinder, knee extension stop,
//     ankle spring, params/prosthesis.yaml; the healthy knee's extension stop and ankle range,
//     params/healthy_joints.yaml) and the CPG drive of the healthy limb (CpgJointDrive,
//     params/cpg_human.yaml: the network of the human-like gait search, apps/search_gait), unless
//     replaced.
// Walking settings (contact feedback scale, initial CPG phase, step detection): params/walk.yaml.
// The rest of the walker: eq18_completion.hpp (initial states from Eq. 18), gait_steps.hpp
// (steps and strides from the contact events), walk_driver.hpp (simulate_walk).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/control/cpg_drive.hpp"
#include "runtime/integration/simulator.hpp"
#include "runtime/walker/subject_body.hpp"

namespace gait {

// The coordinate order of z (Eq. 15) with the four-bar prosthesis.
const std::vector<std::string>& coupled_coordinate_order();

// The initial CPG phase, a fraction of the CPG's period ([0, 1)): walk.yaml's cpg_initial_phase,
// --cpg-phase, an eta file's cpg_phase and Python's cpg_phase.
constexpr InputRange kCpgPhaseRange{0, 1, false, true};

struct WalkSettings {
  double contact_force_scale = 100;  // N, F_ref of the CPG contact flags
  double cpg_phase = 0.463667;        // initial CPG phase (fraction of the period after hip2's upward crossing)
  double min_swing_time = 0.1;       // s, a foot must be airborne this long before its next strike counts
  double min_step_reach = 0.05;      // m, a touch-down counts as a step only this far ahead of the hip (not a scuff)
  double max_stride_time = 3.0;      // s, no new stride for this long = stalled
  double min_stride_length = 0.2;    // m, hip progress below this is not a stride (shuffling, falling back)
  double max_initial_penetration = 0.005;  // m, an Eq. (18) state with a heel/toe deeper than this is refused
  double output_dt = 0.005;          // s, trajectory sampling
  double chunk = 1.0;                // s, simulation chunk (progress, early stop)
  double max_time = 0;               // s, stop after this much simulated time (0: no limit; not in the file)
  static WalkSettings from(const ParameterSet& set);  // params/walk.yaml
};

struct CoupledGaitOptions {
  std::string params_dir;           // empty: default_params_dir()
  bool cpg_drive = true;            // false: no CPG (e.g. replaced by joint springs in `extra_forces`)
  bool healthy_joint_limits = true; // the healthy knee and ankle stops of params/healthy_joints.yaml
  // The prosthesis subsystem: the generated description models/<prosthesis_model>.yaml, its
  // constants <params_dir>/<prosthesis_model>.yaml (prosthesis: the four-bar knee;
  // prosthesis_single_axis).
  std::string prosthesis_model = "prosthesis";
  double hydraulic_stiffness = 0;   // the knee's k (four-bar: N/m), <= 0: the constants file's
  double hydraulic_damping = -1;    // the knee's c (four-bar: N s/m), < 0: the constants file's
  // The prosthesis constants instead of <params_dir>/<prosthesis_model>.yaml (a design study's
  // settings: k, c, a mount); hydraulic_stiffness and hydraulic_damping still override them.
  std::shared_ptr<const ParameterSet> prosthesis_parameters;
  // The CPG constants: <params_dir>/<cpg_file>. The default is the network of the human-like gait
  // search (params/cpg_human.yaml, apps/search_gait, docs/results/human_gait); "cpg_walk.yaml" is
  // the earlier walking network (docs/cpg.md section 10), "cpg.yaml" the one fitted to the measured
  // gait, which does not walk.
  std::string cpg_file = "cpg_human.yaml";
  // CPG constants instead of the file (tuning, sensitivity studies).
  std::shared_ptr<const ParameterSet> cpg_parameters;
  // Contact constants instead of <params_dir>/contact.yaml (the walker contact-set search).
  std::shared_ptr<const ParameterSet> contact_parameters;
  // Walking settings instead of <params_dir>/walk.yaml.
  std::shared_ptr<const WalkSettings> walk_settings;
  // Integrator settings instead of <params_dir>/solver.yaml (e.g. the fixed-point tolerances).
  std::shared_ptr<const SolverOptions> solver_options;
  // The body of a person (runtime/walker/subject_body.hpp, --subject), fitted on the prosthesis
  // description `prosthesis_model`; null: the descriptions' default body (MODEL.md "Body parameters").
  std::shared_ptr<const SubjectBody> body;
  // Additional force elements built on the system (e.g. JointSprings holding a standing posture).
  std::function<ForceList(const MultibodySystem&)> extra_forces;
};

// The assembled coupled model. Owns the system, the forces and the dynamics (stable addresses:
// the dynamics refers to the system). Movable, not copyable. The CPG's initial state (used by
// dynamics().initial_internal_state and complete_eq18 without an explicit CPG state) is the state
// on the CPG's own limit cycle at walk_settings().cpg_phase (CpgJointDrive::limit_cycle_state).
class CoupledGaitModel {
 public:
  explicit CoupledGaitModel(const CoupledGaitOptions& options = {});

  const MultibodySystem& system() const { return *system_; }
  const ConstrainedDynamics& dynamics() const { return *dynamics_; }
  // Null when the model was built without the CPG drive.
  const CpgJointDrive* drive() const { return drive_.get(); }
  // Set the CPG initial state used by dynamics().initial_internal_state (32 values).
  void set_cpg_initial_state(const std::vector<double>& s);
  const ContactParameters& contact() const { return contact_; }
  const WalkSettings& walk_settings() const { return walk_; }
  SolverOptions solver_options() const { return solver_; }
  // <params_dir>/solver.yaml's settings with the walker's own tolerances (walker_*): what a model
  // built without explicit solver options integrates with.
  static SolverOptions walking_solver_options(const std::string& params_dir);
  static SolverOptions walking_solver_options(const ParameterSet& solver_file);  // the same from the file's contents
  std::string params_dir() const { return params_dir_; }
  // The person's body the model was built with; null for the default body.
  const SubjectBody* body() const { return body_.get(); }
  // The knee's stiffness and damping the model walks with (the options' or the constants file's),
  // by their names in that file and with its units.
  struct KneeConstant {
    std::string name, unit;
    double value = 0;
  };
  std::pair<KneeConstant, KneeConstant> knee_constants() const { return knee_constants_; }
  // The walker's fall, a stop condition for its simulations: the hip height y falling through
  // fall_hip_height (params/solver.yaml) ends a run with Outcome::fall.
  EventSpec fall_event() const;

  // Sum of the body masses of both subsystems (model parameters) and gravity.
  double total_mass() const;
  double gravity() const { return system_->parameter("g"); }
  // Index in y of free coordinate z-index `z` (positions; add n_free for rates).
  int y_index(const std::string& coord) const;
  // Names of the entries of the state y: free coordinates, "d" + their names, internal states.
  std::vector<std::string> state_names() const;

 private:
  std::string params_dir_;
  std::unique_ptr<MultibodySystem> system_;
  std::shared_ptr<const SubjectBody> body_;
  std::shared_ptr<CpgJointDrive> drive_;
  std::unique_ptr<ConstrainedDynamics> dynamics_;
  ContactParameters contact_;
  WalkSettings walk_;
  SolverOptions solver_;
  double fall_hip_height_ = 0;  // m
  std::pair<KneeConstant, KneeConstant> knee_constants_;
};

}  // namespace gait
