// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/moving_pivot_rod.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// Model 'moving_pivot_rod': subsystems rod.
// Coordinates (5): px, py, x, y, th; rates qd in the same order.
// All arrays are row-major doubles; q, qd (5), p (5, see param::), SI units.
#pragma once
#include "model_descriptor.hpp"

namespace gait_generated {
namespace moving_pivot_rod {

namespace coord {
enum : int { px = 0, py = 1, x = 2, y = 3, th = 4, count = 5 };
}  // namespace coord
namespace param {
enum : int { g = 0, m_rod = 1, l_rod = 2, I_rod = 3, m_pivot = 4, count = 5 };
}  // namespace param
namespace point {
enum : int { pivot = 0, centre = 1, upper_end = 2, lower_end = 3, count = 4 };
}  // namespace point
namespace force {
enum : int { count = 0 };
}  // namespace force
namespace joint {
enum : int { swing = 0, count = 1 };
}  // namespace joint
constexpr int n_coords = 5, n_params = 5, n_constraints = 2, n_points = 4, n_forces = 0, n_joints = 1;

// M(q), symmetric positive definite. Writes M (5 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void mass_matrix(const double* q, const double* p, double* M);
// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces. Writes h (5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void bias_forces(const double* q, const double* qd, const double* p, double* h);
// N(q) = dV/dq. Writes N (5). Operations: 0 add, 2 mul, 0 div, 0 calls (2 total).
void gravity_forces(const double* q, const double* p, double* N);
// xi(q), loop closure (0 when closed). Writes xi (2). Operations: 4 add, 4 mul, 0 div, 1 calls (9 total).
void constraint_residual(const double* q, const double* p, double* xi);
// Phi(q) = d xi / d q. Writes Phi (2 x 5). Operations: 0 add, 4 mul, 0 div, 1 calls (5 total).
void constraint_jacobian(const double* q, const double* p, double* Phi);
// dPhi/dt qd, the velocity part of the constraint acceleration. Writes out (2). Operations: 0 add, 7 mul, 0 div, 1 calls (8 total).
void constraint_bias(const double* q, const double* qd, const double* p, double* out);
// positions of the named points. Writes r (4 x 2). Operations: 4 add, 4 mul, 0 div, 1 calls (9 total).
void point_positions(const double* q, const double* p, double* r);
// velocities of the named points. Writes v (4 x 2). Operations: 4 add, 6 mul, 0 div, 1 calls (11 total).
void point_velocities(const double* q, const double* qd, const double* p, double* v);
// d r / d q of the named points. Writes J (4 x 2 x 5). Operations: 0 add, 4 mul, 0 div, 1 calls (5 total).
void point_jacobians(const double* q, const double* p, double* J);
// lengths of the force elements. Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_lengths(const double* q, const double* p, double* l);
// dl/dq of the force elements. Writes dl (0 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_gradients(const double* q, const double* p, double* dl);
// joint angles (MODEL.md: flexion positive). Writes theta (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_angles(const double* q, const double* p, double* theta);
// d theta / d q. Writes G (1 x 5). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_gradients(const double* q, const double* p, double* G);
// where the closure's Newton starts for the assembly unknowns (the branch). Writes guess (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_guess(const double* q, const double* p, double* guess);
// positive on the assembly branch the guess aims at (1 when the description names none). Writes branch (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_branch(const double* q, const double* p, double* branch);
// kinetic and potential energy. Writes T (1), V (1). Operations: 5 add, 15 mul, 0 div, 0 calls (20 total).
void energies(const double* q, const double* qd, const double* p, double* T, double* V);
// M, h = C qd and N together. Writes M (5 x 5), h (5), N (5). Operations: 0 add, 2 mul, 0 div, 0 calls (2 total).
void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq. Writes as in the separate kernels. Operations: 12 add, 19 mul, 0 div, 1 calls (32 total).
void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order). Writes as dynamics_terms, with r, v (0 x 2) and J (0 x 2 x 5). Operations: 4 add, 13 mul, 0 div, 1 calls (18 total).
void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills). Writes dMa, dh_dq, dh_dqd, dN (5 x 5), dPhimu (5 x 5), dPhib, dcb_dq, dcb_dqd (2 x 5), Hr (4 x 2 x 5 x 5), Hl (0 x 5 x 5), HG (1 x 5 x 5). Operations: 1 add, 27 mul, 0 div, 1 calls (29 total).
void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);

extern const ModelDescriptor descriptor;

}  // namespace moving_pivot_rod
}  // namespace gait_generated
