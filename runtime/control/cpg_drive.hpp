// The healthy-limb drive of the coupled model (seed paper Eqs. 12-14, MODEL.md "Healthy-limb
// drive: CPG"): a ForceElement that owns a MatsuokaCpg, integrates its 32 oscillator states as
// internal states of the force element (so CVODE integrates them with the mechanics, in
// y = [q_free, qd_free, cpg states]) and applies the CPG torques through the joint gradients:
//
//   tau_j = -k_j (theta_j - theta_ref_j) - c_j dtheta_j/dt          (Eq. 12)
//   Q    += tau_j * d theta_j / d q                                  (virtual work)
//
// Joint mapping (MODEL.md conventions, flexion / dorsiflexion positive), all read from the
// generated joints of the healthy subsystem:
//   CPG hip1  = joint "hip1"   = a1         (healthy thigh)
//   CPG hip2  = joint "hip2"   = a2         (stump; the prosthesis socket is rigid with it)
//   CPG knee  = joint "knee1"  = a1 - a11   (healthy knee)
//   CPG ankle = joint "ankle1" = b1 - a11   (healthy ankle)
//
// The trunk is vertical by assumption (MODEL.md "Frame"): it is a point mass at the hip with no
// rotational coordinate, so the hip angle is the absolute thigh angle and the hip torques act on
// a1 and a2 alone. Their reaction torque on the trunk does not appear in any equation: it is
// absorbed by whatever keeps the trunk upright (in effect, the hip torques are external torques
// on the thighs). This is the paper's modelling assumption, not a numerical shortcut; it gives
// the hips more authority than a free trunk would.
//
// Sensory feedback F_eed (CpgFeedback): the four joint angles and rates above, and a contact
// flag per foot, smooth in [0, 1):
//   contact_f = tanh((F_N,heel_f + F_N,toe_f) / F_ref),
// with F_N the contact law of GroundContact (same parameters as the ground contacts of the model)
// at the foot's heel and toe, and F_ref = contact_force_scale. What the CPG does with the
// feedback is the CPG's business (params/cpg.yaml, docs/cpg.md).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/control/matsuoka_cpg.hpp"

namespace gait {

struct CpgDriveOptions {
  // Generated joint names in CPG order (hip1, hip2, knee, ankle).
  std::array<std::string, kCpgJoints> joints = {"hip1", "hip2", "knee1", "ankle1"};
  // Heel and toe points of the healthy foot (contact[0]) and the prosthetic foot (contact[1]).
  // (The walker gives its descriptions' feet, runtime/mechanics/force_elements.hpp feet().)
  std::array<std::string, 2> heels, toes;
  ContactParameters contact;          // the ground contact law (params/contact.yaml)
  double contact_force_scale = 100;   // N, F_ref of the contact flag
};

class CpgJointDrive : public ForceElement {
 public:
  CpgJointDrive(const MultibodySystem& system, MatsuokaCpg cpg, CpgDriveOptions options);

  void apply(const ForceContext& c, double* Q, double* outputs) const override;
  // theta_ref_<j>, k_<j>, tau_<j> for j = hip1, hip2, knee, ankle; contact_healthy, contact_prosthetic.
  std::vector<std::string> output_names() const override;
  // The heels and toes: the contact flags' derivatives (add_state_jacobian) go through them.
  std::vector<int> jacobian_points() const override { return {heel_[0], toe_[0], heel_[1], toe_[1]}; }
  int state_size() const override { return MatsuokaCpg::kStateSize; }
  void initial_state(double* s) const override;
  void state_derivatives(const ForceContext& c, double* ds) const override;
  // Analytic: the torques through the joint angles and rates (theta, G, d G/dq) and the CPG's
  // outputs; the rates through the network and its feedback (hip angles, contact loads).
  bool add_state_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd, double* dQ_ds, double* drate_dq,
                          double* drate_dqd, double* drate_ds) const override;

  // The feedback the CPG sees at a state (angles, rates, contact flags).
  CpgFeedback feedback(const ForceContext& c) const;
  // Eq. (12) torques at a state (CPG states in c.state).
  void torques(const ForceContext& c, double tau[kCpgJoints]) const;

  const MatsuokaCpg& cpg() const { return cpg_; }
  const CpgDriveOptions& options() const { return opt_; }

  // Replaces the state initial_state() returns (default: MatsuokaCpg::initial_state). Size 32.
  void set_initial_state(const std::vector<double>& s);
  // A state on the CPG's own limit cycle (no mechanics, zero feedback), at `phase` in [0, 1) of
  // the period after the upward crossing of theta_ref_hip2 through its cycle mean. Integrated by
  // RK4 (step 1 ms) for `settle` seconds from MatsuokaCpg::initial_state first; deterministic.
  // Also returns the measured period when `period` is not null.
  std::vector<double> limit_cycle_state(double phase, double* period = nullptr, double settle = 30.0) const;

 private:
  MatsuokaCpg cpg_;
  CpgDriveOptions opt_;
  int n_;
  std::array<int, kCpgJoints> joint_{};
  std::array<int, 2> heel_{}, toe_{};
  std::vector<double> initial_;
};

// Names of the 32 CPG states in MatsuokaCpg::index order: cpg_<net>_<joint>_<var>, net "traj"
// (Eq. 14) or "stiff" (Eq. 13), var u_e, u_f, v_e, v_f.
std::vector<std::string> cpg_state_names();

}  // namespace gait
