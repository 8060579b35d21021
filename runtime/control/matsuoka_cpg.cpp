#include "runtime/control/matsuoka_cpg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gait {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kJointNames[kCpgJoints] = {"hip1", "hip2", "knee", "ankle"};

std::string jn(const std::string& prefix, int j) { return prefix + "_" + kJointNames[j]; }

// The isolated half-centre pair oscillates only for 1 + tau/tau' < a < 1 + beta (Matsuoka 1985,
// 1987): below, the symmetric rest point is stable; above, one neuron wins and stays on.
void check_pair(const ParameterSet& p, const std::string& suffix, double beta, double a, double ratio) {
  if (!(a > 1.0 + 1.0 / ratio) || !(a < 1.0 + beta)) {
    std::ostringstream os;
    os << p.source() << ": parameter 'mutual_inhibition" << suffix << "' = " << a
       << " must lie in (1 + 1/adaptation_ratio" << suffix << ", 1 + beta" << suffix << ") = ("
       << 1.0 + 1.0 / ratio << ", " << 1.0 + beta << ") for the half-centre pair to oscillate";
    throw ParameterError(os.str());
  }
}

inline double pos(double u) { return u > 0.0 ? u : 0.0; }

}  // namespace

const char* cpg_joint_name(int joint) {
  return (joint >= 0 && joint < kCpgJoints) ? kJointNames[joint] : "?";
}

MatsuokaCpg MatsuokaCpg::from_file(const std::string& path) {
  return from_params(ParameterSet::load(path));
}

MatsuokaCpg MatsuokaCpg::from_params(const ParameterSet& p) {
  MatsuokaCpg cpg;
  auto read_net = [&](Network& n, const std::string& sfx) {
    // sfx "" for the trajectory network (Eq. 14), "_s" for the stiffness network (Eq. 13).
    n.beta = p.get_nonnegative("beta" + sfx, "1");
    n.inhibition = p.get_nonnegative("mutual_inhibition" + sfx, "1");
    n.tonic = p.get_positive("tonic_input" + sfx, "1");
    const double ratio = p.get_positive("adaptation_ratio" + sfx, "1");
    check_pair(p, sfx, n.beta, n.inhibition, ratio);
    for (int i = 0; i < kCpgJoints; ++i) {
      n.tau[i] = p.get_positive(jn("tau" + sfx, i), "s");
      n.tau_adapt[i] = ratio * n.tau[i];
      n.c[i] = p.get_nonnegative(jn("c" + sfx, i), "1");
      n.drive_point[i] = p.get(jn("drive_point" + sfx, i), "1");
      for (int j = 0; j < kCpgJoints; ++j) {
        if (j == i) continue;
        const std::string link = sfx + "_" + kJointNames[i] + "_" + kJointNames[j];
        n.w[i][j] = p.get("w" + link, "1");
        // Adaptation (quadrature) coupling exists in the trajectory network only.
        n.wv[i][j] = sfx.empty() ? p.get("wv" + link, "1") : 0.0;
      }
    }
  };
  read_net(cpg.traj_, "");
  read_net(cpg.stiff_, "_s");
  for (int j = 0; j < kCpgJoints; ++j) {
    cpg.offset_[j] = check_range(p.source() + ": parameter '" + jn("offset", j) + "'",
                                 p.get(jn("offset", j), "rad"), -kPi / 2, kPi / 2);
    cpg.amplitude_[j] = p.get_nonnegative(jn("amplitude", j), "rad");
    cpg.k_min_[j] = p.get_nonnegative(jn("k_min", j), "N*m/rad");
    cpg.k_gain_[j] = p.get_nonnegative(jn("k_gain", j), "N*m/rad");
    cpg.drive_from_traj_[j] = p.get(jn("w_s_from_trajectory", j), "1");
    cpg.drive_from_traj_v_[j] = p.get(jn("wv_s_from_trajectory", j), "1");
    cpg.damping_[j] = p.get_nonnegative(jn("damping", j), "N*m*s/rad");
    const std::string per_stiffness = jn("damping_per_stiffness", j);  // optional (header)
    cpg.damping_per_stiffness_[j] = p.has(per_stiffness) ? p.get_nonnegative(per_stiffness, "s") : 0.0;
  }
  cpg.fb_hip_angle_ = p.get_nonnegative("fb_hip_angle", "1/rad");
  cpg.fb_contact_hip_ = p.get_nonnegative("fb_contact_hip", "1");
  cpg.fb_contact_stiffness_ = p.get_nonnegative("fb_contact_stiffness", "1");

  CpgClaims& c = cpg.claims_;
  c.period = p.get_positive("claimed_period", "s");
  for (int j = 0; j < kCpgJoints; ++j) {
    c.phase[j] = j == kCpgHip1 ? 0.0 : p.get(jn("claimed_phase", j), "rad");
    c.amplitude[j] = p.get_nonnegative(jn("claimed_amplitude", j), "rad");
    c.midrange[j] = p.get(jn("claimed_midrange", j), "rad");
    c.stiffness_phase[j] = p.get(jn("claimed_stiffness_phase", j), "rad");
    c.stiffness_peak[j] = p.get_nonnegative(jn("claimed_stiffness_peak", j), "N*m/rad");
  }
  return cpg;
}

void MatsuokaCpg::initial_state(double* s) const {
  std::fill(s, s + kStateSize, 0.0);
  // Break the e/f symmetry of every pair (a symmetric start sits on the unstable rest manifold)
  // and start the two hips on opposite sides, near the antiphase pattern they settle into.
  const double t0 = traj_.tonic, s0 = stiff_.tonic;
  s[index(0, kCpgHip1, 0)] = 0.5 * t0;
  s[index(0, kCpgHip2, 1)] = 0.5 * t0;
  s[index(0, kCpgKnee, 0)] = 0.1 * t0;
  s[index(0, kCpgAnkle, 1)] = 0.1 * t0;
  for (int j = 0; j < kCpgJoints; ++j) s[index(1, j, 0)] = 0.1 * s0;
}

void MatsuokaCpg::derivatives(double /*t*/, const double* s, const CpgFeedback& fb, double* ds) const {
  // x = y_e - y_f (pair output), xv = v_e - v_f (its adaptation, lagging x by about atan(omega tau')).
  double x[2][kCpgJoints], xv[2][kCpgJoints];
  for (int net = 0; net < 2; ++net)
    for (int j = 0; j < kCpgJoints; ++j) {
      x[net][j] = pos(s[index(net, j, 0)]) - pos(s[index(net, j, 1)]);
      xv[net][j] = s[index(net, j, 2)] - s[index(net, j, 3)];
    }

  // Sensory feedback F_eed (docs/cpg.md, "Feedback"): into the hip pairs of the trajectory
  // network, -g_theta theta_hip - g_c contact_ipsilateral on e (flexor), the opposite on f; into
  // the stiffness pairs, +g_cs contact on e, the opposite on f (hip_k: foot k; knee, ankle: foot 1).
  double fe[2][kCpgJoints] = {{0, 0, 0, 0}, {0, 0, 0, 0}};
  for (int h = 0; h < 2; ++h) {
    fe[0][h] = -fb_hip_angle_ * fb.theta[h] - fb_contact_hip_ * fb.contact[h];
    fe[1][h] = fb_contact_stiffness_ * fb.contact[h];
  }
  fe[1][kCpgKnee] = fe[1][kCpgAnkle] = fb_contact_stiffness_ * fb.contact[0];

  for (int net = 0; net < 2; ++net) {
    const Network& n = net == 0 ? traj_ : stiff_;
    for (int i = 0; i < kCpgJoints; ++i) {
      const int ie = index(net, i, 0), iff = index(net, i, 1), ve = index(net, i, 2), vf = index(net, i, 3);
      const double ye = pos(s[ie]), yf = pos(s[iff]);
      double drive = n.drive_point[i] * x[net][i];
      for (int j = 0; j < kCpgJoints; ++j)
        if (j != i) drive += n.w[i][j] * x[net][j] + n.wv[i][j] * xv[net][j];
      if (net == 1) drive += drive_from_traj_[i] * x[0][i] + drive_from_traj_v_[i] * xv[0][i];
      const double in = n.c[i] * n.tonic;
      const double f = fe[net][i];
      ds[ie] = (-s[ie] - n.beta * s[ve] - n.inhibition * yf + in + drive + f) / n.tau[i];
      ds[iff] = (-s[iff] - n.beta * s[vf] - n.inhibition * ye + in - drive - f) / n.tau[i];
      ds[ve] = (-s[ve] + ye) / n.tau_adapt[i];
      ds[vf] = (-s[vf] + yf) / n.tau_adapt[i];
    }
  }
}

void MatsuokaCpg::derivatives_jacobian(const double* s, double* d_ds, double* d_dtheta, double* d_dcontact) const {
  constexpr int N = kStateSize;
  std::fill(d_ds, d_ds + N * N, 0.0);
  std::fill(d_dtheta, d_dtheta + N * kCpgJoints, 0.0);
  std::fill(d_dcontact, d_dcontact + N * 2, 0.0);
  auto slope = [&](int idx) { return s[idx] > 0.0 ? 1.0 : 0.0; };  // d max(0, u) / du
  // d x[net][j] / ds and d xv[net][j] / ds touch four entries each: add coefficient * those.
  auto add_x = [&](double* g, int net, int j, double coef) {
    g[index(net, j, 0)] += coef * slope(index(net, j, 0));
    g[index(net, j, 1)] -= coef * slope(index(net, j, 1));
  };
  auto add_xv = [&](double* g, int net, int j, double coef) {
    g[index(net, j, 2)] += coef;
    g[index(net, j, 3)] -= coef;
  };
  for (int net = 0; net < 2; ++net) {
    const Network& n = net == 0 ? traj_ : stiff_;
    for (int i = 0; i < kCpgJoints; ++i) {
      const int ie = index(net, i, 0), iff = index(net, i, 1), ve = index(net, i, 2), vf = index(net, i, 3);
      double g[N] = {};  // d drive / ds, as in derivatives()
      add_x(g, net, i, n.drive_point[i]);
      for (int j = 0; j < kCpgJoints; ++j)
        if (j != i) add_x(g, net, j, n.w[i][j]), add_xv(g, net, j, n.wv[i][j]);
      if (net == 1) add_x(g, 0, i, drive_from_traj_[i]), add_xv(g, 0, i, drive_from_traj_v_[i]);
      const double inv_tau = 1.0 / n.tau[i], inv_tau_adapt = 1.0 / n.tau_adapt[i];
      for (int l = 0; l < N; ++l) d_ds[ie * N + l] = g[l] * inv_tau, d_ds[iff * N + l] = -g[l] * inv_tau;
      d_ds[ie * N + ie] -= inv_tau;
      d_ds[ie * N + ve] -= n.beta * inv_tau;
      d_ds[ie * N + iff] -= n.inhibition * slope(iff) * inv_tau;
      d_ds[iff * N + iff] -= inv_tau;
      d_ds[iff * N + vf] -= n.beta * inv_tau;
      d_ds[iff * N + ie] -= n.inhibition * slope(ie) * inv_tau;
      d_ds[ve * N + ve] = -inv_tau_adapt;
      d_ds[ve * N + ie] += slope(ie) * inv_tau_adapt;
      d_ds[vf * N + vf] = -inv_tau_adapt;
      d_ds[vf * N + iff] += slope(iff) * inv_tau_adapt;
      // The feedback input f = fe[net][i] enters e with +1/tau and f with -1/tau (derivatives()).
      auto feedback = [&](double dfe, double* row_e, double* row_f) {
        *row_e += dfe * inv_tau;
        *row_f -= dfe * inv_tau;
      };
      if (net == 0 && i < 2) {
        feedback(-fb_hip_angle_, &d_dtheta[ie * kCpgJoints + i], &d_dtheta[iff * kCpgJoints + i]);
        feedback(-fb_contact_hip_, &d_dcontact[ie * 2 + i], &d_dcontact[iff * 2 + i]);
      }
      if (net == 1) {
        const int foot = i < 2 ? i : 0;  // hip k: foot k; knee, ankle: the healthy foot
        feedback(fb_contact_stiffness_, &d_dcontact[ie * 2 + foot], &d_dcontact[iff * 2 + foot]);
      }
    }
  }
}

void MatsuokaCpg::outputs_jacobian(const double* s, double* dref_ds, double* dstiffness_ds) const {
  constexpr int N = kStateSize;
  std::fill(dref_ds, dref_ds + kCpgJoints * N, 0.0);
  std::fill(dstiffness_ds, dstiffness_ds + kCpgJoints * N, 0.0);
  for (int j = 0; j < kCpgJoints; ++j) {
    const int e = index(0, j, 0), f = index(0, j, 1), es = index(1, j, 0);
    const double raw = offset_[j] + amplitude_[j] * (pos(s[e]) - pos(s[f]));
    if (raw > -kPi / 2 && raw < kPi / 2) {  // not saturated
      dref_ds[j * N + e] = s[e] > 0.0 ? amplitude_[j] : 0.0;
      dref_ds[j * N + f] = s[f] > 0.0 ? -amplitude_[j] : 0.0;
    }
    dstiffness_ds[j * N + es] = s[es] > 0.0 ? k_gain_[j] : 0.0;
  }
}

void MatsuokaCpg::outputs(const double* s, double theta_ref[kCpgJoints], double stiffness[kCpgJoints]) const {
  for (int j = 0; j < kCpgJoints; ++j) {
    const double x = pos(s[index(0, j, 0)]) - pos(s[index(0, j, 1)]);
    theta_ref[j] = std::clamp(offset_[j] + amplitude_[j] * x, -kPi / 2, kPi / 2);
    stiffness[j] = k_min_[j] + k_gain_[j] * pos(s[index(1, j, 0)]);
  }
}

void MatsuokaCpg::torques(const double* s, const double theta[kCpgJoints], const double theta_rate[kCpgJoints],
                          double tau[kCpgJoints]) const {
  double ref[kCpgJoints], k[kCpgJoints];
  outputs(s, ref, k);
  for (int j = 0; j < kCpgJoints; ++j) tau[j] = -k[j] * (theta[j] - ref[j]) - damping(j, k[j]) * theta_rate[j];
}

double MatsuokaCpg::natural_period() const {
  // Harmonic balance of the difference mode z = u_e - u_f of one pair (Matsuoka 2011):
  // (tau s + 1)/K + beta/(tau' s + 1) = a_eff with describing gain K, s = i omega, which gives
  // omega^2 = ((tau + tau') beta - tau a_eff) / (tau a_eff tau'^2). A self-drive D x on the pair
  // (+ on e, - on f) enters the difference mode as +2D, so a_eff = a + 2 D. With hip2 locked in
  // antiphase (x_hip2 = -x_hip1) the cross-inhibition w_hip1_hip2 x_hip2 is such a self-drive with
  // D = -w_hip1_hip2. Knee/ankle links into hip1 and the wv links are ignored (0 in params/cpg.yaml).
  const double tau = traj_.tau[kCpgHip1], T = traj_.tau_adapt[kCpgHip1];
  const double a = traj_.inhibition + 2.0 * (traj_.drive_point[kCpgHip1] - traj_.w[kCpgHip1][kCpgHip2]);
  const double b = traj_.beta;
  const double omega2 = ((tau + T) * b - tau * a) / (tau * a * T * T);
  return omega2 > 0 ? 2.0 * kPi / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

}  // namespace gait
