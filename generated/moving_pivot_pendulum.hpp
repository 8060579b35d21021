// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from models/moving_pivot_pendulum.yaml.
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// Model 'moving_pivot_pendulum': subsystems pendulum.
// Coordinates (4): px, py, th1, th2; rates qd in the same order.
// All arrays are row-major doubles; q, qd (4), p (7, see param::), SI units.
#pragma once
#include "model_descriptor.hpp"

namespace gait_generated {
namespace moving_pivot_pendulum {

namespace coord {
enum : int { px = 0, py = 1, th1 = 2, th2 = 3, count = 4 };
}  // namespace coord
namespace param {
enum : int { g = 0, l1 = 1, l2 = 2, m1 = 3, m2 = 4, I1 = 5, I2 = 6, count = 7 };
}  // namespace param
namespace point {
enum : int { pivot = 0, elbow = 1, tip = 2, rod1_com = 3, rod2_com = 4, count = 5 };
}  // namespace point
namespace force {
enum : int { count = 0 };
}  // namespace force
namespace joint {
enum : int { elbow = 0, count = 1 };
}  // namespace joint
constexpr int n_coords = 4, n_params = 7, n_constraints = 0, n_points = 5, n_forces = 0, n_joints = 1;

// M(q), symmetric positive definite. Writes M (4 x 4). Operations: 9 add, 39 mul, 0 div, 2 calls (50 total).
void mass_matrix(const double* q, const double* p, double* M);
// h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces. Writes h (4). Operations: 6 add, 36 mul, 0 div, 2 calls (44 total).
void bias_forces(const double* q, const double* qd, const double* p, double* h);
// N(q) = dV/dq. Writes N (4). Operations: 2 add, 13 mul, 0 div, 2 calls (17 total).
void gravity_forces(const double* q, const double* p, double* N);
// xi(q), loop closure (0 when closed). Writes xi (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_residual(const double* q, const double* p, double* xi);
// Phi(q) = d xi / d q. Writes Phi (0 x 4). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_jacobian(const double* q, const double* p, double* Phi);
// dPhi/dt qd, the velocity part of the constraint acceleration. Writes out (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void constraint_bias(const double* q, const double* qd, const double* p, double* out);
// positions of the named points. Writes r (5 x 2). Operations: 12 add, 12 mul, 0 div, 2 calls (26 total).
void point_positions(const double* q, const double* p, double* r);
// velocities of the named points. Writes v (5 x 2). Operations: 12 add, 20 mul, 0 div, 2 calls (34 total).
void point_velocities(const double* q, const double* qd, const double* p, double* v);
// d r / d q of the named points. Writes J (5 x 2 x 4). Operations: 0 add, 12 mul, 0 div, 2 calls (14 total).
void point_jacobians(const double* q, const double* p, double* J);
// lengths of the force elements. Writes l (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_lengths(const double* q, const double* p, double* l);
// dl/dq of the force elements. Writes dl (0 x 4). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void force_gradients(const double* q, const double* p, double* dl);
// joint angles (MODEL.md: flexion positive). Writes theta (1). Operations: 1 add, 0 mul, 0 div, 0 calls (1 total).
void joint_angles(const double* q, const double* p, double* theta);
// d theta / d q. Writes G (1 x 4). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void joint_gradients(const double* q, const double* p, double* G);
// where the closure's Newton starts for the assembly unknowns (the branch). Writes guess (0). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_guess(const double* q, const double* p, double* guess);
// positive on the assembly branch the guess aims at (1 when the description names none). Writes branch (1). Operations: 0 add, 0 mul, 0 div, 0 calls (0 total).
void assembly_branch(const double* q, const double* p, double* branch);
// kinetic and potential energy. Writes T (1), V (1). Operations: 15 add, 41 mul, 0 div, 2 calls (58 total).
void energies(const double* q, const double* qd, const double* p, double* T, double* V);
// M, h = C qd and N together. Writes M (4 x 4), h (4), N (4). Operations: 17 add, 88 mul, 0 div, 2 calls (107 total).
void equations_of_motion(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
// M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint angles and d theta/dq. Writes as in the separate kernels. Operations: 42 add, 120 mul, 0 div, 2 calls (164 total).
void dynamics_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in their order). Writes as dynamics_terms, with r, v (0 x 2) and J (0 x 2 x 4). Operations: 18 add, 88 mul, 0 div, 2 calls (108 total).
void rhs_terms(const double* q, const double* qd, const double* p, double* M, double* h, double* N, double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl, double* theta, double* G);
// derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force lengths and joint angles; only the nonzero entries are written (the caller zero-fills). Writes dMa, dh_dq, dh_dqd, dN (4 x 4), dPhimu (4 x 4), dPhib, dcb_dq, dcb_dqd (0 x 4), Hr (5 x 2 x 4 x 4), Hl (0 x 4 x 4), HG (1 x 4 x 4). Operations: 24 add, 189 mul, 0 div, 2 calls (215 total).
void jacobian_terms(const double* q, const double* qd, const double* a, const double* b, const double* mu, const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu, double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);

extern const ModelDescriptor descriptor;

}  // namespace moving_pivot_pendulum
}  // namespace gait_generated
