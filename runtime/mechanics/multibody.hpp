// The assembled multibody system of Eq. (15): one or more generated subsystems (the healthy
// limb r and the prosthesis q) over the union of their coordinates z, with selection matrices
// P_s (s = P_s z):
//
//   M_z = sum_s P_s' M_s P_s,   h_z = sum_s P_s' h_s,   N_z = sum_s P_s' N_s,
//   Phi_z = [P_s' Phi_s rows],  points/forces/joints by name from the subsystem that owns them.
//
// P_s is never formed: each subsystem keeps the index in z of each of its coordinates. A single
// subsystem (the prosthesis driven alone, or the generated coupled model used as a check) is the
// trivial case. The model (descriptors, parameter values) is immutable after construction; the
// per-evaluation numbers live in a Kinematics workspace, preallocated once.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model_descriptor.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

using gait_generated::ModelDescriptor;

// Fixed maximum sizes keep every per-step matrix on the stack (no allocation in the RHS).
constexpr int kMaxCoords = 16;
constexpr int kMaxConstraints = 8;
using CoordVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCoords, 1>;
using CoordMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxCoords, kMaxCoords>;
using ConstraintMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxConstraints, kMaxCoords>;
using ConstraintVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraints, 1>;

// One generated subsystem bound to its parameter values and its place in z.
struct Subsystem {
  const ModelDescriptor* model = nullptr;
  std::vector<double> params;  // (n_params), defaults unless overridden
  std::vector<int> z_index;    // (n_coords): index in z of each subsystem coordinate
};

// Everything the dynamics and the force elements need at one state (sizes in comments; n = z size).
struct Kinematics {
  CoordMatrix M;              // (n x n)
  CoordVector h, N;           // (n)
  ConstraintMatrix Phi;       // (nc x n)
  ConstraintVector xi, cbias; // (nc): residual, dPhi/dt qd
  std::vector<double> r, v;   // (npt x 2) point positions and velocities
  std::vector<double> J;      // (npt x 2 x n) point Jacobians (rows of jacobian_points only; others 0)
  // evaluate() fills r and v of every point; evaluate_for_rhs() only those of jacobian_points,
  // the others are NaN after it.
  std::vector<double> l, dl;  // (nf), (nf x n) force-element lengths and gradients
  std::vector<double> theta, theta_rate, G;  // (nj), (nj), (nj x n) joint angles, rates, gradients
  // The points whose Jacobian rows evaluate() assembles onto z (make_workspace: all, or the ones
  // the right-hand side's force elements read). A single subsystem's kernel writes them all.
  std::vector<int> jacobian_points;
  // Per-subsystem scratch in subsystem coordinates (sized by make_workspace).
  struct Scratch {
    std::vector<double> q, qd, M, h, N, xi, Phi, cbias, r, v, J, l, dl, theta, G;
  };
  std::vector<Scratch> scratch;
};

// The derivatives the analytic Jacobian of the right-hand side needs (generated jacobian_terms,
// scattered onto z like M, h, N): for given a, b (n) and multipliers mu (nc),
// [i * n + j] / (i, j) = d(row i) / d z_j.
struct KinematicsDerivatives {
  CoordMatrix dMa, dh_dq, dh_dqd, dN, dPhimu;  // d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq (n x n)
  ConstraintMatrix dPhib, dcb_dq, dcb_dqd;     // d(Phi b)/dq, d(dPhi/dt qd)/dq, /dqd (nc x n)
  std::vector<double> Hr;  // (npt x 2 x n x n) d J / dq of the points: [((2 p + d) n + i) n + j]
                           // (rows of hessian_points only; a single subsystem's kernel writes all)
  std::vector<double> Hl;  // (nf x n x n) d^2 l / dq^2 of the force elements
  std::vector<double> HG;  // (nj x n x n) d^2 theta / dq^2 of the joints
  std::vector<int> hessian_points;  // the points whose Hr rows evaluate_derivatives assembles onto z
  struct Scratch {         // per subsystem, in subsystem coordinates
    std::vector<double> a, b, mu, dMa, dh_dq, dh_dqd, dN, dPhimu, dPhib, dcb_dq, dcb_dqd, Hr, Hl, HG;
  };
  std::vector<Scratch> scratch;
};

class MultibodySystem {
 public:
  // Subsystems in order; z is the union of their coordinates in first-appearance order unless
  // `coordinate_order` lists them all.
  MultibodySystem(std::vector<const ModelDescriptor*> models, std::vector<std::string> coordinate_order = {});

  int n_coords() const { return static_cast<int>(coord_names_.size()); }
  int n_constraints() const { return n_constraints_; }
  int n_points() const { return static_cast<int>(point_names_.size()); }
  int n_forces() const { return static_cast<int>(force_names_.size()); }
  int n_joints() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<std::string>& coord_names() const { return coord_names_; }
  const std::vector<std::string>& point_names() const { return point_names_; }
  const std::vector<std::string>& force_names() const { return force_names_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const std::vector<Subsystem>& subsystems() const { return subsystems_; }

  // Index lookups; throw ParameterError naming the missing item.
  int coord(const std::string& name) const;
  int point(const std::string& name) const;
  int force(const std::string& name) const;
  int joint(const std::string& name) const;

  // Sets a body/geometry parameter in every subsystem that has it (unit checked against the
  // description). Returns the number of subsystems changed; throws if none has it.
  int set_parameter(const std::string& name, double value, const std::string& unit);
  double parameter(const std::string& name) const;
  bool has_parameter(const std::string& name) const;
  const char* parameter_unit(const std::string& name) const;  // as in the description; throws if absent
  // Applies every entry of a parameter file whose name is a model parameter.
  void apply_parameters(const ParameterSet& set);

  // A workspace whose J holds every point's Jacobian, or only those of `jacobian_points`: the
  // assembly of two subsystems' 24 point Jacobians onto z cost more than the kernels that compute
  // them, and a walker's right-hand side reads four (the contacts).
  Kinematics make_workspace() const;
  Kinematics make_workspace(const std::vector<int>& jacobian_points) const;
  // Fills k at (q, qd) (both n): one fused generated kernel per subsystem.
  void evaluate(const double* q, const double* qd, Kinematics& k) const;
  // True when every point of `points` is a ground-contact point of the foot of the subsystem that
  // owns it (ModelDescriptor::foot_points), so that the subsystems' rhs_terms kernels give them.
  bool rhs_terms_cover(const std::vector<int>& points) const;
  // As evaluate(), by each subsystem's rhs_terms kernel (the same bits, without the points a
  // right-hand side does not read): the points only those of k.jacobian_points, which
  // rhs_terms_cover must accept; the other points' r and v are NaN afterwards, so that reading
  // a point nobody declared is a non-finite result, not a stale one.
  void evaluate_for_rhs(const double* q, const double* qd, Kinematics& k) const;
  // Fills only k.r, the point positions at q (event functions need nothing else).
  void point_positions(const double* q, Kinematics& k) const;
  // A derivative workspace whose Hr holds every point's second derivatives, or only those of
  // `hessian_points` (the points the force elements read, as for make_workspace).
  KinematicsDerivatives make_derivative_workspace() const;
  KinematicsDerivatives make_derivative_workspace(const std::vector<int>& hessian_points) const;
  // Fills d at (q, qd) for the given a, b (n) and mu (nc).
  void evaluate_derivatives(const double* q, const double* qd, const double* a, const double* b, const double* mu,
                            KinematicsDerivatives& d) const;
  // Only the constraint residual and Jacobian (for projections and initial states).
  void constraint(const double* q, ConstraintVector& xi, ConstraintMatrix& Phi) const;
  // Total kinetic and potential energy.
  void energies(const double* q, const double* qd, double& T, double& V) const;

 private:
  struct Owned {  // which subsystem owns a named item, and its index there
    int subsystem, index;
  };
  std::vector<Subsystem> subsystems_;
  std::vector<std::string> coord_names_, point_names_, force_names_, joint_names_;
  std::vector<Owned> points_, forces_, joints_;
  std::vector<int> constraint_offset_;  // (subsystems) first row in Phi_z
  // Eq. (15)'s sums M_z = sum_s P_s' M_s P_s (and h, N) as index lists per subsystem: an entry of z
  // that no earlier subsystem wrote is assigned, one that an earlier subsystem wrote is added to
  // (the hip coordinates x, y, a2 shared by both legs), and one that no subsystem has stays the
  // workspace's zero. So evaluate() needs no zero-fill, and each list is one branch-free loop.
  struct Scatter {
    std::vector<int> assign_from, assign_to, add_from, add_to;
  };
  std::vector<Scatter> mass_scatter_, vector_scatter_;
  int n_constraints_ = 0;
  bool single_in_order_ = false;  // one subsystem whose coordinates are z in order (no scatter)
  std::vector<int> foot_slot_;    // (points) index among its subsystem's foot_points (rhs_terms rows), -1: none
  // evaluate() and evaluate_for_rhs(): the kernel of each subsystem, then Eq. (15)'s assembly.
  void evaluate_terms(const double* q, const double* qd, Kinematics& k, bool for_rhs) const;
  // Its stages: each subsystem's kernel into its scratch and Eq. (15)'s assembly of M, h, N, xi,
  // Phi, cbias onto z (several subsystems, or one out of z's order); the points' r, v and
  // Jacobians; the force elements' l, dl and the joints' theta, G (several subsystems).
  void subsystem_terms(const double* q, const double* qd, Kinematics& k, bool for_rhs) const;
  void scatter_subsystem_terms(std::size_t s, Kinematics& k) const;
  void point_terms(Kinematics& k, bool for_rhs) const;
  void force_and_joint_terms(Kinematics& k) const;
  // Each owned item's value and gradient (l, dl of a force element; theta, G of a joint) from
  // the scratch of its subsystem into values (items) and gradients (items x n, onto z). `k` is
  // read for its scratch only.
  void owned_item_terms(const std::vector<Owned>& owned, const std::vector<double> Kinematics::Scratch::*value,
                        const std::vector<double> Kinematics::Scratch::*gradient, std::vector<double>& values,
                        std::vector<double>& gradients, const Kinematics& k) const;
  // The rows of point p in its subsystem's kernel output: all points (dynamics_terms) in the
  // model's order, or the foot points alone (rhs_terms).
  int kernel_row(int p, bool for_rhs) const { return for_rhs ? foot_slot_[p] : points_[p].index; }
  std::vector<int> every_point() const;  // 0 .. n_points() - 1
  // k.theta_rate = G qd from the joint gradients already in k (z coordinates).
  void joint_rates(const double* qd, Kinematics& k) const;
};

}  // namespace gait
