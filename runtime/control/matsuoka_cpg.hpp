// Central pattern generator of the healthy-limb drive (seed paper Eqs. 12-14, MODEL.md
// "Healthy-limb drive: CPG"). Design note: docs/cpg.md; constants: params/cpg.yaml.
//
// Two Matsuoka networks over the four joints j = hip1 (healthy thigh a1), hip2 (stump a2),
// knee (healthy), ankle (healthy):
//   * the trajectory network (Eq. 14) gives the reference angles theta_ref_j,
//   * the stiffness network (Eq. 13) gives the adaptive stiffness k_j >= 0,
// and Eq. (12) turns them into joint torques tau_j = -k_j (theta_j - theta_ref_j) - c_j dtheta_j/dt.
//
// The damping c_j = damping_j + damping_per_stiffness_j k_j: Eq. (12)'s constant c_j, plus an
// optional part that rises with the joint's stiffness, as a muscle's viscosity rises with its
// activation (docs/cpg.md section 12). With the stiffness network's k_j high in stance and low in
// swing, a constant c_j that damps the stiff stance joint also holds the compliant swing joint
// (c_j / k_j of seconds); the stiffness-proportional part damps each phase at its own stiffness.
// damping_per_stiffness_j is optional in the parameter file: absent means 0, Eq. (12) as printed.
//
// Eqs. (13)/(14) as printed have one neuron per joint, inhibited only by its own adaptation
// v_i; such a neuron relaxes to a fixed point and does not oscillate. Every joint here is the
// classic Matsuoka half-centre pair (neuron e drives theta_ref_j up, i.e. towards flexion at
// hip and knee and dorsiflexion at the ankle; neuron f drives it down), each neuron
//
//   tau_j  u'  = -u - beta v - a y_other + c_j u^e + sigma I_j + F
//   tau'_j v'  = -v + y,      y = max(0, u),      sigma = +1 (e), -1 (f)
//   I_j = sum_i (w_ji x_i + wv_ji xv_i) + D_j x_j,   x = y_e - y_f,   xv = v_e - v_f
//
// with the paper's symbols: tau_j = tau_i, beta = beta, c_j u^e = c_i u^e (tonic input),
// w_ji = w_ij (inter-joint coupling), D_j = sum_i w_ji d_ji (driving-point feedback; only this
// sum enters), F = F_eed; a (mutual inhibition inside the pair), wv (coupling through the
// adaptation, which supplies the quadrature component needed for arbitrary phase lags) and
// tau' = adaptation_ratio tau are additions. theta_ref_j = clamp(offset_j + amplitude_j x_j,
// -pi/2, pi/2). The stiffness pairs are the same with superscript s (no wv among them), each also
// driven by its joint's trajectory pair (m_j x_j + mv_j xv_j), which locks the two networks;
// k_j = k_min_j + k_gain_j max(0, u^s_e).
#pragma once
#include <array>
#include <string>

#include "runtime/support/parameters.hpp"

namespace gait {

// Joint order used by every array of this class.
enum CpgJoint : int { kCpgHip1 = 0, kCpgHip2 = 1, kCpgKnee = 2, kCpgAnkle = 3 };
constexpr int kCpgJoints = 4;
// "hip1", "hip2", "knee", "ankle": the suffixes of the names in params/cpg.yaml.
const char* cpg_joint_name(int joint);

// Sensory input F_eed, filled by the mechanics each right-hand-side evaluation. Angles follow
// MODEL.md (flexion / dorsiflexion positive): theta[hip1] = a1, theta[hip2] = a2,
// theta[knee] = a1 - a11, theta[ankle] = b1 - a11. contact[0] is the healthy foot, contact[1]
// the prosthetic foot, each in [0, 1] (0 = airborne, 1 = fully loaded). All zero = no feedback.
struct CpgFeedback {
  double theta[kCpgJoints] = {0, 0, 0, 0};
  double theta_rate[kCpgJoints] = {0, 0, 0, 0};  // not used by the current feedback law
  double contact[2] = {0, 0};
};

// What params/cpg.yaml claims the network produces with zero feedback (checked by
// tests/test_matsuoka_cpg.cpp). Phases are lags behind hip1 in (-pi, pi], measured between
// upward crossings of each signal's cycle mean (stiffness: k_j rising above k_min_j).
struct CpgClaims {
  double period = 0;                                   // s
  std::array<double, kCpgJoints> phase{};              // rad, phase[hip1] = 0
  std::array<double, kCpgJoints> amplitude{};          // rad, half peak-to-peak of theta_ref
  std::array<double, kCpgJoints> midrange{};           // rad, (max + min) / 2 of theta_ref
  std::array<double, kCpgJoints> stiffness_phase{};    // rad, onset of k_j > k_min_j
  std::array<double, kCpgJoints> stiffness_peak{};     // N m/rad, max of k_j
};

class MatsuokaCpg {
 public:
  static constexpr int kStateSize = 32;  // 2 networks x 4 joints x (u_e, u_f, v_e, v_f)

  // Throws ParameterError (naming the parameter) for a missing, mis-united or invalid value.
  static MatsuokaCpg from_file(const std::string& path);
  static MatsuokaCpg from_params(const ParameterSet& params);

  int state_size() const { return kStateSize; }
  // A fixed, asymmetric start (hip1 flexor ahead, hip2 extensor ahead); not on the limit cycle.
  void initial_state(double* s) const;
  // ds = ds/dt. Allocation-free; t is unused (the network is autonomous).
  void derivatives(double t, const double* s, const CpgFeedback& fb, double* ds) const;
  // theta_ref in rad (saturated to [-pi/2, pi/2]); stiffness in N m/rad (>= 0).
  void outputs(const double* s, double theta_ref[kCpgJoints], double stiffness[kCpgJoints]) const;
  // The derivatives of derivatives() (the network is piecewise linear: y = max(0, u) has slope 1
  // for u > 0, 0 otherwise), row-major: d_ds[r * 32 + l] = d ds_r / d s_l, d_dtheta[r * 4 + j] =
  // d ds_r / d fb.theta[j], d_dcontact[r * 2 + f] = d ds_r / d fb.contact[f]. Overwrites all three.
  void derivatives_jacobian(const double* s, double* d_ds, double* d_dtheta, double* d_dcontact) const;
  // d theta_ref_j / d s_l and d stiffness_j / d s_l, [j * 32 + l] (0 where theta_ref saturates).
  void outputs_jacobian(const double* s, double* dref_ds, double* dstiffness_ds) const;
  // Eq. (12): tau_j = -k_j (theta_j - theta_ref_j) - c_j theta_rate_j, N m, with c_j = damping(j, k_j).
  void torques(const double* s, const double theta[kCpgJoints], const double theta_rate[kCpgJoints],
               double tau[kCpgJoints]) const;

  // Describing-function estimate (Matsuoka 2011) of the period of the hip1 pair with hip2 locked
  // in antiphase: omega = sqrt(((tau + tau') beta - tau a_eff) / (tau a_eff)) / tau', with
  // a_eff = a + 2 (D_hip1 - w_hip1_hip2). Infinite when the formula predicts no oscillation.
  double natural_period() const;
  const CpgClaims& claims() const { return claims_; }
  // c_j at stiffness k_j: damping_j + damping_per_stiffness_j k_j, N m s/rad.
  double damping(int joint, double stiffness) const { return damping_[joint] + damping_per_stiffness_[joint] * stiffness; }
  // d c_j / d k_j, s.
  double damping_per_stiffness(int joint) const { return damping_per_stiffness_[joint]; }

  // State indices: net 0 = trajectory, 1 = stiffness; var 0 u_e, 1 u_f, 2 v_e, 3 v_f.
  static constexpr int index(int net, int joint, int var) { return net * 16 + joint * 4 + var; }

 private:
  struct Network {
    double beta = 0, inhibition = 0, tonic = 0;
    std::array<double, kCpgJoints> tau{}, tau_adapt{}, c{}, drive_point{};
    std::array<std::array<double, kCpgJoints>, kCpgJoints> w{};   // w[i][j]: x_j into pair i
    std::array<std::array<double, kCpgJoints>, kCpgJoints> wv{};  // wv[i][j]: xv_j into pair i
  };
  Network traj_, stiff_;
  std::array<double, kCpgJoints> offset_{}, amplitude_{};
  std::array<double, kCpgJoints> k_min_{}, k_gain_{}, drive_from_traj_{}, drive_from_traj_v_{}, damping_{};
  std::array<double, kCpgJoints> damping_per_stiffness_{};
  double fb_hip_angle_ = 0, fb_contact_hip_ = 0, fb_contact_stiffness_ = 0;
  CpgClaims claims_;
};

}  // namespace gait
