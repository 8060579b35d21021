// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/free_rod.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
#include "free_rod.hpp"

#include <cmath>

#include "trig_batch.hpp"

namespace gait_generated {
namespace free_rod {

// M(q), symmetric positive definite.
// Writes M (3 x 3). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void mass_matrix(const double* q, const double* p, double* M) {
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  (void)q;
  M[0] = m_rod;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = m_rod;
  M[5] = 0.0;
  M[6] = 0.0;
  M[7] = 0.0;
  M[8] = I_rod;
}

// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces.
// Writes h (3). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void bias_forces(const double* q, const double* qd, const double* p, double* h) {
  (void)q;
  (void)qd;
  (void)p;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
}

// N(q) = dV/dq.
// Writes N (3). Operations: 0 add, 1 mul, 0 div, 0 calls (1 total).
GAIT_KERNEL void gravity_forces(const double* q, const double* p, double* N) {
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  (void)q;
  N[0] = 0.0;
  N[1] = m_rod*g;
  N[2] = 0.0;
}

// xi(q), loop closure (0 when closed).
// Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void constraint_residual(const double* q, const double* p, double* xi) {
  (void)q;
  (void)p;
}

// Phi(q) = d xi / d q.
// Writes Phi (0 x 3). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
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
// Writes r (3 x 2). Operations: 4 add, 4 mul, 0 div, 1 calls (9 total).
GAIT_KERNEL void point_positions(const double* q, const double* p, double* r) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*cos_of[0]*l_rod;
  const double t1 = 0.5*sin_of[0]*l_rod;
  r[0] = x;
  r[1] = y;
  r[2] = -(t0 - x);
  r[3] = y - t1;
  r[4] = t0 + x;
  r[5] = y + t1;
}

// velocities of the named points.
// Writes v (3 x 2). Operations: 4 add, 6 mul, 0 div, 1 calls (11 total).
GAIT_KERNEL void point_velocities(const double* q, const double* qd, const double* p, double* v) {
  const double th = q[coord::th];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_th = qd[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*qd_th*sin_of[0]*l_rod;
  const double t1 = 0.5*qd_th*cos_of[0]*l_rod;
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = t0 + qd_x;
  v[3] = qd_y - t1;
  v[4] = -(t0 - qd_x);
  v[5] = qd_y + t1;
}

// d r / d q of the named points.
// Writes J (3 x 2 x 3). Operations: 0 add, 4 mul, 0 div, 1 calls (5 total).
GAIT_KERNEL void point_jacobians(const double* q, const double* p, double* J) {
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*sin_of[0]*l_rod;
  const double t1 = 0.5*cos_of[0]*l_rod;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 1.0;
  J[5] = 0.0;
  J[6] = 1.0;
  J[7] = 0.0;
  J[8] = t0;
  J[9] = 0.0;
  J[10] = 1.0;
  J[11] = -t1;
  J[12] = 1.0;
  J[13] = 0.0;
  J[14] = -t0;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t1;
}

// lengths of the force elements.
// Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void force_lengths(const double* q, const double* p, double* l) {
  (void)q;
  (void)p;
}

// dl/dq of the force elements.
// Writes dl (0 x 3). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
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
// Writes G (1 x 3). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
GAIT_KERNEL void joint_gradients(const double* q, const double* p, double* G) {
  (void)q;
  (void)p;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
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
// Writes T (1), V (1). Operations: 2 add, 9 mul, 0 div, 0 calls (11 total).
GAIT_KERNEL void energies(const double* q, const double* qd, const double* p, double* T, double* V) {
  const double y = q[coord::y];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_th = qd[coord::th];
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  T[0] = 0.5*I_rod*(qd_th*qd_th) + 0.5*m_rod*(qd_x*qd_x + qd_y*qd_y);
  V[0] = m_rod*y*g;
}

// M, h = C qd and N together.
// Writes M (3 x 3), h (3), N (3). Operations: 0 add, 1 mul, 0 div, 0 calls (1 total).
GAIT_KERNEL void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N) {
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  (void)q;
  (void)qd;
  M[0] = m_rod;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = m_rod;
  M[5] = 0.0;
  M[6] = 0.0;
  M[7] = 0.0;
  M[8] = I_rod;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  N[0] = 0.0;
  N[1] = m_rod*g;
  N[2] = 0.0;
}

// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq.
// Writes as in the separate kernels. Operations: 8 add, 11 mul, 0 div, 1 calls (20 total).
GAIT_KERNEL void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double x = q[coord::x];
  const double y = q[coord::y];
  const double th = q[coord::th];
  const double qd_x = qd[coord::x];
  const double qd_y = qd[coord::y];
  const double qd_th = qd[coord::th];
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double l_rod = p[param::l_rod];
  const double I_rod = p[param::I_rod];
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double c_th = cos_of[0];
  const double t0 = 0.5*c_th*l_rod;
  const double s_th = sin_of[0];
  const double t1 = 0.5*s_th*l_rod;
  const double t2 = 0.5*qd_th*s_th*l_rod;
  const double t3 = 0.5*qd_th*c_th*l_rod;
  M[0] = m_rod;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = m_rod;
  M[5] = 0.0;
  M[6] = 0.0;
  M[7] = 0.0;
  M[8] = I_rod;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  N[0] = 0.0;
  N[1] = m_rod*g;
  N[2] = 0.0;
  r[0] = x;
  r[1] = y;
  r[2] = -(t0 - x);
  r[3] = y - t1;
  r[4] = t0 + x;
  r[5] = y + t1;
  v[0] = qd_x;
  v[1] = qd_y;
  v[2] = t2 + qd_x;
  v[3] = qd_y - t3;
  v[4] = -(t2 - qd_x);
  v[5] = qd_y + t3;
  J[0] = 1.0;
  J[1] = 0.0;
  J[2] = 0.0;
  J[3] = 0.0;
  J[4] = 1.0;
  J[5] = 0.0;
  J[6] = 1.0;
  J[7] = 0.0;
  J[8] = t1;
  J[9] = 0.0;
  J[10] = 1.0;
  J[11] = -t0;
  J[12] = 1.0;
  J[13] = 0.0;
  J[14] = -t1;
  J[15] = 0.0;
  J[16] = 1.0;
  J[17] = t0;
  theta[0] = th;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
}

// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order).
// Writes as dynamics_terms, with r, v (0 x 2) and J (0 x 2 x 3). Operations: 0 add, 1 mul, 0 div, 0 calls (1 total).
GAIT_KERNEL void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G) {
  const double th = q[coord::th];
  const double g = p[param::g];
  const double m_rod = p[param::m_rod];
  const double I_rod = p[param::I_rod];
  (void)qd;
  M[0] = m_rod;
  M[1] = 0.0;
  M[2] = 0.0;
  M[3] = 0.0;
  M[4] = m_rod;
  M[5] = 0.0;
  M[6] = 0.0;
  M[7] = 0.0;
  M[8] = I_rod;
  h[0] = 0.0;
  h[1] = 0.0;
  h[2] = 0.0;
  N[0] = 0.0;
  N[1] = m_rod*g;
  N[2] = 0.0;
  theta[0] = th;
  G[0] = 0.0;
  G[1] = 0.0;
  G[2] = 1.0;
}

// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills).
// Writes dMa, dh_dq, dh_dqd, dN (3 x 3), dPhimu (3 x 3), dPhib, dcb_dq, dcb_dqd (0 x 3), Hr (3 x 2 x 3 x 3), Hl (0 x 3 x 3), HG (1 x 3 x 3). Operations: 0 add, 4 mul, 0 div, 1 calls (5 total).
GAIT_KERNEL void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG) {
  const double th = q[coord::th];
  const double l_rod = p[param::l_rod];
  (void)qd;
  (void)a;
  (void)b;
  (void)mu;
  (void)dMa;
  (void)dh_dq;
  (void)dh_dqd;
  (void)dN;
  (void)dPhimu;
  (void)dPhib;
  (void)dcb_dq;
  (void)dcb_dqd;
  (void)Hl;
  (void)HG;
  // The sines and cosines of 1 angles in one vectorisable call (trig_batch.hpp).
  const double trig_argument[1] = {th};
  double sin_of[1], cos_of[1];
  sincos_batch<1>(trig_argument, sin_of, cos_of);
  const double t0 = 0.5*cos_of[0]*l_rod;
  const double t1 = 0.5*sin_of[0]*l_rod;
  Hr[26] = t0;
  Hr[35] = t1;
  Hr[44] = -t0;
  Hr[53] = -t1;
}

namespace {
const char* const coord_names[] = {"x", "y", "th"};
const char* const param_names[] = {"g", "m_rod", "l_rod", "I_rod"};
const char* const param_units[] = {"m/s^2", "kg", "m", "kg m^2"};
const double param_defaults[] = {9.8100000000000005, 1, 0.29999999999999999, 0.0074999999999999997};
const char* const point_names[] = {"centre", "end_a", "end_b"};
const char* const force_names[] = {nullptr};
const char* const joint_names[] = {"tilt"};
const char* const constraint_names[] = {nullptr};
const char* const body_names[] = {"rod"};
const char* const body_subsystems[] = {"rod"};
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
    "free_rod", "models/free_rod.yaml", false,
    n_coords, n_params, n_constraints, n_points, n_forces, n_joints, 1,
    coord_names, param_names, param_units, param_defaults, point_names, force_names, joint_names,
    constraint_names, body_names, body_subsystems,
    mass_matrix, bias_forces, gravity_forces, constraint_residual, constraint_jacobian, constraint_bias,
    point_positions, point_velocities, point_jacobians, force_lengths, force_gradients, joint_angles,
    joint_gradients, energies, equations_of_motion, dynamics_terms, rhs_terms, jacobian_terms,
    0, assembly_unknowns, assembly_guess, assembly_branch,
    0, passive_element_names, passive_element_laws, passive_element_targets,
    passive_element_offsets, passive_element_fields, passive_element_parameters,
    0, segment_points, 0, foot_points, "", ""};

}  // namespace free_rod
}  // namespace gait_generated
