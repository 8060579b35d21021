// The coupled heterogeneous walking model (seed paper section 2.4 and 3.3, Eqs. 15-18):
//
//   * MultibodySystem of the generated subsystems healthy (x, y, a1, a2, a11, b1) and prosthesis
//     (x, y, a2, a22, thA, thB, b2) over z = (x, y, a1, a2, a11, b1, a22, thA, thB, b2), Eq. (15);
//   * forces: ground contact at heel1, toe1, heel2, toe2 (params/contact.yaml), the prosthesis'
//     passive elements (hydraulic cylinder, knee extension stop, ankle spring; params/prosthesis.yaml),
//     the healthy knee's extension stop and ankle range (params/healthy_joints.yaml)
//     and the CPG drive of the healthy limb (CpgJointDrive, params/cpg_human.yaml: the network of
//     the human-like gait search, apps/search_gait), unless replaced;
//   * initial states from the paper's 10-number vector eta of Eq. (18) completed by the ground
//     constraints (complete_eq18);
//   * steps and strides from the contact events (detect_steps), and a chunked walk driver
//     (simulate_walk) that stops after N strides, a fall, a stall or a solver failure.
// Walking settings (contact feedback scale, initial CPG phase, step detection): params/walk.yaml.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/control/cpg_drive.hpp"
#include "runtime/integration/simulator.hpp"

namespace gait {

// Eq. (18): (a1, a2, a1 - a11, a2 - a22, b1, and the five rates).
using Eq18Vector = std::array<double, 10>;
// The paper's optimal particle g (section 3.3).
constexpr Eq18Vector kPaperOptimalEta = {-0.2201, 0.3805, 0.0211, 0.0388, -0.0120,
                                         -0.1344, -1.9049, 0.6274, 0.6219, 0.1438};
// "a1", "a2", "knee1", "knee2", "b1", "da1", "da2", "dknee1", "dknee2", "db1".
const std::array<const char*, 10>& eq18_names();

// The coordinate order of z (Eq. 15).
const std::vector<std::string>& coupled_coordinate_order();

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
  std::string params_dir() const { return params_dir_; }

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
  std::shared_ptr<CpgJointDrive> drive_;
  std::unique_ptr<ConstrainedDynamics> dynamics_;
  ContactParameters contact_;
  WalkSettings walk_;
  SolverOptions solver_;
};

// Eq. (18) completion. Given eta, the state y (dynamics().state_size()) with
//   a1, a2, a11 = a1 - eta[2], a22 = a2 - eta[3], b1 and their rates from eta,
//   x, y, b2 and the knee's assembly unknowns (the four-bar: thA, thB) from Newton on: toe1 = (0, 0),
//   heel2 height = 0 and the closure (3 + its rows),
//   their rates from the linear velocity equations: toe1 velocity = 0, heel2 vertical velocity = 0,
//   Phi qd = 0,
// and the internal (CPG) states from `cpg_state` (32 values) or, when empty, the model's
// initial internal state. The ground constraints pin only toe1 and heel2; a state that puts heel1
// or toe2 deeper than walk_settings().max_initial_penetration into the ground (a foot tilted
// through it, with a kilonewton contact force at t = 0) is refused (ok = false, message names it).
// Newton starts from the description's assembly guess and the foot flat, so it lands on the
// description's branch (the four-bar: D below A), which is checked.
struct Completion {
  std::vector<double> y;
  bool ok = false;
  double position_residual = 0;  // max |constraint| after Newton [m]
  double velocity_residual = 0;  // max |constraint rate| [m/s]
  double lowest_height = 0;      // m, lowest of heel1, toe1, heel2, toe2 (<= 0)
  std::string lowest_point;
  int iterations = 0;
  std::string message;  // why it failed
};
Completion complete_eq18(const CoupledGaitModel& model, const Eq18Vector& eta, double tolerance = 1e-12,
                         const std::vector<double>& cpg_state = {});
// Newton start for the knee's assembly unknowns (the four-bar's thA, thB on its working branch),
// from the other coordinates of q (z order): the description's guess.
void linkage_branch_start(const MultibodySystem& sys, std::vector<double>& q);
// eta of a state (the inverse of complete_eq18's free part).
Eq18Vector eq18_of_state(const CoupledGaitModel& model, const std::vector<double>& y);

// ---- steps and strides ------------------------------------------------------------------------
// Height at which the contact events fire: 1e-9 m, not 0. A point height is the difference of
// O(1) terms, so near the ground it is a multiple of about 2^-54 m and is exactly 0.0 whenever
// the true height is below that; where a foot point lifts slowly, CVODE then sees g = 0 both at
// the root and a rounding step later and fails ("root found at and very near t", cvRcheck2),
// and the Eq. (18) state itself has toe1 and heel2 at exactly 0. The double nearest to 1e-9 is
// not on that grid, so height - level is never exactly zero; the offset is physically nil.
constexpr double kContactEventLevel = 1e-9;
// Adds rising and falling ground-crossing events of heel1, toe1, heel2, toe2 (names
// "strike:<point>" and "lift:<point>", level kContactEventLevel) and the fall event.
void add_gait_events(Simulator& sim);

struct GaitStep {
  int foot = 0;          // 0 healthy, 1 prosthetic
  double t = 0;          // s, first ground contact of the foot after a swing
  std::string point;     // the point that touched first (heel1, toe1, heel2, toe2)
  double hip_x = 0;      // m at t (NaN without a trajectory)
};
struct Stride {           // prosthetic step to prosthetic step with a healthy step between
  double t_start = 0, t_end = 0, duration = 0;
  double hip_x_start = 0, hip_x_end = 0, length = 0, speed = 0;
};
struct GaitSteps {
  std::vector<GaitStep> steps;      // both feet, in time order; the t0 state counts as a prosthetic step
  std::vector<Stride> strides;
  double mean_stride_time = 0, mean_speed = 0;  // over `strides` (0 when none)
};
// Steps from the events "strike:/lift:<point>" of a run starting at t0 with the initial contact
// status of each point given by its height at t0 (<= kContactEventLevel touching). A foot is
// airborne while both its points are above the ground; a step is its first touch after at least
// settings.min_swing_time in the air, with the touching point at least settings.min_step_reach
// ahead of the hip (a swing foot scuffing the ground under or behind the hip is not a step). The
// state at t0 is the first prosthetic step (the Poincare section G of Eq. 16). Strides with hip
// progress below settings.min_stride_length are not counted (the next one starts there). Without
// a trajectory (rows at the event times) the reach and length checks are skipped, hip_x is NaN.
GaitSteps detect_steps(const CoupledGaitModel& model, const SimulationResult& run, const std::vector<double>& y0,
                       double t0, const WalkSettings& settings);

// ---- the walk driver ----------------------------------------------------------------------------
struct WalkProgress {
  double t;
  int strides;
  double hip_x, hip_y;
};
struct WalkResult {
  SimulationResult run;   // merged chunks: trajectory, events, stats, final state
  GaitSteps gait;
  // completed, fall, stalled, time_limit, solver_failure, singular_constraint or non_finite.
  Outcome outcome = Outcome::completed;
  std::string message;
  double wall_seconds = 0;
};
// The state y of a row of a walk's trajectory (t, coordinates, rates, outputs, internal states
// last), e.g. the row recorded at a strike event.
std::vector<double> state_of_row(const CoupledGaitModel& model, const std::vector<double>& row);
// Simulates from y0 at t = 0 until `strides` strides are complete (the trajectory is cut at the
// end of the last one), a fall, no new stride within settings.max_stride_time, settings.max_time
// (when set), or a failure.
// `output_dt` 0 records no trajectory (events only; steps then have NaN hip_x).
WalkResult simulate_walk(const CoupledGaitModel& model, const std::vector<double>& y0, int strides,
                         const WalkSettings& settings, const std::function<void(const WalkProgress&)>& progress = {});

}  // namespace gait
