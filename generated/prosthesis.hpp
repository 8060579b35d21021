// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/prosthesis.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// Model 'prosthesis': subsystems prosthesis.
// Coordinates (7): x, y, a2, a22, thA, thB, b2; rates qd in the same order.
// All arrays are row-major doubles; q, qd (7), p (29, see param::), SI units.
#pragma once
#include "model_descriptor.hpp"

namespace gait_generated {
namespace prosthesis {

namespace coord {
enum : int { x = 0, y = 1, a2 = 2, a22 = 3, thA = 4, thB = 5, b2 = 6, count = 7 };
}  // namespace coord
namespace param {
enum : int { g = 0, l_t2 = 1, m_t2 = 2, c_t2 = 3, I_t2 = 4, l_AB = 5, m_AB = 6, I_AB = 7, l_AD = 8, m_AD = 9, I_AD = 10, l_BC = 11, m_BC = 12, I_BC = 13, l_CD = 14, m_CD = 15, I_CD = 16, gamma1 = 17, gamma2 = 18, l_s2 = 19, m_s2 = 20, c_s2 = 21, I_s2 = 22, l_f2 = 23, r_f2 = 24, m_f2 = 25, I_f2 = 26, cylinder_upper_offset = 27, cylinder_lower_offset = 28, count = 29 };
}  // namespace param
namespace point {
enum : int { H = 0, A = 1, B = 2, D = 3, C_via_B = 4, C_via_D = 5, ankle2 = 6, heel2 = 7, toe2 = 8, cylinder_upper = 9, cylinder_lower = 10, socket_com = 11, AB_com = 12, AD_com = 13, BC_com = 14, CD_com = 15, pylon_com = 16, foot2_com = 17, count = 18 };
}  // namespace point
namespace force {
enum : int { hydraulic_cylinder = 0, count = 1 };
}  // namespace force
namespace joint {
enum : int { knee2 = 0, ankle2 = 1, count = 2 };
}  // namespace joint
constexpr int n_coords = 7, n_params = 29, n_constraints = 2, n_points = 18, n_forces = 1, n_joints = 2;

// M(q), symmetric positive definite. Writes M (7 x 7). Operations: 83 add, 221 mul, 0 div, 7 calls (311 total).
void mass_matrix(const double* q, const double* p, double* M);
// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces. Writes h (7). Operations: 62 add, 172 mul, 0 div, 7 calls (241 total).
void bias_forces(const double* q, const double* qd, const double* p, double* h);
// N(q) = dV/dq. Writes N (7). Operations: 23 add, 65 mul, 0 div, 7 calls (95 total).
void gravity_forces(const double* q, const double* p, double* N);
// xi(q), loop closure (0 when closed). Writes xi (2). Operations: 8 add, 8 mul, 0 div, 4 calls (20 total).
void constraint_residual(const double* q, const double* p, double* xi);
// Phi(q) = d xi / d q. Writes Phi (2 x 7). Operations: 2 add, 8 mul, 0 div, 4 calls (14 total).
void constraint_jacobian(const double* q, const double* p, double* Phi);
// dPhi/dt qd, the velocity part of the constraint acceleration. Writes out (2). Operations: 8 add, 20 mul, 0 div, 4 calls (32 total).
void constraint_bias(const double* q, const double* qd, const double* p, double* out);
// positions of the named points. Writes r (18 x 2). Operations: 97 add, 56 mul, 0 div, 7 calls (160 total).
void point_positions(const double* q, const double* p, double* r);
// velocities of the named points. Writes v (18 x 2). Operations: 93 add, 92 mul, 0 div, 7 calls (192 total).
void point_velocities(const double* q, const double* qd, const double* p, double* v);
// d r / d q of the named points. Writes J (18 x 2 x 7). Operations: 13 add, 56 mul, 0 div, 7 calls (76 total).
void point_jacobians(const double* q, const double* p, double* J);
// lengths of the force elements. Writes l (1). Operations: 9 add, 12 mul, 0 div, 5 calls (26 total).
void force_lengths(const double* q, const double* p, double* l);
// dl/dq of the force elements. Writes dl (1 x 7). Operations: 14 add, 25 mul, 1 div, 5 calls (45 total).
void force_gradients(const double* q, const double* p, double* dl);
// joint angles (MODEL.md: flexion positive). Writes theta (2). Operations: 2 add, 0 mul, 0 div, 0 calls (2 total).
void joint_angles(const double* q, const double* p, double* theta);
// d theta / d q. Writes G (2 x 7). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_gradients(const double* q, const double* p, double* G);
// where the closure's Newton starts for the assembly unknowns (the branch). Writes guess (2). Operations: 3 add, 2 mul, 0 div, 0 calls (5 total).
void assembly_guess(const double* q, const double* p, double* guess);
// positive on the assembly branch the guess aims at (1 when the description names none). Writes branch (1). Operations: 0 add, 0 mul, 0 div, 1 calls (1 total).
void assembly_branch(const double* q, const double* p, double* branch);
// kinetic and potential energy. Writes T (1), V (1). Operations: 86 add, 146 mul, 0 div, 7 calls (239 total).
void energies(const double* q, const double* qd, const double* p, double* T, double* V);
// M, h = C qd and N together. Writes M (7 x 7), h (7), N (7). Operations: 153 add, 434 mul, 0 div, 7 calls (594 total).
void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq. Writes as in the separate kernels. Operations: 361 add, 571 mul, 1 div, 9 calls (942 total).
void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order). Writes as dynamics_terms, with r, v (2 x 2) and J (2 x 2 x 7). Operations: 211 add, 489 mul, 1 div, 9 calls (710 total).
void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills). Writes dMa, dh_dq, dh_dqd, dN (7 x 7), dPhimu (7 x 7), dPhib, dcb_dq, dcb_dqd (2 x 7), Hr (18 x 2 x 7 x 7), Hl (1 x 7 x 7), HG (2 x 7 x 7). Operations: 306 add, 1274 mul, 1 div, 9 calls (1590 total).
void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);

extern const ModelDescriptor descriptor;

}  // namespace prosthesis
}  // namespace gait_generated
