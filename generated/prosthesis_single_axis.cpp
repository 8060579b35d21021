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
// Writes M (5 x 5). Operations: 37 add, 77 mul, 0 div, 5 calls (119 total).
GAIT_KERNEL void mass_matrix(const double* q, const double* p, double* M) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double I_t2 = p[param::I_t2];
  const double m_knee = p[param::m_knee];
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t1 = 0.5*3.1415926535897931;
  const double t2 = a2 - t1;
  const double t5 = t1 + a22;
  const double t8 = 1.0 - r_f2;
  const double t18 = c_t2*c_t2;
  const double t21 = c_s2*c_s2;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t2, a2, a22, t5, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[1];
  const double t3 = cos_of[0]*knee_alignment_offset + c_a2*l_t2;
  const double t4 = t3*m_s2 + t3*m_knee + m_t2*c_a2*c_t2 + t3*m_f2;
  const double c_a22 = cos_of[2];
  const double t6 = l_s2*c_a22 + cos_of[3]*knee_alignment_offset;
  const double t7 = t6*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[4];
  const double t9 = l_f2*r_f2*s_b2 - l_f2*s_b2*t8;
  const double t10 = 0.5*t9*m_f2;
  const double s_a2 = sin_of[1];
  const double t11 = knee_alignment_offset*sin_of[0] + s_a2*l_t2;
  const double t12 = m_knee*t11 + s_a2*m_t2*c_t2 + t11*m_f2 + m_s2*t11;
  const double s_a22 = sin_of[2];
  const double t13 = l_s2*s_a22 + knee_alignment_offset*sin_of[3];
  const double t14 = m_f2*t13 + m_s2*s_a22*c_s2;
  const double c_b2 = cos_of[4];
  const double t15 = c_b2*l_f2*r_f2 - c_b2*l_f2*t8;
  const double t16 = 0.5*m_f2*t15;
  const double t17 = t3*t3 + t11*t11;
  const double t19 = (t3*t6 + t11*t13)*m_f2 + m_s2*(t3*c_a22*c_s2 + t11*s_a22*c_s2);
  const double t20 = 0.5*(t3*t9 - t11*t15)*m_f2;
  const double t22 = 0.5*m_f2*(t13*t15 - t9*t6);
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t4;
  M[3] = t7;
  M[4] = t10;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t12;
  M[8] = t14;
  M[9] = -t16;
  M[10] = t4;
  M[11] = t12;
  M[12] = I_t2 + t17*m_s2 + ((c_a2*c_a2)*t18 + t18*(s_a2*s_a2))*m_t2 + m_knee*t17 + t17*m_f2;
  M[13] = t19;
  M[14] = t20;
  M[15] = t7;
  M[16] = t14;
  M[17] = t19;
  M[18] = I_s2 + m_s2*((s_a22*s_a22)*t21 + (c_a22*c_a22)*t21) + (t6*t6 + t13*t13)*m_f2;
  M[19] = -t22;
  M[20] = t10;
  M[21] = -t16;
  M[22] = t20;
  M[23] = -t22;
  M[24] = I_f2 + 0.25*m_f2*(t9*t9 + t15*t15);
}

// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces.
// Writes h (5). Operations: 28 add, 72 mul, 0 div, 5 calls (105 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double t0 = 0.5*3.1415926535897931;
  const double t1 = a2 - t0;
  const double t3 = qd_a2*qd_a2;
  const double t4 = qd_b2*qd_b2;
  const double t5 = 1.0 - r_f2;
  const double t7 = t0 + a22;
  const double t9 = qd_a22*qd_a22;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t1, a2, b2, a22, t7};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[1];
  const double t2 = knee_alignment_offset*sin_of[0] + s_a2*l_t2;
  const double c_b2 = cos_of[2];
  const double t6 = c_b2*l_f2*r_f2 - c_b2*l_f2*t5;
  const double s_a22 = sin_of[3];
  const double t8 = l_s2*s_a22 + knee_alignment_offset*sin_of[4];
  const double t10 = t4*t6 - 2.0*t8*t9 - 2.0*t2*t3;
  const double t11 = s_a22*c_s2*t9 + t2*t3;
  const double c_a22 = cos_of[3];
  const double t12 = l_s2*c_a22 + cos_of[4]*knee_alignment_offset;
  const double c_a2 = cos_of[1];
  const double t13 = cos_of[0]*knee_alignment_offset + c_a2*l_t2;
  const double s_b2 = sin_of[2];
  const double t14 = l_f2*r_f2*s_b2 - l_f2*s_b2*t5;
  const double t15 = 2.0*t12*t9 + 2.0*t13*t3 + t14*t4;
  const double t16 = t13*t3 + c_a22*c_s2*t9;
  h[0] = -(m_knee*t2*t3 - 0.5*m_f2*t10 + m_s2*t11 + s_a2*m_t2*t3*c_t2);
  h[1] = 0.5*t15*m_f2 + m_s2*t16 + t13*m_knee*t3 + m_t2*c_a2*t3*c_t2;
  h[2] = 0.5*m_f2*(t15*t2 + t13*t10) - m_s2*(t13*t11 - t2*t16);
  h[3] = 0.5*(t12*t10 + t15*t8)*m_f2 - m_s2*(c_a22*t11*c_s2 - s_a22*t16*c_s2);
  h[4] = 0.25*(t14*t10 - t15*t6)*m_f2;
}

// N(q) = dV/dq.
// Writes N (5). Operations: 13 add, 30 mul, 0 div, 5 calls (48 total).
GAIT_KERNEL void gravity_forces(const double* q, const double* p, double* N) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double g = p[param::g];
  const double l_t2 = p[param::l_t2];
  const double m_t2 = p[param::m_t2];
  const double c_t2 = p[param::c_t2];
  const double m_knee = p[param::m_knee];
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double t0 = 0.5*3.1415926535897931;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {a2 - t0, a2, a22, t0 + a22, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[1];
  const double t1 = knee_alignment_offset*sin_of[0] + s_a2*l_t2;
  const double s_a22 = sin_of[2];
  const double c_b2 = cos_of[4];
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = t1*m_f2*g + m_s2*t1*g + s_a2*m_t2*c_t2*g + m_knee*t1*g;
  N[3] = m_f2*(l_s2*s_a22 + knee_alignment_offset*sin_of[3])*g + m_s2*s_a22*c_s2*g;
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
// Writes r (10 x 2). Operations: 63 add, 33 mul, 0 div, 5 calls (101 total).
GAIT_KERNEL void point_positions(const double* q, const double* p, double* r) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double c_t2 = p[param::c_t2];
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double t2 = 0.5*3.1415926535897931;
  const double t3 = a2 - t2;
  const double t8 = t2 + a22;
  const double t11 = 1.0 - r_f2;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {a2, t3, a22, t8, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[0];
  const double t0 = s_a2*l_t2;
  const double c_a2 = cos_of[0];
  const double t1 = c_a2*l_t2;
  const double t4 = knee_alignment_offset*sin_of[1];
  const double t5 = cos_of[1]*knee_alignment_offset;
  const double s_a22 = sin_of[2];
  const double t6 = l_s2*s_a22;
  const double c_a22 = cos_of[2];
  const double t7 = l_s2*c_a22;
  const double t9 = knee_alignment_offset*sin_of[3];
  const double t10 = cos_of[3]*knee_alignment_offset;
  const double c_b2 = cos_of[4];
  const double s_b2 = sin_of[4];
  r[0] = x;
  r[1] = y;
  r[2] = t0 + x;
  r[3] = y - t1;
  r[4] = t4 + t0 + x;
  r[5] = y - t5 - t1;
  r[6] = t4 + t0 + x + t6;
  r[7] = y - t7 - t5 - t1;
  r[8] = t4 + t0 + x + t6 + t9;
  r[9] = y - t7 - t5 - t10 - t1;
  r[10] = t4 + t0 - c_b2*l_f2*r_f2 + x + t6 + t9;
  r[11] = y - l_f2*r_f2*s_b2 - t7 - t5 - t10 - t1;
  r[12] = t4 + t0 + x + c_b2*l_f2*t11 + t6 + t9;
  r[13] = y + l_f2*s_b2*t11 - t7 - t5 - t10 - t1;
  r[14] = s_a2*c_t2 + x;
  r[15] = y - c_a2*c_t2;
  r[16] = t4 + s_a22*c_s2 + t0 + x;
  r[17] = y - c_a22*c_s2 - t5 - t1;
  r[18] = t4 - 0.5*c_b2*l_f2*r_f2 + t0 + 0.5*c_b2*l_f2*t11 + x + t6 + t9;
  r[19] = 0.5*l_f2*s_b2*t11 - 0.5*l_f2*r_f2*s_b2 + y - t7 - t5 - t10 - t1;
}

// velocities of the named points.
// Writes v (10 x 2). Operations: 45 add, 53 mul, 0 div, 5 calls (103 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double t0 = 0.5*3.1415926535897931;
  const double t1 = a2 - t0;
  const double t4 = t0 + a22;
  const double t7 = 1.0 - r_f2;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {a2, t1, a22, t4, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double s_a2 = sin_of[0];
  const double t2 = (cos_of[1]*knee_alignment_offset + c_a2*l_t2)*qd_a2;
  const double t3 = (knee_alignment_offset*sin_of[1] + s_a2*l_t2)*qd_a2;
  const double c_a22 = cos_of[2];
  const double s_a22 = sin_of[2];
  const double t5 = (l_s2*c_a22 + cos_of[3]*knee_alignment_offset)*qd_a22;
  const double t6 = qd_a22*(l_s2*s_a22 + knee_alignment_offset*sin_of[3]);
  const double s_b2 = sin_of[4];
  const double c_b2 = cos_of[4];
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = c_a2*l_t2*qd_a2 + qd_x;
  v[3] = qd_y + s_a2*l_t2*qd_a2;
  v[4] = t2 + qd_x;
  v[5] = qd_y + t3;
  v[6] = t2 + l_s2*c_a22*qd_a22 + qd_x;
  v[7] = qd_y + t3 + l_s2*s_a22*qd_a22;
  v[8] = t5 + t2 + qd_x;
  v[9] = qd_y + t6 + t3;
  v[10] = t5 + t2 + qd_b2*l_f2*r_f2*s_b2 + qd_x;
  v[11] = qd_y - qd_b2*c_b2*l_f2*r_f2 + t6 + t3;
  v[12] = t5 + t2 - qd_b2*l_f2*s_b2*t7 + qd_x;
  v[13] = qd_y + t6 + qd_b2*c_b2*l_f2*t7 + t3;
  v[14] = c_a2*c_t2*qd_a2 + qd_x;
  v[15] = s_a2*c_t2*qd_a2 + qd_y;
  v[16] = t2 + c_a22*qd_a22*c_s2 + qd_x;
  v[17] = qd_y + s_a22*qd_a22*c_s2 + t3;
  v[18] = t5 + t2 + 0.5*(l_f2*r_f2*s_b2 - l_f2*s_b2*t7)*qd_b2 + qd_x;
  v[19] = qd_y + t6 + t3 - 0.5*qd_b2*(c_b2*l_f2*r_f2 - c_b2*l_f2*t7);
}

// d r / d q of the named points.
// Writes J (10 x 2 x 5). Operations: 9 add, 33 mul, 0 div, 5 calls (47 total).
GAIT_KERNEL void point_jacobians(const double* q, const double* p, double* J) {
  const double a2 = q[coord::a2];
  const double a22 = q[coord::a22];
  const double b2 = q[coord::b2];
  const double l_t2 = p[param::l_t2];
  const double c_t2 = p[param::c_t2];
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double c_s2 = p[param::c_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double t2 = 0.5*3.1415926535897931;
  const double t3 = a2 - t2;
  const double t8 = t2 + a22;
  const double t11 = 1.0 - r_f2;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {a2, t3, a22, t8, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[0];
  const double t0 = c_a2*l_t2;
  const double s_a2 = sin_of[0];
  const double t1 = s_a2*l_t2;
  const double t4 = cos_of[1]*knee_alignment_offset + t0;
  const double t5 = knee_alignment_offset*sin_of[1] + t1;
  const double c_a22 = cos_of[2];
  const double t6 = l_s2*c_a22;
  const double s_a22 = sin_of[2];
  const double t7 = l_s2*s_a22;
  const double t9 = t6 + cos_of[3]*knee_alignment_offset;
  const double t10 = t7 + knee_alignment_offset*sin_of[3];
  const double s_b2 = sin_of[4];
  const double c_b2 = cos_of[4];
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
  J[22] = t4;
  J[23] = 0.0;
  J[24] = 0.0;
  J[25] = 0.0;
  J[26] = 1.0;
  J[27] = t5;
  J[28] = 0.0;
  J[29] = 0.0;
  J[30] = 1.0;
  J[31] = 0.0;
  J[32] = t4;
  J[33] = t6;
  J[34] = 0.0;
  J[35] = 0.0;
  J[36] = 1.0;
  J[37] = t5;
  J[38] = t7;
  J[39] = 0.0;
  J[40] = 1.0;
  J[41] = 0.0;
  J[42] = t4;
  J[43] = t9;
  J[44] = 0.0;
  J[45] = 0.0;
  J[46] = 1.0;
  J[47] = t5;
  J[48] = t10;
  J[49] = 0.0;
  J[50] = 1.0;
  J[51] = 0.0;
  J[52] = t4;
  J[53] = t9;
  J[54] = l_f2*r_f2*s_b2;
  J[55] = 0.0;
  J[56] = 1.0;
  J[57] = t5;
  J[58] = t10;
  J[59] = -c_b2*l_f2*r_f2;
  J[60] = 1.0;
  J[61] = 0.0;
  J[62] = t4;
  J[63] = t9;
  J[64] = -l_f2*s_b2*t11;
  J[65] = 0.0;
  J[66] = 1.0;
  J[67] = t5;
  J[68] = t10;
  J[69] = c_b2*l_f2*t11;
  J[70] = 1.0;
  J[71] = 0.0;
  J[72] = c_a2*c_t2;
  J[73] = 0.0;
  J[74] = 0.0;
  J[75] = 0.0;
  J[76] = 1.0;
  J[77] = s_a2*c_t2;
  J[78] = 0.0;
  J[79] = 0.0;
  J[80] = 1.0;
  J[81] = 0.0;
  J[82] = t4;
  J[83] = c_a22*c_s2;
  J[84] = 0.0;
  J[85] = 0.0;
  J[86] = 1.0;
  J[87] = t5;
  J[88] = s_a22*c_s2;
  J[89] = 0.0;
  J[90] = 1.0;
  J[91] = 0.0;
  J[92] = t4;
  J[93] = t9;
  J[94] = -(0.5*l_f2*s_b2*t11 - 0.5*l_f2*r_f2*s_b2);
  J[95] = 0.0;
  J[96] = 1.0;
  J[97] = t5;
  J[98] = t10;
  J[99] = -(0.5*c_b2*l_f2*r_f2 - 0.5*c_b2*l_f2*t11);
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
// Writes T (1), V (1). Operations: 48 add, 84 mul, 0 div, 5 calls (137 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = 0.5*3.1415926535897931;
  const double t1 = a2 - t0;
  const double t15 = t0 + a22;
  const double t16 = 1.0 - r_f2;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t1, a2, a22, t15, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[1];
  const double t2 = knee_alignment_offset*sin_of[0] + s_a2*l_t2;
  const double t3 = t2*qd_a2;
  const double t4 = qd_y + t3;
  const double t5 = cos_of[0];
  const double t6 = t5*knee_alignment_offset;
  const double c_a2 = cos_of[1];
  const double t7 = c_a2*l_t2;
  const double t8 = t6 + t7;
  const double t9 = t8*qd_a2;
  const double t10 = t9 + qd_x;
  const double t11 = c_a2*c_t2*qd_a2 + qd_x;
  const double t12 = s_a2*c_t2*qd_a2 + qd_y;
  const double s_a22 = sin_of[2];
  const double t13 = qd_y + s_a22*qd_a22*c_s2 + t3;
  const double c_a22 = cos_of[2];
  const double t14 = t9 + c_a22*qd_a22*c_s2 + qd_x;
  const double c_b2 = cos_of[4];
  const double t17 = 2.0*qd_a22*(l_s2*s_a22 + knee_alignment_offset*sin_of[3]) + 2.0*qd_y - qd_b2*(c_b2*l_f2*r_f2 - c_b2*l_f2*t16) + 2.0*t2*qd_a2;
  const double t18 = cos_of[3];
  const double s_b2 = sin_of[4];
  const double t19 = l_f2*r_f2*s_b2;
  const double t20 = l_f2*s_b2*t16;
  const double t21 = 2.0*(l_s2*c_a22 + t18*knee_alignment_offset)*qd_a22 + (t19 - t20)*qd_b2 + 2.0*t8*qd_a2 + 2.0*qd_x;
  T[0] = 0.5*m_knee*(t4*t4 + t10*t10) + 0.5*m_t2*(t11*t11 + t12*t12) + 0.5*I_f2*(qd_b2*qd_b2) + 0.5*m_s2*(t13*t13 + t14*t14) + 0.5*I_t2*(qd_a2*qd_a2) + 0.125*(t17*t17 + t21*t21)*m_f2 + 0.5*I_s2*(qd_a22*qd_a22);
  V[0] = m_t2*(y - c_a2*c_t2)*g - 0.5*m_f2*(2.0*c_a2*l_t2 - 2.0*y + t19 - t20 + 2.0*l_s2*c_a22 + 2.0*t18*knee_alignment_offset + 2.0*t5*knee_alignment_offset)*g + (y - c_a22*c_s2 - t6 - t7)*m_s2*g + (y - t6 - t7)*m_knee*g;
}

// M, h = C qd and N together.
// Writes M (5 x 5), h (5), N (5). Operations: 63 add, 153 mul, 0 div, 5 calls (221 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t1 = 0.5*3.1415926535897931;
  const double t2 = a2 - t1;
  const double t5 = t1 + a22;
  const double t8 = 1.0 - r_f2;
  const double t18 = c_t2*c_t2;
  const double t21 = c_s2*c_s2;
  const double t23 = qd_a2*qd_a2;
  const double t24 = qd_b2*qd_b2;
  const double t25 = qd_a22*qd_a22;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t2, a2, a22, t5, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double c_a2 = cos_of[1];
  const double t3 = cos_of[0]*knee_alignment_offset + c_a2*l_t2;
  const double t4 = t3*m_s2 + t3*m_knee + m_t2*c_a2*c_t2 + t3*m_f2;
  const double c_a22 = cos_of[2];
  const double t6 = l_s2*c_a22 + cos_of[3]*knee_alignment_offset;
  const double t7 = t6*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[4];
  const double t9 = l_f2*r_f2*s_b2 - l_f2*s_b2*t8;
  const double t10 = 0.5*t9*m_f2;
  const double s_a2 = sin_of[1];
  const double t11 = knee_alignment_offset*sin_of[0] + s_a2*l_t2;
  const double t12 = m_knee*t11 + s_a2*m_t2*c_t2 + t11*m_f2 + m_s2*t11;
  const double s_a22 = sin_of[2];
  const double t13 = l_s2*s_a22 + knee_alignment_offset*sin_of[3];
  const double t14 = m_f2*t13 + m_s2*s_a22*c_s2;
  const double c_b2 = cos_of[4];
  const double t15 = c_b2*l_f2*r_f2 - c_b2*l_f2*t8;
  const double t16 = 0.5*m_f2*t15;
  const double t17 = t3*t3 + t11*t11;
  const double t19 = (t3*t6 + t11*t13)*m_f2 + m_s2*(t3*c_a22*c_s2 + t11*s_a22*c_s2);
  const double t20 = 0.5*(t3*t9 - t11*t15)*m_f2;
  const double t22 = 0.5*m_f2*(t13*t15 - t9*t6);
  const double t26 = t24*t15 - 2.0*t13*t25 - 2.0*t11*t23;
  const double t27 = s_a22*c_s2*t25 + t11*t23;
  const double t28 = 2.0*t6*t25 + 2.0*t3*t23 + t9*t24;
  const double t29 = t3*t23 + c_a22*c_s2*t25;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t4;
  M[3] = t7;
  M[4] = t10;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t12;
  M[8] = t14;
  M[9] = -t16;
  M[10] = t4;
  M[11] = t12;
  M[12] = I_t2 + t17*m_s2 + ((c_a2*c_a2)*t18 + t18*(s_a2*s_a2))*m_t2 + m_knee*t17 + t17*m_f2;
  M[13] = t19;
  M[14] = t20;
  M[15] = t7;
  M[16] = t14;
  M[17] = t19;
  M[18] = I_s2 + m_s2*((s_a22*s_a22)*t21 + (c_a22*c_a22)*t21) + (t6*t6 + t13*t13)*m_f2;
  M[19] = -t22;
  M[20] = t10;
  M[21] = -t16;
  M[22] = t20;
  M[23] = -t22;
  M[24] = I_f2 + 0.25*m_f2*(t9*t9 + t15*t15);
  h[0] = -(m_knee*t11*t23 - 0.5*m_f2*t26 + m_s2*t27 + s_a2*m_t2*t23*c_t2);
  h[1] = 0.5*t28*m_f2 + m_s2*t29 + t3*m_knee*t23 + m_t2*c_a2*t23*c_t2;
  h[2] = 0.5*m_f2*(t28*t11 + t3*t26) - m_s2*(t3*t27 - t11*t29);
  h[3] = 0.5*(t6*t26 + t28*t13)*m_f2 - m_s2*(c_a22*t27*c_s2 - s_a22*t29*c_s2);
  h[4] = 0.25*(t9*t26 - t28*t15)*m_f2;
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = t11*m_f2*g + m_s2*t11*g + s_a2*m_t2*c_t2*g + m_knee*t11*g;
  N[3] = m_f2*t13*g + m_s2*s_a22*c_s2*g;
  N[4] = -0.5*m_f2*t15*g;
}

// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq.
// Writes as in the separate kernels. Operations: 163 add, 205 mul, 0 div, 5 calls (373 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t1 = 0.5*3.1415926535897931;
  const double t2 = a2 - t1;
  const double t8 = t1 + a22;
  const double t13 = 1.0 - r_f2;
  const double t30 = c_t2*c_t2;
  const double t33 = c_s2*c_s2;
  const double t35 = qd_a2*qd_a2;
  const double t36 = qd_b2*qd_b2;
  const double t37 = qd_a22*qd_a22;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t2, a2, a22, t8, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double t3 = cos_of[0]*knee_alignment_offset;
  const double c_a2 = cos_of[1];
  const double t4 = c_a2*l_t2;
  const double t5 = t3 + t4;
  const double t6 = t5*m_s2 + t5*m_knee + m_t2*c_a2*c_t2 + t5*m_f2;
  const double c_a22 = cos_of[2];
  const double t7 = l_s2*c_a22;
  const double t9 = cos_of[3]*knee_alignment_offset;
  const double t10 = t7 + t9;
  const double t11 = t10*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[4];
  const double t12 = l_f2*r_f2*s_b2;
  const double t14 = l_f2*s_b2*t13;
  const double t15 = t12 - t14;
  const double t16 = 0.5*t15*m_f2;
  const double t17 = knee_alignment_offset*sin_of[0];
  const double s_a2 = sin_of[1];
  const double t18 = s_a2*l_t2;
  const double t19 = t17 + t18;
  const double t20 = m_knee*t19 + s_a2*m_t2*c_t2 + t19*m_f2 + m_s2*t19;
  const double s_a22 = sin_of[2];
  const double t21 = l_s2*s_a22;
  const double t22 = knee_alignment_offset*sin_of[3];
  const double t23 = t21 + t22;
  const double t24 = m_f2*t23 + m_s2*s_a22*c_s2;
  const double c_b2 = cos_of[4];
  const double t25 = c_b2*l_f2*r_f2;
  const double t26 = c_b2*l_f2*t13;
  const double t27 = t25 - t26;
  const double t28 = 0.5*m_f2*t27;
  const double t29 = t5*t5 + t19*t19;
  const double t31 = (t5*t10 + t19*t23)*m_f2 + m_s2*(t5*c_a22*c_s2 + t19*s_a22*c_s2);
  const double t32 = 0.5*(t5*t15 - t19*t27)*m_f2;
  const double t34 = 0.5*m_f2*(t23*t27 - t15*t10);
  const double t38 = t36*t27 - 2.0*t23*t37 - 2.0*t19*t35;
  const double t39 = s_a22*c_s2*t37 + t19*t35;
  const double t40 = 2.0*t10*t37 + 2.0*t5*t35 + t15*t36;
  const double t41 = t5*t35 + c_a22*c_s2*t37;
  const double t42 = s_a2*c_t2;
  const double t43 = c_a2*c_t2;
  const double t44 = s_a22*c_s2;
  const double t45 = c_a22*c_s2;
  const double t46 = 0.5*c_b2*l_f2*r_f2;
  const double t47 = 0.5*c_b2*l_f2*t13;
  const double t48 = 0.5*l_f2*s_b2*t13;
  const double t49 = 0.5*l_f2*r_f2*s_b2;
  const double t50 = t5*qd_a2;
  const double t51 = t19*qd_a2;
  const double t52 = t10*qd_a22;
  const double t53 = qd_a22*t23;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t6;
  M[3] = t11;
  M[4] = t16;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t20;
  M[8] = t24;
  M[9] = -t28;
  M[10] = t6;
  M[11] = t20;
  M[12] = I_t2 + t29*m_s2 + ((c_a2*c_a2)*t30 + t30*(s_a2*s_a2))*m_t2 + m_knee*t29 + t29*m_f2;
  M[13] = t31;
  M[14] = t32;
  M[15] = t11;
  M[16] = t24;
  M[17] = t31;
  M[18] = I_s2 + m_s2*((s_a22*s_a22)*t33 + (c_a22*c_a22)*t33) + (t10*t10 + t23*t23)*m_f2;
  M[19] = -t34;
  M[20] = t16;
  M[21] = -t28;
  M[22] = t32;
  M[23] = -t34;
  M[24] = I_f2 + 0.25*m_f2*(t15*t15 + t27*t27);
  h[0] = -(m_knee*t19*t35 - 0.5*m_f2*t38 + m_s2*t39 + s_a2*m_t2*t35*c_t2);
  h[1] = 0.5*t40*m_f2 + m_s2*t41 + t5*m_knee*t35 + m_t2*c_a2*t35*c_t2;
  h[2] = 0.5*m_f2*(t40*t19 + t5*t38) - m_s2*(t5*t39 - t19*t41);
  h[3] = 0.5*(t10*t38 + t40*t23)*m_f2 - m_s2*(c_a22*t39*c_s2 - s_a22*t41*c_s2);
  h[4] = 0.25*(t15*t38 - t40*t27)*m_f2;
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = t19*m_f2*g + m_s2*t19*g + s_a2*m_t2*c_t2*g + m_knee*t19*g;
  N[3] = m_f2*t23*g + m_s2*s_a22*c_s2*g;
  N[4] = -0.5*m_f2*t27*g;
  r[0] = x;
  r[1] = y;
  r[2] = t18 + x;
  r[3] = y - t4;
  r[4] = t17 + t18 + x;
  r[5] = y - t3 - t4;
  r[6] = t17 + t18 + x + t21;
  r[7] = y - t7 - t3 - t4;
  r[8] = t17 + t18 + x + t21 + t22;
  r[9] = y - t7 - t3 - t9 - t4;
  r[10] = t17 + t18 - t25 + x + t21 + t22;
  r[11] = y - t12 - t7 - t3 - t9 - t4;
  r[12] = t17 + t18 + x + t26 + t21 + t22;
  r[13] = y + t14 - t7 - t3 - t9 - t4;
  r[14] = t42 + x;
  r[15] = y - t43;
  r[16] = t17 + t44 + t18 + x;
  r[17] = y - t45 - t3 - t4;
  r[18] = t17 - t46 + t18 + t47 + x + t21 + t22;
  r[19] = t48 - t49 + y - t7 - t3 - t9 - t4;
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = c_a2*l_t2*qd_a2 + qd_x;
  v[3] = qd_y + s_a2*l_t2*qd_a2;
  v[4] = t50 + qd_x;
  v[5] = qd_y + t51;
  v[6] = t50 + l_s2*c_a22*qd_a22 + qd_x;
  v[7] = qd_y + t51 + l_s2*s_a22*qd_a22;
  v[8] = t52 + t50 + qd_x;
  v[9] = qd_y + t53 + t51;
  v[10] = t52 + t50 + qd_b2*l_f2*r_f2*s_b2 + qd_x;
  v[11] = qd_y - qd_b2*c_b2*l_f2*r_f2 + t53 + t51;
  v[12] = t52 + t50 - qd_b2*l_f2*s_b2*t13 + qd_x;
  v[13] = qd_y + t53 + qd_b2*c_b2*l_f2*t13 + t51;
  v[14] = c_a2*c_t2*qd_a2 + qd_x;
  v[15] = s_a2*c_t2*qd_a2 + qd_y;
  v[16] = t50 + c_a22*qd_a22*c_s2 + qd_x;
  v[17] = qd_y + s_a22*qd_a22*c_s2 + t51;
  v[18] = t52 + t50 + 0.5*t15*qd_b2 + qd_x;
  v[19] = qd_y + t53 + t51 - 0.5*qd_b2*t27;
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
  J[12] = t4;
  J[13] = 0.0;
  J[14] = 0.0;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t18;
  J[18] = 0.0;
  J[19] = 0.0;
  J[20] = 1.0;
  J[21] = 0.0;
  J[22] = t5;
  J[23] = 0.0;
  J[24] = 0.0;
  J[25] = 0.0;
  J[26] = 1.0;
  J[27] = t19;
  J[28] = 0.0;
  J[29] = 0.0;
  J[30] = 1.0;
  J[31] = 0.0;
  J[32] = t5;
  J[33] = t7;
  J[34] = 0.0;
  J[35] = 0.0;
  J[36] = 1.0;
  J[37] = t19;
  J[38] = t21;
  J[39] = 0.0;
  J[40] = 1.0;
  J[41] = 0.0;
  J[42] = t5;
  J[43] = t10;
  J[44] = 0.0;
  J[45] = 0.0;
  J[46] = 1.0;
  J[47] = t19;
  J[48] = t23;
  J[49] = 0.0;
  J[50] = 1.0;
  J[51] = 0.0;
  J[52] = t5;
  J[53] = t10;
  J[54] = t12;
  J[55] = 0.0;
  J[56] = 1.0;
  J[57] = t19;
  J[58] = t23;
  J[59] = -t25;
  J[60] = 1.0;
  J[61] = 0.0;
  J[62] = t5;
  J[63] = t10;
  J[64] = -t14;
  J[65] = 0.0;
  J[66] = 1.0;
  J[67] = t19;
  J[68] = t23;
  J[69] = t26;
  J[70] = 1.0;
  J[71] = 0.0;
  J[72] = t43;
  J[73] = 0.0;
  J[74] = 0.0;
  J[75] = 0.0;
  J[76] = 1.0;
  J[77] = t42;
  J[78] = 0.0;
  J[79] = 0.0;
  J[80] = 1.0;
  J[81] = 0.0;
  J[82] = t5;
  J[83] = t45;
  J[84] = 0.0;
  J[85] = 0.0;
  J[86] = 1.0;
  J[87] = t19;
  J[88] = t44;
  J[89] = 0.0;
  J[90] = 1.0;
  J[91] = 0.0;
  J[92] = t5;
  J[93] = t10;
  J[94] = -(t48 - t49);
  J[95] = 0.0;
  J[96] = 1.0;
  J[97] = t19;
  J[98] = t23;
  J[99] = -(t46 - t47);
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
// Writes as dynamics_terms, with r, v (2 x 2) and J (2 x 2 x 5). Operations: 97 add, 169 mul, 0 div, 5 calls (271 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
  const double l_s2 = p[param::l_s2];
  const double m_s2 = p[param::m_s2];
  const double c_s2 = p[param::c_s2];
  const double I_s2 = p[param::I_s2];
  const double l_f2 = p[param::l_f2];
  const double r_f2 = p[param::r_f2];
  const double m_f2 = p[param::m_f2];
  const double I_f2 = p[param::I_f2];
  const double t0 = m_knee + m_s2 + m_t2 + m_f2;
  const double t1 = 0.5*3.1415926535897931;
  const double t2 = a2 - t1;
  const double t8 = t1 + a22;
  const double t13 = 1.0 - r_f2;
  const double t30 = c_t2*c_t2;
  const double t33 = c_s2*c_s2;
  const double t35 = qd_a2*qd_a2;
  const double t36 = qd_b2*qd_b2;
  const double t37 = qd_a22*qd_a22;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t2, a2, a22, t8, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double t3 = cos_of[0]*knee_alignment_offset;
  const double c_a2 = cos_of[1];
  const double t4 = c_a2*l_t2;
  const double t5 = t3 + t4;
  const double t6 = t5*m_s2 + t5*m_knee + m_t2*c_a2*c_t2 + t5*m_f2;
  const double c_a22 = cos_of[2];
  const double t7 = l_s2*c_a22;
  const double t9 = cos_of[3]*knee_alignment_offset;
  const double t10 = t7 + t9;
  const double t11 = t10*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[4];
  const double t12 = l_f2*r_f2*s_b2;
  const double t14 = l_f2*s_b2*t13;
  const double t15 = t12 - t14;
  const double t16 = 0.5*t15*m_f2;
  const double t17 = knee_alignment_offset*sin_of[0];
  const double s_a2 = sin_of[1];
  const double t18 = s_a2*l_t2;
  const double t19 = t17 + t18;
  const double t20 = m_knee*t19 + s_a2*m_t2*c_t2 + t19*m_f2 + m_s2*t19;
  const double s_a22 = sin_of[2];
  const double t21 = l_s2*s_a22;
  const double t22 = knee_alignment_offset*sin_of[3];
  const double t23 = t21 + t22;
  const double t24 = m_f2*t23 + m_s2*s_a22*c_s2;
  const double c_b2 = cos_of[4];
  const double t25 = c_b2*l_f2*r_f2;
  const double t26 = c_b2*l_f2*t13;
  const double t27 = t25 - t26;
  const double t28 = 0.5*m_f2*t27;
  const double t29 = t5*t5 + t19*t19;
  const double t31 = (t5*t10 + t19*t23)*m_f2 + m_s2*(t5*c_a22*c_s2 + t19*s_a22*c_s2);
  const double t32 = 0.5*(t5*t15 - t19*t27)*m_f2;
  const double t34 = 0.5*m_f2*(t23*t27 - t15*t10);
  const double t38 = t36*t27 - 2.0*t23*t37 - 2.0*t19*t35;
  const double t39 = s_a22*c_s2*t37 + t19*t35;
  const double t40 = 2.0*t10*t37 + 2.0*t5*t35 + t15*t36;
  const double t41 = t5*t35 + c_a22*c_s2*t37;
  const double t42 = t10*qd_a22;
  const double t43 = t5*qd_a2;
  const double t44 = qd_a22*t23;
  const double t45 = t19*qd_a2;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t6;
  M[3] = t11;
  M[4] = t16;
  M[5] = 0.0;
  M[6] = t0;
  M[7] = t20;
  M[8] = t24;
  M[9] = -t28;
  M[10] = t6;
  M[11] = t20;
  M[12] = I_t2 + t29*m_s2 + ((c_a2*c_a2)*t30 + t30*(s_a2*s_a2))*m_t2 + m_knee*t29 + t29*m_f2;
  M[13] = t31;
  M[14] = t32;
  M[15] = t11;
  M[16] = t24;
  M[17] = t31;
  M[18] = I_s2 + m_s2*((s_a22*s_a22)*t33 + (c_a22*c_a22)*t33) + (t10*t10 + t23*t23)*m_f2;
  M[19] = -t34;
  M[20] = t16;
  M[21] = -t28;
  M[22] = t32;
  M[23] = -t34;
  M[24] = I_f2 + 0.25*m_f2*(t15*t15 + t27*t27);
  h[0] = -(m_knee*t19*t35 - 0.5*m_f2*t38 + m_s2*t39 + s_a2*m_t2*t35*c_t2);
  h[1] = 0.5*t40*m_f2 + m_s2*t41 + t5*m_knee*t35 + m_t2*c_a2*t35*c_t2;
  h[2] = 0.5*m_f2*(t40*t19 + t5*t38) - m_s2*(t5*t39 - t19*t41);
  h[3] = 0.5*(t10*t38 + t40*t23)*m_f2 - m_s2*(c_a22*t39*c_s2 - s_a22*t41*c_s2);
  h[4] = 0.25*(t15*t38 - t40*t27)*m_f2;
  N[0] = 0.0;
  N[1] = m_f2*g + m_knee*g + m_t2*g + m_s2*g;
  N[2] = t19*m_f2*g + m_s2*t19*g + s_a2*m_t2*c_t2*g + m_knee*t19*g;
  N[3] = m_f2*t23*g + m_s2*s_a22*c_s2*g;
  N[4] = -0.5*m_f2*t27*g;
  r[0] = t17 + t18 - t25 + x + t21 + t22;
  r[1] = y - t12 - t7 - t3 - t9 - t4;
  r[2] = t17 + t18 + x + t26 + t21 + t22;
  r[3] = y + t14 - t7 - t3 - t9 - t4;
  v[0] = t42 + t43 + qd_b2*l_f2*r_f2*s_b2 + qd_x;
  v[1] = qd_y - qd_b2*c_b2*l_f2*r_f2 + t44 + t45;
  v[2] = t42 + t43 - qd_b2*l_f2*s_b2*t13 + qd_x;
  v[3] = qd_y + t44 + qd_b2*c_b2*l_f2*t13 + t45;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = t5;
  J[3] = t10;
  J[4] = t12;
  J[5] = 0.0;
  J[6] = 1.0;
  J[7] = t19;
  J[8] = t23;
  J[9] = -t25;
  J[10] = 1.0;
  J[11] = 0.0;
  J[12] = t5;
  J[13] = t10;
  J[14] = -t14;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t19;
  J[18] = t23;
  J[19] = t26;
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
// Writes dMa, dh_dq, dh_dqd, dN (5 x 5), dPhimu (5 x 5), dPhib, dcb_dq, dcb_dqd (0 x 5), Hr (10 x 2 x 5 x 5), Hl (0 x 5 x 5), HG (2 x 5 x 5). Operations: 96 add, 350 mul, 0 div, 5 calls (451 total).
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
  const double knee_alignment_offset = p[param::knee_alignment_offset];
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
  const double t0 = 0.5*3.1415926535897931;
  const double t1 = a2 - t0;
  const double t6 = t0 + a22;
  const double t10 = 1.0 - r_f2;
  const double t31 = qd_a2*qd_a2;
  const double t32 = qd_a22*qd_a22;
  const double t33 = qd_b2*qd_b2;
  const double t40 = c_s2*c_s2;
  // The sines and cosines of 5 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[5] = {t1, a2, a22, t6, b2};
  double sin_of[5], cos_of[5];
  sincos_batch<5>(trig_argument, sin_of, cos_of);
  const double s_a2 = sin_of[1];
  const double t2 = s_a2*l_t2;
  const double t3 = knee_alignment_offset*sin_of[0] + t2;
  const double t4 = m_knee*t3 + s_a2*m_t2*c_t2 + t3*m_f2 + m_s2*t3;
  const double s_a22 = sin_of[2];
  const double t5 = l_s2*s_a22;
  const double t7 = t5 + knee_alignment_offset*sin_of[3];
  const double t8 = m_f2*t7 + m_s2*s_a22*c_s2;
  const double c_b2 = cos_of[4];
  const double t9 = c_b2*l_f2*r_f2;
  const double t11 = c_b2*l_f2*t10;
  const double t12 = t9 - t11;
  const double c_a2 = cos_of[1];
  const double t13 = c_a2*l_t2;
  const double t14 = cos_of[0]*knee_alignment_offset + t13;
  const double t15 = t14*m_s2 + t14*m_knee + m_t2*c_a2*c_t2 + t14*m_f2;
  const double c_a22 = cos_of[2];
  const double t16 = l_s2*c_a22;
  const double t17 = t16 + cos_of[3]*knee_alignment_offset;
  const double t18 = t17*m_f2 + m_s2*c_a22*c_s2;
  const double s_b2 = sin_of[4];
  const double t19 = l_f2*r_f2*s_b2;
  const double t20 = l_f2*s_b2*t10;
  const double t21 = t19 - t20;
  const double t22 = t14*t12 + t21*t3;
  const double t23 = 0.5*t22*a_b2*m_f2;
  const double t24 = m_s2*(t14*s_a22*c_s2 - t3*c_a22*c_s2) + m_f2*(t14*t7 - t3*t17);
  const double t25 = t24*a_a22;
  const double t26 = t24*a_a2;
  const double t27 = t17*t12 + t21*t7;
  const double t28 = 0.5*a_b2*t27*m_f2;
  const double t29 = 0.5*t22*m_f2*a_a2;
  const double t30 = 0.5*t27*m_f2*a_a22;
  const double t34 = t14*t14;
  const double t35 = t14*t31 + c_a22*c_s2*t32;
  const double t36 = s_a22*c_s2*t32 + t3*t31;
  const double t37 = t3*t3;
  const double t38 = 2.0*t17*t32 + 2.0*t14*t31 + t21*t33;
  const double t39 = t33*t12 - 2.0*t7*t32 - 2.0*t3*t31;
  dMa[2] = -t4*a_a2;
  dMa[3] = -t8*a_a22;
  dMa[4] = 0.5*a_b2*m_f2*t12;
  dMa[7] = t15*a_a2;
  dMa[8] = t18*a_a22;
  dMa[9] = 0.5*t21*a_b2*m_f2;
  dMa[12] = a_y*t15 - t4*a_x - t23 + t25;
  dMa[13] = -t25;
  dMa[14] = t23;
  dMa[17] = t26;
  dMa[18] = -(t28 + t26 + t8*a_x - t18*a_y);
  dMa[19] = t28;
  dMa[22] = -t29;
  dMa[23] = -t30;
  dMa[24] = t29 + t30 + 0.5*t21*a_y*m_f2 + 0.5*m_f2*a_x*t12;
  dh_dq[2] = -(t14*m_s2*t31 + t14*m_f2*t31 + t14*m_knee*t31 + m_t2*c_a2*t31*c_t2);
  dh_dq[3] = -(t17*m_f2*t32 + m_s2*c_a22*c_s2*t32);
  dh_dq[4] = -0.5*t21*t33*m_f2;
  dh_dq[7] = -(m_knee*t3*t31 + t3*m_f2*t31 + m_s2*t3*t31 + s_a2*m_t2*t31*c_t2);
  dh_dq[8] = -(m_f2*t7*t32 + m_s2*s_a22*c_s2*t32);
  dh_dq[9] = 0.5*t33*m_f2*t12;
  dh_dq[12] = -((t34*t31 - t14*t35 - t3*t36 + t37*t31)*m_s2 + 0.5*(2.0*t37*t31 - t14*t38 + 2.0*t34*t31 + t3*t39)*m_f2);
  dh_dq[13] = -((t14*t17*t32 + t3*t7*t32)*m_f2 + m_s2*(t14*c_a22*c_s2*t32 + t3*s_a22*c_s2*t32));
  dh_dq[14] = 0.5*(t3*t33*t12 - t14*t21*t33)*m_f2;
  dh_dq[17] = -((t3*t7*t31 + t14*t17*t31)*m_f2 + m_s2*(t14*c_a22*t31*c_s2 + t3*s_a22*t31*c_s2));
  dh_dq[18] = -(m_s2*((s_a22*s_a22)*t40*t32 + (c_a22*c_a22)*t40*t32 - c_a22*t35*c_s2 - s_a22*t36*c_s2) + 0.5*(2.0*(t7*t7)*t32 - t38*t17 + t39*t7 + 2.0*(t17*t17)*t32)*m_f2);
  dh_dq[19] = 0.5*m_f2*(t33*t7*t12 - t21*t17*t33);
  dh_dq[22] = -0.5*(t14*t21*t31 - t3*t31*t12)*m_f2;
  dh_dq[23] = 0.5*(t7*t32*t12 - t21*t17*t32)*m_f2;
  dh_dq[24] = 0.25*m_f2*(t21*t38 - (t21*t21)*t33 + t39*t12 - t33*(t12*t12));
  dh_dqd[2] = -(2.0*t3*m_f2*qd_a2 + 2.0*m_knee*t3*qd_a2 + 2.0*s_a2*m_t2*c_t2*qd_a2 + 2.0*m_s2*t3*qd_a2);
  dh_dqd[3] = -(2.0*m_s2*s_a22*qd_a22*c_s2 + 2.0*qd_a22*m_f2*t7);
  dh_dqd[4] = qd_b2*m_f2*t12;
  dh_dqd[7] = 2.0*t14*m_f2*qd_a2 + 2.0*m_t2*c_a2*c_t2*qd_a2 + 2.0*t14*m_s2*qd_a2 + 2.0*t14*m_knee*qd_a2;
  dh_dqd[8] = 2.0*m_s2*c_a22*qd_a22*c_s2 + 2.0*t17*qd_a22*m_f2;
  dh_dqd[9] = t21*qd_b2*m_f2;
  dh_dqd[13] = 2.0*m_f2*(t3*t17*qd_a22 - t14*qd_a22*t7) - 2.0*m_s2*(t14*s_a22*qd_a22*c_s2 - t3*c_a22*qd_a22*c_s2);
  dh_dqd[14] = (t21*qd_b2*t3 + t14*qd_b2*t12)*m_f2;
  dh_dqd[17] = -(2.0*(t3*c_a22*c_s2*qd_a2 - t14*s_a22*c_s2*qd_a2)*m_s2 - 2.0*(t14*t7*qd_a2 - t3*t17*qd_a2)*m_f2);
  dh_dqd[19] = m_f2*(qd_b2*t17*t12 + t21*qd_b2*t7);
  dh_dqd[22] = -(t14*t12*qd_a2 + t21*t3*qd_a2)*m_f2;
  dh_dqd[23] = -(t17*qd_a22*t12 + t21*qd_a22*t7)*m_f2;
  dN[12] = m_t2*c_a2*c_t2*g + t14*m_s2*g + t14*m_f2*g + t14*m_knee*g;
  dN[18] = m_s2*c_a22*c_s2*g + t17*m_f2*g;
  dN[24] = 0.5*t21*m_f2*g;
  Hr[62] = -t2;
  Hr[87] = t13;
  Hr[112] = -t3;
  Hr[137] = t14;
  Hr[162] = -t3;
  Hr[168] = -t5;
  Hr[187] = t14;
  Hr[193] = t16;
  Hr[212] = -t3;
  Hr[218] = -t7;
  Hr[237] = t14;
  Hr[243] = t17;
  Hr[262] = -t3;
  Hr[268] = -t7;
  Hr[274] = t9;
  Hr[287] = t14;
  Hr[293] = t17;
  Hr[299] = t19;
  Hr[312] = -t3;
  Hr[318] = -t7;
  Hr[324] = -t11;
  Hr[337] = t14;
  Hr[343] = t17;
  Hr[349] = -t20;
  Hr[362] = -s_a2*c_t2;
  Hr[387] = c_a2*c_t2;
  Hr[412] = -t3;
  Hr[418] = -s_a22*c_s2;
  Hr[437] = t14;
  Hr[443] = c_a22*c_s2;
  Hr[462] = -t3;
  Hr[468] = -t7;
  Hr[474] = 0.5*c_b2*l_f2*r_f2 - 0.5*c_b2*l_f2*t10;
  Hr[487] = t14;
  Hr[493] = t17;
  Hr[499] = -(0.5*l_f2*s_b2*t10 - 0.5*l_f2*r_f2*s_b2);
}

namespace {
const char* const coord_names[] = {"x", "y", "a2", "a22", "b2"};
const char* const param_names[] = {"g", "l_t2", "m_t2", "c_t2", "I_t2", "m_knee", "knee_alignment_offset", "l_s2", "m_s2", "c_s2", "I_s2", "l_f2", "r_f2", "m_f2", "I_f2"};
const char* const param_units[] = {"m/s^2", "m", "kg", "m", "kg m^2", "kg", "m", "m", "kg", "m", "kg m^2", "m", "1", "kg", "kg m^2"};
const double param_defaults[] = {9.8100000000000005, 0.40000000000000002, 1, 0.29999999999999999, 0.01, 0.90969999999999995, 0, 0.46000000000000002, 0.5, 0.23000000000000001, 0.0040600000000000002, 0.26600000000000001, 0.25, 0.59999999999999998, 0.0035400000000000002};
const char* const point_names[] = {"H", "knee_line", "knee2", "pylon_end", "ankle2", "heel2", "toe2", "socket_com", "pylon_com", "foot2_com"};
const char* const force_names[] = {nullptr};
const char* const joint_names[] = {"knee2", "ankle2"};
const char* const constraint_names[] = {nullptr};
const char* const body_names[] = {"socket", "knee_housing", "pylon", "prosthetic_foot"};
const char* const body_subsystems[] = {"prosthesis", "prosthesis", "prosthesis", "prosthesis"};
const char* const assembly_unknowns[] = {nullptr};
const char* const passive_element_names[] = {"knee2_hydraulic", "knee2_stance_control", "ankle2_spring"};
const char* const passive_element_laws[] = {"joint_spring", "weight_activated_damper", "joint_spring"};
const char* const passive_element_targets[] = {"knee2", "knee2", "ankle2"};
const int passive_element_offsets[] = {0, 7, 10, 18};
const char* const passive_element_fields[] = {"stiffness", "damping", "neutral", "lower", "stop_stiffness", "stop_damping", "stop_damping_depth", "damping", "engage_depth", "load_point", "stiffness", "damping", "neutral", "lower", "upper", "stop_stiffness", "stop_damping", "stop_damping_depth"};
const char* const passive_element_parameters[] = {"knee_stiffness", "knee_damping", "knee_neutral", "knee_stop_angle", "knee_stop_stiffness", "knee_stop_damping", "stop_damping_depth", "stance_damping", "stance_engage_depth", "heel2", "ankle_stiffness", "ankle_damping", "ankle_neutral", "ankle_range_lower", "ankle_range_upper", "ankle_stop_stiffness", "ankle_stop_damping", "stop_damping_depth"};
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
    3, passive_element_names, passive_element_laws, passive_element_targets,
    passive_element_offsets, passive_element_fields, passive_element_parameters,
    3, segment_points, 2, foot_points, "knee_stiffness", "knee_damping"};

}  // namespace prosthesis_single_axis
}  // namespace gait_generated
