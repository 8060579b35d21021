// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/prosthesis_single_axis.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// Model 'prosthesis_single_axis': subsystems prosthesis.
// Coordinates (5): x, y, a2, a22, b2; rates qd in the same order.
// All arrays are row-major doubles; q, qd (5), p (15, see param::), SI units.
#pragma once
#include "model_descriptor.hpp"

namespace gait_generated {
namespace prosthesis_single_axis {

namespace coord {
enum : int { x = 0, y = 1, a2 = 2, a22 = 3, b2 = 4, count = 5 };
}  // namespace coord
namespace param {
enum : int { g = 0, l_t2 = 1, m_t2 = 2, c_t2 = 3, I_t2 = 4, m_knee = 5, knee_alignment_offset = 6, l_s2 = 7, m_s2 = 8, c_s2 = 9, I_s2 = 10, l_f2 = 11, r_f2 = 12, m_f2 = 13, I_f2 = 14, count = 15 };
}  // namespace param
namespace point {
enum : int { H = 0, knee_line = 1, knee2 = 2, pylon_end = 3, ankle2 = 4, heel2 = 5, toe2 = 6, socket_com = 7, pylon_com = 8, foot2_com = 9, count = 10 };
}  // namespace point
namespace force {
enum : int { count = 0 };
}  // namespace force
namespace joint {
enum : int { knee2 = 0, ankle2 = 1, count = 2 };
}  // namespace joint
constexpr int n_coords = 5, n_params = 15, n_constraints = 0, n_points = 10, n_forces = 0, n_joints = 2;

// M(q), symmetric positive definite. Writes M (5 x 5). Operations: 37 add, 77 mul, 0 div, 5 calls (119 total).
void mass_matrix(const double* q, const double* p, double* M);
// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces. Writes h (5). Operations: 28 add, 72 mul, 0 div, 5 calls (105 total).
void bias_forces(const double* q, const double* qd, const double* p, double* h);
// N(q) = dV/dq. Writes N (5). Operations: 13 add, 30 mul, 0 div, 5 calls (48 total).
void gravity_forces(const double* q, const double* p, double* N);
// xi(q), loop closure (0 when closed). Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_residual(const double* q, const double* p, double* xi);
// Phi(q) = d xi / d q. Writes Phi (0 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_jacobian(const double* q, const double* p, double* Phi);
// dPhi/dt qd, the velocity part of the constraint acceleration. Writes out (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_bias(const double* q, const double* qd, const double* p, double* out);
// positions of the named points. Writes r (10 x 2). Operations: 63 add, 33 mul, 0 div, 5 calls (101 total).
void point_positions(const double* q, const double* p, double* r);
// velocities of the named points. Writes v (10 x 2). Operations: 45 add, 53 mul, 0 div, 5 calls (103 total).
void point_velocities(const double* q, const double* qd, const double* p, double* v);
// d r / d q of the named points. Writes J (10 x 2 x 5). Operations: 9 add, 33 mul, 0 div, 5 calls (47 total).
void point_jacobians(const double* q, const double* p, double* J);
// lengths of the force elements. Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_lengths(const double* q, const double* p, double* l);
// dl/dq of the force elements. Writes dl (0 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_gradients(const double* q, const double* p, double* dl);
// joint angles (MODEL.md: flexion positive). Writes theta (2). Operations: 2 add, 0 mul, 0 div, 0 calls (2 total).
void joint_angles(const double* q, const double* p, double* theta);
// d theta / d q. Writes G (2 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_gradients(const double* q, const double* p, double* G);
// where the closure's Newton starts for the assembly unknowns (the branch). Writes guess (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_guess(const double* q, const double* p, double* guess);
// positive on the assembly branch the guess aims at (1 when the description names none). Writes branch (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_branch(const double* q, const double* p, double* branch);
// kinetic and potential energy. Writes T (1), V (1). Operations: 48 add, 84 mul, 0 div, 5 calls (137 total).
void energies(const double* q, const double* qd, const double* p, double* T, double* V);
// M, h = C qd and N together. Writes M (5 x 5), h (5), N (5). Operations: 63 add, 153 mul, 0 div, 5 calls (221 total).
void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq. Writes as in the separate kernels. Operations: 163 add, 205 mul, 0 div, 5 calls (373 total).
void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order). Writes as dynamics_terms, with r, v (2 x 2) and J (2 x 2 x 5). Operations: 97 add, 169 mul, 0 div, 5 calls (271 total).
void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills). Writes dMa, dh_dq, dh_dqd, dN (5 x 5), dPhimu (5 x 5), dPhib, dcb_dq, dcb_dqd (0 x 5), Hr (10 x 2 x 5 x 5), Hl (0 x 5 x 5), HG (2 x 5 x 5). Operations: 96 add, 350 mul, 0 div, 5 calls (451 total).
void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);

extern const ModelDescriptor descriptor;

}  // namespace prosthesis_single_axis
}  // namespace gait_generated
