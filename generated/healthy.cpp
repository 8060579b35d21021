// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/healthy.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
#include "healthy.hpp"

#include <cmath>

#include "trig_batch.hpp"

namespace gait_generated {
namespace healthy {

// M(q), symmetric positive definite.
// Writes M (6 x 6). Operations: 31 add, 93 mul, 0 div, 4 calls (128 total).
GAIT_KERNEL void mass_matrix(const double* q, const double* p, double* M) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double m_trunk = p[param::m_trunk];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double I_t1 = p[param::I_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double I_s1 = p[param::I_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double I_f1 = p[param::I_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  const double I_st = p[param::I_st];
  const double t0 = m_st + m_trunk + m_t1 + m_f1 + m_s1;
  const double t4 = 1.0 - r_f1;
  const double t13 = c_t1*c_t1;
  const double t15 = l_t1*l_t1;
  const double t19 = c_st*c_st;
  const double t20 = c_s1*c_s1;
  const double t23 = l_s1*l_s1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a2, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double c_a1 = cos_of[0];
  const double t1 = c_a1*l_t1*m_f1 + c_a1*l_t1*m_s1 + c_t1*c_a1*m_t1;
  const double c_a2 = cos_of[1];
  const double t2 = c_st*m_st*c_a2;
  const double c_a11 = cos_of[2];
  const double t3 = m_s1*c_a11*c_s1 + m_f1*c_a11*l_s1;
  const double s_b1 = sin_of[3];
  const double t5 = l_f1*s_b1*t4 - l_f1*s_b1*r_f1;
  const double t6 = 0.5*t5*m_f1;
  const double s_a1 = sin_of[0];
  const double t7 = c_t1*s_a1*m_t1 + s_a1*l_t1*m_s1 + s_a1*l_t1*m_f1;
  const double s_a2 = sin_of[1];
  const double t8 = c_st*s_a2*m_st;
  const double s_a11 = sin_of[2];
  const double t9 = s_a11*m_f1*l_s1 + s_a11*m_s1*c_s1;
  const double c_b1 = cos_of[3];
  const double t10 = l_f1*c_b1*t4 - l_f1*r_f1*c_b1;
  const double t11 = 0.5*t10*m_f1;
  const double t12 = c_a1*c_a1;
  const double t14 = s_a1*s_a1;
  const double t16 = t12*t15 + t15*t14;
  const double t17 = (c_a1*l_t1*c_a11*c_s1 + s_a11*s_a1*l_t1*c_s1)*m_s1 + m_f1*(c_a1*l_t1*c_a11*l_s1 + s_a11*s_a1*l_t1*l_s1);
  const double t18 = 0.5*(t10*s_a1*l_t1 - t5*c_a1*l_t1)*m_f1;
  const double t21 = c_a11*c_a11;
  const double t22 = s_a11*s_a11;
  const double t24 = 0.5*(t5*c_a11*l_s1 - s_a11*t10*l_s1)*m_f1;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t3;
  M[5] = -t6;
  M[6] = 0.0;
  M[7] = t0;
  M[8] = t7;
  M[9] = t8;
  M[10] = t9;
  M[11] = t11;
  M[12] = t1;
  M[13] = t7;
  M[14] = I_t1 + (t12*t13 + t13*t14)*m_t1 + m_f1*t16 + m_s1*t16;
  M[15] = 0.0;
  M[16] = t17;
  M[17] = t18;
  M[18] = t2;
  M[19] = t8;
  M[20] = 0.0;
  M[21] = m_st*((c_a2*c_a2)*t19 + (s_a2*s_a2)*t19) + I_st;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = t3;
  M[25] = t9;
  M[26] = t17;
  M[27] = 0.0;
  M[28] = I_s1 + (t20*t21 + t20*t22)*m_s1 + (t23*t21 + t23*t22)*m_f1;
  M[29] = -t24;
  M[30] = -t6;
  M[31] = t11;
  M[32] = t18;
  M[33] = 0.0;
  M[34] = -t24;
  M[35] = I_f1 + 0.25*(t5*t5 + t10*t10)*m_f1;
}

// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces.
// Writes h (6). Operations: 22 add, 78 mul, 0 div, 4 calls (104 total).
GAIT_KERNEL void bias_forces(const double* q, const double* qd, const double* p, double* h) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double qd_a1 = qd[coord::a1];
  const double qd_a2 = qd[coord::a2];
  const double qd_a11 = qd[coord::a11];
  const double qd_b1 = qd[coord::b1];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  const double t0 = qd_a2*qd_a2;
  const double t1 = qd_a1*qd_a1;
  const double t2 = qd_a11*qd_a11;
  const double t4 = qd_b1*qd_b1;
  const double t5 = 1.0 - r_f1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a2, a1, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double s_a1 = sin_of[1];
  const double s_a11 = sin_of[2];
  const double t3 = s_a1*l_t1*t1 + s_a11*c_s1*t2;
  const double c_b1 = cos_of[3];
  const double t6 = l_f1*c_b1*t5 - l_f1*r_f1*c_b1;
  const double t7 = t4*t6 + 2.0*s_a1*l_t1*t1 + 2.0*s_a11*l_s1*t2;
  const double c_a1 = cos_of[1];
  const double c_a11 = cos_of[2];
  const double t8 = c_a1*l_t1*t1 + c_a11*c_s1*t2;
  const double s_b1 = sin_of[3];
  const double t9 = l_f1*s_b1*t5 - l_f1*s_b1*r_f1;
  const double t10 = t4*t9 - 2.0*c_a1*l_t1*t1 - 2.0*c_a11*l_s1*t2;
  h[0] = -(c_st*sin_of[0]*m_st*t0 + m_s1*t3 + c_t1*s_a1*m_t1*t1 + 0.5*t7*m_f1);
  h[1] = c_t1*c_a1*m_t1*t1 + t8*m_s1 + c_st*m_st*cos_of[0]*t0 - 0.5*t10*m_f1;
  h[2] = -(0.5*m_f1*(c_a1*t7*l_t1 + s_a1*t10*l_t1) - (t8*s_a1*l_t1 - c_a1*l_t1*t3)*m_s1);
  h[3] = 0.0;
  h[4] = -(m_s1*(c_a11*c_s1*t3 - s_a11*t8*c_s1) + 0.5*m_f1*(s_a11*t10*l_s1 + t7*c_a11*l_s1));
  h[5] = -0.25*m_f1*(t6*t10 - t9*t7);
}

// N(q) = dV/dq.
// Writes N (6). Operations: 9 add, 30 mul, 0 div, 4 calls (43 total).
GAIT_KERNEL void gravity_forces(const double* q, const double* p, double* N) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double g = p[param::g];
  const double m_trunk = p[param::m_trunk];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a2, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double s_a1 = sin_of[0];
  const double s_a11 = sin_of[2];
  const double c_b1 = cos_of[3];
  N[0] = 0.0;
  N[1] = m_s1*g + m_st*g + m_t1*g + m_trunk*g + m_f1*g;
  N[2] = s_a1*l_t1*m_f1*g + s_a1*l_t1*m_s1*g + c_t1*s_a1*m_t1*g;
  N[3] = c_st*sin_of[1]*m_st*g;
  N[4] = s_a11*m_f1*l_s1*g + s_a11*m_s1*c_s1*g;
  N[5] = 0.5*(l_f1*c_b1*(1.0 - r_f1) - l_f1*r_f1*c_b1)*m_f1*g;
}

// xi(q), loop closure (0 when closed).
// Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void constraint_residual(const double* q, const double* p, double* xi) {
  (void)q;
  (void)p;
}

// Phi(q) = d xi / d q.
// Writes Phi (0 x 6). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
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
// Writes r (9 x 2). Operations: 35 add, 30 mul, 0 div, 4 calls (69 total).
GAIT_KERNEL void point_positions(const double* q, const double* p, double* r) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double l_t1 = p[param::l_t1];
  const double c_t1 = p[param::c_t1];
  const double l_s1 = p[param::l_s1];
  const double c_s1 = p[param::c_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double c_st = p[param::c_st];
  const double t4 = 1.0 - r_f1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a11, b1, a2};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double s_a1 = sin_of[0];
  const double t0 = s_a1*l_t1;
  const double c_a1 = cos_of[0];
  const double t1 = c_a1*l_t1;
  const double s_a11 = sin_of[1];
  const double t2 = s_a11*l_s1;
  const double c_a11 = cos_of[1];
  const double t3 = c_a11*l_s1;
  const double c_b1 = cos_of[2];
  const double s_b1 = sin_of[2];
  r[0] = x;
  r[1] = y;
  r[2] = t0 + x;
  r[3] = y - t1;
  r[4] = t2 + t0 + x;
  r[5] = y - t1 - t3;
  r[6] = t2 - l_f1*r_f1*c_b1 + t0 + x;
  r[7] = y - t1 - l_f1*s_b1*r_f1 - t3;
  r[8] = l_f1*c_b1*t4 + t2 + t0 + x;
  r[9] = y - t1 + l_f1*s_b1*t4 - t3;
  r[10] = x + c_t1*s_a1;
  r[11] = y - c_t1*c_a1;
  r[12] = t0 + s_a11*c_s1 + x;
  r[13] = y - t1 - c_a11*c_s1;
  r[14] = t2 + t0 + 0.5*l_f1*c_b1*t4 + x - 0.5*l_f1*r_f1*c_b1;
  r[15] = y - 0.5*l_f1*s_b1*r_f1 - t1 - t3 + 0.5*l_f1*s_b1*t4;
  r[16] = x + c_st*sin_of[3];
  r[17] = -(c_st*cos_of[3] - y);
}

// velocities of the named points.
// Writes v (9 x 2). Operations: 35 add, 44 mul, 0 div, 4 calls (83 total).
GAIT_KERNEL void point_velocities(const double* q, const double* qd, const double* p, double* v) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a1 = qd[coord::a1];
  const double qd_a2 = qd[coord::a2];
  const double qd_a11 = qd[coord::a11];
  const double qd_b1 = qd[coord::b1];
  const double l_t1 = p[param::l_t1];
  const double c_t1 = p[param::c_t1];
  const double l_s1 = p[param::l_s1];
  const double c_s1 = p[param::c_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double c_st = p[param::c_st];
  const double t4 = 1.0 - r_f1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a11, b1, a2};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double c_a1 = cos_of[0];
  const double t0 = c_a1*l_t1*qd_a1;
  const double s_a1 = sin_of[0];
  const double t1 = s_a1*l_t1*qd_a1;
  const double c_a11 = cos_of[1];
  const double t2 = c_a11*qd_a11*l_s1;
  const double s_a11 = sin_of[1];
  const double t3 = s_a11*qd_a11*l_s1;
  const double s_b1 = sin_of[2];
  const double c_b1 = cos_of[2];
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = t0 + qd_x;
  v[3] = qd_y + t1;
  v[4] = t0 + t2 + qd_x;
  v[5] = qd_y + t1 + t3;
  v[6] = l_f1*s_b1*qd_b1*r_f1 + t0 + t2 + qd_x;
  v[7] = qd_y + t1 - l_f1*qd_b1*r_f1*c_b1 + t3;
  v[8] = -(l_f1*s_b1*qd_b1*t4 - t0 - t2 - qd_x);
  v[9] = qd_y + t1 + l_f1*qd_b1*c_b1*t4 + t3;
  v[10] = c_t1*c_a1*qd_a1 + qd_x;
  v[11] = qd_y + c_t1*s_a1*qd_a1;
  v[12] = t0 + c_a11*c_s1*qd_a11 + qd_x;
  v[13] = qd_y + t1 + s_a11*c_s1*qd_a11;
  v[14] = -(0.5*(l_f1*s_b1*t4 - l_f1*s_b1*r_f1)*qd_b1 - t0 - t2 - qd_x);
  v[15] = qd_y + t1 + 0.5*(l_f1*c_b1*t4 - l_f1*r_f1*c_b1)*qd_b1 + t3;
  v[16] = c_st*cos_of[3]*qd_a2 + qd_x;
  v[17] = qd_y + c_st*sin_of[3]*qd_a2;
}

// d r / d q of the named points.
// Writes J (9 x 2 x 6). Operations: 3 add, 30 mul, 0 div, 4 calls (37 total).
GAIT_KERNEL void point_jacobians(const double* q, const double* p, double* J) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double l_t1 = p[param::l_t1];
  const double c_t1 = p[param::c_t1];
  const double l_s1 = p[param::l_s1];
  const double c_s1 = p[param::c_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double c_st = p[param::c_st];
  const double t4 = 1.0 - r_f1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a11, b1, a2};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double c_a1 = cos_of[0];
  const double t0 = c_a1*l_t1;
  const double s_a1 = sin_of[0];
  const double t1 = s_a1*l_t1;
  const double c_a11 = cos_of[1];
  const double t2 = c_a11*l_s1;
  const double s_a11 = sin_of[1];
  const double t3 = s_a11*l_s1;
  const double s_b1 = sin_of[2];
  const double c_b1 = cos_of[2];
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 0.0;
  J[5] = 0.0;
  J[6] = 0.0;
  J[7] = 1.0;
  J[8] = 0.0;
  J[9] = 0.0;
  J[10] = 0.0;
  J[11] = 0.0;
  J[12] = 1.0;
  J[13] = 0.0;
  J[14] = t0;
  J[15] = 0.0;
  J[16] = 0.0;
  J[17] = 0.0;
  J[18] = 0.0;
  J[19] = 1.0;
  J[20] = t1;
  J[21] = 0.0;
  J[22] = 0.0;
  J[23] = 0.0;
  J[24] = 1.0;
  J[25] = 0.0;
  J[26] = t0;
  J[27] = 0.0;
  J[28] = t2;
  J[29] = 0.0;
  J[30] = 0.0;
  J[31] = 1.0;
  J[32] = t1;
  J[33] = 0.0;
  J[34] = t3;
  J[35] = 0.0;
  J[36] = 1.0;
  J[37] = 0.0;
  J[38] = t0;
  J[39] = 0.0;
  J[40] = t2;
  J[41] = l_f1*s_b1*r_f1;
  J[42] = 0.0;
  J[43] = 1.0;
  J[44] = t1;
  J[45] = 0.0;
  J[46] = t3;
  J[47] = -l_f1*r_f1*c_b1;
  J[48] = 1.0;
  J[49] = 0.0;
  J[50] = t0;
  J[51] = 0.0;
  J[52] = t2;
  J[53] = -l_f1*s_b1*t4;
  J[54] = 0.0;
  J[55] = 1.0;
  J[56] = t1;
  J[57] = 0.0;
  J[58] = t3;
  J[59] = l_f1*c_b1*t4;
  J[60] = 1.0;
  J[61] = 0.0;
  J[62] = c_t1*c_a1;
  J[63] = 0.0;
  J[64] = 0.0;
  J[65] = 0.0;
  J[66] = 0.0;
  J[67] = 1.0;
  J[68] = c_t1*s_a1;
  J[69] = 0.0;
  J[70] = 0.0;
  J[71] = 0.0;
  J[72] = 1.0;
  J[73] = 0.0;
  J[74] = t0;
  J[75] = 0.0;
  J[76] = c_a11*c_s1;
  J[77] = 0.0;
  J[78] = 0.0;
  J[79] = 1.0;
  J[80] = t1;
  J[81] = 0.0;
  J[82] = s_a11*c_s1;
  J[83] = 0.0;
  J[84] = 1.0;
  J[85] = 0.0;
  J[86] = t0;
  J[87] = 0.0;
  J[88] = t2;
  J[89] = 0.5*l_f1*s_b1*r_f1 - 0.5*l_f1*s_b1*t4;
  J[90] = 0.0;
  J[91] = 1.0;
  J[92] = t1;
  J[93] = 0.0;
  J[94] = t3;
  J[95] = 0.5*l_f1*c_b1*t4 - 0.5*l_f1*r_f1*c_b1;
  J[96] = 1.0;
  J[97] = 0.0;
  J[98] = 0.0;
  J[99] = c_st*cos_of[3];
  J[100] = 0.0;
  J[101] = 0.0;
  J[102] = 0.0;
  J[103] = 1.0;
  J[104] = 0.0;
  J[105] = c_st*sin_of[3];
  J[106] = 0.0;
  J[107] = 0.0;
}

// lengths of the force elements.
// Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_lengths(const double* q, const double* p, double* l) {
  (void)q;
  (void)p;
}

// dl/dq of the force elements.
// Writes dl (0 x 6). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_gradients(const double* q, const double* p, double* dl) {
  (void)q;
  (void)p;
}

// joint angles (MODEL.md: flexion positive).
// Writes theta (4). Operations: 2 add, 0 mul, 0 div, 0 calls (2 total).
GAIT_KERNEL void joint_angles(const double* q, const double* p, double* theta) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  (void)p;
  theta[0] = a1;
  theta[1] = a2;
  theta[2] = -(a11 - a1);
  theta[3] = -(a11 - b1);
}

// d theta / d q.
// Writes G (4 x 6). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void joint_gradients(const double* q, const double* p, double* G) {
  (void)q;
  (void)p;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = 0.0;
  G[4] = 0.0;
  G[5] = 0.0;
  G[6] = 0.0;
  G[7] = 0.0;
  G[8] = 0.0;
  G[9] = 1.0;
  G[10] = 0.0;
  G[11] = 0.0;
  G[12] = 0.0;
  G[13] = 0.0;
  G[14] = 1.0;
  G[15] = 0.0;
  G[16] = -1.0;
  G[17] = 0.0;
  G[18] = 0.0;
  G[19] = 0.0;
  G[20] = 0.0;
  G[21] = 0.0;
  G[22] = -1.0;
  G[23] = 1.0;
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
// Writes T (1), V (1). Operations: 42 add, 92 mul, 0 div, 4 calls (138 total).
GAIT_KERNEL void energies(const double* q, const double* qd, const double* p, double* T, double* V) {
  const double y = q[coord::y];
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a1 = qd[coord::a1];
  const double qd_a2 = qd[coord::a2];
  const double qd_a11 = qd[coord::a11];
  const double qd_b1 = qd[coord::b1];
  const double g = p[param::g];
  const double m_trunk = p[param::m_trunk];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double I_t1 = p[param::I_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double I_s1 = p[param::I_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double I_f1 = p[param::I_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  const double I_st = p[param::I_st];
  const double t6 = 1.0 - r_f1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a2, a1, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double t0 = qd_y + c_st*sin_of[0]*qd_a2;
  const double c_a2 = cos_of[0];
  const double t1 = c_st*c_a2*qd_a2 + qd_x;
  const double c_a1 = cos_of[1];
  const double c_a11 = cos_of[2];
  const double t2 = c_a1*l_t1*qd_a1 + c_a11*c_s1*qd_a11 + qd_x;
  const double s_a1 = sin_of[1];
  const double s_a11 = sin_of[2];
  const double t3 = qd_y + s_a1*l_t1*qd_a1 + s_a11*c_s1*qd_a11;
  const double t4 = qd_y + c_t1*s_a1*qd_a1;
  const double t5 = c_t1*c_a1*qd_a1 + qd_x;
  const double c_b1 = cos_of[3];
  const double t7 = 2.0*qd_y + (l_f1*c_b1*t6 - l_f1*r_f1*c_b1)*qd_b1 + 2.0*s_a1*l_t1*qd_a1 + 2.0*s_a11*qd_a11*l_s1;
  const double s_b1 = sin_of[3];
  const double t8 = l_f1*s_b1*t6;
  const double t9 = l_f1*s_b1*r_f1;
  const double t10 = 2.0*c_a1*l_t1*qd_a1 - (t8 - t9)*qd_b1 + 2.0*qd_x + 2.0*c_a11*qd_a11*l_s1;
  T[0] = 0.5*(t0*t0 + t1*t1)*m_st + 0.5*(t2*t2 + t3*t3)*m_s1 + 0.5*(t4*t4 + t5*t5)*m_t1 + 0.5*I_st*(qd_a2*qd_a2) + 0.5*I_s1*(qd_a11*qd_a11) + 0.125*(t7*t7 + t10*t10)*m_f1 + 0.5*(qd_b1*qd_b1)*I_f1 + 0.5*I_t1*(qd_a1*qd_a1) + 0.5*(qd_x*qd_x + qd_y*qd_y)*m_trunk;
  V[0] = m_s1*(y - c_a1*l_t1 - c_a11*c_s1)*g + 0.5*m_f1*(2.0*y - 2.0*c_a1*l_t1 + t8 - t9 - 2.0*c_a11*l_s1)*g + m_t1*(y - c_t1*c_a1)*g + y*m_trunk*g - (c_st*c_a2 - y)*m_st*g;
}

// M, h = C qd and N together.
// Writes M (6 x 6), h (6), N (6). Operations: 57 add, 189 mul, 0 div, 4 calls (250 total).
GAIT_KERNEL void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double qd_a1 = qd[coord::a1];
  const double qd_a2 = qd[coord::a2];
  const double qd_a11 = qd[coord::a11];
  const double qd_b1 = qd[coord::b1];
  const double g = p[param::g];
  const double m_trunk = p[param::m_trunk];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double I_t1 = p[param::I_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double I_s1 = p[param::I_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double I_f1 = p[param::I_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  const double I_st = p[param::I_st];
  const double t0 = m_st + m_trunk + m_t1 + m_f1 + m_s1;
  const double t4 = 1.0 - r_f1;
  const double t13 = c_t1*c_t1;
  const double t15 = l_t1*l_t1;
  const double t19 = c_st*c_st;
  const double t20 = c_s1*c_s1;
  const double t23 = l_s1*l_s1;
  const double t25 = qd_a2*qd_a2;
  const double t26 = qd_a1*qd_a1;
  const double t27 = qd_a11*qd_a11;
  const double t29 = qd_b1*qd_b1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a2, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double c_a1 = cos_of[0];
  const double t1 = c_a1*l_t1*m_f1 + c_a1*l_t1*m_s1 + c_t1*c_a1*m_t1;
  const double c_a2 = cos_of[1];
  const double t2 = c_st*m_st*c_a2;
  const double c_a11 = cos_of[2];
  const double t3 = m_s1*c_a11*c_s1 + m_f1*c_a11*l_s1;
  const double s_b1 = sin_of[3];
  const double t5 = l_f1*s_b1*t4 - l_f1*s_b1*r_f1;
  const double t6 = 0.5*t5*m_f1;
  const double s_a1 = sin_of[0];
  const double t7 = c_t1*s_a1*m_t1 + s_a1*l_t1*m_s1 + s_a1*l_t1*m_f1;
  const double s_a2 = sin_of[1];
  const double t8 = c_st*s_a2*m_st;
  const double s_a11 = sin_of[2];
  const double t9 = s_a11*m_f1*l_s1 + s_a11*m_s1*c_s1;
  const double c_b1 = cos_of[3];
  const double t10 = l_f1*c_b1*t4 - l_f1*r_f1*c_b1;
  const double t11 = 0.5*t10*m_f1;
  const double t12 = c_a1*c_a1;
  const double t14 = s_a1*s_a1;
  const double t16 = t12*t15 + t15*t14;
  const double t17 = (c_a1*l_t1*c_a11*c_s1 + s_a11*s_a1*l_t1*c_s1)*m_s1 + m_f1*(c_a1*l_t1*c_a11*l_s1 + s_a11*s_a1*l_t1*l_s1);
  const double t18 = 0.5*(t10*s_a1*l_t1 - t5*c_a1*l_t1)*m_f1;
  const double t21 = c_a11*c_a11;
  const double t22 = s_a11*s_a11;
  const double t24 = 0.5*(t5*c_a11*l_s1 - s_a11*t10*l_s1)*m_f1;
  const double t28 = s_a1*l_t1*t26 + s_a11*c_s1*t27;
  const double t30 = t29*t10 + 2.0*s_a1*l_t1*t26 + 2.0*s_a11*l_s1*t27;
  const double t31 = c_a1*l_t1*t26 + c_a11*c_s1*t27;
  const double t32 = t29*t5 - 2.0*c_a1*l_t1*t26 - 2.0*c_a11*l_s1*t27;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t3;
  M[5] = -t6;
  M[6] = 0.0;
  M[7] = t0;
  M[8] = t7;
  M[9] = t8;
  M[10] = t9;
  M[11] = t11;
  M[12] = t1;
  M[13] = t7;
  M[14] = I_t1 + (t12*t13 + t13*t14)*m_t1 + m_f1*t16 + m_s1*t16;
  M[15] = 0.0;
  M[16] = t17;
  M[17] = t18;
  M[18] = t2;
  M[19] = t8;
  M[20] = 0.0;
  M[21] = m_st*((c_a2*c_a2)*t19 + (s_a2*s_a2)*t19) + I_st;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = t3;
  M[25] = t9;
  M[26] = t17;
  M[27] = 0.0;
  M[28] = I_s1 + (t20*t21 + t20*t22)*m_s1 + (t23*t21 + t23*t22)*m_f1;
  M[29] = -t24;
  M[30] = -t6;
  M[31] = t11;
  M[32] = t18;
  M[33] = 0.0;
  M[34] = -t24;
  M[35] = I_f1 + 0.25*(t5*t5 + t10*t10)*m_f1;
  h[0] = -(c_st*s_a2*m_st*t25 + m_s1*t28 + c_t1*s_a1*m_t1*t26 + 0.5*t30*m_f1);
  h[1] = c_t1*c_a1*m_t1*t26 + t31*m_s1 + c_st*m_st*c_a2*t25 - 0.5*t32*m_f1;
  h[2] = -(0.5*m_f1*(c_a1*t30*l_t1 + s_a1*t32*l_t1) - (t31*s_a1*l_t1 - c_a1*l_t1*t28)*m_s1);
  h[3] = 0.0;
  h[4] = -(m_s1*(c_a11*c_s1*t28 - s_a11*t31*c_s1) + 0.5*m_f1*(s_a11*t32*l_s1 + t30*c_a11*l_s1));
  h[5] = -0.25*m_f1*(t10*t32 - t5*t30);
  N[0] = 0.0;
  N[1] = m_s1*g + m_st*g + m_t1*g + m_trunk*g + m_f1*g;
  N[2] = s_a1*l_t1*m_f1*g + s_a1*l_t1*m_s1*g + c_t1*s_a1*m_t1*g;
  N[3] = c_st*s_a2*m_st*g;
  N[4] = s_a11*m_f1*l_s1*g + s_a11*m_s1*c_s1*g;
  N[5] = 0.5*t10*m_f1*g;
}

// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq.
// Writes as in the separate kernels. Operations: 127 add, 247 mul, 0 div, 4 calls (378 total).
GAIT_KERNEL void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_a1 = qd[coord::a1];
  const double qd_a2 = qd[coord::a2];
  const double qd_a11 = qd[coord::a11];
  const double qd_b1 = qd[coord::b1];
  const double g = p[param::g];
  const double m_trunk = p[param::m_trunk];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double I_t1 = p[param::I_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double I_s1 = p[param::I_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double I_f1 = p[param::I_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  const double I_st = p[param::I_st];
  const double t0 = m_st + m_trunk + m_t1 + m_f1 + m_s1;
  const double t4 = 1.0 - r_f1;
  const double t17 = c_t1*c_t1;
  const double t19 = l_t1*l_t1;
  const double t23 = c_st*c_st;
  const double t24 = c_s1*c_s1;
  const double t27 = l_s1*l_s1;
  const double t29 = qd_a2*qd_a2;
  const double t30 = qd_a1*qd_a1;
  const double t31 = qd_a11*qd_a11;
  const double t33 = qd_b1*qd_b1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a2, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double c_a1 = cos_of[0];
  const double t1 = c_a1*l_t1*m_f1 + c_a1*l_t1*m_s1 + c_t1*c_a1*m_t1;
  const double c_a2 = cos_of[1];
  const double t2 = c_st*m_st*c_a2;
  const double c_a11 = cos_of[2];
  const double t3 = m_s1*c_a11*c_s1 + m_f1*c_a11*l_s1;
  const double s_b1 = sin_of[3];
  const double t5 = l_f1*s_b1*t4;
  const double t6 = l_f1*s_b1*r_f1;
  const double t7 = t5 - t6;
  const double t8 = 0.5*t7*m_f1;
  const double s_a1 = sin_of[0];
  const double t9 = c_t1*s_a1*m_t1 + s_a1*l_t1*m_s1 + s_a1*l_t1*m_f1;
  const double s_a2 = sin_of[1];
  const double t10 = c_st*s_a2*m_st;
  const double s_a11 = sin_of[2];
  const double t11 = s_a11*m_f1*l_s1 + s_a11*m_s1*c_s1;
  const double c_b1 = cos_of[3];
  const double t12 = l_f1*c_b1*t4;
  const double t13 = l_f1*r_f1*c_b1;
  const double t14 = t12 - t13;
  const double t15 = 0.5*t14*m_f1;
  const double t16 = c_a1*c_a1;
  const double t18 = s_a1*s_a1;
  const double t20 = t16*t19 + t19*t18;
  const double t21 = (c_a1*l_t1*c_a11*c_s1 + s_a11*s_a1*l_t1*c_s1)*m_s1 + m_f1*(c_a1*l_t1*c_a11*l_s1 + s_a11*s_a1*l_t1*l_s1);
  const double t22 = 0.5*(t14*s_a1*l_t1 - t7*c_a1*l_t1)*m_f1;
  const double t25 = c_a11*c_a11;
  const double t26 = s_a11*s_a11;
  const double t28 = 0.5*(t7*c_a11*l_s1 - s_a11*t14*l_s1)*m_f1;
  const double t32 = s_a1*l_t1*t30 + s_a11*c_s1*t31;
  const double t34 = t33*t14 + 2.0*s_a1*l_t1*t30 + 2.0*s_a11*l_s1*t31;
  const double t35 = c_a1*l_t1*t30 + c_a11*c_s1*t31;
  const double t36 = t33*t7 - 2.0*c_a1*l_t1*t30 - 2.0*c_a11*l_s1*t31;
  const double t37 = s_a1*l_t1;
  const double t38 = c_a1*l_t1;
  const double t39 = s_a11*l_s1;
  const double t40 = c_a11*l_s1;
  const double t41 = c_t1*s_a1;
  const double t42 = c_t1*c_a1;
  const double t43 = s_a11*c_s1;
  const double t44 = c_a11*c_s1;
  const double t45 = 0.5*l_f1*c_b1*t4;
  const double t46 = 0.5*l_f1*r_f1*c_b1;
  const double t47 = 0.5*l_f1*s_b1*r_f1;
  const double t48 = 0.5*l_f1*s_b1*t4;
  const double t49 = c_st*s_a2;
  const double t50 = c_st*c_a2;
  const double t51 = c_a1*l_t1*qd_a1;
  const double t52 = s_a1*l_t1*qd_a1;
  const double t53 = c_a11*qd_a11*l_s1;
  const double t54 = s_a11*qd_a11*l_s1;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = t3;
  M[5] = -t8;
  M[6] = 0.0;
  M[7] = t0;
  M[8] = t9;
  M[9] = t10;
  M[10] = t11;
  M[11] = t15;
  M[12] = t1;
  M[13] = t9;
  M[14] = I_t1 + (t16*t17 + t17*t18)*m_t1 + m_f1*t20 + m_s1*t20;
  M[15] = 0.0;
  M[16] = t21;
  M[17] = t22;
  M[18] = t2;
  M[19] = t10;
  M[20] = 0.0;
  M[21] = m_st*((c_a2*c_a2)*t23 + (s_a2*s_a2)*t23) + I_st;
  M[22] = 0.0;
  M[23] = 0.0;
  M[24] = t3;
  M[25] = t11;
  M[26] = t21;
  M[27] = 0.0;
  M[28] = I_s1 + (t24*t25 + t24*t26)*m_s1 + (t27*t25 + t27*t26)*m_f1;
  M[29] = -t28;
  M[30] = -t8;
  M[31] = t15;
  M[32] = t22;
  M[33] = 0.0;
  M[34] = -t28;
  M[35] = I_f1 + 0.25*(t7*t7 + t14*t14)*m_f1;
  h[0] = -(c_st*s_a2*m_st*t29 + m_s1*t32 + c_t1*s_a1*m_t1*t30 + 0.5*t34*m_f1);
  h[1] = c_t1*c_a1*m_t1*t30 + t35*m_s1 + c_st*m_st*c_a2*t29 - 0.5*t36*m_f1;
  h[2] = -(0.5*m_f1*(c_a1*t34*l_t1 + s_a1*t36*l_t1) - (t35*s_a1*l_t1 - c_a1*l_t1*t32)*m_s1);
  h[3] = 0.0;
  h[4] = -(m_s1*(c_a11*c_s1*t32 - s_a11*t35*c_s1) + 0.5*m_f1*(s_a11*t36*l_s1 + t34*c_a11*l_s1));
  h[5] = -0.25*m_f1*(t14*t36 - t7*t34);
  N[0] = 0.0;
  N[1] = m_s1*g + m_st*g + m_t1*g + m_trunk*g + m_f1*g;
  N[2] = s_a1*l_t1*m_f1*g + s_a1*l_t1*m_s1*g + c_t1*s_a1*m_t1*g;
  N[3] = c_st*s_a2*m_st*g;
  N[4] = s_a11*m_f1*l_s1*g + s_a11*m_s1*c_s1*g;
  N[5] = 0.5*t14*m_f1*g;
  r[0] = x;
  r[1] = y;
  r[2] = t37 + x;
  r[3] = y - t38;
  r[4] = t39 + t37 + x;
  r[5] = y - t38 - t40;
  r[6] = t39 - t13 + t37 + x;
  r[7] = y - t38 - t6 - t40;
  r[8] = t12 + t39 + t37 + x;
  r[9] = y - t38 + t5 - t40;
  r[10] = x + t41;
  r[11] = y - t42;
  r[12] = t37 + t43 + x;
  r[13] = y - t38 - t44;
  r[14] = t39 + t37 + t45 + x - t46;
  r[15] = y - t47 - t38 - t40 + t48;
  r[16] = x + t49;
  r[17] = -(t50 - y);
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = t51 + qd_x;
  v[3] = qd_y + t52;
  v[4] = t51 + t53 + qd_x;
  v[5] = qd_y + t52 + t54;
  v[6] = l_f1*s_b1*qd_b1*r_f1 + t51 + t53 + qd_x;
  v[7] = qd_y + t52 - l_f1*qd_b1*r_f1*c_b1 + t54;
  v[8] = -(l_f1*s_b1*qd_b1*t4 - t51 - t53 - qd_x);
  v[9] = qd_y + t52 + l_f1*qd_b1*c_b1*t4 + t54;
  v[10] = c_t1*c_a1*qd_a1 + qd_x;
  v[11] = qd_y + c_t1*s_a1*qd_a1;
  v[12] = t51 + c_a11*c_s1*qd_a11 + qd_x;
  v[13] = qd_y + t52 + s_a11*c_s1*qd_a11;
  v[14] = -(0.5*t7*qd_b1 - t51 - t53 - qd_x);
  v[15] = qd_y + t52 + 0.5*t14*qd_b1 + t54;
  v[16] = c_st*c_a2*qd_a2 + qd_x;
  v[17] = qd_y + c_st*s_a2*qd_a2;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 0.0;
  J[5] = 0.0;
  J[6] = 0.0;
  J[7] = 1.0;
  J[8] = 0.0;
  J[9] = 0.0;
  J[10] = 0.0;
  J[11] = 0.0;
  J[12] = 1.0;
  J[13] = 0.0;
  J[14] = t38;
  J[15] = 0.0;
  J[16] = 0.0;
  J[17] = 0.0;
  J[18] = 0.0;
  J[19] = 1.0;
  J[20] = t37;
  J[21] = 0.0;
  J[22] = 0.0;
  J[23] = 0.0;
  J[24] = 1.0;
  J[25] = 0.0;
  J[26] = t38;
  J[27] = 0.0;
  J[28] = t40;
  J[29] = 0.0;
  J[30] = 0.0;
  J[31] = 1.0;
  J[32] = t37;
  J[33] = 0.0;
  J[34] = t39;
  J[35] = 0.0;
  J[36] = 1.0;
  J[37] = 0.0;
  J[38] = t38;
  J[39] = 0.0;
  J[40] = t40;
  J[41] = t6;
  J[42] = 0.0;
  J[43] = 1.0;
  J[44] = t37;
  J[45] = 0.0;
  J[46] = t39;
  J[47] = -t13;
  J[48] = 1.0;
  J[49] = 0.0;
  J[50] = t38;
  J[51] = 0.0;
  J[52] = t40;
  J[53] = -t5;
  J[54] = 0.0;
  J[55] = 1.0;
  J[56] = t37;
  J[57] = 0.0;
  J[58] = t39;
  J[59] = t12;
  J[60] = 1.0;
  J[61] = 0.0;
  J[62] = t42;
  J[63] = 0.0;
  J[64] = 0.0;
  J[65] = 0.0;
  J[66] = 0.0;
  J[67] = 1.0;
  J[68] = t41;
  J[69] = 0.0;
  J[70] = 0.0;
  J[71] = 0.0;
  J[72] = 1.0;
  J[73] = 0.0;
  J[74] = t38;
  J[75] = 0.0;
  J[76] = t44;
  J[77] = 0.0;
  J[78] = 0.0;
  J[79] = 1.0;
  J[80] = t37;
  J[81] = 0.0;
  J[82] = t43;
  J[83] = 0.0;
  J[84] = 1.0;
  J[85] = 0.0;
  J[86] = t38;
  J[87] = 0.0;
  J[88] = t40;
  J[89] = t47 - t48;
  J[90] = 0.0;
  J[91] = 1.0;
  J[92] = t37;
  J[93] = 0.0;
  J[94] = t39;
  J[95] = t45 - t46;
  J[96] = 1.0;
  J[97] = 0.0;
  J[98] = 0.0;
  J[99] = t50;
  J[100] = 0.0;
  J[101] = 0.0;
  J[102] = 0.0;
  J[103] = 1.0;
  J[104] = 0.0;
  J[105] = t49;
  J[106] = 0.0;
  J[107] = 0.0;
  theta[0] = a1;
  theta[1] = a2;
  theta[2] = -(a11 - a1);
  theta[3] = -(a11 - b1);
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = 0.0;
  G[4] = 0.0;
  G[5] = 0.0;
  G[6] = 0.0;
  G[7] = 0.0;
  G[8] = 0.0;
  G[9] = 1.0;
  G[10] = 0.0;
  G[11] = 0.0;
  G[12] = 0.0;
  G[13] = 0.0;
  G[14] = 1.0;
  G[15] = 0.0;
  G[16] = -1.0;
  G[17] = 0.0;
  G[18] = 0.0;
  G[19] = 0.0;
  G[20] = 0.0;
  G[21] = 0.0;
  G[22] = -1.0;
  G[23] = 1.0;
}

// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills).
// Writes dMa, dh_dq, dh_dqd, dN (6 x 6), dPhimu (6 x 6), dPhib, dcb_dq, dcb_dqd (0 x 6), Hr (9 x 2 x 6 x 6), Hl (0 x 6 x 6), HG (4 x 6 x 6). Operations: 84 add, 452 mul, 0 div, 4 calls (540 total).
GAIT_KERNEL void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG) {
  const double a1 = q[coord::a1];
  const double a2 = q[coord::a2];
  const double a11 = q[coord::a11];
  const double b1 = q[coord::b1];
  const double qd_a1 = qd[coord::a1];
  const double qd_a2 = qd[coord::a2];
  const double qd_a11 = qd[coord::a11];
  const double qd_b1 = qd[coord::b1];
  const double a_x = a[coord::x];
  const double a_y = a[coord::y];
  const double a_a1 = a[coord::a1];
  const double a_a2 = a[coord::a2];
  const double a_a11 = a[coord::a11];
  const double a_b1 = a[coord::b1];
  const double g = p[param::g];
  const double l_t1 = p[param::l_t1];
  const double m_t1 = p[param::m_t1];
  const double c_t1 = p[param::c_t1];
  const double l_s1 = p[param::l_s1];
  const double m_s1 = p[param::m_s1];
  const double c_s1 = p[param::c_s1];
  const double l_f1 = p[param::l_f1];
  const double r_f1 = p[param::r_f1];
  const double m_f1 = p[param::m_f1];
  const double m_st = p[param::m_st];
  const double c_st = p[param::c_st];
  (void)b;
  (void)mu;
  (void)dPhimu;
  (void)dPhib;
  (void)dcb_dq;
  (void)dcb_dqd;
  (void)Hl;
  (void)HG;
  const double t2 = 1.0 - r_f1;
  const double t20 = qd_a1*qd_a1;
  const double t21 = qd_a2*qd_a2;
  const double t22 = qd_a11*qd_a11;
  const double t23 = qd_b1*qd_b1;
  const double t27 = l_t1*l_t1;
  const double t31 = c_s1*c_s1;
  const double t34 = l_s1*l_s1;
  // The sines and cosines of 4 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[4] = {a1, a2, a11, b1};
  double sin_of[4], cos_of[4];
  sincos_batch<4>(trig_argument, sin_of, cos_of);
  const double s_a1 = sin_of[0];
  const double t0 = c_t1*s_a1*m_t1 + s_a1*l_t1*m_s1 + s_a1*l_t1*m_f1;
  const double s_a2 = sin_of[1];
  const double s_a11 = sin_of[2];
  const double t1 = s_a11*m_f1*l_s1 + s_a11*m_s1*c_s1;
  const double c_b1 = cos_of[3];
  const double t3 = l_f1*c_b1*t2;
  const double t4 = l_f1*r_f1*c_b1;
  const double t5 = t3 - t4;
  const double c_a1 = cos_of[0];
  const double t6 = c_a1*l_t1*m_f1 + c_a1*l_t1*m_s1 + c_t1*c_a1*m_t1;
  const double c_a2 = cos_of[1];
  const double c_a11 = cos_of[2];
  const double t7 = m_s1*c_a11*c_s1 + m_f1*c_a11*l_s1;
  const double s_b1 = sin_of[3];
  const double t8 = l_f1*s_b1*t2;
  const double t9 = l_f1*s_b1*r_f1;
  const double t10 = t8 - t9;
  const double t11 = t5*c_a1*l_t1 + t10*s_a1*l_t1;
  const double t12 = 0.5*t11*a_b1*m_f1;
  const double t13 = (s_a11*c_a1*l_t1*c_s1 - s_a1*l_t1*c_a11*c_s1)*m_s1 + (s_a11*c_a1*l_t1*l_s1 - s_a1*l_t1*c_a11*l_s1)*m_f1;
  const double t14 = t13*a_a11;
  const double t15 = t13*a_a1;
  const double t16 = t5*c_a11*l_s1 + t10*s_a11*l_s1;
  const double t17 = 0.5*t16*a_b1*m_f1;
  const double t18 = 0.5*a_a1*t11*m_f1;
  const double t19 = 0.5*t16*a_a11*m_f1;
  const double t24 = t23*t10 - 2.0*c_a1*l_t1*t20 - 2.0*c_a11*l_s1*t22;
  const double t25 = t23*t5 + 2.0*s_a1*l_t1*t20 + 2.0*s_a11*l_s1*t22;
  const double t26 = c_a1*c_a1;
  const double t28 = s_a1*s_a1;
  const double t29 = c_a1*l_t1*t20 + c_a11*c_s1*t22;
  const double t30 = s_a1*l_t1*t20 + s_a11*c_s1*t22;
  const double t32 = s_a11*s_a11;
  const double t33 = c_a11*c_a11;
  const double t35 = s_a1*l_t1;
  const double t36 = c_a1*l_t1;
  const double t37 = s_a11*l_s1;
  const double t38 = c_a11*l_s1;
  dMa[2] = -a_a1*t0;
  dMa[3] = -c_st*s_a2*m_st*a_a2;
  dMa[4] = -t1*a_a11;
  dMa[5] = -0.5*t5*a_b1*m_f1;
  dMa[8] = t6*a_a1;
  dMa[9] = c_st*m_st*c_a2*a_a2;
  dMa[10] = a_a11*t7;
  dMa[11] = -0.5*t10*a_b1*m_f1;
  dMa[14] = t12 - t0*a_x + t14 + t6*a_y;
  dMa[16] = -t14;
  dMa[17] = -t12;
  dMa[21] = c_st*a_y*m_st*c_a2 - c_st*s_a2*m_st*a_x;
  dMa[26] = t15;
  dMa[28] = a_y*t7 - t1*a_x + t17 - t15;
  dMa[29] = -t17;
  dMa[32] = t18;
  dMa[34] = t19;
  dMa[35] = -(t18 + t19 + 0.5*t10*a_y*m_f1 + 0.5*t5*m_f1*a_x);
  dh_dq[2] = -(c_a1*l_t1*m_f1*t20 + c_a1*l_t1*m_s1*t20 + c_t1*c_a1*m_t1*t20);
  dh_dq[3] = -c_st*m_st*c_a2*t21;
  dh_dq[4] = -(m_f1*c_a11*l_s1*t22 + m_s1*c_a11*c_s1*t22);
  dh_dq[5] = 0.5*t23*t10*m_f1;
  dh_dq[8] = -(s_a1*l_t1*m_f1*t20 + s_a1*l_t1*m_s1*t20 + c_t1*s_a1*m_t1*t20);
  dh_dq[9] = -c_st*s_a2*m_st*t21;
  dh_dq[10] = -(s_a11*m_s1*c_s1*t22 + s_a11*m_f1*l_s1*t22);
  dh_dq[11] = -0.5*t23*t5*m_f1;
  dh_dq[14] = -(0.5*(c_a1*t24*l_t1 - s_a1*t25*l_t1 + 2.0*t26*t27*t20 + 2.0*t27*t28*t20)*m_f1 + m_s1*(t26*t27*t20 - t29*c_a1*l_t1 - s_a1*l_t1*t30 + t27*t28*t20));
  dh_dq[16] = -((s_a11*s_a1*l_t1*l_s1*t22 + c_a1*l_t1*c_a11*l_s1*t22)*m_f1 + (s_a11*s_a1*l_t1*c_s1*t22 + c_a1*l_t1*c_a11*c_s1*t22)*m_s1);
  dh_dq[17] = 0.5*(t23*t10*c_a1*l_t1 - t23*t5*s_a1*l_t1)*m_f1;
  dh_dq[26] = -((c_a1*l_t1*c_a11*t20*c_s1 + s_a11*s_a1*l_t1*t20*c_s1)*m_s1 + (c_a1*l_t1*c_a11*t20*l_s1 + s_a11*s_a1*l_t1*t20*l_s1)*m_f1);
  dh_dq[28] = -(m_s1*(t31*t32*t22 - s_a11*c_s1*t30 - t29*c_a11*c_s1 + t31*t33*t22) + 0.5*m_f1*(t24*c_a11*l_s1 + 2.0*t34*t33*t22 - s_a11*t25*l_s1 + 2.0*t34*t32*t22));
  dh_dq[29] = -0.5*m_f1*(t23*s_a11*t5*l_s1 - t23*t10*c_a11*l_s1);
  dh_dq[32] = -0.5*(t5*s_a1*l_t1*t20 - t10*c_a1*l_t1*t20)*m_f1;
  dh_dq[34] = -0.5*(s_a11*t5*l_s1*t22 - t10*c_a11*l_s1*t22)*m_f1;
  dh_dq[35] = 0.25*(t5*t25 - t23*(t10*t10) + t10*t24 - t23*(t5*t5))*m_f1;
  dh_dqd[2] = -(2.0*c_t1*s_a1*m_t1*qd_a1 + 2.0*s_a1*l_t1*m_f1*qd_a1 + 2.0*s_a1*l_t1*m_s1*qd_a1);
  dh_dqd[3] = -2.0*c_st*s_a2*m_st*qd_a2;
  dh_dqd[4] = -(2.0*s_a11*m_f1*qd_a11*l_s1 + 2.0*s_a11*m_s1*c_s1*qd_a11);
  dh_dqd[5] = -t5*qd_b1*m_f1;
  dh_dqd[8] = 2.0*c_a1*l_t1*m_s1*qd_a1 + 2.0*c_t1*c_a1*m_t1*qd_a1 + 2.0*c_a1*l_t1*m_f1*qd_a1;
  dh_dqd[9] = 2.0*c_st*m_st*c_a2*qd_a2;
  dh_dqd[10] = 2.0*m_f1*c_a11*qd_a11*l_s1 + 2.0*m_s1*c_a11*c_s1*qd_a11;
  dh_dqd[11] = -t10*qd_b1*m_f1;
  dh_dqd[16] = 2.0*m_s1*(s_a1*l_t1*c_a11*c_s1*qd_a11 - s_a11*c_a1*l_t1*c_s1*qd_a11) + 2.0*(s_a1*l_t1*c_a11*qd_a11*l_s1 - s_a11*c_a1*l_t1*qd_a11*l_s1)*m_f1;
  dh_dqd[17] = -(t5*c_a1*qd_b1*l_t1 + t10*s_a1*qd_b1*l_t1)*m_f1;
  dh_dqd[26] = -(2.0*m_f1*(s_a1*l_t1*qd_a1*c_a11*l_s1 - s_a11*c_a1*l_t1*qd_a1*l_s1) - 2.0*m_s1*(s_a11*c_a1*l_t1*qd_a1*c_s1 - s_a1*l_t1*qd_a1*c_a11*c_s1));
  dh_dqd[29] = -(t10*s_a11*qd_b1*l_s1 + t5*qd_b1*c_a11*l_s1)*m_f1;
  dh_dqd[32] = (t10*s_a1*l_t1*qd_a1 + t5*c_a1*l_t1*qd_a1)*m_f1;
  dh_dqd[34] = (t5*c_a11*qd_a11*l_s1 + t10*s_a11*qd_a11*l_s1)*m_f1;
  dN[14] = c_t1*c_a1*m_t1*g + c_a1*l_t1*m_s1*g + c_a1*l_t1*m_f1*g;
  dN[21] = c_st*m_st*c_a2*g;
  dN[28] = m_f1*c_a11*l_s1*g + m_s1*c_a11*c_s1*g;
  dN[35] = -0.5*t10*m_f1*g;
  Hr[86] = -t35;
  Hr[122] = t36;
  Hr[158] = -t35;
  Hr[172] = -t37;
  Hr[194] = t36;
  Hr[208] = t38;
  Hr[230] = -t35;
  Hr[244] = -t37;
  Hr[251] = t4;
  Hr[266] = t36;
  Hr[280] = t38;
  Hr[287] = t9;
  Hr[302] = -t35;
  Hr[316] = -t37;
  Hr[323] = -t3;
  Hr[338] = t36;
  Hr[352] = t38;
  Hr[359] = -t8;
  Hr[374] = -c_t1*s_a1;
  Hr[410] = c_t1*c_a1;
  Hr[446] = -t35;
  Hr[460] = -s_a11*c_s1;
  Hr[482] = t36;
  Hr[496] = c_a11*c_s1;
  Hr[518] = -t35;
  Hr[532] = -t37;
  Hr[539] = -(0.5*l_f1*c_b1*t2 - 0.5*l_f1*r_f1*c_b1);
  Hr[554] = t36;
  Hr[568] = t38;
  Hr[575] = 0.5*l_f1*s_b1*r_f1 - 0.5*l_f1*s_b1*t2;
  Hr[597] = -c_st*s_a2;
  Hr[633] = c_st*c_a2;
}

namespace {
const char* const coord_names[] = {"x", "y", "a1", "a2", "a11", "b1"};
const char* const param_names[] = {"g", "m_trunk", "l_t1", "m_t1", "c_t1", "I_t1", "l_s1", "m_s1", "c_s1", "I_s1", "l_f1", "r_f1", "m_f1", "I_f1", "m_st", "c_st", "I_st"};
const char* const param_units[] = {"m/s^2", "kg", "m", "kg", "m", "kg m^2", "m", "kg", "m", "kg m^2", "m", "1", "kg", "kg m^2", "kg", "m", "kg m^2"};
const double param_defaults[] = {9.8100000000000005, 47.460000000000001, 0.42875000000000002, 7, 0.18565000000000001, 0.13425000000000001, 0.43049999999999999, 3.2549999999999999, 0.18640999999999999, 0.055019999999999999, 0.26600000000000001, 0.25, 1.0149999999999999, 0.016199999999999999, 4.2000000000000002, 0.14999999999999999, 0.059999999999999998};
const char* const point_names[] = {"H", "knee1", "ankle1", "heel1", "toe1", "thigh1_com", "shank1_com", "foot1_com", "stump_com"};
const char* const force_names[] = {nullptr};
const char* const joint_names[] = {"hip1", "hip2", "knee1", "ankle1"};
const char* const constraint_names[] = {nullptr};
const char* const body_names[] = {"trunk", "healthy_thigh", "healthy_shank", "healthy_foot", "stump"};
const char* const body_subsystems[] = {"healthy", "healthy", "healthy", "healthy", "healthy"};
const char* const assembly_unknowns[] = {nullptr};
const char* const passive_element_names[] = {"knee1_extension_stop", "ankle1_range"};
const char* const passive_element_laws[] = {"joint_spring", "joint_spring"};
const char* const passive_element_targets[] = {"knee1", "ankle1"};
const int passive_element_offsets[] = {0, 4, 9};
const char* const passive_element_fields[] = {"lower", "stop_stiffness", "stop_damping", "stop_damping_depth", "lower", "upper", "stop_stiffness", "stop_damping", "stop_damping_depth"};
const char* const passive_element_parameters[] = {"knee_stop_angle", "knee_stop_stiffness", "knee_stop_damping", "stop_damping_depth", "ankle_range_lower", "ankle_range_upper", "ankle_stop_stiffness", "ankle_stop_damping", "stop_damping_depth"};
const char* const segment_points[] = {"H", "knee1", "knee1", "ankle1", "heel1", "toe1"};
const char* const foot_points[] = {"heel1", "toe1"};
}  // namespace

const ModelDescriptor descriptor = {
    "healthy", "models/healthy.yaml", false,
    n_coords, n_params, n_constraints, n_points, n_forces, n_joints, 5,
    coord_names, param_names, param_units, param_defaults, point_names, force_names, joint_names,
    constraint_names, body_names, body_subsystems,
    mass_matrix, bias_forces, gravity_forces, constraint_residual, constraint_jacobian, constraint_bias,
    point_positions, point_velocities, point_jacobians, force_lengths, force_gradients, joint_angles,
    joint_gradients, energies, equations_of_motion, dynamics_terms, jacobian_terms,
    0, assembly_unknowns, assembly_guess, assembly_branch,
    2, passive_element_names, passive_element_laws, passive_element_targets,
    passive_element_offsets, passive_element_fields, passive_element_parameters,
    3, segment_points, 2, foot_points, "", ""};

}  // namespace healthy
}  // namespace gait_generated
