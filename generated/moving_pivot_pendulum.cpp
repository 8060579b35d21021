// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/moving_pivot_pendulum.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
#include "moving_pivot_pendulum.hpp"

#include <cmath>

#include "trig_batch.hpp"

namespace gait_generated {
namespace moving_pivot_pendulum {

// M(q), symmetric positive definite.
// Writes M (4 x 4). Operations: 9 add, 39 mul, 0 div, 2 calls (50 total).
GAIT_KERNEL void mass_matrix(const double* q, const double* p, double* M) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  const double I1 = p[param::I1];
  const double I2 = p[param::I2];
  const double t0 = m1 + m2;
  const double t5 = l1*l1;
  const double t8 = l2*l2;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double c_th1 = cos_of[0];
  const double t1 = l1*m2*c_th1 + 0.5*m1*l1*c_th1;
  const double c_th2 = cos_of[1];
  const double t2 = 0.5*l2*c_th2*m2;
  const double s_th1 = sin_of[0];
  const double t3 = 0.5*s_th1*m1*l1 + s_th1*l1*m2;
  const double s_th2 = sin_of[1];
  const double t4 = 0.5*l2*m2*s_th2;
  const double t6 = t5*(c_th1*c_th1) + t5*(s_th1*s_th1);
  const double t7 = 0.5*(l2*s_th1*l1*s_th2 + l2*l1*c_th2*c_th1)*m2;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = 0.0;
  M[5] = t0;
  M[6] = t3;
  M[7] = t4;
  M[8] = t1;
  M[9] = t3;
  M[10] = t6*m2 + I1 + 0.25*m1*t6;
  M[11] = t7;
  M[12] = t2;
  M[13] = t4;
  M[14] = t7;
  M[15] = I2 + 0.25*(t8*(c_th2*c_th2) + (s_th2*s_th2)*t8)*m2;
}

// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces.
// Writes h (4). Operations: 6 add, 36 mul, 0 div, 2 calls (44 total).
GAIT_KERNEL void bias_forces(const double* q, const double* qd, const double* p, double* h) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  const double t0 = qd_th1*qd_th1;
  const double t1 = qd_th2*qd_th2;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double s_th1 = sin_of[0];
  const double s_th2 = sin_of[1];
  const double t2 = l2*s_th2*t1 + 2.0*s_th1*t0*l1;
  const double c_th1 = cos_of[0];
  const double c_th2 = cos_of[1];
  const double t3 = l2*c_th2*t1 + 2.0*t0*l1*c_th1;
  h[0] = -(0.5*s_th1*m1*t0*l1 + 0.5*t2*m2);
  h[1] = 0.5*m1*t0*l1*c_th1 + 0.5*t3*m2;
  h[2] = -0.5*m2*(l1*t2*c_th1 - s_th1*t3*l1);
  h[3] = -0.25*(l2*c_th2*t2 - l2*t3*s_th2)*m2;
}

// N(q) = dV/dq.
// Writes N (4). Operations: 2 add, 13 mul, 0 div, 2 calls (17 total).
GAIT_KERNEL void gravity_forces(const double* q, const double* p, double* N) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double g = p[param::g];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double s_th1 = sin_of[0];
  N[0] = 0.0;
  N[1] = m2*g + m1*g;
  N[2] = 0.5*s_th1*m1*l1*g + s_th1*l1*m2*g;
  N[3] = 0.5*l2*m2*sin_of[1]*g;
}

// xi(q), loop closure (0 when closed).
// Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void constraint_residual(const double* q, const double* p, double* xi) {
  (void)q;
  (void)p;
}

// Phi(q) = d xi / d q.
// Writes Phi (0 x 4). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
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
// Writes r (5 x 2). Operations: 12 add, 12 mul, 0 div, 2 calls (26 total).
GAIT_KERNEL void point_positions(const double* q, const double* p, double* r) {
  const double px = q[coord::px];
  const double py = q[coord::py];
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double s_th1 = sin_of[0];
  const double t0 = s_th1*l1;
  const double c_th1 = cos_of[0];
  const double t1 = l1*c_th1;
  const double s_th2 = sin_of[1];
  const double c_th2 = cos_of[1];
  r[0] = px;
  r[1] = py;
  r[2] = px + t0;
  r[3] = -(t1 - py);
  r[4] = l2*s_th2 + px + t0;
  r[5] = -(l2*c_th2 + t1 - py);
  r[6] = 0.5*s_th1*l1 + px;
  r[7] = py - 0.5*l1*c_th1;
  r[8] = 0.5*l2*s_th2 + px + t0;
  r[9] = -(0.5*l2*c_th2 + t1 - py);
}

// velocities of the named points.
// Writes v (5 x 2). Operations: 12 add, 20 mul, 0 div, 2 calls (34 total).
GAIT_KERNEL void point_velocities(const double* q, const double* qd, const double* p, double* v) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_px = qd[coord::px];
  const double qd_py = qd[coord::py];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double c_th1 = cos_of[0];
  const double t0 = l1*qd_th1*c_th1;
  const double s_th1 = sin_of[0];
  const double t1 = s_th1*l1*qd_th1;
  const double c_th2 = cos_of[1];
  const double s_th2 = sin_of[1];
  v[0] = qd_px;
  v[1] = qd_py;
  v[2] = qd_px + t0;
  v[3] = t1 + qd_py;
  v[4] = qd_px + l2*c_th2*qd_th2 + t0;
  v[5] = t1 + qd_py + l2*s_th2*qd_th2;
  v[6] = qd_px + 0.5*l1*qd_th1*c_th1;
  v[7] = 0.5*s_th1*l1*qd_th1 + qd_py;
  v[8] = qd_px + t0 + 0.5*l2*c_th2*qd_th2;
  v[9] = t1 + qd_py + 0.5*l2*s_th2*qd_th2;
}

// d r / d q of the named points.
// Writes J (5 x 2 x 4). Operations: 0 add, 12 mul, 0 div, 2 calls (14 total).
GAIT_KERNEL void point_jacobians(const double* q, const double* p, double* J) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double c_th1 = cos_of[0];
  const double t0 = l1*c_th1;
  const double s_th1 = sin_of[0];
  const double t1 = s_th1*l1;
  const double c_th2 = cos_of[1];
  const double s_th2 = sin_of[1];
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 0.0;
  J[5] = 1.0;
  J[6] = 0.0;
  J[7] = 0.0;
  J[8] = 1.0;
  J[9] = 0.0;
  J[10] = t0;
  J[11] = 0.0;
  J[12] = 0.0;
  J[13] = 1.0;
  J[14] = t1;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = 0.0;
  J[18] = t0;
  J[19] = l2*c_th2;
  J[20] = 0.0;
  J[21] = 1.0;
  J[22] = t1;
  J[23] = l2*s_th2;
  J[24] = 1.0;
  J[25] = 0.0;
  J[26] = 0.5*l1*c_th1;
  J[27] = 0.0;
  J[28] = 0.0;
  J[29] = 1.0;
  J[30] = 0.5*s_th1*l1;
  J[31] = 0.0;
  J[32] = 1.0;
  J[33] = 0.0;
  J[34] = t0;
  J[35] = 0.5*l2*c_th2;
  J[36] = 0.0;
  J[37] = 1.0;
  J[38] = t1;
  J[39] = 0.5*l2*s_th2;
}

// lengths of the force elements.
// Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_lengths(const double* q, const double* p, double* l) {
  (void)q;
  (void)p;
}

// dl/dq of the force elements.
// Writes dl (0 x 4). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_gradients(const double* q, const double* p, double* dl) {
  (void)q;
  (void)p;
}

// joint angles (MODEL.md: flexion positive).
// Writes theta (1). Operations: 1 add, 0 mul, 0 div, 0 calls (1 total).
GAIT_KERNEL void joint_angles(const double* q, const double* p, double* theta) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  (void)p;
  theta[0] = -(th2 - th1);
}

// d theta / d q.
// Writes G (1 x 4). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void joint_gradients(const double* q, const double* p, double* G) {
  (void)q;
  (void)p;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = -1.0;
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
// Writes T (1), V (1). Operations: 15 add, 41 mul, 0 div, 2 calls (58 total).
GAIT_KERNEL void energies(const double* q, const double* qd, const double* p, double* T, double* V) {
  const double py = q[coord::py];
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_px = qd[coord::px];
  const double qd_py = qd[coord::py];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double g = p[param::g];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  const double I1 = p[param::I1];
  const double I2 = p[param::I2];
  const double t0 = 2.0*qd_py;
  const double t2 = 2.0*qd_px;
  const double t6 = 2.0*py;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double s_th1 = sin_of[0];
  const double t1 = s_th1*l1*qd_th1 + t0;
  const double c_th1 = cos_of[0];
  const double t3 = t2 + l1*qd_th1*c_th1;
  const double c_th2 = cos_of[1];
  const double t4 = 2.0*l1*qd_th1*c_th1 + t2 + l2*c_th2*qd_th2;
  const double t5 = l2*sin_of[1]*qd_th2 + 2.0*s_th1*l1*qd_th1 + t0;
  T[0] = 0.125*m1*(t1*t1 + t3*t3) + 0.5*(qd_th1*qd_th1)*I1 + 0.5*I2*(qd_th2*qd_th2) + 0.125*(t4*t4 + t5*t5)*m2;
  V[0] = 0.5*m1*(t6 - l1*c_th1)*g + 0.5*(t6 - l2*c_th2 - 2.0*l1*c_th1)*m2*g;
}

// M, h = C qd and N together.
// Writes M (4 x 4), h (4), N (4). Operations: 17 add, 88 mul, 0 div, 2 calls (107 total).
GAIT_KERNEL void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double g = p[param::g];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  const double I1 = p[param::I1];
  const double I2 = p[param::I2];
  const double t0 = m1 + m2;
  const double t5 = l1*l1;
  const double t8 = l2*l2;
  const double t9 = qd_th1*qd_th1;
  const double t10 = qd_th2*qd_th2;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double c_th1 = cos_of[0];
  const double t1 = l1*m2*c_th1 + 0.5*m1*l1*c_th1;
  const double c_th2 = cos_of[1];
  const double t2 = 0.5*l2*c_th2*m2;
  const double s_th1 = sin_of[0];
  const double t3 = 0.5*s_th1*m1*l1 + s_th1*l1*m2;
  const double s_th2 = sin_of[1];
  const double t4 = 0.5*l2*m2*s_th2;
  const double t6 = t5*(c_th1*c_th1) + t5*(s_th1*s_th1);
  const double t7 = 0.5*(l2*s_th1*l1*s_th2 + l2*l1*c_th2*c_th1)*m2;
  const double t11 = l2*s_th2*t10 + 2.0*s_th1*t9*l1;
  const double t12 = l2*c_th2*t10 + 2.0*t9*l1*c_th1;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = 0.0;
  M[5] = t0;
  M[6] = t3;
  M[7] = t4;
  M[8] = t1;
  M[9] = t3;
  M[10] = t6*m2 + I1 + 0.25*m1*t6;
  M[11] = t7;
  M[12] = t2;
  M[13] = t4;
  M[14] = t7;
  M[15] = I2 + 0.25*(t8*(c_th2*c_th2) + (s_th2*s_th2)*t8)*m2;
  h[0] = -(0.5*s_th1*m1*t9*l1 + 0.5*t11*m2);
  h[1] = 0.5*m1*t9*l1*c_th1 + 0.5*t12*m2;
  h[2] = -0.5*m2*(l1*t11*c_th1 - s_th1*t12*l1);
  h[3] = -0.25*(l2*c_th2*t11 - l2*t12*s_th2)*m2;
  N[0] = 0.0;
  N[1] = m2*g + m1*g;
  N[2] = 0.5*s_th1*m1*l1*g + s_th1*l1*m2*g;
  N[3] = 0.5*l2*m2*s_th2*g;
}

// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq.
// Writes as in the separate kernels. Operations: 42 add, 120 mul, 0 div, 2 calls (164 total).
GAIT_KERNEL void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double px = q[coord::px];
  const double py = q[coord::py];
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_px = qd[coord::px];
  const double qd_py = qd[coord::py];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double g = p[param::g];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  const double I1 = p[param::I1];
  const double I2 = p[param::I2];
  const double t0 = m1 + m2;
  const double t5 = l1*l1;
  const double t8 = l2*l2;
  const double t9 = qd_th1*qd_th1;
  const double t10 = qd_th2*qd_th2;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double c_th1 = cos_of[0];
  const double t1 = l1*m2*c_th1 + 0.5*m1*l1*c_th1;
  const double c_th2 = cos_of[1];
  const double t2 = 0.5*l2*c_th2*m2;
  const double s_th1 = sin_of[0];
  const double t3 = 0.5*s_th1*m1*l1 + s_th1*l1*m2;
  const double s_th2 = sin_of[1];
  const double t4 = 0.5*l2*m2*s_th2;
  const double t6 = t5*(c_th1*c_th1) + t5*(s_th1*s_th1);
  const double t7 = 0.5*(l2*s_th1*l1*s_th2 + l2*l1*c_th2*c_th1)*m2;
  const double t11 = l2*s_th2*t10 + 2.0*s_th1*t9*l1;
  const double t12 = l2*c_th2*t10 + 2.0*t9*l1*c_th1;
  const double t13 = s_th1*l1;
  const double t14 = l1*c_th1;
  const double t15 = l2*s_th2;
  const double t16 = l2*c_th2;
  const double t17 = 0.5*s_th1*l1;
  const double t18 = 0.5*l1*c_th1;
  const double t19 = 0.5*l2*s_th2;
  const double t20 = 0.5*l2*c_th2;
  const double t21 = l1*qd_th1*c_th1;
  const double t22 = s_th1*l1*qd_th1;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = 0.0;
  M[5] = t0;
  M[6] = t3;
  M[7] = t4;
  M[8] = t1;
  M[9] = t3;
  M[10] = t6*m2 + I1 + 0.25*m1*t6;
  M[11] = t7;
  M[12] = t2;
  M[13] = t4;
  M[14] = t7;
  M[15] = I2 + 0.25*(t8*(c_th2*c_th2) + (s_th2*s_th2)*t8)*m2;
  h[0] = -(0.5*s_th1*m1*t9*l1 + 0.5*t11*m2);
  h[1] = 0.5*m1*t9*l1*c_th1 + 0.5*t12*m2;
  h[2] = -0.5*m2*(l1*t11*c_th1 - s_th1*t12*l1);
  h[3] = -0.25*(l2*c_th2*t11 - l2*t12*s_th2)*m2;
  N[0] = 0.0;
  N[1] = m2*g + m1*g;
  N[2] = 0.5*s_th1*m1*l1*g + s_th1*l1*m2*g;
  N[3] = 0.5*l2*m2*s_th2*g;
  r[0] = px;
  r[1] = py;
  r[2] = px + t13;
  r[3] = -(t14 - py);
  r[4] = t15 + px + t13;
  r[5] = -(t16 + t14 - py);
  r[6] = t17 + px;
  r[7] = py - t18;
  r[8] = t19 + px + t13;
  r[9] = -(t20 + t14 - py);
  v[0] = qd_px;
  v[1] = qd_py;
  v[2] = qd_px + t21;
  v[3] = t22 + qd_py;
  v[4] = qd_px + l2*c_th2*qd_th2 + t21;
  v[5] = t22 + qd_py + l2*s_th2*qd_th2;
  v[6] = qd_px + 0.5*l1*qd_th1*c_th1;
  v[7] = 0.5*s_th1*l1*qd_th1 + qd_py;
  v[8] = qd_px + t21 + 0.5*l2*c_th2*qd_th2;
  v[9] = t22 + qd_py + 0.5*l2*s_th2*qd_th2;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 0.0;
  J[5] = 1.0;
  J[6] = 0.0;
  J[7] = 0.0;
  J[8] = 1.0;
  J[9] = 0.0;
  J[10] = t14;
  J[11] = 0.0;
  J[12] = 0.0;
  J[13] = 1.0;
  J[14] = t13;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = 0.0;
  J[18] = t14;
  J[19] = t16;
  J[20] = 0.0;
  J[21] = 1.0;
  J[22] = t13;
  J[23] = t15;
  J[24] = 1.0;
  J[25] = 0.0;
  J[26] = t18;
  J[27] = 0.0;
  J[28] = 0.0;
  J[29] = 1.0;
  J[30] = t17;
  J[31] = 0.0;
  J[32] = 1.0;
  J[33] = 0.0;
  J[34] = t14;
  J[35] = t20;
  J[36] = 0.0;
  J[37] = 1.0;
  J[38] = t13;
  J[39] = t19;
  theta[0] = -(th2 - th1);
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = -1.0;
}

// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order).
// Writes as dynamics_terms, with r, v (0 x 2) and J (0 x 2 x 4). Operations: 18 add, 88 mul, 0 div, 2 calls (108 total).
GAIT_KERNEL void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double g = p[param::g];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  const double I1 = p[param::I1];
  const double I2 = p[param::I2];
  const double t0 = m1 + m2;
  const double t5 = l1*l1;
  const double t8 = l2*l2;
  const double t9 = qd_th1*qd_th1;
  const double t10 = qd_th2*qd_th2;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double c_th1 = cos_of[0];
  const double t1 = l1*m2*c_th1 + 0.5*m1*l1*c_th1;
  const double c_th2 = cos_of[1];
  const double t2 = 0.5*l2*c_th2*m2;
  const double s_th1 = sin_of[0];
  const double t3 = 0.5*s_th1*m1*l1 + s_th1*l1*m2;
  const double s_th2 = sin_of[1];
  const double t4 = 0.5*l2*m2*s_th2;
  const double t6 = t5*(c_th1*c_th1) + t5*(s_th1*s_th1);
  const double t7 = 0.5*(l2*s_th1*l1*s_th2 + l2*l1*c_th2*c_th1)*m2;
  const double t11 = l2*s_th2*t10 + 2.0*s_th1*t9*l1;
  const double t12 = l2*c_th2*t10 + 2.0*t9*l1*c_th1;
  M[0] = t0;
  M[1] = 0.0;
  M[2] = t1;
  M[3] = t2;
  M[4] = 0.0;
  M[5] = t0;
  M[6] = t3;
  M[7] = t4;
  M[8] = t1;
  M[9] = t3;
  M[10] = t6*m2 + I1 + 0.25*m1*t6;
  M[11] = t7;
  M[12] = t2;
  M[13] = t4;
  M[14] = t7;
  M[15] = I2 + 0.25*(t8*(c_th2*c_th2) + (s_th2*s_th2)*t8)*m2;
  h[0] = -(0.5*s_th1*m1*t9*l1 + 0.5*t11*m2);
  h[1] = 0.5*m1*t9*l1*c_th1 + 0.5*t12*m2;
  h[2] = -0.5*m2*(l1*t11*c_th1 - s_th1*t12*l1);
  h[3] = -0.25*(l2*c_th2*t11 - l2*t12*s_th2)*m2;
  N[0] = 0.0;
  N[1] = m2*g + m1*g;
  N[2] = 0.5*s_th1*m1*l1*g + s_th1*l1*m2*g;
  N[3] = 0.5*l2*m2*s_th2*g;
  theta[0] = -(th2 - th1);
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
  G[3] = -1.0;
}

// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills).
// Writes dMa, dh_dq, dh_dqd, dN (4 x 4), dPhimu (4 x 4), dPhib, dcb_dq, dcb_dqd (0 x 4), Hr (5 x 2 x 4 x 4), Hl (0 x 4 x 4), HG (1 x 4 x 4). Operations: 24 add, 189 mul, 0 div, 2 calls (215 total).
GAIT_KERNEL void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG) {
  const double th1 = q[coord::th1];
  const double th2 = q[coord::th2];
  const double qd_th1 = qd[coord::th1];
  const double qd_th2 = qd[coord::th2];
  const double a_px = a[coord::px];
  const double a_py = a[coord::py];
  const double a_th1 = a[coord::th1];
  const double a_th2 = a[coord::th2];
  const double g = p[param::g];
  const double l1 = p[param::l1];
  const double l2 = p[param::l2];
  const double m1 = p[param::m1];
  const double m2 = p[param::m2];
  (void)b;
  (void)mu;
  (void)dPhimu;
  (void)dPhib;
  (void)dcb_dq;
  (void)dcb_dqd;
  (void)Hl;
  (void)HG;
  const double t5 = qd_th1*qd_th1;
  const double t6 = qd_th2*qd_th2;
  const double t8 = l1*l1;
  const double t10 = l2*l2;
  // The sines and cosines of 2 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[2] = {th1, th2};
  double sin_of[2], cos_of[2];
  sincos_batch<2>(trig_argument, sin_of, cos_of);
  const double s_th1 = sin_of[0];
  const double t0 = s_th1*m1*l1 + 2.0*s_th1*l1*m2;
  const double s_th2 = sin_of[1];
  const double c_th1 = cos_of[0];
  const double t1 = m1*l1*c_th1 + 2.0*l1*m2*c_th1;
  const double c_th2 = cos_of[1];
  const double t2 = l2*s_th1*l1*c_th2 - l2*l1*s_th2*c_th1;
  const double t3 = 0.5*m2*t2*a_th2;
  const double t4 = 0.5*m2*t2*a_th1;
  const double t7 = l2*c_th2*t6 + 2.0*t5*l1*c_th1;
  const double t9 = l2*s_th2*t6 + 2.0*s_th1*t5*l1;
  const double t11 = s_th1*l1;
  const double t12 = l1*c_th1;
  dMa[2] = -0.5*t0*a_th1;
  dMa[3] = -0.5*l2*m2*s_th2*a_th2;
  dMa[6] = 0.5*t1*a_th1;
  dMa[7] = 0.5*l2*c_th2*m2*a_th2;
  dMa[10] = -(t3 + 0.5*a_px*t0 - 0.5*a_py*t1);
  dMa[11] = t3;
  dMa[14] = -t4;
  dMa[15] = -(0.5*l2*a_px*m2*s_th2 - t4 - 0.5*l2*c_th2*m2*a_py);
  dh_dq[2] = -(t5*l1*m2*c_th1 + 0.5*m1*t5*l1*c_th1);
  dh_dq[3] = -0.5*l2*c_th2*m2*t6;
  dh_dq[6] = -(s_th1*t5*l1*m2 + 0.5*s_th1*m1*t5*l1);
  dh_dq[7] = -0.5*l2*m2*s_th2*t6;
  dh_dq[10] = 0.5*(t7*l1*c_th1 - 2.0*t8*t5*(c_th1*c_th1) - 2.0*t8*t5*(s_th1*s_th1) + s_th1*l1*t9)*m2;
  dh_dq[11] = -0.5*m2*(l2*l1*c_th2*t6*c_th1 + l2*s_th1*l1*s_th2*t6);
  dh_dq[14] = -0.5*m2*(l2*s_th1*t5*l1*s_th2 + l2*t5*l1*c_th2*c_th1);
  dh_dq[15] = 0.25*m2*(l2*t7*c_th2 + l2*t9*s_th2 - t10*(c_th2*c_th2)*t6 - (s_th2*s_th2)*t10*t6);
  dh_dqd[2] = -(s_th1*m1*l1*qd_th1 + 2.0*s_th1*l1*qd_th1*m2);
  dh_dqd[3] = -l2*m2*s_th2*qd_th2;
  dh_dqd[6] = 2.0*l1*qd_th1*m2*c_th1 + m1*l1*qd_th1*c_th1;
  dh_dqd[7] = l2*c_th2*m2*qd_th2;
  dh_dqd[11] = -(l2*l1*s_th2*qd_th2*c_th1 - l2*s_th1*l1*c_th2*qd_th2)*m2;
  dh_dqd[14] = -m2*(l2*s_th1*l1*qd_th1*c_th2 - l2*l1*qd_th1*s_th2*c_th1);
  dN[10] = 0.5*m1*l1*c_th1*g + l1*m2*c_th1*g;
  dN[15] = 0.5*l2*c_th2*m2*g;
  Hr[42] = -t11;
  Hr[58] = t12;
  Hr[74] = -t11;
  Hr[79] = -l2*s_th2;
  Hr[90] = t12;
  Hr[95] = l2*c_th2;
  Hr[106] = -0.5*s_th1*l1;
  Hr[122] = 0.5*l1*c_th1;
  Hr[138] = -t11;
  Hr[143] = -0.5*l2*s_th2;
  Hr[154] = t12;
  Hr[159] = 0.5*l2*c_th2;
}

namespace {
const char* const coord_names[] = {"px", "py", "th1", "th2"};
const char* const param_names[] = {"g", "l1", "l2", "m1", "m2", "I1", "I2"};
const char* const param_units[] = {"m/s^2", "m", "m", "kg", "kg", "kg m^2", "kg m^2"};
const double param_defaults[] = {9.8100000000000005, 0.90000000000000002, 0.59999999999999998, 1.2, 0.80000000000000004, 0.081000000000000003, 0.024};
const char* const point_names[] = {"pivot", "elbow", "tip", "rod1_com", "rod2_com"};
const char* const force_names[] = {nullptr};
const char* const joint_names[] = {"elbow"};
const char* const constraint_names[] = {nullptr};
const char* const body_names[] = {"rod1", "rod2"};
const char* const body_subsystems[] = {"pendulum", "pendulum"};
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
    "moving_pivot_pendulum", "models/moving_pivot_pendulum.yaml", false,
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

}  // namespace moving_pivot_pendulum
}  // namespace gait_generated
