// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/healthy.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// Model 'healthy': subsystems healthy.
// Coordinates (6): x, y, a1, a2, a11, b1; rates qd in the same order.
// All arrays are row-major doubles; q, qd (6), p (17, see param::), SI units.
#pragma once
#include "model_descriptor.hpp"

namespace gait_generated {
namespace healthy {

namespace coord {
enum : int { x = 0, y = 1, a1 = 2, a2 = 3, a11 = 4, b1 = 5, count = 6 };
}  // namespace coord
namespace param {
enum : int { g = 0, m_trunk = 1, l_t1 = 2, m_t1 = 3, c_t1 = 4, I_t1 = 5, l_s1 = 6, m_s1 = 7, c_s1 = 8, I_s1 = 9, l_f1 = 10, r_f1 = 11, m_f1 = 12, I_f1 = 13, m_st = 14, c_st = 15, I_st = 16, count = 17 };
}  // namespace param
namespace point {
enum : int { H = 0, knee1 = 1, ankle1 = 2, heel1 = 3, toe1 = 4, thigh1_com = 5, shank1_com = 6, foot1_com = 7, stump_com = 8, count = 9 };
}  // namespace point
namespace force {
enum : int { count = 0 };
}  // namespace force
namespace joint {
enum : int { hip1 = 0, hip2 = 1, knee1 = 2, ankle1 = 3, count = 4 };
}  // namespace joint
constexpr int n_coords = 6, n_params = 17, n_constraints = 0, n_points = 9, n_forces = 0, n_joints = 4;

// M(q), symmetric positive definite. Writes M (6 x 6). Operations: 31 add, 93 mul, 0 div, 4 calls (128 total).
void mass_matrix(const double* q, const double* p, double* M);
// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces. Writes h (6). Operations: 22 add, 78 mul, 0 div, 4 calls (104 total).
void bias_forces(const double* q, const double* qd, const double* p, double* h);
// N(q) = dV/dq. Writes N (6). Operations: 9 add, 30 mul, 0 div, 4 calls (43 total).
void gravity_forces(const double* q, const double* p, double* N);
// xi(q), loop closure (0 when closed). Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_residual(const double* q, const double* p, double* xi);
// Phi(q) = d xi / d q. Writes Phi (0 x 6). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_jacobian(const double* q, const double* p, double* Phi);
// dPhi/dt qd, the velocity part of the constraint acceleration. Writes out (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_bias(const double* q, const double* qd, const double* p, double* out);
// positions of the named points. Writes r (9 x 2). Operations: 35 add, 30 mul, 0 div, 4 calls (69 total).
void point_positions(const double* q, const double* p, double* r);
// velocities of the named points. Writes v (9 x 2). Operations: 35 add, 44 mul, 0 div, 4 calls (83 total).
void point_velocities(const double* q, const double* qd, const double* p, double* v);
// d r / d q of the named points. Writes J (9 x 2 x 6). Operations: 3 add, 30 mul, 0 div, 4 calls (37 total).
void point_jacobians(const double* q, const double* p, double* J);
// lengths of the force elements. Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_lengths(const double* q, const double* p, double* l);
// dl/dq of the force elements. Writes dl (0 x 6). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_gradients(const double* q, const double* p, double* dl);
// joint angles (MODEL.md: flexion positive). Writes theta (4). Operations: 2 add, 0 mul, 0 div, 0 calls (2 total).
void joint_angles(const double* q, const double* p, double* theta);
// d theta / d q. Writes G (4 x 6). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_gradients(const double* q, const double* p, double* G);
// where the closure's Newton starts for the assembly unknowns (the branch). Writes guess (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_guess(const double* q, const double* p, double* guess);
// positive on the assembly branch the guess aims at (1 when the description names none). Writes branch (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_branch(const double* q, const double* p, double* branch);
// kinetic and potential energy. Writes T (1), V (1). Operations: 42 add, 92 mul, 0 div, 4 calls (138 total).
void energies(const double* q, const double* qd, const double* p, double* T, double* V);
// M, h = C qd and N together. Writes M (6 x 6), h (6), N (6). Operations: 57 add, 189 mul, 0 div, 4 calls (250 total).
void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq. Writes as in the separate kernels. Operations: 127 add, 247 mul, 0 div, 4 calls (378 total).
void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order). Writes as dynamics_terms, with r, v (2 x 2) and J (2 x 2 x 6). Operations: 83 add, 213 mul, 0 div, 4 calls (300 total).
void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills). Writes dMa, dh_dq, dh_dqd, dN (6 x 6), dPhimu (6 x 6), dPhib, dcb_dq, dcb_dqd (0 x 6), Hr (9 x 2 x 6 x 6), Hl (0 x 6 x 6), HG (4 x 6 x 6). Operations: 84 add, 452 mul, 0 div, 4 calls (540 total).
void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);

extern const ModelDescriptor descriptor;

}  // namespace healthy
}  // namespace gait_generated
