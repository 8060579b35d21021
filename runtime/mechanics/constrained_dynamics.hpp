// Constrained dynamics with prescribed coordinates (paper Eqs. 9, 11, 15).
//
// z splits into free coordinates f (integrated) and prescribed ones p (given functions of time,
// e.g. the hip x, y and the thigh a2 driving the prosthesis, section 3.2). The equations of the
// prescribed coordinates are dropped (they carry whatever force drives them); the free ones obey
//
//   [ M_ff  Phi_f' ] [ qdd_f  ]   [ Q_f - h_f - N_f - M_fp qdd_p                               ]
//   [ Phi_f   0    ] [ -lambda] = [ -dPhi/dt qd - Phi_p qdd_p - 2 alpha Phi qd - beta^2 xi ]
//
// (Baumgarte-stabilised acceleration-level closure). It is solved by the Schur complement:
// Cholesky of M_ff (SPD), then S = Phi_f M_ff^-1 Phi_f' (nc x nc); a near-singular S is the
// four-bar at a locked configuration and is reported, not divided by. All matrices have fixed
// maximum sizes: no allocation in the right-hand side. Positions and velocities are also
// projected back onto xi = 0, Phi qd = 0 (Gauss-Newton, minimum-norm) by the integrator.
//
// State vector y = [q_f (nf), qd_f (nf), internal states of the force elements].
//
// Analytic Jacobian (jacobian()). Write A (n) for the full acceleration (A_f = qdd_f, A_p =
// qdd_p) and mu for the Schur solve's multipliers; the right-hand side then solves
//
//   (M A)_f + (Phi' mu)_f = (Q - h - N)_f,   Phi A = -dPhi/dt qd - 2 alpha Phi qd - beta^2 xi.
//
// Differentiating both at fixed t with respect to one entry x of y (a free q_j, qd_j or an
// internal state) gives the same saddle-point system for (dA_f, dmu),
//
//   M_ff dA_f + Phi_f' dmu = R1,   Phi_f dA_f = R2,   solved as above with the factorizations
//   of the right-hand side:  dmu = S^-1 (Phi_f M_ff^-1 R1 - R2),  dA_f = M_ff^-1 (R1 - Phi_f' dmu),
//
// with, for x = q_j:  R1 = [dQ/dq_j - dh/dq_j - dN/dq_j - d(M a)/dq_j - d(Phi' mu)/dq_j]_f at a = A,
//                     R2 = -d(dPhi/dt qd)/dq_j - d(Phi b)/dq_j - beta^2 Phi_:j at b = A + 2 alpha qd
//                          (dxi/dq = Phi);
//      for x = qd_j: R1 = [dQ/dqd_j - dh/dqd_j]_f,  R2 = -d(dPhi/dt qd)/dqd_j - 2 alpha Phi_:j;
//      for x = s_k:  R1 = [dQ/ds_k]_f,              R2 = 0.
// The a-, b- and mu-contracted derivatives, dh, dN, d(dPhi/dt qd) and the second derivatives of
// the point positions, force lengths and joint angles come from the generated jacobian_terms
// kernel (MultibodySystem::evaluate_derivatives); dQ from each element's add_jacobian. Prescribed
// coordinates are functions of t only and have no column. Elements without an analytic
// derivative (and all elements with internal states) are differenced centrally, their internal
// state rates (the rows of y's internal part) too; the rows of q_f are d qd_f / dy = [0 I 0].
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/mechanics/multibody.hpp"
#include "runtime/mechanics/small_cholesky.hpp"

namespace gait {

struct PrescribedMotion {
  std::vector<int> coords;  // indices in z of the prescribed coordinates
  // Fills q, qd, qdd (each coords.size()) at time t.
  std::function<void(double t, double* q, double* qd, double* qdd)> motion;
};

struct StabilisationOptions {
  double alpha = 20, beta = 20;  // Baumgarte gains [1/s]
};

enum class DynamicsStatus { ok = 0, singular_constraint, non_finite };

class ConstrainedDynamics;

// The prescribed coordinates' values at time t (NaN: none yet).
struct PrescribedValues {
  double t = std::numeric_limits<double>::quiet_NaN();
  double q[kMaxCoords], qd[kMaxCoords], qdd[kMaxCoords];
};

// What one evaluation of a ConstrainedDynamics writes (MuJoCo's mjData beside its mjModel): the
// kinematics, the factorizations the Jacobian reuses after the right-hand side, and the prescribed
// motion at the last time asked for. The dynamics itself is immutable, so one model serves any
// number of threads, each with a workspace of its own. Every evaluation overwrites what it reads
// (the drive cache is keyed by t, and the motion is a function of t alone), so which workspace an
// evaluation gets does not change a bit of its result.
class DynamicsWorkspace {
 public:
  explicit DynamicsWorkspace(const ConstrainedDynamics& dynamics);

 private:
  friend class ConstrainedDynamics;
  Kinematics k_;
  KinematicsDerivatives dk_;
  CoordVector q_, qd_, Q_, pqdd_;
  // CVODE evaluates the right-hand side, the projection and the event functions several times at
  // one t (Newton iterations), and the drive's Fourier series is a sizeable part of one evaluation.
  PrescribedValues drive_;
  // The latest derivatives() solve, reused by jacobian().
  SmallCholesky<kMaxCoords> chol_;         // of M_ff
  SmallCholesky<kMaxConstraints> schur_;   // of S = Phi_f M_ff^-1 Phi_f'
  double Mff_[kMaxCoords * kMaxCoords];    // M_ff (row stride n_free) when coordinates are prescribed
  double W_[kMaxConstraints][kMaxCoords];  // L^-1 Phi_f' by columns (M_ff = L L')
  ConstraintMatrix Phif_;
  CoordVector qdd_;
  ConstraintVector mu_;
};

// The model: the system, its force elements, the prescribed motion and the stabilisation.
// Immutable and thread-safe; every evaluation writes into the caller's DynamicsWorkspace.
class ConstrainedDynamics {
 public:
  ConstrainedDynamics(const MultibodySystem& system, ForceList forces, PrescribedMotion prescribed = {},
                      StabilisationOptions stabilisation = {});

  const MultibodySystem& system() const { return system_; }
  const ForceList& forces() const { return forces_; }
  int n_free() const { return static_cast<int>(free_.size()); }
  const std::vector<int>& free_coords() const { return free_; }
  const std::vector<int>& prescribed_coords() const { return prescribed_.coords; }
  int n_internal() const { return n_internal_; }
  int state_size() const { return 2 * n_free() + n_internal_; }
  // The points the force elements read (ForceElement::jacobian_points): the workspace assembles
  // only their Jacobians, and the right-hand side computes only their kinematics when they are
  // all ground-contact points of the feet (the generated rhs_terms).
  const std::vector<int>& jacobian_points() const { return jacobian_points_; }

  // Full q, qd (n each) at time t from the state y; qdd_p (prescribed count) may be null. The
  // first form keeps the prescribed motion at t in w for the next call at the same t.
  void full_state(DynamicsWorkspace& w, double t, const double* y, double* q, double* qd, double* qdd_p = nullptr) const;
  void full_state(double t, const double* y, double* q, double* qd, double* qdd_p = nullptr) const;
  // dy/dt.
  DynamicsStatus derivatives(DynamicsWorkspace& w, double t, const double* y, double* ydot) const;
  // d(dy/dt)/dy (state_size() squared, row-major: J[i * size + j] = d ydot_i / d y_j), analytic
  // (see the header comment).
  DynamicsStatus jacobian(DynamicsWorkspace& w, double t, const double* y, double* J) const;
  // Projects y onto xi = 0 and Phi qd = 0 by moving the free coordinates (`movable`: indices
  // into z that may move; empty = all free). Returns false if Gauss-Newton does not converge.
  bool project(DynamicsWorkspace& w, double t, double* y, double tolerance, const std::vector<int>& movable = {}) const;
  // Initial internal states of the force elements into y.
  void initial_internal_state(double* y) const;

  // Reported quantities at a state: joint angles, force outputs, |xi|, Lagrange multipliers.
  std::vector<std::string> output_names() const;
  void outputs(DynamicsWorkspace& w, double t, const double* y, double* out) const;
  // Everything the right-hand side needs at (t, y); the reference (into w) stays valid until w's
  // next evaluation.
  const Kinematics& evaluate(DynamicsWorkspace& w, double t, const double* y) const;
  // Only the point positions at (t, y) (npt x 2), for event functions; valid until w's next evaluation.
  const std::vector<double>& point_positions(DynamicsWorkspace& w, double t, const double* y) const;

 private:
  // full_state with the prescribed values at t kept in (or taken from) `drive`.
  void full_state(PrescribedValues& drive, double t, const double* y, double* q, double* qd, double* qdd_p) const;
  // Element e's generalized force added to Q (n) and its internal state rates (if it has any)
  // into rates + its offset, its internal states read from y + its offset.
  void apply_element(ForceContext& c, std::size_t e, const double* y, double* Q, double* rates) const;
  // The stages of derivatives() (the Schur-complement solve of the header comment), in the
  // workspace: the free equations' right-hand side into qdd_, the Cholesky factor of M_ff (false:
  // not positive definite), and the closure (Phif_, W_, the multipliers mu_).
  void free_equation_rhs(DynamicsWorkspace& w) const;
  bool factor_free_mass(DynamicsWorkspace& w) const;
  DynamicsStatus closure_multipliers(DynamicsWorkspace& w) const;
  // The stages of jacobian() (the differentiated saddle-point system of the header comment):
  // the kernel's contracted derivatives at the solve's accelerations, dQ of the analytic elements,
  // dQ of the others by central differences, and the solve for dA.
  void acceleration_derivatives(DynamicsWorkspace& w) const;
  void element_jacobians(DynamicsWorkspace& w, double t, const double* y, double* J, Eigen::MatrixXd& dQ,
                         std::vector<std::size_t>& numeric) const;
  void differenced_element_jacobians(DynamicsWorkspace& w, double t, const double* y,
                                     const std::vector<std::size_t>& numeric, Eigen::MatrixXd& dQ, double* J) const;
  void solve_saddle_point(DynamicsWorkspace& w, const Eigen::MatrixXd& R2, Eigen::MatrixXd& dA) const;
  const MultibodySystem& system_;
  ForceList forces_;
  PrescribedMotion prescribed_;
  StabilisationOptions stab_;
  std::vector<int> free_;
  std::vector<int> internal_offset_;  // (forces) first internal state of each element in y
  std::vector<int> jacobian_points_;
  bool rhs_terms_ = false;  // derivatives() evaluates by the subsystems' rhs_terms (MultibodySystem::rhs_terms_cover)
  int n_internal_ = 0;
};

}  // namespace gait
