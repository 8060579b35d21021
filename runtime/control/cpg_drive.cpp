#include "runtime/control/cpg_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace gait {

namespace {

constexpr int kS = MatsuokaCpg::kStateSize;

// One classic RK4 step of the CPG alone with the given (constant) feedback.
void rk4_step(const MatsuokaCpg& cpg, const CpgFeedback& fb, double h, double* s) {
  double k1[kS], k2[kS], k3[kS], k4[kS], tmp[kS];
  cpg.derivatives(0, s, fb, k1);
  for (int i = 0; i < kS; ++i) tmp[i] = s[i] + 0.5 * h * k1[i];
  cpg.derivatives(0, tmp, fb, k2);
  for (int i = 0; i < kS; ++i) tmp[i] = s[i] + 0.5 * h * k2[i];
  cpg.derivatives(0, tmp, fb, k3);
  for (int i = 0; i < kS; ++i) tmp[i] = s[i] + h * k3[i];
  cpg.derivatives(0, tmp, fb, k4);
  for (int i = 0; i < kS; ++i) s[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

double ref_hip2(const MatsuokaCpg& cpg, const double* s) {
  double ref[kCpgJoints], k[kCpgJoints];
  cpg.outputs(s, ref, k);
  return ref[kCpgHip2];
}

}  // namespace

std::vector<std::string> cpg_state_names() {
  static const char* const nets[2] = {"traj", "stiff"};
  static const char* const vars[4] = {"ue", "uf", "ve", "vf"};
  std::vector<std::string> names(kS);
  for (int net = 0; net < 2; ++net)
    for (int j = 0; j < kCpgJoints; ++j)
      for (int v = 0; v < 4; ++v)
        names[MatsuokaCpg::index(net, j, v)] =
            std::string("cpg_") + nets[net] + "_" + cpg_joint_name(j) + "_" + vars[v];
  return names;
}

CpgJointDrive::CpgJointDrive(const MultibodySystem& system, MatsuokaCpg cpg, CpgDriveOptions options)
    : cpg_(std::move(cpg)), opt_(std::move(options)), n_(system.n_coords()) {
  for (int j = 0; j < kCpgJoints; ++j) joint_[j] = system.joint(opt_.joints[j]);
  for (int f = 0; f < 2; ++f) {
    heel_[f] = system.point(opt_.heels[f]);
    toe_[f] = system.point(opt_.toes[f]);
  }
  if (!(opt_.contact_force_scale > 0) || !std::isfinite(opt_.contact_force_scale))
    throw ParameterError("CPG drive: contact_force_scale must be positive and finite");
  initial_.resize(kS);
  cpg_.initial_state(initial_.data());
}

std::vector<std::string> CpgJointDrive::output_names() const {
  std::vector<std::string> names;
  for (const char* what : {"theta_ref_", "k_", "tau_"})
    for (int j = 0; j < kCpgJoints; ++j) names.push_back(what + std::string(cpg_joint_name(j)));
  names.push_back("contact_healthy");
  names.push_back("contact_prosthetic");
  return names;
}

void CpgJointDrive::initial_state(double* s) const { std::copy(initial_.begin(), initial_.end(), s); }

void CpgJointDrive::set_initial_state(const std::vector<double>& s) {
  if (static_cast<int>(s.size()) != kS) throw std::invalid_argument("CPG initial state must have 32 values");
  for (double v : s)
    if (!std::isfinite(v)) throw std::invalid_argument("CPG initial state is not finite");
  initial_ = s;
}

CpgFeedback CpgJointDrive::feedback(const ForceContext& c) const {
  const Kinematics& k = *c.k;
  CpgFeedback fb;
  for (int j = 0; j < kCpgJoints; ++j) {
    fb.theta[j] = k.theta[joint_[j]];
    fb.theta_rate[j] = k.theta_rate[joint_[j]];
  }
  for (int f = 0; f < 2; ++f) {
    double load = 0;
    for (int p : {heel_[f], toe_[f]})
      load += std::max(0.0, GroundContact::normal_force(opt_.contact, k.r[2 * p + 1], k.v[2 * p + 1]));
    fb.contact[f] = std::tanh(load / opt_.contact_force_scale);
  }
  return fb;
}

void CpgJointDrive::torques(const ForceContext& c, double tau[kCpgJoints]) const {
  const Kinematics& k = *c.k;
  double theta[kCpgJoints], rate[kCpgJoints];
  for (int j = 0; j < kCpgJoints; ++j) theta[j] = k.theta[joint_[j]], rate[j] = k.theta_rate[joint_[j]];
  cpg_.torques(c.state, theta, rate, tau);
}

void CpgJointDrive::apply(const ForceContext& c, double* Q, double* outputs) const {
  const Kinematics& k = *c.k;
  double tau[kCpgJoints];
  torques(c, tau);
  for (int j = 0; j < kCpgJoints; ++j) {
    const double* G = &k.G[joint_[j] * n_];
    for (int i = 0; i < n_; ++i) Q[i] += tau[j] * G[i];
  }
  if (outputs) {
    double ref[kCpgJoints], stiff[kCpgJoints];
    cpg_.outputs(c.state, ref, stiff);
    for (int j = 0; j < kCpgJoints; ++j) {
      outputs[j] = ref[j];
      outputs[kCpgJoints + j] = stiff[j];
      outputs[2 * kCpgJoints + j] = tau[j];
    }
    const CpgFeedback fb = feedback(c);
    outputs[3 * kCpgJoints] = fb.contact[0];
    outputs[3 * kCpgJoints + 1] = fb.contact[1];
  }
}

// Q = sum_j tau_j G_j with tau_j = -k_j (theta_j - ref_j) - c_j theta'_j, theta'_j = G_j qd,
// c_j = damping_j + damping_per_stiffness_j k_j:
//   dtau_j/dq = -k_j G_j - c_j (dG_j/dq)' qd,  dtau_j/dqd = -c_j G_j,
//   dtau_j/ds = -(dk_j/ds) (theta_j - ref_j + damping_per_stiffness_j theta'_j) + k_j dref_j/ds,
//   dQ/dq = sum_j G_j dtau_j/dq + tau_j dG_j/dq,  dQ/dqd, dQ/ds = sum_j G_j dtau_j/d(.).
// The rates: ds'/ds from the network, ds'/dq through theta_hip (G) and the contact flags
// tanh(load / F_ref), load = sum max(0, F_N) at heel and toe, F_N through the point's height
// (dy/dq = J_y) and fall rate (dyd/dq = (dJ_y/dq)' qd, dyd/dqd = J_y).
bool CpgJointDrive::add_state_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd, double* dQ_ds,
                                       double* drate_dq, double* drate_dqd, double* drate_ds) const {
  constexpr int N = MatsuokaCpg::kStateSize;
  const Kinematics& k = *c.k;
  const KinematicsDerivatives& dk = *c.dk;
  const int n = n_;
  double ref[kCpgJoints], stiff[kCpgJoints], dref[kCpgJoints * N], dstiff[kCpgJoints * N];
  cpg_.outputs(c.state, ref, stiff);
  cpg_.outputs_jacobian(c.state, dref, dstiff);
  std::vector<double> dtheta_rate(n);
  for (int j = 0; j < kCpgJoints; ++j) {
    const int jj = joint_[j];
    const double* G = &k.G[jj * n];
    const double* HG = &dk.HG[static_cast<std::size_t>(jj) * n * n];
    const double theta = k.theta[jj], rate = k.theta_rate[jj], damping = cpg_.damping(j, stiff[j]);
    const double tau = -stiff[j] * (theta - ref[j]) - damping * rate;
    const double dtau_dstiffness = -(theta - ref[j]) - cpg_.damping_per_stiffness(j) * rate;
    for (int m = 0; m < n; ++m) {
      double d = 0;
      for (int i = 0; i < n; ++i) d += HG[i * n + m] * c.qd[i];
      dtheta_rate[m] = d;
    }
    for (int m = 0; m < n; ++m) {
      const double dtau_dq = -stiff[j] * G[m] - damping * dtheta_rate[m], dtau_dqd = -damping * G[m];
      for (int i = 0; i < n; ++i) {
        dQ_dq[i * n + m] += G[i] * dtau_dq + tau * HG[i * n + m];
        dQ_dqd[i * n + m] += G[i] * dtau_dqd;
      }
    }
    for (int l = 0; l < N; ++l) {
      const double dtau_ds = dstiff[j * N + l] * dtau_dstiffness + stiff[j] * dref[j * N + l];
      if (dtau_ds != 0)
        for (int i = 0; i < n; ++i) dQ_ds[i * N + l] += G[i] * dtau_ds;
    }
  }

  double d_dtheta[N * kCpgJoints], d_dcontact[N * 2];
  std::vector<double> d_ds(N * N);
  cpg_.derivatives_jacobian(c.state, d_ds.data(), d_dtheta, d_dcontact);
  for (int i = 0; i < N * N; ++i) drate_ds[i] += d_ds[i];
  // d fb.contact[f] / dq and / dqd, with d tanh(load / F_ref) / d load = (1 - flag^2) / F_ref.
  const CpgFeedback fb = feedback(c);
  std::vector<double> dcontact_dq(2 * n, 0.0), dcontact_dqd(2 * n, 0.0);
  for (int f = 0; f < 2; ++f) {
    const double dflag = (1 - fb.contact[f] * fb.contact[f]) / opt_.contact_force_scale;
    for (int p : {heel_[f], toe_[f]}) {
      const double y = k.r[2 * p + 1], yd = k.v[2 * p + 1];
      double normal, friction, dN_dy, dN_dyd;
      GroundContact::contact_force(opt_.contact, y, k.v[2 * p], yd, normal, friction);
      if (!(normal > 0)) continue;  // max(0, F_N): no slope where it is 0
      GroundContact::normal_force_derivatives(opt_.contact, y, yd, normal, dN_dy, dN_dyd);
      const double* Jy = &k.J[(2 * p + 1) * n];
      const double* Hy = &dk.Hr[static_cast<std::size_t>(2 * p + 1) * n * n];
      for (int m = 0; m < n; ++m) {
        double dyd = 0;
        for (int i = 0; i < n; ++i) dyd += Hy[i * n + m] * c.qd[i];
        dcontact_dq[f * n + m] += dflag * (dN_dy * Jy[m] + dN_dyd * dyd);
        dcontact_dqd[f * n + m] += dflag * dN_dyd * Jy[m];
      }
    }
  }
  for (int r = 0; r < N; ++r)
    for (int m = 0; m < n; ++m) {
      double dq = 0, dqd = 0;
      for (int j = 0; j < kCpgJoints; ++j) dq += d_dtheta[r * kCpgJoints + j] * k.G[joint_[j] * n + m];
      for (int f = 0; f < 2; ++f) dq += d_dcontact[r * 2 + f] * dcontact_dq[f * n + m], dqd += d_dcontact[r * 2 + f] * dcontact_dqd[f * n + m];
      drate_dq[r * n + m] += dq;
      drate_dqd[r * n + m] += dqd;
    }
  return true;
}

void CpgJointDrive::state_derivatives(const ForceContext& c, double* ds) const {
  const CpgFeedback fb = feedback(c);
  cpg_.derivatives(c.t, c.state, fb, ds);
}

std::vector<double> CpgJointDrive::limit_cycle_state(double phase, double* period, double settle) const {
  if (!(phase >= 0 && phase < 1)) throw std::invalid_argument("CPG phase must lie in [0, 1)");
  const CpgFeedback none;
  const double h = 1e-3;
  std::vector<double> s(kS);
  cpg_.initial_state(s.data());
  const long n_settle = std::lround(settle / h);
  for (long i = 0; i < n_settle; ++i) rk4_step(cpg_, none, h, s.data());
  // Record 8 s of the settled cycle: its midrange level, then its upward crossings.
  const long n_rec = 8000;
  std::vector<std::vector<double>> states(n_rec + 1, s);
  std::vector<double> ref(n_rec + 1);
  ref[0] = ref_hip2(cpg_, s.data());
  for (long i = 1; i <= n_rec; ++i) {
    rk4_step(cpg_, none, h, s.data());
    states[i] = s;
    ref[i] = ref_hip2(cpg_, s.data());
  }
  const double level = 0.5 * (*std::max_element(ref.begin(), ref.end()) + *std::min_element(ref.begin(), ref.end()));
  std::vector<double> crossings;
  std::vector<long> before;
  for (long i = 0; i < n_rec; ++i)
    if (ref[i] < level && ref[i + 1] >= level) {
      crossings.push_back(h * (i + (level - ref[i]) / (ref[i + 1] - ref[i])));
      before.push_back(i);
    }
  if (crossings.size() < 3)
    throw std::runtime_error("CPG alone does not oscillate (fewer than 3 cycles of theta_ref_hip2 in 8 s)");
  const double T = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  if (period) *period = T;
  // From the sample before the first crossing, integrate to crossing + phase T (steps <= h).
  std::vector<double> out = states[before[0]];
  const double span = crossings[0] - h * before[0] + phase * T;
  const long steps = std::max(1L, static_cast<long>(std::ceil(span / h)));
  for (long i = 0; i < steps; ++i) rk4_step(cpg_, none, span / steps, out.data());
  return out;
}

}  // namespace gait
