// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/moving_pivot_rod.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
#include "moving_pivot_rod.hpp"

#include <cmath>

#include "trig_batch.hpp"

namespace gait_generated {
namespace moving_pivot_rod {

// M(q), symmetric positive definite.
// Writes M (5 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void mass_matrix(const double* q, const double* p, double* M) {
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  const double m_pivot = p[param::m_pivot];
  (void)q;
  M[0] = m_pivot;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = 0.0;
  M[5] = 0.0;
  M[6] = m_pivot;
  M[7] = 0.0;
  M[8] = 0.0;
  M[9] = 0.0;
  M[10] = 0.0;
  M[11] = 0.0;
  M[12] = m_rod;
  M[13] = 0.0;
  M[14] = 0.0;
  M[15] = 0.0;
  M[16] = 0.0;
  M[17] = 0.0;
  M[18] = m_rod;
  M[19] = 0.0;
  M[20] = 0.0;
  M[21] = 0.0;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = I_rod;
}

// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces.
// Writes h (5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void bias_forces(const double* q, const double* qd, const double* p, double* h) {
  (void)q;
  (void)qd;
  (void)p;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = 0.0;
  h[4] = 0.0;
}

// N(q) = dV/dq.
// Writes N (5). Operations: 0 add, 2 mul, 0 div, 0 calls (2 total).
GAIT_KERNEL void gravity_forces(const double* q, const double* p, double* N) {
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double m_pivot = p[param::m_pivot];
  (void)q;
  N[0] = 0.0;
  N[1] = m_pivot*g;
  N[2] = 0.0;
  N[3] = m_rod*g;
  N[4] = 0.0;
}

// xi(q), loop closure (0 when closed).
// Writes xi (2). Operations: 4 add, 4 mul, 0 div, 1 calls (9 total).
GAIT_KERNEL void constraint_residual(const double* q, const double* p, double* xi) {
  const double px = q[coord::px];
  const double py = q[coord::py];
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  xi[0] = -(px - x + 0.5*sin_of[0]*l_rod);
  xi[1] = 0.5*cos_of[0]*l_rod + y - py;
}

// Phi(q) = d xi / d q.
// Writes Phi (2 x 5). Operations: 0 add, 4 mul, 0 div, 1 calls (5 total).
GAIT_KERNEL void constraint_jacobian(const double* q, const double* p, double* Phi) {
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  Phi[0] = -1.0;
  Phi[1] = 0.0;
  Phi[2] = 1.0;
  Phi[3] = 0.0;
  Phi[4] = -0.5*cos_of[0]*l_rod;
  Phi[5] = 0.0;
  Phi[6] = -1.0;
  Phi[7] = 0.0;
  Phi[8] = 1.0;
  Phi[9] = -0.5*sin_of[0]*l_rod;
}

// dPhi/dt qd, the velocity part of the constraint acceleration.
// Writes out (2). Operations: 0 add, 7 mul, 0 div, 1 calls (8 total).
GAIT_KERNEL void constraint_bias(const double* q, const double* qd, const double* p, double* out) {
  const double th = q[coord::th];
  const double qd_th = qd[coord::th];
  const double l_rod = p[param::l_rod];
  const double t0 = qd_th*qd_th;
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  out[0] = 0.5*sin_of[0]*l_rod*t0;
  out[1] = -0.5*cos_of[0]*l_rod*t0;
}

// positions of the named points.
// Writes r (4 x 2). Operations: 4 add, 4 mul, 0 div, 1 calls (9 total).
GAIT_KERNEL void point_positions(const double* q, const double* p, double* r) {
  const double px = q[coord::px];
  const double py = q[coord::py];
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*sin_of[0]*l_rod;
  const double t1 = 0.5*cos_of[0]*l_rod;
  r[0] = px;
  r[1] = py;
  r[2] = x;
  r[3] = y;
  r[4] = x - t0;
  r[5] = t1 + y;
  r[6] = x + t0;
  r[7] = -(t1 - y);
}

// velocities of the named points.
// Writes v (4 x 2). Operations: 4 add, 6 mul, 0 div, 1 calls (11 total).
GAIT_KERNEL void point_velocities(const double* q, const double* qd, const double* p, double* v) {
  const double th = q[coord::th];
  const double qd_px = qd[coord::px];
  const double qd_py = qd[coord::py];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_th = qd[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*qd_th*cos_of[0]*l_rod;
  const double t1 = 0.5*qd_th*sin_of[0]*l_rod;
  v[0] = qd_px;
  v[1] = qd_py;
  v[2] = qd_x;
  v[3] = qd_y;
  v[4] = -(t0 - qd_x);
  v[5] = qd_y - t1;
  v[6] = t0 + qd_x;
  v[7] = qd_y + t1;
}

// d r / d q of the named points.
// Writes J (4 x 2 x 5). Operations: 0 add, 4 mul, 0 div, 1 calls (5 total).
GAIT_KERNEL void point_jacobians(const double* q, const double* p, double* J) {
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*cos_of[0]*l_rod;
  const double t1 = 0.5*sin_of[0]*l_rod;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 0.0;
  J[5] = 0.0;
  J[6] = 1.0;
  J[7] = 0.0;
  J[8] = 0.0;
  J[9] = 0.0;
  J[10] = 0.0;
  J[11] = 0.0;
  J[12] = 1.0;
  J[13] = 0.0;
  J[14] = 0.0;
  J[15] = 0.0;
  J[16] = 0.0;
  J[17] = 0.0;
  J[18] = 1.0;
  J[19] = 0.0;
  J[20] = 0.0;
  J[21] = 0.0;
  J[22] = 1.0;
  J[23] = 0.0;
  J[24] = -t0;
  J[25] = 0.0;
  J[26] = 0.0;
  J[27] = 0.0;
  J[28] = 1.0;
  J[29] = -t1;
  J[30] = 0.0;
  J[31] = 0.0;
  J[32] = 1.0;
  J[33] = 0.0;
  J[34] = t0;
  J[35] = 0.0;
  J[36] = 0.0;
  J[37] = 0.0;
  J[38] = 1.0;
  J[39] = t1;
}

// lengths of the force elements.
// Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_lengths(const double* q, const double* p, double* l) {
  (void)q;
  (void)p;
}

// dl/dq of the force elements.
// Writes dl (0 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_gradients(const double* q, const double* p, double* dl) {
  (void)q;
  (void)p;
}

// joint angles (MODEL.md: flexion positive).
// Writes theta (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void joint_angles(const double* q, const double* p, double* theta) {
  const double th = q[coord::th];
  (void)p;
  theta[0] = th;
}

// d theta / d q.
// Writes G (1 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void joint_gradients(const double* q, const double* p, double* G) {
  (void)q;
  (void)p;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 0.0;
  G[3] = 0.0;
  G[4] = 1.0;
}

// where the closure's Newton starts for the assembly unknowns (the branch).
// Writes guess (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void assembly_guess(const double* q, const double* p, double* guess) {
  (void)q;
  (void)p;
}

// positive on the assembly branch the guess aims at (1 when the description names none).
// Writes branch (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void assembly_branch(const double* q, const double* p, double* branch) {
  (void)q;
  (void)p;
  branch[0] = 1.0;
}

// kinetic and potential energy.
// Writes T (1), V (1). Operations: 5 add, 15 mul, 0 div, 0 calls (20 total).
GAIT_KERNEL void energies(const double* q, const double* qd, const double* p, double* T, double* V) {
  const double py = q[coord::py];
  const double y = q[coord::y];
  const double qd_px = qd[coord::px];
  const double qd_py = qd[coord::py];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_th = qd[coord::th];
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  const double m_pivot = p[param::m_pivot];
  T[0] = 0.5*m_pivot*(qd_py*qd_py + qd_px*qd_px) + 0.5*I_rod*(qd_th*qd_th) + 0.5*m_rod*(qd_x*qd_x + qd_y*qd_y);
  V[0] = m_pivot*py*g + m_rod*y*g;
}

// M, h = C qd and N together.
// Writes M (5 x 5), h (5), N (5). Operations: 0 add, 2 mul, 0 div, 0 calls (2 total).
GAIT_KERNEL void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N) {
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  const double m_pivot = p[param::m_pivot];
  (void)q;
  (void)qd;
  M[0] = m_pivot;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = 0.0;
  M[5] = 0.0;
  M[6] = m_pivot;
  M[7] = 0.0;
  M[8] = 0.0;
  M[9] = 0.0;
  M[10] = 0.0;
  M[11] = 0.0;
  M[12] = m_rod;
  M[13] = 0.0;
  M[14] = 0.0;
  M[15] = 0.0;
  M[16] = 0.0;
  M[17] = 0.0;
  M[18] = m_rod;
  M[19] = 0.0;
  M[20] = 0.0;
  M[21] = 0.0;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = I_rod;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = 0.0;
  h[4] = 0.0;
  N[0] = 0.0;
  N[1] = m_pivot*g;
  N[2] = 0.0;
  N[3] = m_rod*g;
  N[4] = 0.0;
}

// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq.
// Writes as in the separate kernels. Operations: 12 add, 19 mul, 0 div, 1 calls (32 total).
GAIT_KERNEL void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double px = q[coord::px];
  const double py = q[coord::py];
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double th = q[coord::th];
  const double qd_px = qd[coord::px];
  const double qd_py = qd[coord::py];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_th = qd[coord::th];
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double l_rod = p[param::l_rod];
  const double I_rod = p[param::I_rod];
  const double m_pivot = p[param::m_pivot];
  const double t2 = qd_th*qd_th;
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double s_th = sin_of[0];
  const double t0 = 0.5*s_th*l_rod;
  const double c_th = cos_of[0];
  const double t1 = 0.5*c_th*l_rod;
  const double t3 = 0.5*qd_th*c_th*l_rod;
  const double t4 = 0.5*qd_th*s_th*l_rod;
  M[0] = m_pivot;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = 0.0;
  M[5] = 0.0;
  M[6] = m_pivot;
  M[7] = 0.0;
  M[8] = 0.0;
  M[9] = 0.0;
  M[10] = 0.0;
  M[11] = 0.0;
  M[12] = m_rod;
  M[13] = 0.0;
  M[14] = 0.0;
  M[15] = 0.0;
  M[16] = 0.0;
  M[17] = 0.0;
  M[18] = m_rod;
  M[19] = 0.0;
  M[20] = 0.0;
  M[21] = 0.0;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = I_rod;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = 0.0;
  h[4] = 0.0;
  N[0] = 0.0;
  N[1] = m_pivot*g;
  N[2] = 0.0;
  N[3] = m_rod*g;
  N[4] = 0.0;
  xi[0] = -(px - x + t0);
  xi[1] = t1 + y - py;
  Phi[0] = -1.0;
  Phi[1] = 0.0;
  Phi[2] = 1.0;
  Phi[3] = 0.0;
  Phi[4] = -t1;
  Phi[5] = 0.0;
  Phi[6] = -1.0;
  Phi[7] = 0.0;
  Phi[8] = 1.0;
  Phi[9] = -t0;
  cbias[0] = 0.5*s_th*l_rod*t2;
  cbias[1] = -0.5*c_th*l_rod*t2;
  r[0] = px;
  r[1] = py;
  r[2] = x;
  r[3] = y;
  r[4] = x - t0;
  r[5] = t1 + y;
  r[6] = x + t0;
  r[7] = -(t1 - y);
  v[0] = qd_px;
  v[1] = qd_py;
  v[2] = qd_x;
  v[3] = qd_y;
  v[4] = -(t3 - qd_x);
  v[5] = qd_y - t4;
  v[6] = t3 + qd_x;
  v[7] = qd_y + t4;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 0.0;
  J[5] = 0.0;
  J[6] = 1.0;
  J[7] = 0.0;
  J[8] = 0.0;
  J[9] = 0.0;
  J[10] = 0.0;
  J[11] = 0.0;
  J[12] = 1.0;
  J[13] = 0.0;
  J[14] = 0.0;
  J[15] = 0.0;
  J[16] = 0.0;
  J[17] = 0.0;
  J[18] = 1.0;
  J[19] = 0.0;
  J[20] = 0.0;
  J[21] = 0.0;
  J[22] = 1.0;
  J[23] = 0.0;
  J[24] = -t1;
  J[25] = 0.0;
  J[26] = 0.0;
  J[27] = 0.0;
  J[28] = 1.0;
  J[29] = -t0;
  J[30] = 0.0;
  J[31] = 0.0;
  J[32] = 1.0;
  J[33] = 0.0;
  J[34] = t1;
  J[35] = 0.0;
  J[36] = 0.0;
  J[37] = 0.0;
  J[38] = 1.0;
  J[39] = t0;
  theta[0] = th;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 0.0;
  G[3] = 0.0;
  G[4] = 1.0;
}

// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order).
// Writes as dynamics_terms, with r, v (0 x 2) and J (0 x 2 x 5). Operations: 4 add, 13 mul, 0 div, 1 calls (18 total).
GAIT_KERNEL void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double px = q[coord::px];
  const double py = q[coord::py];
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double th = q[coord::th];
  const double qd_th = qd[coord::th];
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double l_rod = p[param::l_rod];
  const double I_rod = p[param::I_rod];
  const double m_pivot = p[param::m_pivot];
  const double t2 = qd_th*qd_th;
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double s_th = sin_of[0];
  const double t0 = 0.5*s_th*l_rod;
  const double c_th = cos_of[0];
  const double t1 = 0.5*c_th*l_rod;
  M[0] = m_pivot;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = 0.0;
  M[5] = 0.0;
  M[6] = m_pivot;
  M[7] = 0.0;
  M[8] = 0.0;
  M[9] = 0.0;
  M[10] = 0.0;
  M[11] = 0.0;
  M[12] = m_rod;
  M[13] = 0.0;
  M[14] = 0.0;
  M[15] = 0.0;
  M[16] = 0.0;
  M[17] = 0.0;
  M[18] = m_rod;
  M[19] = 0.0;
  M[20] = 0.0;
  M[21] = 0.0;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = I_rod;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = 0.0;
  h[4] = 0.0;
  N[0] = 0.0;
  N[1] = m_pivot*g;
  N[2] = 0.0;
  N[3] = m_rod*g;
  N[4] = 0.0;
  xi[0] = -(px - x + t0);
  xi[1] = t1 + y - py;
  Phi[0] = -1.0;
  Phi[1] = 0.0;
  Phi[2] = 1.0;
  Phi[3] = 0.0;
  Phi[4] = -t1;
  Phi[5] = 0.0;
  Phi[6] = -1.0;
  Phi[7] = 0.0;
  Phi[8] = 1.0;
  Phi[9] = -t0;
  cbias[0] = 0.5*s_th*l_rod*t2;
  cbias[1] = -0.5*c_th*l_rod*t2;
  theta[0] = th;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 0.0;
  G[3] = 0.0;
  G[4] = 1.0;
}

// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills).
// Writes dMa, dh_dq, dh_dqd, dN (5 x 5), dPhimu (5 x 5), dPhib, dcb_dq, dcb_dqd (2 x 5), Hr (4 x 2 x 5 x 5), Hl (0 x 5 x 5), HG (1 x 5 x 5). Operations: 1 add, 27 mul, 0 div, 1 calls (29 total).
GAIT_KERNEL void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG) {
  const double th = q[coord::th];
  const double qd_th = qd[coord::th];
  const double b_th = b[coord::th];
  const double mu_0 = mu[0];
  const double mu_1 = mu[1];
  const double l_rod = p[param::l_rod];
  (void)a;
  (void)dMa;
  (void)dh_dq;
  (void)dh_dqd;
  (void)dN;
  (void)Hl;
  (void)HG;
  const double t0 = qd_th*qd_th;
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double c_th = cos_of[0];
  const double s_th = sin_of[0];
  const double t1 = 0.5*s_th*l_rod;
  const double t2 = 0.5*c_th*l_rod;
  dPhimu[24] = -(0.5*mu_1*c_th*l_rod - 0.5*mu_0*s_th*l_rod);
  dPhib[4] = 0.5*s_th*l_rod*b_th;
  dPhib[9] = -0.5*c_th*l_rod*b_th;
  dcb_dq[4] = 0.5*c_th*l_rod*t0;
  dcb_dq[9] = 0.5*s_th*l_rod*t0;
  dcb_dqd[4] = qd_th*s_th*l_rod;
  dcb_dqd[9] = -qd_th*c_th*l_rod;
  Hr[124] = t1;
  Hr[149] = -t2;
  Hr[174] = -t1;
  Hr[199] = t2;
}

namespace {
const char* const coord_names[] = {"px", "py", "x", "y", "th"};
const char* const param_names[] = {"g", "m_rod", "l_rod", "I_rod", "m_pivot"};
const char* const param_units[] = {"m/s^2", "kg", "m", "kg m^2", "kg"};
const double param_defaults[] = {9.8100000000000005, 1.5, 0.80000000000000004, 0.080000000000000002, 0.5};
const char* const point_names[] = {"pivot", "centre", "upper_end", "lower_end"};
const char* const force_names[] = {nullptr};
const char* const joint_names[] = {"swing"};
const char* const constraint_names[] = {"hinge"};
const char* const body_names[] = {"rod", "pivot_slider"};
const char* const body_subsystems[] = {"rod", "rod"};
const char* const assembly_unknowns[] = {nullptr};
const char* const passive_element_names[] = {nullptr};
const char* const passive_element_laws[] = {nullptr};
const char* const passive_element_targets[] = {nullptr};
const int passive_element_offsets[] = {0};
const char* const passive_element_fields[] = {nullptr};
const char* const passive_element_parameters[] = {nullptr};
const char* const segment_points[] = {nullptr};
const char* const foot_points[] = {nullptr};
}  // namespace

const ModelDescriptor descriptor = {
    "moving_pivot_rod", "models/moving_pivot_rod.yaml", false,
    n_coords, n_params, n_constraints, n_points, n_forces, n_joints, 2,
    coord_names, param_names, param_units, param_defaults, point_names, force_names, joint_names,
    constraint_names, body_names, body_subsystems,
    mass_matrix, bias_forces, gravity_forces, constraint_residual, constraint_jacobian, constraint_bias,
    point_positions, point_velocities, point_jacobians, force_lengths, force_gradients, joint_angles,
    joint_gradients, energies, equations_of_motion, dynamics_terms, rhs_terms, jacobian_terms,
    0, assembly_unknowns, assembly_guess, assembly_branch,
    0, passive_element_names, passive_element_laws, passive_element_targets,
    passive_element_offsets, passive_element_fields, passive_element_parameters,
    0, segment_points, 0, foot_points, "", ""};

}  // namespace moving_pivot_rod
}  // namespace gait_generated
