// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/coupled.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// Model 'coupled': subsystems healthy, prosthesis.
// Coordinates (10): x, y, a1, a2, a11, b1, a22, thA, thB, b2; rates qd in the same order.
// All arrays are row-major doubles; q, qd (10), p (45, see param::), SI units.
#pragma once
#include "model_descriptor.hpp"

namespace gait_generated {
namespace coupled {

namespace coord {
enum : int { x = 0, y = 1, a1 = 2, a2 = 3, a11 = 4, b1 = 5, a22 = 6, thA = 7, thB = 8, b2 = 9, count = 10 };
}  // namespace coord
namespace param {
enum : int { g = 0, m_trunk = 1, l_t1 = 2, m_t1 = 3, c_t1 = 4, I_t1 = 5, l_s1 = 6, m_s1 = 7, c_s1 = 8, I_s1 = 9, l_f1 = 10, r_f1 = 11, m_f1 = 12, I_f1 = 13, m_st = 14, c_st = 15, I_st = 16, l_t2 = 17, m_t2 = 18, c_t2 = 19, I_t2 = 20, l_AB = 21, m_AB = 22, I_AB = 23, l_AD = 24, m_AD = 25, I_AD = 26, l_BC = 27, m_BC = 28, I_BC = 29, l_CD = 30, m_CD = 31, I_CD = 32, gamma1 = 33, gamma2 = 34, l_s2 = 35, m_s2 = 36, c_s2 = 37, I_s2 = 38, l_f2 = 39, r_f2 = 40, m_f2 = 41, I_f2 = 42, cylinder_upper_offset = 43, cylinder_lower_offset = 44, count = 45 };
}  // namespace param
namespace point {
enum : int { H = 0, knee1 = 1, ankle1 = 2, heel1 = 3, toe1 = 4, thigh1_com = 5, shank1_com = 6, foot1_com = 7, stump_com = 8, A = 9, B = 10, D = 11, C_via_B = 12, C_via_D = 13, ankle2 = 14, heel2 = 15, toe2 = 16, cylinder_upper = 17, cylinder_lower = 18, socket_com = 19, AB_com = 20, AD_com = 21, BC_com = 22, CD_com = 23, pylon_com = 24, foot2_com = 25, count = 26 };
}  // namespace point
namespace force {
enum : int { hydraulic_cylinder = 0, count = 1 };
}  // namespace force
namespace joint {
enum : int { hip1 = 0, hip2 = 1, knee1 = 2, ankle1 = 3, knee2 = 4, ankle2 = 5, count = 6 };
}  // namespace joint
constexpr int n_coords = 10, n_params = 45, n_constraints = 2, n_points = 26, n_forces = 1, n_joints = 6;

// M(q), symmetric positive definite. Writes M (10 x 10). Operations: 118 add, 312 mul, 0 div, 10 calls (440 total).
void mass_matrix(const double* q, const double* p, double* M);
// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces. Writes h (10). Operations: 86 add, 249 mul, 0 div, 10 calls (345 total).
void bias_forces(const double* q, const double* qd, const double* p, double* h);
// N(q) = dV/dq. Writes N (10). Operations: 34 add, 95 mul, 0 div, 10 calls (139 total).
void gravity_forces(const double* q, const double* p, double* N);
// xi(q), loop closure (0 when closed). Writes xi (2). Operations: 8 add, 8 mul, 0 div, 4 calls (20 total).
void constraint_residual(const double* q, const double* p, double* xi);
// Phi(q) = d xi / d q. Writes Phi (2 x 10). Operations: 2 add, 8 mul, 0 div, 4 calls (14 total).
void constraint_jacobian(const double* q, const double* p, double* Phi);
// dPhi/dt qd, the velocity part of the constraint acceleration. Writes out (2). Operations: 8 add, 20 mul, 0 div, 4 calls (32 total).
void constraint_bias(const double* q, const double* qd, const double* p, double* out);
// positions of the named points. Writes r (26 x 2). Operations: 132 add, 86 mul, 0 div, 10 calls (228 total).
void point_positions(const double* q, const double* p, double* r);
// velocities of the named points. Writes v (26 x 2). Operations: 128 add, 136 mul, 0 div, 10 calls (274 total).
void point_velocities(const double* q, const double* qd, const double* p, double* v);
// d r / d q of the named points. Writes J (26 x 2 x 10). Operations: 16 add, 86 mul, 0 div, 10 calls (112 total).
void point_jacobians(const double* q, const double* p, double* J);
// lengths of the force elements. Writes l (1). Operations: 9 add, 12 mul, 0 div, 5 calls (26 total).
void force_lengths(const double* q, const double* p, double* l);
// dl/dq of the force elements. Writes dl (1 x 10). Operations: 14 add, 25 mul, 1 div, 5 calls (45 total).
void force_gradients(const double* q, const double* p, double* dl);
// joint angles (MODEL.md: flexion positive). Writes theta (6). Operations: 4 add, 0 mul, 0 div, 0 calls (4 total).
void joint_angles(const double* q, const double* p, double* theta);
// d theta / d q. Writes G (6 x 10). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_gradients(const double* q, const double* p, double* G);
// where the closure's Newton starts for the assembly unknowns (the branch). Writes guess (2). Operations: 3 add, 2 mul, 0 div, 0 calls (5 total).
void assembly_guess(const double* q, const double* p, double* guess);
// positive on the assembly branch the guess aims at (1 when the description names none). Writes branch (1). Operations: 0 add, 0 mul, 0 div, 1 calls (1 total).
void assembly_branch(const double* q, const double* p, double* branch);
// kinetic and potential energy. Writes T (1), V (1). Operations: 130 add, 234 mul, 0 div, 10 calls (374 total).
void energies(const double* q, const double* qd, const double* p, double* T, double* V);
// M, h = C qd and N together. Writes M (10 x 10), h (10), N (10). Operations: 218 add, 620 mul, 0 div, 10 calls (848 total).
void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq. Writes as in the separate kernels. Operations: 496 add, 815 mul, 1 div, 12 calls (1324 total).
void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order). Writes as dynamics_terms, with r, v (4 x 2) and J (4 x 2 x 10). Operations: 302 add, 699 mul, 1 div, 12 calls (1014 total).
void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills). Writes dMa, dh_dq, dh_dqd, dN (10 x 10), dPhimu (10 x 10), dPhib, dcb_dq, dcb_dqd (2 x 10), Hr (26 x 2 x 10 x 10), Hl (1 x 10 x 10), HG (6 x 10 x 10). Operations: 396 add, 1719 mul, 1 div, 12 calls (2128 total).
void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);

extern const ModelDescriptor descriptor;

}  // namespace coupled
}  // namespace gait_generated
