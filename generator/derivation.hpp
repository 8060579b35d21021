// Symbolic derivation of the equations of motion of a described planar multibody system
// (Lagrange's equations of the first kind, Eq. (9)/(11) of the paper):
//
//   M(q) qdd + h(q, qd) + N(q) = Q + Phi(q)' lambda,   xi(q) = 0,
//
// with T = sum_b (m_b |v_b|^2 + I_b w_b^2) / 2 and V = sum_b m_b g y_b. Rather than
// differentiating T twice, M is assembled from the centre-of-mass Jacobians J_b = d r_b / d q and
// the angular-rate gradients g_b = d angle_b / d q: M = sum_b m_b J_b' J_b + I_b g_b' g_b, and
// h = C(q, qd) qd = sum_b m_b J_b' (Jdot_b qd) + I_b g_b (gdot_b . qd), where Jdot qd is the
// velocity-dependent part of the acceleration. This is exact; the tests check it against the
// Christoffel form dM/dt qd - d(qd' M qd / 2)/dq by finite differences.
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "description.hpp"

namespace gaitgen {

struct Derived {
  Description desc;
  std::vector<GiNaC::symbol> q, qd, p;  // coordinates, their rates, parameters (by description order)
  int n = 0, n_constraints = 0;         // n_constraints = 2 per coincidence constraint
  // Row-major arrays of expressions; sizes in the comments.
  std::vector<GiNaC::ex> mass_matrix;          // (n x n)
  std::vector<GiNaC::ex> bias_forces;          // h = C qd (n)
  std::vector<GiNaC::ex> gravity_forces;       // N = dV/dq (n)
  std::vector<GiNaC::ex> constraint_residual;  // xi (nc)
  std::vector<GiNaC::ex> constraint_jacobian;  // Phi (nc x n)
  std::vector<GiNaC::ex> constraint_bias;      // dPhi/dt qd (nc)
  std::vector<GiNaC::ex> point_positions;      // (npt x 2)
  std::vector<GiNaC::ex> point_velocities;     // (npt x 2)
  std::vector<GiNaC::ex> point_jacobians;      // (npt x 2 x n)
  std::vector<GiNaC::ex> force_lengths;        // (nf)
  std::vector<GiNaC::ex> force_gradients;      // dl/dq (nf x n)
  std::vector<GiNaC::ex> joint_angles;         // (nj)
  std::vector<GiNaC::ex> joint_gradients;      // (nj x n)
  std::vector<GiNaC::ex> assembly_guess;       // (n_assembly_unknowns) where the closure's Newton starts
  GiNaC::ex assembly_branch;                   // > 0 on the assembly branch the guess aims at (1 if none)
  GiNaC::ex kinetic_energy, potential_energy;

  // Derivatives for the analytic Jacobian of the right-hand side (ConstrainedDynamics::jacobian).
  // a, b (n) and mu (nc) are given vectors (symbols "a_<coord>", "b_<coord>", "mu_<row>"): the
  // runtime passes a = qdd, b = qdd + 2 alpha qd and mu = the multipliers of its Schur solve, so
  // the terms whose value depends on them are directional derivatives, never 3-index tensors.
  std::vector<GiNaC::symbol> a, b, mu;        // (n), (n), (nc)
  std::vector<GiNaC::ex> mass_matrix_a_dq;    // d(M a)/dq (n x n)
  std::vector<GiNaC::ex> bias_forces_dq;      // dh/dq (n x n)
  std::vector<GiNaC::ex> bias_forces_dqd;     // dh/dqd (n x n)
  std::vector<GiNaC::ex> gravity_forces_dq;   // dN/dq (n x n)
  std::vector<GiNaC::ex> constraint_mu_dq;    // d(Phi' mu)/dq (n x n)
  std::vector<GiNaC::ex> constraint_b_dq;     // d(Phi b)/dq (nc x n)
  std::vector<GiNaC::ex> constraint_bias_dq;  // d(dPhi/dt qd)/dq (nc x n)
  std::vector<GiNaC::ex> constraint_bias_dqd; // d(dPhi/dt qd)/dqd (nc x n)
  std::vector<GiNaC::ex> point_hessians;      // d J / d q (npt x 2 x n x n): [(2 p + d) n + i] n + j
  std::vector<GiNaC::ex> force_hessians;      // d^2 l / dq^2 (nf x n x n)
  std::vector<GiNaC::ex> joint_hessians;      // d^2 theta / dq^2 (nj x n x n)
};

// Throws DescriptionError for physically meaningless bodies (mass or inertia expressions that are
// not positive at the default parameters).
Derived derive(const Description& description);

// Substitutes the default parameter values (the generator's --fold-parameters option).
GiNaC::ex fold_parameters(const Derived& d, const GiNaC::ex& e);

}  // namespace gaitgen
