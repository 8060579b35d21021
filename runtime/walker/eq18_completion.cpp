#include "runtime/walker/eq18_completion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/mechanics/assembly.hpp"

namespace gait {

const std::array<const char*, 10>& eq18_names() {
  static const std::array<const char*, 10> names = {"a1",  "a2",  "knee1",  "knee2",  "b1",
                                                    "da1", "da2", "dknee1", "dknee2", "db1"};
  return names;
}


void linkage_branch_start(const MultibodySystem& sys, std::vector<double>& q) {
  // The description's guess (models/prosthesis.yaml assembly): the working assembly near the
  // straight knee, rotated with the thigh and shank; Newton on the closure converges from here.
  assembly_guess(sys, q.data());
}


namespace {

using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3 + kMaxConstraints, 3 + kMaxConstraints>;
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 + kMaxConstraints, 1>;

// q, qd (z order) of eta's free part, with Newton's start for the rest: the hip above the toe by
// the closed form of section 3.3, the knee's assembly unknowns from the description's guess
// (rotated with the thigh), the prosthetic foot perpendicular to the pylon.
void eq18_start(const MultibodySystem& sys, const Eq18Vector& eta, std::vector<double>& q, std::vector<double>& qd) {
  const int ix = sys.coord("x"), iy = sys.coord("y"), ia1 = sys.coord("a1"), ia2 = sys.coord("a2"),
            ia11 = sys.coord("a11"), ib1 = sys.coord("b1"), ia22 = sys.coord("a22"), ib2 = sys.coord("b2");
  q[ia1] = eta[0];
  q[ia2] = eta[1];
  q[ia11] = eta[0] - eta[2];
  q[ia22] = eta[1] - eta[3];
  q[ib1] = eta[4];
  qd[ia1] = eta[5];
  qd[ia2] = eta[6];
  qd[ia11] = eta[5] - eta[7];
  qd[ia22] = eta[6] - eta[8];
  qd[ib1] = eta[9];
  const double lt1 = sys.parameter("l_t1"), ls1 = sys.parameter("l_s1"), lf1 = sys.parameter("l_f1"),
               rf1 = sys.parameter("r_f1");
  q[ix] = -lf1 * (1 - rf1) * std::cos(q[ib1]) - ls1 * std::sin(q[ia11]) - lt1 * std::sin(q[ia1]);
  q[iy] = -lf1 * (1 - rf1) * std::sin(q[ib1]) + ls1 * std::cos(q[ia11]) + lt1 * std::cos(q[ia1]);
  linkage_branch_start(sys, q);
  q[ib2] = q[ia22];
}

// The completion's constraints: toe1 at the origin, heel2 on the ground, then the knee's closure;
// unknowns the hip position, the prosthetic foot angle and the closure's assembly unknowns (none
// for a single-axis knee).
class GroundConstraints {
 public:
  GroundConstraints(const MultibodySystem& sys, const std::vector<int>& closure_unknowns)
      : sys_(sys), n_(sys.n_coords()), nc_(sys.n_constraints()), toe1_(sys.point(feet(sys)[0].toe)),
        heel2_(sys.point(feet(sys)[1].heel)), k_(sys.make_workspace()) {
    unknown_ = {sys.coord("x"), sys.coord("y"), sys.coord("b2")};
    unknown_.insert(unknown_.end(), closure_unknowns.begin(), closure_unknowns.end());
  }
  int size() const { return static_cast<int>(unknown_.size()); }
  const std::vector<int>& unknowns() const { return unknown_; }
  const Kinematics& kinematics() const { return k_; }
  void evaluate(const std::vector<double>& q, const std::vector<double>& qd) { sys_.evaluate(q.data(), qd.data(), k_); }
  void residual(Column& F) const {
    F[0] = k_.r[2 * toe1_];
    F[1] = k_.r[2 * toe1_ + 1];
    F[2] = k_.r[2 * heel2_ + 1];
    for (int r = 0; r < nc_; ++r) F[3 + r] = k_.xi[r];
  }
  // Row r's gradient with respect to z coordinate i.
  double gradient(int r, int i) const {
    switch (r) {
      case 0: return k_.J[(2 * toe1_) * n_ + i];
      case 1: return k_.J[(2 * toe1_ + 1) * n_ + i];
      case 2: return k_.J[(2 * heel2_ + 1) * n_ + i];
      default: return k_.Phi(r - 3, i);
    }
  }
  void jacobian(Square& A) const {
    for (int r = 0; r < size(); ++r)
      for (int c = 0; c < size(); ++c) A(r, c) = gradient(r, unknown_[c]);
  }
  // The rows' rates, (d row / dz) qd.
  double rate(int r, const std::vector<double>& qd) const {
    double s = 0;
    for (int i = 0; i < n_; ++i) s += gradient(r, i) * qd[i];
    return s;
  }

 private:
  const MultibodySystem& sys_;
  int n_, nc_, toe1_, heel2_;
  std::vector<int> unknown_;
  Kinematics k_;
};

// Damped Newton on the positions; false (and out.message) if it does not converge.
bool solve_positions(GroundConstraints& g, std::vector<double>& q, const std::vector<double>& qd, double tolerance,
                     Completion& out) {
  const int m = g.size();
  Square A(m, m);
  Column F(m);
  double worst = 0;
  bool converged = false;
  for (int it = 0; it < 50; ++it) {
    g.evaluate(q, qd);
    g.residual(F);
    worst = F.lpNorm<Eigen::Infinity>();
    out.iterations = it;
    if (worst < tolerance) {
      converged = true;
      break;
    }
    g.jacobian(A);
    Column dq = A.fullPivLu().solve(-F);
    // Damped: no angle (every unknown but x, y) moves more than 0.2 rad per iteration.
    const double biggest = dq.tail(m - 2).lpNorm<Eigen::Infinity>();
    if (biggest > 0.2) dq *= 0.2 / biggest;
    for (int c = 0; c < m; ++c) q[g.unknowns()[c]] += dq[c];
  }
  out.position_residual = worst;
  if (!converged) {
    std::ostringstream os;
    os << "Eq. (18) completion: Newton did not converge (residual " << worst << " after 50 iterations)";
    out.message = os.str();
  }
  return converged;
}

// The lowest contact point at the solved positions; false if it is deeper than allowed.
bool check_penetration(const MultibodySystem& sys, const Kinematics& k, double max_penetration, Completion& out) {
  out.lowest_height = 0;
  for (const auto& p : foot_contact_points(sys)) {
    const double h = k.r[2 * sys.point(p) + 1];
    if (h < out.lowest_height) out.lowest_height = h, out.lowest_point = p;
  }
  if (-out.lowest_height <= max_penetration) return true;
  std::ostringstream os;
  os << "Eq. (18) completion: " << out.lowest_point << " is " << -out.lowest_height * 1000
     << " mm below the ground (more than max_initial_penetration = " << max_penetration * 1000
     << " mm); the foot is tilted through the ground";
  out.message = os.str();
  return false;
}

// The unknowns' rates from the same rows, linear in qd; false if the equations are singular.
bool solve_rates(GroundConstraints& g, const std::vector<double>& q, std::vector<double>& qd, Completion& out) {
  const int m = g.size();
  for (int i : g.unknowns()) qd[i] = 0;
  g.evaluate(q, qd);
  Square A(m, m);
  Column b(m);
  for (int r = 0; r < m; ++r) b[r] = -g.rate(r, qd);
  g.jacobian(A);
  Eigen::FullPivLU<Square> lu(A);
  if (!lu.isInvertible()) {
    out.message = "Eq. (18) completion: the velocity equations are singular (locked linkage?)";
    return false;
  }
  const Column v = lu.solve(b);
  for (int c = 0; c < m; ++c) qd[g.unknowns()[c]] = v[c];
  g.evaluate(q, qd);
  double vres = 0;
  for (int r = 0; r < m; ++r) vres = std::max(vres, std::abs(g.rate(r, qd)));
  out.velocity_residual = vres;
  return true;
}

}  // namespace

Completion complete_eq18(const CoupledGaitModel& model, const Eq18Vector& eta, double tolerance,
                         const std::vector<double>& cpg_state) {
  const MultibodySystem& sys = model.system();
  const ConstrainedDynamics& dyn = model.dynamics();
  const int n = sys.n_coords(), nc = sys.n_constraints();
  Completion out;
  for (double v : eta)
    if (!std::isfinite(v)) {
      out.message = "eta has a non-finite entry";
      return out;
    }
  const std::vector<int> closure_unknowns = assembly_coordinates(sys);
  if (static_cast<int>(closure_unknowns.size()) != nc) {
    out.message = "the prosthesis description's assembly fixes " + std::to_string(closure_unknowns.size()) +
                  " coordinates for " + std::to_string(nc) + " closure rows";
    return out;
  }
  std::vector<double> q(n, 0.0), qd(n, 0.0);
  eq18_start(sys, eta, q, qd);
  GroundConstraints ground(sys, closure_unknowns);
  if (!solve_positions(ground, q, qd, tolerance, out)) return out;
  if (!on_assembly_branch(sys, q.data())) {
    out.message = "Eq. (18) completion landed on the wrong assembly branch of the knee (the four-bar: D above A)";
    return out;
  }
  if (!check_penetration(sys, ground.kinematics(), model.walk_settings().max_initial_penetration, out)) return out;
  if (!solve_rates(ground, q, qd, out)) return out;

  out.y.assign(dyn.state_size(), 0.0);
  const int nf = dyn.n_free();
  for (int a = 0; a < nf; ++a) {
    out.y[a] = q[dyn.free_coords()[a]];
    out.y[nf + a] = qd[dyn.free_coords()[a]];
  }
  if (dyn.n_internal() > 0) {
    if (!cpg_state.empty()) {
      if (static_cast<int>(cpg_state.size()) != dyn.n_internal()) {
        out.message = "CPG state has " + std::to_string(cpg_state.size()) + " values, the model " +
                      std::to_string(dyn.n_internal());
        return out;
      }
      std::copy(cpg_state.begin(), cpg_state.end(), out.y.begin() + 2 * nf);
    } else {
      dyn.initial_internal_state(out.y.data());
    }
  }
  out.ok = true;
  return out;
}

Eq18Vector eq18_of_state(const CoupledGaitModel& model, const std::vector<double>& y) {
  const int nf = model.dynamics().n_free();
  auto q = [&](const char* c) { return y[model.y_index(c)]; };
  auto qd = [&](const char* c) { return y[nf + model.y_index(c)]; };
  return {q("a1"),  q("a2"),  q("a1") - q("a11"),   q("a2") - q("a22"),   q("b1"),
          qd("a1"), qd("a2"), qd("a1") - qd("a11"), qd("a2") - qd("a22"), qd("b1")};
}

}  // namespace gait
