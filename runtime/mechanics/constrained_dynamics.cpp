#include "runtime/mechanics/constrained_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace gait {

ConstrainedDynamics::ConstrainedDynamics(const MultibodySystem& system, ForceList forces, PrescribedMotion prescribed,
                                         StabilisationOptions stabilisation)
    : system_(system), forces_(std::move(forces)), prescribed_(std::move(prescribed)), stab_(stabilisation) {
  const int n = system_.n_coords();
  for (int i = 0; i < n; ++i)
    if (std::find(prescribed_.coords.begin(), prescribed_.coords.end(), i) == prescribed_.coords.end()) free_.push_back(i);
  if (!prescribed_.coords.empty() && !prescribed_.motion)
    throw ParameterError("prescribed coordinates given without a motion");
  for (const auto& f : forces_) {
    internal_offset_.push_back(2 * n_free() + n_internal_);
    n_internal_ += f->state_size();
  }
  for (const auto& f : forces_)  // the point Jacobians the elements read, each once
    for (int p : f->jacobian_points())
      if (std::find(jacobian_points_.begin(), jacobian_points_.end(), p) == jacobian_points_.end())
        jacobian_points_.push_back(p);
  rhs_terms_ = system_.rhs_terms_cover(jacobian_points_);
}

DynamicsWorkspace::DynamicsWorkspace(const ConstrainedDynamics& dynamics) {
  const MultibodySystem& system = dynamics.system();
  const int n = system.n_coords();
  k_ = system.make_workspace(dynamics.jacobian_points());
  dk_ = system.make_derivative_workspace(dynamics.jacobian_points());
  q_.setZero(n);
  qd_.setZero(n);
  Q_.setZero(n);
  pqdd_.setZero(static_cast<int>(dynamics.prescribed_coords().size()));
}

void ConstrainedDynamics::full_state(PrescribedValues& drive, double t, const double* y, double* q, double* qd,
                                     double* qdd_p) const {
  const int nf = n_free();
  for (int i = 0; i < nf; ++i) q[free_[i]] = y[i], qd[free_[i]] = y[nf + i];
  const int np = static_cast<int>(prescribed_.coords.size());
  if (np == 0) return;
  if (!(t == drive.t)) {  // the motion is a function of t alone: same t, same values
    prescribed_.motion(t, drive.q, drive.qd, drive.qdd);
    drive.t = t;
  }
  for (int i = 0; i < np; ++i) {
    q[prescribed_.coords[i]] = drive.q[i];
    qd[prescribed_.coords[i]] = drive.qd[i];
    if (qdd_p) qdd_p[i] = drive.qdd[i];
  }
}

void ConstrainedDynamics::full_state(DynamicsWorkspace& w, double t, const double* y, double* q, double* qd,
                                     double* qdd_p) const {
  full_state(w.drive_, t, y, q, qd, qdd_p);
}

void ConstrainedDynamics::full_state(double t, const double* y, double* q, double* qd, double* qdd_p) const {
  PrescribedValues drive;
  full_state(drive, t, y, q, qd, qdd_p);
}

const Kinematics& ConstrainedDynamics::evaluate(DynamicsWorkspace& w, double t, const double* y) const {
  full_state(w, t, y, w.q_.data(), w.qd_.data(), w.pqdd_.data());
  system_.evaluate(w.q_.data(), w.qd_.data(), w.k_);
  return w.k_;
}

const std::vector<double>& ConstrainedDynamics::point_positions(DynamicsWorkspace& w, double t, const double* y) const {
  full_state(w, t, y, w.q_.data(), w.qd_.data());
  system_.point_positions(w.q_.data(), w.k_);
  return w.k_.r;
}

// The right-hand side's stages are `inline` so that GCC inlines them into derivatives() (the
// walker's hot path: ~10^4 calls per stride); only this file calls them.
inline void ConstrainedDynamics::apply_element(ForceContext& c, std::size_t e, const double* y, double* Q, double* rates) const {
  c.state = forces_[e]->state_size() ? y + internal_offset_[e] : nullptr;
  forces_[e]->apply(c, Q, nullptr);
  if (forces_[e]->state_size()) forces_[e]->state_derivatives(c, rates + internal_offset_[e]);
}

// Right-hand side of the free equations, prescribed accelerations moved over.
inline void ConstrainedDynamics::free_equation_rhs(DynamicsWorkspace& w) const {
  const int nf = n_free(), np = static_cast<int>(prescribed_.coords.size());
  CoordVector& qdd = w.qdd_;
  qdd.resize(nf);
  for (int a = 0; a < nf; ++a) {
    const int i = free_[a];
    double r = w.Q_[i] - w.k_.h[i] - w.k_.N[i];
    for (int b = 0; b < np; ++b) r -= w.k_.M(i, prescribed_.coords[b]) * w.pqdd_[b];
    qdd[a] = r;
  }
}

inline bool ConstrainedDynamics::factor_free_mass(DynamicsWorkspace& w) const {
  const int nf = n_free();
  // M_ff: M itself when nothing is prescribed (free_ is then 0..n-1), else its free block.
  const double* Mff = w.k_.M.data();
  if (!prescribed_.coords.empty()) {
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) w.Mff_[a * nf + b] = w.k_.M(free_[a], free_[b]);
    Mff = w.Mff_;
  }
  return w.chol_.factor(nf, Mff, nf);
}

// The closure: its right-hand side crhs = -dPhi/dt qd - Phi_p qdd_p - 2 alpha Phi qd -
// beta^2 xi, Phi_f and W = L^-1 Phi_f' (M_ff = L L', already factored); the multipliers from the
// Schur complement S = W' W, S mu = W' z - crhs (z = L^-1 rhs in w.qdd_); then z - W mu in w.qdd_.
// singular_constraint for a locked linkage.
inline DynamicsStatus ConstrainedDynamics::closure_multipliers(DynamicsWorkspace& w) const {
  const int n = system_.n_coords(), nf = n_free(), nc = system_.n_constraints();
  if (nc <= 0) return DynamicsStatus::ok;  // no closure: no multipliers
  const int np = static_cast<int>(prescribed_.coords.size());
  CoordVector& qdd = w.qdd_;
  ConstraintMatrix& Phif = w.Phif_;
  Phif.resize(nc, nf);
  double crhs[kMaxConstraints];
  for (int r = 0; r < nc; ++r) {
    double phi_qd = 0, v = -w.k_.cbias[r];
    for (int b = 0; b < n; ++b) phi_qd += w.k_.Phi(r, b) * w.qd_[b];
    for (int b = 0; b < np; ++b) v -= w.k_.Phi(r, prescribed_.coords[b]) * w.pqdd_[b];
    v -= 2 * stab_.alpha * phi_qd + stab_.beta * stab_.beta * w.k_.xi[r];
    crhs[r] = v;
    for (int a = 0; a < nf; ++a) w.W_[r][a] = Phif(r, a) = w.k_.Phi(r, free_[a]);
    w.chol_.forward_solve(w.W_[r]);
  }
  double S[kMaxConstraints * kMaxConstraints];
  for (int r = 0; r < nc; ++r)
    for (int q = 0; q < nc; ++q) {
      double sum = 0;
      for (int a = 0; a < nf; ++a) sum += w.W_[r][a] * w.W_[q][a];
      S[r * nc + q] = sum;
    }
  // A locked linkage makes Phi_f rank-deficient: S loses positive definiteness or its smallest
  // pivot collapses relative to the largest.
  if (!w.schur_.factor(nc, S, nc)) return DynamicsStatus::singular_constraint;
  double smallest = w.schur_.diagonal(0), largest = smallest;
  for (int r = 1; r < nc; ++r) smallest = std::min(smallest, w.schur_.diagonal(r)), largest = std::max(largest, w.schur_.diagonal(r));
  if (smallest < 1e-7 * largest) return DynamicsStatus::singular_constraint;
  for (int r = 0; r < nc; ++r) {
    double v = -crhs[r];
    for (int a = 0; a < nf; ++a) v += w.W_[r][a] * qdd[a];
    w.mu_[r] = v;
  }
  w.schur_.solve(w.mu_.data());
  for (int r = 0; r < nc; ++r)
    for (int a = 0; a < nf; ++a) qdd[a] -= w.W_[r][a] * w.mu_[r];
  return DynamicsStatus::ok;
}

DynamicsStatus ConstrainedDynamics::derivatives(DynamicsWorkspace& w, double t, const double* y, double* ydot) const {
  const int nf = n_free(), nc = system_.n_constraints();
  for (int i = 0; i < state_size(); ++i)
    if (!std::isfinite(y[i])) return DynamicsStatus::non_finite;
  full_state(w, t, y, w.q_.data(), w.qd_.data(), w.pqdd_.data());
  if (rhs_terms_)  // the points the elements read (jacobian_points) are all feet: the lean kernels
    system_.evaluate_for_rhs(w.q_.data(), w.qd_.data(), w.k_);
  else
    system_.evaluate(w.q_.data(), w.qd_.data(), w.k_);

  // Generalized forces of every element (and the rates of their internal states).
  w.Q_.setZero();
  ForceContext c{t, w.q_.data(), w.qd_.data(), &w.k_, nullptr};
  for (std::size_t e = 0; e < forces_.size(); ++e) apply_element(c, e, y, w.Q_.data(), ydot);

  free_equation_rhs(w);
  if (!factor_free_mass(w)) return DynamicsStatus::singular_constraint;
  // With M_ff = L L', z = L^-1 rhs and W = L^-1 Phi_f': Phi_f M_ff^-1 Phi_f' = W' W and
  // Phi_f M_ff^-1 rhs = W' z, so the closure costs forward substitutions only, and one back
  // substitution gives qdd = L'^-1 (z - W mu).
  CoordVector& qdd = w.qdd_;
  w.chol_.forward_solve(qdd.data());
  w.mu_.setZero(nc);
  const DynamicsStatus status = closure_multipliers(w);
  if (status != DynamicsStatus::ok) return status;
  w.chol_.back_solve(qdd.data());
  for (int a = 0; a < nf; ++a) {
    ydot[a] = y[nf + a];
    ydot[nf + a] = qdd[a];
  }
  for (int a = 0; a < nf; ++a)
    if (!std::isfinite(qdd[a])) return DynamicsStatus::non_finite;
  return DynamicsStatus::ok;
}

namespace {

// What the saddle-point right-hand sides read of the kinematics and their derivatives at y,
// copied before the differencing moves the kinematics workspace.
struct SolveDerivatives {
  CoordMatrix dMa, dh_dq, dh_dqd, dN, dPm;
  ConstraintMatrix Phi, dPhib, dcb_dq, dcb_dqd;
};

// R1 (nf x size) and R2 (nc x size) of the header comment, from dQ (n x size, z rows).
void saddle_point_rhs(const std::vector<int>& free, const StabilisationOptions& stab, const SolveDerivatives& d,
                      const Eigen::MatrixXd& dQ, Eigen::MatrixXd& R1, Eigen::MatrixXd& R2) {
  const int nf = static_cast<int>(free.size()), nc = static_cast<int>(R2.rows()), size = static_cast<int>(dQ.cols());
  const double beta2 = stab.beta * stab.beta;
  for (int col = 0; col < size; ++col)
    for (int a = 0; a < nf; ++a) R1(a, col) = dQ(free[a], col);
  for (int j = 0; j < nf; ++j) {
    const int z = free[j];
    for (int a = 0; a < nf; ++a) {
      const int i = free[a];
      R1(a, j) -= d.dh_dq(i, z) + d.dN(i, z) + d.dMa(i, z) + d.dPm(i, z);
      R1(a, nf + j) -= d.dh_dqd(i, z);
    }
    for (int r = 0; r < nc; ++r) {
      R2(r, j) = -d.dcb_dq(r, z) - d.dPhib(r, z) - beta2 * d.Phi(r, z);
      R2(r, nf + j) = -d.dcb_dqd(r, z) - 2 * stab.alpha * d.Phi(r, z);
    }
  }
}

}  // namespace

// The a-, b- and mu-contracted derivatives at the solve's accelerations A (a = A, b = A + 2 alpha qd).
void ConstrainedDynamics::acceleration_derivatives(DynamicsWorkspace& w) const {
  const int n = system_.n_coords(), nf = n_free();
  CoordVector A(n), B(n);
  for (int a = 0; a < nf; ++a) A[free_[a]] = w.qdd_[a];
  for (std::size_t b = 0; b < prescribed_.coords.size(); ++b) A[prescribed_.coords[b]] = w.pqdd_[b];
  B = A + 2 * stab_.alpha * w.qd_.head(n);
  system_.evaluate_derivatives(w.q_.data(), w.qd_.data(), A.data(), B.data(), w.mu_.data(), w.dk_);
}

// The analytic elements' dQ/dq, dQ/dqd (and dQ/ds) into dQ's free columns, and the rows of their
// internal state rates into J; the elements without an analytic derivative into `numeric`.
void ConstrainedDynamics::element_jacobians(DynamicsWorkspace& w, double t, const double* y, double* J,
                                            Eigen::MatrixXd& dQ, std::vector<std::size_t>& numeric) const {
  const int n = system_.n_coords(), nf = n_free(), size = state_size();
  CoordMatrix dQq = CoordMatrix::Zero(n, n), dQqd = CoordMatrix::Zero(n, n);
  ForceContext c{t, w.q_.data(), w.qd_.data(), &w.k_, nullptr, &w.dk_};
  for (std::size_t e = 0; e < forces_.size(); ++e) {
    const int ns = forces_[e]->state_size();
    if (ns == 0) {
      if (!forces_[e]->add_jacobian(c, dQq.data(), dQqd.data())) numeric.push_back(e);
      continue;
    }
    // An element with internal states: its dQ/ds columns and the rows of its state rates.
    const int off = internal_offset_[e];
    std::vector<double> dQs(static_cast<std::size_t>(n) * ns, 0.0), dRq(static_cast<std::size_t>(ns) * n, 0.0),
        dRqd(static_cast<std::size_t>(ns) * n, 0.0), dRs(static_cast<std::size_t>(ns) * ns, 0.0);
    c.state = y + off;
    const bool analytic = forces_[e]->add_state_jacobian(c, dQq.data(), dQqd.data(), dQs.data(), dRq.data(),
                                                         dRqd.data(), dRs.data());
    c.state = nullptr;
    if (!analytic) {
      numeric.push_back(e);
      continue;
    }
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < ns; ++l) dQ(i, off + l) += dQs[static_cast<std::size_t>(i) * ns + l];
    for (int r = 0; r < ns; ++r) {
      double* row = J + static_cast<std::size_t>(off + r) * size;
      for (int a = 0; a < nf; ++a) {
        row[a] = dRq[static_cast<std::size_t>(r) * n + free_[a]];
        row[nf + a] = dRqd[static_cast<std::size_t>(r) * n + free_[a]];
      }
      for (int l = 0; l < ns; ++l) row[off + l] = dRs[static_cast<std::size_t>(r) * ns + l];
    }
  }
  for (int a = 0; a < nf; ++a)
    for (int i = 0; i < n; ++i) dQ(i, a) += dQq(i, free_[a]), dQ(i, nf + a) += dQqd(i, free_[a]);
}

// The `numeric` elements by central differences: their Q into dQ, their state rates into J's
// rows. Leaves w evaluated at y.
void ConstrainedDynamics::differenced_element_jacobians(DynamicsWorkspace& w, double t, const double* y,
                                                        const std::vector<std::size_t>& numeric, Eigen::MatrixXd& dQ,
                                                        double* J) const {
  const int n = system_.n_coords(), nf = n_free(), size = state_size();
  CoordVector Qp(n), Qm(n);
  std::vector<double> yp(y, y + size), sp(size), sm(size);
  // A column of q_f or qd_f moves the kinematics, which are evaluated again on each side; an
  // internal-state column does not, and reuses the workspace at y.
  auto differenced = [&](const std::vector<std::size_t>& elements, int col) {
    const double h = 1e-7 * std::max(1.0, std::abs(y[col]));
    const bool moves_kinematics = col < 2 * nf;
    for (int side = 0; side < 2; ++side) {
      yp[col] = y[col] + (side ? -h : h);
      CoordVector& Q = side ? Qm : Qp;
      std::vector<double>& rate = side ? sm : sp;
      Q.setZero();
      if (moves_kinematics) evaluate(w, t, yp.data());
      ForceContext c{t, w.q_.data(), w.qd_.data(), &w.k_, nullptr};
      for (std::size_t e : elements) apply_element(c, e, yp.data(), Q.data(), rate.data());
    }
    yp[col] = y[col];
    for (int i = 0; i < n; ++i) dQ(i, col) += (Qp[i] - Qm[i]) / (2 * h);
    for (std::size_t e : elements)
      for (int r = internal_offset_[e]; r < internal_offset_[e] + forces_[e]->state_size(); ++r)
        J[r * size + col] = (sp[r] - sm[r]) / (2 * h);
  };
  for (int col = 0; col < 2 * nf; ++col) differenced(numeric, col);
  evaluate(w, t, y);  // back at y: the internal-state columns and the caller use it
  for (std::size_t e : numeric)
    for (int k = 0; k < forces_[e]->state_size(); ++k) differenced({e}, internal_offset_[e] + k);
}

// dA (nf x size) from R1 (in dA on entry) and R2: dmu = S^-1 (Phi_f M_ff^-1 R1 - R2),
// dA = M_ff^-1 (R1 - Phi_f' dmu), by the factorizations of the last derivatives().
void ConstrainedDynamics::solve_saddle_point(DynamicsWorkspace& w, const Eigen::MatrixXd& R2, Eigen::MatrixXd& dA) const {
  const int nf = n_free(), nc = system_.n_constraints(), size = state_size();
  for (int col = 0; col < size; ++col) w.chol_.solve(dA.col(col).data());
  if (nc == 0) return;
  Eigen::MatrixXd MinvPhiT(nf, nc);  // M_ff^-1 Phi_f' = L'^-1 W
  for (int r = 0; r < nc; ++r) {
    for (int a = 0; a < nf; ++a) MinvPhiT(a, r) = w.W_[r][a];
    w.chol_.back_solve(MinvPhiT.col(r).data());
  }
  Eigen::MatrixXd dmu = w.Phif_ * dA - R2;
  for (int col = 0; col < size; ++col) w.schur_.solve(dmu.col(col).data());
  dA -= MinvPhiT * dmu;
}

DynamicsStatus ConstrainedDynamics::jacobian(DynamicsWorkspace& w, double t, const double* y, double* J) const {
  const int n = system_.n_coords(), nf = n_free(), nc = system_.n_constraints(), size = state_size();
  std::fill(J, J + size * size, 0.0);
  Eigen::MatrixXd dQ = Eigen::MatrixXd::Zero(n, size);  // d Q / d y (z rows)

  // The solve at y (kinematics, factorizations, A, mu), then the analytic elements' dQ.
  std::vector<double> ydot(size);
  DynamicsStatus status = derivatives(w, t, y, ydot.data());
  if (status != DynamicsStatus::ok) return status;
  acceleration_derivatives(w);
  std::vector<std::size_t> numeric;  // elements without an analytic derivative
  element_jacobians(w, t, y, J, dQ, numeric);

  // Copy what the assembly needs before the differencing moves the kinematics workspace.
  const SolveDerivatives d{w.dk_.dMa,  w.dk_.dh_dq, w.dk_.dh_dqd, w.dk_.dN,     w.dk_.dPhimu,
                           w.k_.Phi,   w.dk_.dPhib, w.dk_.dcb_dq, w.dk_.dcb_dqd};
  if (!numeric.empty()) differenced_element_jacobians(w, t, y, numeric, dQ, J);

  Eigen::MatrixXd R1 = Eigen::MatrixXd::Zero(nf, size), R2 = Eigen::MatrixXd::Zero(nc, size);
  saddle_point_rhs(free_, stab_, d, dQ, R1, R2);
  Eigen::MatrixXd dA = R1;  // column-major: each column is one solve
  solve_saddle_point(w, R2, dA);
  for (int a = 0; a < nf; ++a) {
    J[a * size + nf + a] = 1;
    for (int col = 0; col < size; ++col) {
      J[(nf + a) * size + col] = dA(a, col);
      if (!std::isfinite(dA(a, col))) return DynamicsStatus::non_finite;
    }
  }
  return DynamicsStatus::ok;
}

bool ConstrainedDynamics::project(DynamicsWorkspace& w, double t, double* y, double tolerance, const std::vector<int>& movable) const {
  const int n = system_.n_coords(), nf = n_free(), nc = system_.n_constraints();
  if (nc == 0) return true;
  int cols[kMaxCoords];  // positions in y (0..nf) that may move; no allocation (called every step)
  int m = 0;
  for (int a = 0; a < nf; ++a)
    if (movable.empty() || std::find(movable.begin(), movable.end(), free_[a]) != movable.end()) cols[m++] = a;
  ConstraintVector xi;
  ConstraintMatrix Phi;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConstraints, kMaxCoords> A(nc, m);
  bool converged = false;
  for (int it = 0; it < 30; ++it) {
    full_state(w, t, y, w.q_.data(), w.qd_.data());
    system_.constraint(w.q_.data(), xi, Phi);
    for (int r = 0; r < nc; ++r)
      for (int a = 0; a < m; ++a) A(r, a) = Phi(r, free_[cols[a]]);
    if (xi.lpNorm<Eigen::Infinity>() < tolerance) {
      converged = true;  // q, qd (in w) and A are at the final positions
      break;
    }
    // Minimum-norm Gauss-Newton step: dq = -A' (A A')^-1 xi.
    const ConstraintVector step = (A * A.transpose()).ldlt().solve(xi);
    const CoordVector dq = -A.transpose() * step;
    for (int a = 0; a < m; ++a) y[cols[a]] += dq[a];
  }
  if (!converged) return false;
  // Velocities: remove the component that violates Phi qd = 0 (Phi at the projected positions).
  const ConstraintVector violation = Phi * w.qd_.head(n);
  const ConstraintVector step = (A * A.transpose()).ldlt().solve(violation);
  const CoordVector dqd = -A.transpose() * step;
  for (int a = 0; a < m; ++a) y[nf + cols[a]] += dqd[a];
  return true;
}

void ConstrainedDynamics::initial_internal_state(double* y) const {
  for (std::size_t e = 0; e < forces_.size(); ++e)
    if (forces_[e]->state_size()) forces_[e]->initial_state(y + internal_offset_[e]);
}

std::vector<std::string> ConstrainedDynamics::output_names() const {
  std::vector<std::string> names;
  for (const auto& j : system_.joint_names()) names.push_back(j);
  for (const auto& j : system_.joint_names()) names.push_back(j + "_rate");
  for (const auto& f : forces_)
    for (const auto& o : f->output_names()) names.push_back(o);
  names.push_back("closure_residual");
  return names;
}

void ConstrainedDynamics::outputs(DynamicsWorkspace& w, double t, const double* y, double* out) const {
  evaluate(w, t, y);
  const int nj = system_.n_joints();
  for (int j = 0; j < nj; ++j) out[j] = w.k_.theta[j], out[nj + j] = w.k_.theta_rate[j];
  double* o = out + 2 * nj;
  CoordVector Q(system_.n_coords());
  Q.setZero();
  ForceContext c{t, w.q_.data(), w.qd_.data(), &w.k_, nullptr};
  for (std::size_t e = 0; e < forces_.size(); ++e) {
    c.state = forces_[e]->state_size() ? y + internal_offset_[e] : nullptr;
    forces_[e]->apply(c, Q.data(), o);
    o += forces_[e]->output_names().size();
  }
  *o = system_.n_constraints() ? w.k_.xi.norm() : 0.0;
}

}  // namespace gait
