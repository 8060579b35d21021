// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/prosthesis_single_axis.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
#include "prosthesis_single_axis.hpp"

#include <cmath>

#include "trig_batch.hpp"

namespace gait_generated {
namespace prosthesis_single_axis {

// M(q), symmetric positive definite.
// Writes M (5 x 5). Operations: 31 add, 88 mul, 0 div, 3 calls (122 total).
GAIT_KERNEL void mass_matrix(const double* q, const double* p, double* M) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double I_t2 = p[param::I_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t3 = 1.0 - r_f2;
  const double t10 = l_t2*l_t2;
  const double t14 = c_t2*c_t2;
  const double t18 = c_s2*c_s2;
  const double t20 = l_s2*l_s2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t1 = m_knee*c_a2*l_t2 + m_s2*c_a2*l_t2 + m_t2*c_a2*c_t2 + m_f2*c_a2*l_t2;
  const double c_a22 = cos_of[1];
  const double t2 = l_s2*c_a22*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[2];
  const double t4 = l_f2*r_f2*s_b2 - l_f2*s_b2*t3;
  const double t5 = 0.5*t4*m_f2;
  const double s_a2 = sin_of[0];
  const double t6 = m_knee*s_a2*l_t2 + s_a2*m_t2*c_t2 + m_s2*s_a2*l_t2 + s_a2*m_f2*l_t2;
  const double s_a22 = sin_of[1];
  const double t7 = m_s2*s_a22*c_s2 + l_s2*s_a22*m_f2;
  const double c_b2 = cos_of[2];
  const double t8 = c_b2*l_f2*r_f2 - c_b2*l_f2*t3;
  const double t9 = 0.5*m_f2*t8;
  const double t11 = s_a2*s_a2;
  const double t12 = c_a2*c_a2;
  const double t13 = t10*t11 + t12*t10;
  const double t15 = (l_s2*s_a22*s_a2*l_t2 + l_s2*c_a22*c_a2*l_t2)*m_f2 + m_s2*(c_a22*c_a2*l_t2*c_s2 + s_a22*s_a2*l_t2*c_s2);
  const double t16 = 0.5*(t4*c_a2*l_t2 - s_a2*l_t2*t8)*m_f2;
  const double t17 = s_a22*s_a22;
  const double t19 = c_a22*c_a22;
  const double t21 = 0.5*m_f2*(t4*l_s2*c_a22 - l_s2*s_a22*t8);
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t5;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t6;
  M[8] = t7;
  M[9] = -t9;
  M[10] = t1;
  M[11] = t6;
  M[12] = t13*m_knee + t13*m_f2 + I_t2 + (t12*t14 + t14*t11)*m_t2 + t13*m_s2;
  M[13] = t15;
  M[14] = t16;
  M[15] = t2;
  M[16] = t7;
  M[17] = t15;
  M[18] = I_s2 + m_s2*(t17*t18 + t19*t18) + m_f2*(t19*t20 + t20*t17);
  M[19] = t21;
  M[20] = t5;
  M[21] = -t9;
  M[22] = t16;
  M[23] = t21;
  M[24] = I_f2 + 0.25*m_f2*(t4*t4 + t8*t8);
}

// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces.
// Writes h (5). Operations: 22 add, 77 mul, 0 div, 3 calls (102 total).
GAIT_KERNEL void bias_forces(const double* q, const double* qd, const double* p, double* h) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double t0 = qd_b2*qd_b2;
  const double t1 = 1.0 - r_f2;
  const double t3 = qd_a22*qd_a22;
  const double t4 = qd_a2*qd_a2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {b2, a22, a2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_b2 = cos_of[0];
  const double t2 = c_b2*l_f2*r_f2 - c_b2*l_f2*t1;
  const double s_a22 = sin_of[1];
  const double s_a2 = sin_of[2];
  const double t5 = t0*t2 - 2.0*l_s2*s_a22*t3 - 2.0*s_a2*l_t2*t4;
  const double t6 = s_a22*c_s2*t3 + s_a2*l_t2*t4;
  const double c_a2 = cos_of[2];
  const double c_a22 = cos_of[1];
  const double t7 = c_a2*l_t2*t4 + c_a22*c_s2*t3;
  const double s_b2 = sin_of[0];
  const double t8 = l_f2*r_f2*s_b2 - l_f2*s_b2*t1;
  const double t9 = 2.0*c_a2*l_t2*t4 + 2.0*l_s2*c_a22*t3 + t8*t0;
  h[0] = 0.5*t5*m_f2 - m_s2*t6 - s_a2*m_t2*t4*c_t2 - m_knee*s_a2*l_t2*t4;
  h[1] = m_s2*t7 + 0.5*m_f2*t9 + m_knee*c_a2*l_t2*t4 + m_t2*c_a2*t4*c_t2;
  h[2] = 0.5*(s_a2*t9*l_t2 + t5*c_a2*l_t2)*m_f2 + m_s2*(s_a2*l_t2*t7 - t6*c_a2*l_t2);
  h[3] = (s_a22*c_s2*t7 - t6*c_a22*c_s2)*m_s2 + 0.5*m_f2*(l_s2*s_a22*t9 + t5*l_s2*c_a22);
  h[4] = 0.25*(t5*t8 - t9*t2)*m_f2;
}

// N(q) = dV/dq.
// Writes N (5). Operations: 9 add, 29 mul, 0 div, 3 calls (41 total).
GAIT_KERNEL void gravity_forces(const double* q, const double* p, double* N) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[0];
  const double s_a22 = sin_of[1];
  const double c_b2 = cos_of[2];
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = m_knee*s_a2*l_t2*g + m_s2*s_a2*l_t2*g + s_a2*m_f2*l_t2*g + s_a2*m_t2*c_t2*g;
  N[3] = m_s2*s_a22*c_s2*g + l_s2*s_a22*m_f2*g;
  N[4] = -0.5*m_f2*(c_b2*l_f2*r_f2 - c_b2*l_f2*(1.0 - r_f2))*g;
}

// xi(q), loop closure (0 when closed).
// Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void constraint_residual(const double* q, const double* p, double* xi) {
  (void)q;
  (void)p;
}

// Phi(q) = d xi / d q.
// Writes Phi (0 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void constraint_jacobian(const double* q, const double* p, double* Phi) {
  (void)q;
  (void)p;
}

// dPhi/dt qd, the velocity part of the constraint acceleration.
// Writes out (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void constraint_bias(const double* q, const double* qd, const double* p, double* out) {
  (void)q;
  (void)qd;
  (void)p;
}

// positions of the named points.
// Writes r (8 x 2). Operations: 33 add, 28 mul, 0 div, 3 calls (64 total).
GAIT_KERNEL void point_positions(const double* q, const double* p, double* r) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double c_t2 = p[param::c_t2];
  const double l_s2 = p[param::l_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double t4 = 1.0 - r_f2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[0];
  const double t0 = s_a2*l_t2;
  const double c_a2 = cos_of[0];
  const double t1 = c_a2*l_t2;
  const double s_a22 = sin_of[1];
  const double t2 = l_s2*s_a22;
  const double c_a22 = cos_of[1];
  const double t3 = l_s2*c_a22;
  const double c_b2 = cos_of[2];
  const double s_b2 = sin_of[2];
  r[0] = x;
  r[1] = y;
  r[2] = t0 + x;
  r[3] = y - t1;
  r[4] = t0 + x + t2;
  r[5] = y - t3 - t1;
  r[6] = t0 - c_b2*l_f2*r_f2 + x + t2;
  r[7] = y - l_f2*r_f2*s_b2 - t3 - t1;
  r[8] = t0 + x + c_b2*l_f2*t4 + t2;
  r[9] = y + l_f2*s_b2*t4 - t3 - t1;
  r[10] = s_a2*c_t2 + x;
  r[11] = y - c_a2*c_t2;
  r[12] = s_a22*c_s2 + t0 + x;
  r[13] = y - c_a22*c_s2 - t1;
  r[14] = -(0.5*c_b2*l_f2*r_f2 - t0 - 0.5*c_b2*l_f2*t4 - x - t2);
  r[15] = 0.5*l_f2*s_b2*t4 - 0.5*l_f2*r_f2*s_b2 + y - t3 - t1;
}

// velocities of the named points.
// Writes v (8 x 2). Operations: 33 add, 40 mul, 0 div, 3 calls (76 total).
GAIT_KERNEL void point_velocities(const double* q, const double* qd, const double* p, double* v) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double c_t2 = p[param::c_t2];
  const double l_s2 = p[param::l_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double t4 = 1.0 - r_f2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t0 = c_a2*l_t2*qd_a2;
  const double s_a2 = sin_of[0];
  const double t1 = s_a2*l_t2*qd_a2;
  const double c_a22 = cos_of[1];
  const double t2 = l_s2*c_a22*qd_a22;
  const double s_a22 = sin_of[1];
  const double t3 = l_s2*s_a22*qd_a22;
  const double s_b2 = sin_of[2];
  const double c_b2 = cos_of[2];
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = t0 + qd_x;
  v[3] = qd_y + t1;
  v[4] = t2 + t0 + qd_x;
  v[5] = qd_y + t1 + t3;
  v[6] = qd_b2*l_f2*r_f2*s_b2 + t2 + t0 + qd_x;
  v[7] = qd_y - qd_b2*c_b2*l_f2*r_f2 + t1 + t3;
  v[8] = -(qd_b2*l_f2*s_b2*t4 - t2 - t0 - qd_x);
  v[9] = qd_y + t1 + qd_b2*c_b2*l_f2*t4 + t3;
  v[10] = c_a2*c_t2*qd_a2 + qd_x;
  v[11] = s_a2*c_t2*qd_a2 + qd_y;
  v[12] = c_a22*qd_a22*c_s2 + t0 + qd_x;
  v[13] = qd_y + s_a22*qd_a22*c_s2 + t1;
  v[14] = 0.5*(l_f2*r_f2*s_b2 - l_f2*s_b2*t4)*qd_b2 + t2 + t0 + qd_x;
  v[15] = qd_y + t1 - 0.5*qd_b2*(c_b2*l_f2*r_f2 - c_b2*l_f2*t4) + t3;
}

// d r / d q of the named points.
// Writes J (8 x 2 x 5). Operations: 3 add, 28 mul, 0 div, 3 calls (34 total).
GAIT_KERNEL void point_jacobians(const double* q, const double* p, double* J) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double c_t2 = p[param::c_t2];
  const double l_s2 = p[param::l_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double t4 = 1.0 - r_f2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t0 = c_a2*l_t2;
  const double s_a2 = sin_of[0];
  const double t1 = s_a2*l_t2;
  const double c_a22 = cos_of[1];
  const double t2 = l_s2*c_a22;
  const double s_a22 = sin_of[1];
  const double t3 = l_s2*s_a22;
  const double s_b2 = sin_of[2];
  const double c_b2 = cos_of[2];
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
  J[10] = 1.0;
  J[11] = 0.0;
  J[12] = t0;
  J[13] = 0.0;
  J[14] = 0.0;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t1;
  J[18] = 0.0;
  J[19] = 0.0;
  J[20] = 1.0;
  J[21] = 0.0;
  J[22] = t0;
  J[23] = t2;
  J[24] = 0.0;
  J[25] = 0.0;
  J[26] = 1.0;
  J[27] = t1;
  J[28] = t3;
  J[29] = 0.0;
  J[30] = 1.0;
  J[31] = 0.0;
  J[32] = t0;
  J[33] = t2;
  J[34] = l_f2*r_f2*s_b2;
  J[35] = 0.0;
  J[36] = 1.0;
  J[37] = t1;
  J[38] = t3;
  J[39] = -c_b2*l_f2*r_f2;
  J[40] = 1.0;
  J[41] = 0.0;
  J[42] = t0;
  J[43] = t2;
  J[44] = -l_f2*s_b2*t4;
  J[45] = 0.0;
  J[46] = 1.0;
  J[47] = t1;
  J[48] = t3;
  J[49] = c_b2*l_f2*t4;
  J[50] = 1.0;
  J[51] = 0.0;
  J[52] = c_a2*c_t2;
  J[53] = 0.0;
  J[54] = 0.0;
  J[55] = 0.0;
  J[56] = 1.0;
  J[57] = s_a2*c_t2;
  J[58] = 0.0;
  J[59] = 0.0;
  J[60] = 1.0;
  J[61] = 0.0;
  J[62] = t0;
  J[63] = c_a22*c_s2;
  J[64] = 0.0;
  J[65] = 0.0;
  J[66] = 1.0;
  J[67] = t1;
  J[68] = s_a22*c_s2;
  J[69] = 0.0;
  J[70] = 1.0;
  J[71] = 0.0;
  J[72] = t0;
  J[73] = t2;
  J[74] = -(0.5*l_f2*s_b2*t4 - 0.5*l_f2*r_f2*s_b2);
  J[75] = 0.0;
  J[76] = 1.0;
  J[77] = t1;
  J[78] = t3;
  J[79] = -(0.5*c_b2*l_f2*r_f2 - 0.5*c_b2*l_f2*t4);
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
// Writes theta (2). Operations: 2 add, 0 mul, 0 div, 0 calls (2 total).
GAIT_KERNEL void joint_angles(const double* q, const double* p, double* theta) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  (void)p;
  theta[0] = a2 - a22;
  theta[1] = -(a22 - b2);
}

// d theta / d q.
// Writes G (2 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void joint_gradients(const double* q, const double* p, double* G) {
  (void)q;
  (void)p;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = -1.0;
  G[4] = 0.0;
  G[5] = 0.0;
  G[6] = 0.0;
  G[7] = 0.0;
  G[8] = -1.0;
  G[9] = 1.0;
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
// Writes T (1), V (1). Operations: 38 add, 78 mul, 0 div, 3 calls (119 total).
GAIT_KERNEL void energies(const double* q, const double* qd, const double* p, double* T, double* V) {
  const double y = q[coord::y];
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double I_t2 = p[param::I_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t7 = 1.0 - r_f2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t0 = c_a2*c_t2*qd_a2 + qd_x;
  const double s_a2 = sin_of[0];
  const double t1 = s_a2*c_t2*qd_a2 + qd_y;
  const double t2 = c_a2*l_t2*qd_a2;
  const double t3 = t2 + qd_x;
  const double t4 = s_a2*l_t2*qd_a2;
  const double t5 = qd_y + t4;
  const double c_a22 = cos_of[1];
  const double s_b2 = sin_of[2];
  const double t6 = l_f2*r_f2*s_b2;
  const double t8 = l_f2*s_b2*t7;
  const double t9 = 2.0*c_a2*l_t2*qd_a2 + 2.0*l_s2*c_a22*qd_a22 + (t6 - t8)*qd_b2 + 2.0*qd_x;
  const double c_b2 = cos_of[2];
  const double s_a22 = sin_of[1];
  const double t10 = 2.0*qd_y - qd_b2*(c_b2*l_f2*r_f2 - c_b2*l_f2*t7) + 2.0*l_s2*s_a22*qd_a22 + 2.0*s_a2*l_t2*qd_a2;
  const double t11 = c_a22*qd_a22*c_s2 + t2 + qd_x;
  const double t12 = qd_y + s_a22*qd_a22*c_s2 + t4;
  const double t13 = c_a2*l_t2;
  T[0] = 0.5*m_t2*(t0*t0 + t1*t1) + 0.5*I_f2*(qd_b2*qd_b2) + 0.5*m_knee*(t3*t3 + t5*t5) + 0.125*(t9*t9 + t10*t10)*m_f2 + 0.5*(t11*t11 + t12*t12)*m_s2 + 0.5*I_t2*(qd_a2*qd_a2) + 0.5*I_s2*(qd_a22*qd_a22);
  V[0] = m_knee*(y - t13)*g + m_t2*(y - c_a2*c_t2)*g + m_s2*(y - c_a22*c_s2 - t13)*g - 0.5*(2.0*c_a2*l_t2 - 2.0*y + t6 - t8 + 2.0*l_s2*c_a22)*m_f2*g;
}

// M, h = C qd and N together.
// Writes M (5 x 5), h (5), N (5). Operations: 57 add, 182 mul, 0 div, 3 calls (242 total).
GAIT_KERNEL void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double I_t2 = p[param::I_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t3 = 1.0 - r_f2;
  const double t10 = l_t2*l_t2;
  const double t14 = c_t2*c_t2;
  const double t18 = c_s2*c_s2;
  const double t20 = l_s2*l_s2;
  const double t22 = qd_b2*qd_b2;
  const double t23 = qd_a22*qd_a22;
  const double t24 = qd_a2*qd_a2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t1 = m_knee*c_a2*l_t2 + m_s2*c_a2*l_t2 + m_t2*c_a2*c_t2 + m_f2*c_a2*l_t2;
  const double c_a22 = cos_of[1];
  const double t2 = l_s2*c_a22*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[2];
  const double t4 = l_f2*r_f2*s_b2 - l_f2*s_b2*t3;
  const double t5 = 0.5*t4*m_f2;
  const double s_a2 = sin_of[0];
  const double t6 = m_knee*s_a2*l_t2 + s_a2*m_t2*c_t2 + m_s2*s_a2*l_t2 + s_a2*m_f2*l_t2;
  const double s_a22 = sin_of[1];
  const double t7 = m_s2*s_a22*c_s2 + l_s2*s_a22*m_f2;
  const double c_b2 = cos_of[2];
  const double t8 = c_b2*l_f2*r_f2 - c_b2*l_f2*t3;
  const double t9 = 0.5*m_f2*t8;
  const double t11 = s_a2*s_a2;
  const double t12 = c_a2*c_a2;
  const double t13 = t10*t11 + t12*t10;
  const double t15 = (l_s2*s_a22*s_a2*l_t2 + l_s2*c_a22*c_a2*l_t2)*m_f2 + m_s2*(c_a22*c_a2*l_t2*c_s2 + s_a22*s_a2*l_t2*c_s2);
  const double t16 = 0.5*(t4*c_a2*l_t2 - s_a2*l_t2*t8)*m_f2;
  const double t17 = s_a22*s_a22;
  const double t19 = c_a22*c_a22;
  const double t21 = 0.5*m_f2*(t4*l_s2*c_a22 - l_s2*s_a22*t8);
  const double t25 = t22*t8 - 2.0*l_s2*s_a22*t23 - 2.0*s_a2*l_t2*t24;
  const double t26 = s_a22*c_s2*t23 + s_a2*l_t2*t24;
  const double t27 = c_a2*l_t2*t24 + c_a22*c_s2*t23;
  const double t28 = 2.0*c_a2*l_t2*t24 + 2.0*l_s2*c_a22*t23 + t4*t22;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t5;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t6;
  M[8] = t7;
  M[9] = -t9;
  M[10] = t1;
  M[11] = t6;
  M[12] = t13*m_knee + t13*m_f2 + I_t2 + (t12*t14 + t14*t11)*m_t2 + t13*m_s2;
  M[13] = t15;
  M[14] = t16;
  M[15] = t2;
  M[16] = t7;
  M[17] = t15;
  M[18] = I_s2 + m_s2*(t17*t18 + t19*t18) + m_f2*(t19*t20 + t20*t17);
  M[19] = t21;
  M[20] = t5;
  M[21] = -t9;
  M[22] = t16;
  M[23] = t21;
  M[24] = I_f2 + 0.25*m_f2*(t4*t4 + t8*t8);
  h[0] = 0.5*t25*m_f2 - m_s2*t26 - s_a2*m_t2*t24*c_t2 - m_knee*s_a2*l_t2*t24;
  h[1] = m_s2*t27 + 0.5*m_f2*t28 + m_knee*c_a2*l_t2*t24 + m_t2*c_a2*t24*c_t2;
  h[2] = 0.5*(s_a2*t28*l_t2 + t25*c_a2*l_t2)*m_f2 + m_s2*(s_a2*l_t2*t27 - t26*c_a2*l_t2);
  h[3] = (s_a22*c_s2*t27 - t26*c_a22*c_s2)*m_s2 + 0.5*m_f2*(l_s2*s_a22*t28 + t25*l_s2*c_a22);
  h[4] = 0.25*(t25*t4 - t28*t8)*m_f2;
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = m_knee*s_a2*l_t2*g + m_s2*s_a2*l_t2*g + s_a2*m_f2*l_t2*g + s_a2*m_t2*c_t2*g;
  N[3] = m_s2*s_a22*c_s2*g + l_s2*s_a22*m_f2*g;
  N[4] = -0.5*m_f2*t8*g;
}

// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq.
// Writes as in the separate kernels. Operations: 123 add, 234 mul, 0 div, 3 calls (360 total).
GAIT_KERNEL void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double I_t2 = p[param::I_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t4 = 1.0 - r_f2;
  const double t14 = l_t2*l_t2;
  const double t18 = c_t2*c_t2;
  const double t22 = c_s2*c_s2;
  const double t24 = l_s2*l_s2;
  const double t26 = qd_b2*qd_b2;
  const double t27 = qd_a22*qd_a22;
  const double t28 = qd_a2*qd_a2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t1 = m_knee*c_a2*l_t2 + m_s2*c_a2*l_t2 + m_t2*c_a2*c_t2 + m_f2*c_a2*l_t2;
  const double c_a22 = cos_of[1];
  const double t2 = l_s2*c_a22*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[2];
  const double t3 = l_f2*r_f2*s_b2;
  const double t5 = l_f2*s_b2*t4;
  const double t6 = t3 - t5;
  const double t7 = 0.5*t6*m_f2;
  const double s_a2 = sin_of[0];
  const double t8 = m_knee*s_a2*l_t2 + s_a2*m_t2*c_t2 + m_s2*s_a2*l_t2 + s_a2*m_f2*l_t2;
  const double s_a22 = sin_of[1];
  const double t9 = m_s2*s_a22*c_s2 + l_s2*s_a22*m_f2;
  const double c_b2 = cos_of[2];
  const double t10 = c_b2*l_f2*r_f2;
  const double t11 = c_b2*l_f2*t4;
  const double t12 = t10 - t11;
  const double t13 = 0.5*m_f2*t12;
  const double t15 = s_a2*s_a2;
  const double t16 = c_a2*c_a2;
  const double t17 = t14*t15 + t16*t14;
  const double t19 = (l_s2*s_a22*s_a2*l_t2 + l_s2*c_a22*c_a2*l_t2)*m_f2 + m_s2*(c_a22*c_a2*l_t2*c_s2 + s_a22*s_a2*l_t2*c_s2);
  const double t20 = 0.5*(t6*c_a2*l_t2 - s_a2*l_t2*t12)*m_f2;
  const double t21 = s_a22*s_a22;
  const double t23 = c_a22*c_a22;
  const double t25 = 0.5*m_f2*(t6*l_s2*c_a22 - l_s2*s_a22*t12);
  const double t29 = t26*t12 - 2.0*l_s2*s_a22*t27 - 2.0*s_a2*l_t2*t28;
  const double t30 = s_a22*c_s2*t27 + s_a2*l_t2*t28;
  const double t31 = c_a2*l_t2*t28 + c_a22*c_s2*t27;
  const double t32 = 2.0*c_a2*l_t2*t28 + 2.0*l_s2*c_a22*t27 + t6*t26;
  const double t33 = s_a2*l_t2;
  const double t34 = c_a2*l_t2;
  const double t35 = l_s2*s_a22;
  const double t36 = l_s2*c_a22;
  const double t37 = s_a2*c_t2;
  const double t38 = c_a2*c_t2;
  const double t39 = s_a22*c_s2;
  const double t40 = c_a22*c_s2;
  const double t41 = 0.5*c_b2*l_f2*r_f2;
  const double t42 = 0.5*c_b2*l_f2*t4;
  const double t43 = 0.5*l_f2*s_b2*t4;
  const double t44 = 0.5*l_f2*r_f2*s_b2;
  const double t45 = c_a2*l_t2*qd_a2;
  const double t46 = s_a2*l_t2*qd_a2;
  const double t47 = l_s2*c_a22*qd_a22;
  const double t48 = l_s2*s_a22*qd_a22;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t7;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t8;
  M[8] = t9;
  M[9] = -t13;
  M[10] = t1;
  M[11] = t8;
  M[12] = t17*m_knee + t17*m_f2 + I_t2 + (t16*t18 + t18*t15)*m_t2 + t17*m_s2;
  M[13] = t19;
  M[14] = t20;
  M[15] = t2;
  M[16] = t9;
  M[17] = t19;
  M[18] = I_s2 + m_s2*(t21*t22 + t23*t22) + m_f2*(t23*t24 + t24*t21);
  M[19] = t25;
  M[20] = t7;
  M[21] = -t13;
  M[22] = t20;
  M[23] = t25;
  M[24] = I_f2 + 0.25*m_f2*(t6*t6 + t12*t12);
  h[0] = 0.5*t29*m_f2 - m_s2*t30 - s_a2*m_t2*t28*c_t2 - m_knee*s_a2*l_t2*t28;
  h[1] = m_s2*t31 + 0.5*m_f2*t32 + m_knee*c_a2*l_t2*t28 + m_t2*c_a2*t28*c_t2;
  h[2] = 0.5*(s_a2*t32*l_t2 + t29*c_a2*l_t2)*m_f2 + m_s2*(s_a2*l_t2*t31 - t30*c_a2*l_t2);
  h[3] = (s_a22*c_s2*t31 - t30*c_a22*c_s2)*m_s2 + 0.5*m_f2*(l_s2*s_a22*t32 + t29*l_s2*c_a22);
  h[4] = 0.25*(t29*t6 - t32*t12)*m_f2;
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = m_knee*s_a2*l_t2*g + m_s2*s_a2*l_t2*g + s_a2*m_f2*l_t2*g + s_a2*m_t2*c_t2*g;
  N[3] = m_s2*s_a22*c_s2*g + l_s2*s_a22*m_f2*g;
  N[4] = -0.5*m_f2*t12*g;
  r[0] = x;
  r[1] = y;
  r[2] = t33 + x;
  r[3] = y - t34;
  r[4] = t33 + x + t35;
  r[5] = y - t36 - t34;
  r[6] = t33 - t10 + x + t35;
  r[7] = y - t3 - t36 - t34;
  r[8] = t33 + x + t11 + t35;
  r[9] = y + t5 - t36 - t34;
  r[10] = t37 + x;
  r[11] = y - t38;
  r[12] = t39 + t33 + x;
  r[13] = y - t40 - t34;
  r[14] = -(t41 - t33 - t42 - x - t35);
  r[15] = t43 - t44 + y - t36 - t34;
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = t45 + qd_x;
  v[3] = qd_y + t46;
  v[4] = t47 + t45 + qd_x;
  v[5] = qd_y + t46 + t48;
  v[6] = qd_b2*l_f2*r_f2*s_b2 + t47 + t45 + qd_x;
  v[7] = qd_y - qd_b2*c_b2*l_f2*r_f2 + t46 + t48;
  v[8] = -(qd_b2*l_f2*s_b2*t4 - t47 - t45 - qd_x);
  v[9] = qd_y + t46 + qd_b2*c_b2*l_f2*t4 + t48;
  v[10] = c_a2*c_t2*qd_a2 + qd_x;
  v[11] = s_a2*c_t2*qd_a2 + qd_y;
  v[12] = c_a22*qd_a22*c_s2 + t45 + qd_x;
  v[13] = qd_y + s_a22*qd_a22*c_s2 + t46;
  v[14] = 0.5*t6*qd_b2 + t47 + t45 + qd_x;
  v[15] = qd_y + t46 - 0.5*qd_b2*t12 + t48;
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
  J[10] = 1.0;
  J[11] = 0.0;
  J[12] = t34;
  J[13] = 0.0;
  J[14] = 0.0;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t33;
  J[18] = 0.0;
  J[19] = 0.0;
  J[20] = 1.0;
  J[21] = 0.0;
  J[22] = t34;
  J[23] = t36;
  J[24] = 0.0;
  J[25] = 0.0;
  J[26] = 1.0;
  J[27] = t33;
  J[28] = t35;
  J[29] = 0.0;
  J[30] = 1.0;
  J[31] = 0.0;
  J[32] = t34;
  J[33] = t36;
  J[34] = t3;
  J[35] = 0.0;
  J[36] = 1.0;
  J[37] = t33;
  J[38] = t35;
  J[39] = -t10;
  J[40] = 1.0;
  J[41] = 0.0;
  J[42] = t34;
  J[43] = t36;
  J[44] = -t5;
  J[45] = 0.0;
  J[46] = 1.0;
  J[47] = t33;
  J[48] = t35;
  J[49] = t11;
  J[50] = 1.0;
  J[51] = 0.0;
  J[52] = t38;
  J[53] = 0.0;
  J[54] = 0.0;
  J[55] = 0.0;
  J[56] = 1.0;
  J[57] = t37;
  J[58] = 0.0;
  J[59] = 0.0;
  J[60] = 1.0;
  J[61] = 0.0;
  J[62] = t34;
  J[63] = t40;
  J[64] = 0.0;
  J[65] = 0.0;
  J[66] = 1.0;
  J[67] = t33;
  J[68] = t39;
  J[69] = 0.0;
  J[70] = 1.0;
  J[71] = 0.0;
  J[72] = t34;
  J[73] = t36;
  J[74] = -(t43 - t44);
  J[75] = 0.0;
  J[76] = 1.0;
  J[77] = t33;
  J[78] = t35;
  J[79] = -(t41 - t42);
  theta[0] = a2 - a22;
  theta[1] = -(a22 - b2);
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = -1.0;
  G[4] = 0.0;
  G[5] = 0.0;
  G[6] = 0.0;
  G[7] = 0.0;
  G[8] = -1.0;
  G[9] = 1.0;
}

// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order).
// Writes as dynamics_terms, with r, v (2 x 2) and J (2 x 2 x 5). Operations: 83 add, 206 mul, 0 div, 3 calls (292 total).
GAIT_KERNEL void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double I_t2 = p[param::I_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t4 = 1.0 - r_f2;
  const double t14 = l_t2*l_t2;
  const double t18 = c_t2*c_t2;
  const double t22 = c_s2*c_s2;
  const double t24 = l_s2*l_s2;
  const double t26 = qd_b2*qd_b2;
  const double t27 = qd_a22*qd_a22;
  const double t28 = qd_a2*qd_a2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t1 = m_knee*c_a2*l_t2 + m_s2*c_a2*l_t2 + m_t2*c_a2*c_t2 + m_f2*c_a2*l_t2;
  const double c_a22 = cos_of[1];
  const double t2 = l_s2*c_a22*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[2];
  const double t3 = l_f2*r_f2*s_b2;
  const double t5 = l_f2*s_b2*t4;
  const double t6 = t3 - t5;
  const double t7 = 0.5*t6*m_f2;
  const double s_a2 = sin_of[0];
  const double t8 = m_knee*s_a2*l_t2 + s_a2*m_t2*c_t2 + m_s2*s_a2*l_t2 + s_a2*m_f2*l_t2;
  const double s_a22 = sin_of[1];
  const double t9 = m_s2*s_a22*c_s2 + l_s2*s_a22*m_f2;
  const double c_b2 = cos_of[2];
  const double t10 = c_b2*l_f2*r_f2;
  const double t11 = c_b2*l_f2*t4;
  const double t12 = t10 - t11;
  const double t13 = 0.5*m_f2*t12;
  const double t15 = s_a2*s_a2;
  const double t16 = c_a2*c_a2;
  const double t17 = t14*t15 + t16*t14;
  const double t19 = (l_s2*s_a22*s_a2*l_t2 + l_s2*c_a22*c_a2*l_t2)*m_f2 + m_s2*(c_a22*c_a2*l_t2*c_s2 + s_a22*s_a2*l_t2*c_s2);
  const double t20 = 0.5*(t6*c_a2*l_t2 - s_a2*l_t2*t12)*m_f2;
  const double t21 = s_a22*s_a22;
  const double t23 = c_a22*c_a22;
  const double t25 = 0.5*m_f2*(t6*l_s2*c_a22 - l_s2*s_a22*t12);
  const double t29 = t26*t12 - 2.0*l_s2*s_a22*t27 - 2.0*s_a2*l_t2*t28;
  const double t30 = s_a22*c_s2*t27 + s_a2*l_t2*t28;
  const double t31 = c_a2*l_t2*t28 + c_a22*c_s2*t27;
  const double t32 = 2.0*c_a2*l_t2*t28 + 2.0*l_s2*c_a22*t27 + t6*t26;
  const double t33 = s_a2*l_t2;
  const double t34 = l_s2*s_a22;
  const double t35 = l_s2*c_a22;
  const double t36 = c_a2*l_t2;
  const double t37 = l_s2*c_a22*qd_a22;
  const double t38 = c_a2*l_t2*qd_a2;
  const double t39 = s_a2*l_t2*qd_a2;
  const double t40 = l_s2*s_a22*qd_a22;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t7;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t8;
  M[8] = t9;
  M[9] = -t13;
  M[10] = t1;
  M[11] = t8;
  M[12] = t17*m_knee + t17*m_f2 + I_t2 + (t16*t18 + t18*t15)*m_t2 + t17*m_s2;
  M[13] = t19;
  M[14] = t20;
  M[15] = t2;
  M[16] = t9;
  M[17] = t19;
  M[18] = I_s2 + m_s2*(t21*t22 + t23*t22) + m_f2*(t23*t24 + t24*t21);
  M[19] = t25;
  M[20] = t7;
  M[21] = -t13;
  M[22] = t20;
  M[23] = t25;
  M[24] = I_f2 + 0.25*m_f2*(t6*t6 + t12*t12);
  h[0] = 0.5*t29*m_f2 - m_s2*t30 - s_a2*m_t2*t28*c_t2 - m_knee*s_a2*l_t2*t28;
  h[1] = m_s2*t31 + 0.5*m_f2*t32 + m_knee*c_a2*l_t2*t28 + m_t2*c_a2*t28*c_t2;
  h[2] = 0.5*(s_a2*t32*l_t2 + t29*c_a2*l_t2)*m_f2 + m_s2*(s_a2*l_t2*t31 - t30*c_a2*l_t2);
  h[3] = (s_a22*c_s2*t31 - t30*c_a22*c_s2)*m_s2 + 0.5*m_f2*(l_s2*s_a22*t32 + t29*l_s2*c_a22);
  h[4] = 0.25*(t29*t6 - t32*t12)*m_f2;
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = m_knee*s_a2*l_t2*g + m_s2*s_a2*l_t2*g + s_a2*m_f2*l_t2*g + s_a2*m_t2*c_t2*g;
  N[3] = m_s2*s_a22*c_s2*g + l_s2*s_a22*m_f2*g;
  N[4] = -0.5*m_f2*t12*g;
  r[0] = t33 - t10 + x + t34;
  r[1] = y - t3 - t35 - t36;
  r[2] = t33 + x + t11 + t34;
  r[3] = y + t5 - t35 - t36;
  v[0] = qd_b2*l_f2*r_f2*s_b2 + t37 + t38 + qd_x;
  v[1] = qd_y - qd_b2*c_b2*l_f2*r_f2 + t39 + t40;
  v[2] = -(qd_b2*l_f2*s_b2*t4 - t37 - t38 - qd_x);
  v[3] = qd_y + t39 + qd_b2*c_b2*l_f2*t4 + t40;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = t36;
  J[3] = t35;
  J[4] = t3;
  J[5] = 0.0;
  J[6] = 1.0;
  J[7] = t33;
  J[8] = t34;
  J[9] = -t10;
  J[10] = 1.0;
  J[11] = 0.0;
  J[12] = t36;
  J[13] = t35;
  J[14] = -t5;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t33;
  J[18] = t34;
  J[19] = t11;
  theta[0] = a2 - a22;
  theta[1] = -(a22 - b2);
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = -1.0;
  G[4] = 0.0;
  G[5] = 0.0;
  G[6] = 0.0;
  G[7] = 0.0;
  G[8] = -1.0;
  G[9] = 1.0;
}

// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills).
// Writes dMa, dh_dq, dh_dqd, dN (5 x 5), dPhimu (5 x 5), dPhib, dcb_dq, dcb_dqd (0 x 5), Hr (8 x 2 x 5 x 5), Hl (0 x 5 x 5), HG (2 x 5 x 5). Operations: 90 add, 441 mul, 0 div, 3 calls (534 total).
GAIT_KERNEL void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double qd_a2 = qd[coord::a2];
  const double qd_a22 = qd[coord::a22];
  const double qd_b2 = qd[coord::b2];
  const double a_x = a[coord::x];
  const double a_y = a[coord::y];
  const double a_a2 = a[coord::a2];
  const double a_a22 = a[coord::a22];
  const double a_b2 = a[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double m_knee = p[param::m_knee];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  (void)b;
  (void)mu;
  (void)dPhimu;
  (void)dPhib;
  (void)dcb_dq;
  (void)dcb_dqd;
  (void)Hl;
  (void)HG;
  const double t3 = 1.0 - r_f2;
  const double t20 = qd_a2*qd_a2;
  const double t21 = qd_a22*qd_a22;
  const double t22 = qd_b2*qd_b2;
  const double t25 = l_t2*l_t2;
  const double t31 = c_s2*c_s2;
  const double t33 = l_s2*l_s2;
  // The sines and cosines of 3 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[3] = {a2, a22, b2};
  double sin_of[3], cos_of[3];
  sincos_batch<3>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[0];
  const double t0 = m_knee*s_a2*l_t2 + s_a2*m_t2*c_t2 + m_s2*s_a2*l_t2 + s_a2*m_f2*l_t2;
  const double s_a22 = sin_of[1];
  const double t1 = m_s2*s_a22*c_s2 + l_s2*s_a22*m_f2;
  const double c_b2 = cos_of[2];
  const double t2 = c_b2*l_f2*r_f2;
  const double t4 = c_b2*l_f2*t3;
  const double t5 = t2 - t4;
  const double c_a2 = cos_of[0];
  const double t6 = m_knee*c_a2*l_t2 + m_s2*c_a2*l_t2 + m_t2*c_a2*c_t2 + m_f2*c_a2*l_t2;
  const double c_a22 = cos_of[1];
  const double t7 = l_s2*c_a22*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[2];
  const double t8 = l_f2*r_f2*s_b2;
  const double t9 = l_f2*s_b2*t3;
  const double t10 = t8 - t9;
  const double t11 = t10*s_a2*l_t2 + c_a2*l_t2*t5;
  const double t12 = 0.5*t11*a_b2*m_f2;
  const double t13 = m_f2*(l_s2*s_a2*c_a22*l_t2 - l_s2*s_a22*c_a2*l_t2) - m_s2*(s_a22*c_a2*l_t2*c_s2 - s_a2*c_a22*l_t2*c_s2);
  const double t14 = t13*a_a22;
  const double t15 = t13*a_a2;
  const double t16 = t10*l_s2*s_a22 + l_s2*c_a22*t5;
  const double t17 = 0.5*t16*a_b2*m_f2;
  const double t18 = 0.5*t11*m_f2*a_a2;
  const double t19 = 0.5*t16*m_f2*a_a22;
  const double t23 = t22*t5 - 2.0*l_s2*s_a22*t21 - 2.0*s_a2*l_t2*t20;
  const double t24 = c_a2*c_a2;
  const double t26 = s_a2*s_a2;
  const double t27 = 2.0*c_a2*l_t2*t20 + 2.0*l_s2*c_a22*t21 + t10*t22;
  const double t28 = s_a22*c_s2*t21 + s_a2*l_t2*t20;
  const double t29 = c_a2*l_t2*t20 + c_a22*c_s2*t21;
  const double t30 = s_a22*s_a22;
  const double t32 = c_a22*c_a22;
  const double t34 = s_a2*l_t2;
  const double t35 = c_a2*l_t2;
  const double t36 = l_s2*s_a22;
  const double t37 = l_s2*c_a22;
  dMa[2] = -t0*a_a2;
  dMa[3] = -t1*a_a22;
  dMa[4] = 0.5*a_b2*m_f2*t5;
  dMa[7] = t6*a_a2;
  dMa[8] = t7*a_a22;
  dMa[9] = 0.5*t10*a_b2*m_f2;
  dMa[12] = -(t0*a_x - t6*a_y + t12 + t14);
  dMa[13] = t14;
  dMa[14] = t12;
  dMa[17] = -t15;
  dMa[18] = t15 - t17 + t7*a_y - t1*a_x;
  dMa[19] = t17;
  dMa[22] = -t18;
  dMa[23] = -t19;
  dMa[24] = t18 + t19 + 0.5*t10*a_y*m_f2 + 0.5*m_f2*a_x*t5;
  dh_dq[2] = -(m_s2*c_a2*l_t2*t20 + m_f2*c_a2*l_t2*t20 + m_knee*c_a2*l_t2*t20 + m_t2*c_a2*t20*c_t2);
  dh_dq[3] = -(m_s2*c_a22*c_s2*t21 + l_s2*c_a22*m_f2*t21);
  dh_dq[4] = -0.5*t10*t22*m_f2;
  dh_dq[7] = -(s_a2*m_f2*l_t2*t20 + m_s2*s_a2*l_t2*t20 + s_a2*m_t2*t20*c_t2 + m_knee*s_a2*l_t2*t20);
  dh_dq[8] = -(l_s2*s_a22*m_f2*t21 + m_s2*s_a22*c_s2*t21);
  dh_dq[9] = 0.5*t22*m_f2*t5;
  dh_dq[12] = -(0.5*m_f2*(t23*s_a2*l_t2 + 2.0*t24*t25*t20 + 2.0*t25*t26*t20 - c_a2*t27*l_t2) + m_s2*(t24*t25*t20 - t28*s_a2*l_t2 - c_a2*l_t2*t29 + t25*t26*t20));
  dh_dq[13] = -(m_s2*(c_a22*c_a2*l_t2*c_s2*t21 + s_a22*s_a2*l_t2*c_s2*t21) + (l_s2*c_a22*c_a2*l_t2*t21 + l_s2*s_a22*s_a2*l_t2*t21)*m_f2);
  dh_dq[14] = -0.5*m_f2*(t10*t22*c_a2*l_t2 - s_a2*t22*l_t2*t5);
  dh_dq[17] = -((l_s2*s_a22*s_a2*l_t2*t20 + l_s2*c_a22*c_a2*l_t2*t20)*m_f2 + m_s2*(s_a22*s_a2*l_t2*t20*c_s2 + c_a22*c_a2*l_t2*t20*c_s2));
  dh_dq[18] = (c_a22*c_s2*t29 - t30*t31*t21 - t32*t31*t21 + t28*s_a22*c_s2)*m_s2 - 0.5*(2.0*t33*t30*t21 + t23*l_s2*s_a22 - l_s2*c_a22*t27 + 2.0*t32*t33*t21)*m_f2;
  dh_dq[19] = 0.5*(l_s2*s_a22*t22*t5 - t10*l_s2*c_a22*t22)*m_f2;
  dh_dq[22] = 0.5*m_f2*(s_a2*l_t2*t20*t5 - t10*c_a2*l_t2*t20);
  dh_dq[23] = 0.5*(l_s2*s_a22*t21*t5 - t10*l_s2*c_a22*t21)*m_f2;
  dh_dq[24] = 0.25*m_f2*(t23*t5 + t10*t27 - (t10*t10)*t22 - t22*(t5*t5));
  dh_dqd[2] = -(2.0*m_s2*s_a2*l_t2*qd_a2 + 2.0*m_knee*s_a2*l_t2*qd_a2 + 2.0*s_a2*m_f2*l_t2*qd_a2 + 2.0*s_a2*m_t2*c_t2*qd_a2);
  dh_dqd[3] = -(2.0*m_s2*s_a22*qd_a22*c_s2 + 2.0*l_s2*s_a22*qd_a22*m_f2);
  dh_dqd[4] = qd_b2*m_f2*t5;
  dh_dqd[7] = 2.0*m_s2*c_a2*l_t2*qd_a2 + 2.0*m_t2*c_a2*c_t2*qd_a2 + 2.0*m_f2*c_a2*l_t2*qd_a2 + 2.0*m_knee*c_a2*l_t2*qd_a2;
  dh_dqd[8] = 2.0*m_s2*c_a22*qd_a22*c_s2 + 2.0*l_s2*c_a22*qd_a22*m_f2;
  dh_dqd[9] = t10*qd_b2*m_f2;
  dh_dqd[13] = -(2.0*m_s2*(s_a22*qd_a22*c_a2*l_t2*c_s2 - s_a2*c_a22*qd_a22*l_t2*c_s2) + 2.0*(l_s2*s_a22*qd_a22*c_a2*l_t2 - l_s2*s_a2*c_a22*qd_a22*l_t2)*m_f2);
  dh_dqd[14] = (t10*qd_b2*s_a2*l_t2 + qd_b2*c_a2*l_t2*t5)*m_f2;
  dh_dqd[17] = -(2.0*m_s2*(s_a2*c_a22*l_t2*c_s2*qd_a2 - s_a22*c_a2*l_t2*c_s2*qd_a2) - 2.0*(l_s2*s_a22*c_a2*l_t2*qd_a2 - l_s2*s_a2*c_a22*l_t2*qd_a2)*m_f2);
  dh_dqd[19] = (qd_b2*l_s2*c_a22*t5 + t10*qd_b2*l_s2*s_a22)*m_f2;
  dh_dqd[22] = -m_f2*(c_a2*l_t2*t5*qd_a2 + t10*s_a2*l_t2*qd_a2);
  dh_dqd[23] = -(t10*l_s2*s_a22*qd_a22 + l_s2*c_a22*qd_a22*t5)*m_f2;
  dN[12] = m_t2*c_a2*c_t2*g + m_f2*c_a2*l_t2*g + m_knee*c_a2*l_t2*g + m_s2*c_a2*l_t2*g;
  dN[18] = m_s2*c_a22*c_s2*g + l_s2*c_a22*m_f2*g;
  dN[24] = 0.5*t10*m_f2*g;
  Hr[62] = -t34;
  Hr[87] = t35;
  Hr[112] = -t34;
  Hr[118] = -t36;
  Hr[137] = t35;
  Hr[143] = t37;
  Hr[162] = -t34;
  Hr[168] = -t36;
  Hr[174] = t2;
  Hr[187] = t35;
  Hr[193] = t37;
  Hr[199] = t8;
  Hr[212] = -t34;
  Hr[218] = -t36;
  Hr[224] = -t4;
  Hr[237] = t35;
  Hr[243] = t37;
  Hr[249] = -t9;
  Hr[262] = -s_a2*c_t2;
  Hr[287] = c_a2*c_t2;
  Hr[312] = -t34;
  Hr[318] = -s_a22*c_s2;
  Hr[337] = t35;
  Hr[343] = c_a22*c_s2;
  Hr[362] = -t34;
  Hr[368] = -t36;
  Hr[374] = 0.5*c_b2*l_f2*r_f2 - 0.5*c_b2*l_f2*t3;
  Hr[387] = t35;
  Hr[393] = t37;
  Hr[399] = -(0.5*l_f2*s_b2*t3 - 0.5*l_f2*r_f2*s_b2);
}

namespace {
const char* const coord_names[] = {"x", "y", "a2", "a22", "b2"};
const char* const param_names[] = {"g", "l_t2", "m_t2", "c_t2", "I_t2", "m_knee", "l_s2", "m_s2", "c_s2", "I_s2", "l_f2", "r_f2", "m_f2", "I_f2"};
const char* const param_units[] = {"m/s^2", "m", "kg", "m", "kg m^2", "kg", "m", "kg", "m", "kg m^2", "m", "1", "kg", "kg m^2"};
const double param_defaults[] = {9.8100000000000005, 0.40000000000000002, 1, 0.29999999999999999, 0.01, 0.90969999999999995, 0.46000000000000002, 0.5, 0.23000000000000001, 0.0040600000000000002, 0.26600000000000001, 0.25, 0.59999999999999998, 0.0035400000000000002};
const char* const point_names[] = {"H", "knee2", "ankle2", "heel2", "toe2", "socket_com", "pylon_com", "foot2_com"};
const char* const force_names[] = {nullptr};
const char* const joint_names[] = {"knee2", "ankle2"};
const char* const constraint_names[] = {nullptr};
const char* const body_names[] = {"socket", "knee_housing", "pylon", "prosthetic_foot"};
const char* const body_subsystems[] = {"prosthesis", "prosthesis", "prosthesis", "prosthesis"};
const char* const assembly_unknowns[] = {nullptr};
const char* const passive_element_names[] = {"knee2_hydraulic", "ankle2_spring"};
const char* const passive_element_laws[] = {"joint_spring", "joint_spring"};
const char* const passive_element_targets[] = {"knee2", "ankle2"};
const int passive_element_offsets[] = {0, 7, 15};
const char* const passive_element_fields[] = {"stiffness", "damping", "neutral", "lower", "stop_stiffness", "stop_damping", "stop_damping_depth", "stiffness", "damping", "neutral", "lower", "upper", "stop_stiffness", "stop_damping", "stop_damping_depth"};
const char* const passive_element_parameters[] = {"knee_stiffness", "knee_damping", "knee_neutral", "knee_stop_angle", "knee_stop_stiffness", "knee_stop_damping", "stop_damping_depth", "ankle_stiffness", "ankle_damping", "ankle_neutral", "ankle_range_lower", "ankle_range_upper", "ankle_stop_stiffness", "ankle_stop_damping", "stop_damping_depth"};
const char* const segment_points[] = {"H", "knee2", "knee2", "ankle2", "heel2", "toe2"};
const char* const foot_points[] = {"heel2", "toe2"};
}  // namespace

const ModelDescriptor descriptor = {
    "prosthesis_single_axis", "models/prosthesis_single_axis.yaml", false,
    n_coords, n_params, n_constraints, n_points, n_forces, n_joints, 4,
    coord_names, param_names, param_units, param_defaults, point_names, force_names, joint_names,
    constraint_names, body_names, body_subsystems,
    mass_matrix, bias_forces, gravity_forces, constraint_residual, constraint_jacobian, constraint_bias,
    point_positions, point_velocities, point_jacobians, force_lengths, force_gradients, joint_angles,
    joint_gradients, energies, equations_of_motion, dynamics_terms, rhs_terms, jacobian_terms,
    0, assembly_unknowns, assembly_guess, assembly_branch,
    2, passive_element_names, passive_element_laws, passive_element_targets,
    passive_element_offsets, passive_element_fields, passive_element_parameters,
    3, segment_points, 2, foot_points, "knee_stiffness", "knee_damping"};

}  // namespace prosthesis_single_axis
}  // namespace gait_generated
