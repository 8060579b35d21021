#include "runtime/mechanics/multibody.hpp"

#include <algorithm>
#include <limits>

namespace gait {

MultibodySystem::MultibodySystem(std::vector<const ModelDescriptor*> models, std::vector<std::string> order) {
  if (models.empty()) throw ParameterError("a multibody system needs at least one generated model");
  for (const ModelDescriptor* m : models) {
    if (!m) throw ParameterError("unknown generated model");
    for (int i = 0; i < m->n_coords; ++i)
      if (std::find(coord_names_.begin(), coord_names_.end(), m->coord_names[i]) == coord_names_.end())
        coord_names_.push_back(m->coord_names[i]);
  }
  if (!order.empty()) {
    std::vector<std::string> sorted_a = order, sorted_b = coord_names_;
    std::sort(sorted_a.begin(), sorted_a.end());
    std::sort(sorted_b.begin(), sorted_b.end());
    if (sorted_a != sorted_b) throw ParameterError("coordinate order must list every coordinate of the subsystems once");
    coord_names_ = order;
  }
  if (n_coords() > kMaxCoords) throw ParameterError("too many coordinates for the runtime (kMaxCoords)");
  for (int s = 0; s < static_cast<int>(models.size()); ++s) {
    const ModelDescriptor* m = models[s];
    Subsystem sub;
    sub.model = m;
    sub.params.assign(m->param_defaults, m->param_defaults + m->n_params);
    for (int i = 0; i < m->n_coords; ++i) sub.z_index.push_back(coord(m->coord_names[i]));
    subsystems_.push_back(sub);
    constraint_offset_.push_back(n_constraints_);
    n_constraints_ += m->n_constraints;
    auto claim = [&](int count, const char* const* names, std::vector<std::string>& all, std::vector<Owned>& owned) {
      for (int i = 0; i < count; ++i)
        if (std::find(all.begin(), all.end(), names[i]) == all.end()) {
          all.push_back(names[i]);
          owned.push_back({s, i});
        }
    };
    claim(m->n_points, m->point_names, point_names_, points_);
    claim(m->n_forces, m->force_names, force_names_, forces_);
    claim(m->n_joints, m->joint_names, joint_names_, joints_);
  }
  if (n_constraints_ > kMaxConstraints) throw ParameterError("too many constraint rows for the runtime");
  // First writer assigns, later writers add (Eq. 15 sums; see Scatter).
  const int n = n_coords();
  std::vector<char> mass_written(static_cast<std::size_t>(n) * n, 0), vector_written(n, 0);
  for (const Subsystem& sub : subsystems_) {
    const int ns = sub.model->n_coords;
    Scatter mass, vector;
    for (int i = 0; i < ns; ++i) {
      const int zi = sub.z_index[i];
      (vector_written[zi] ? vector.add_from : vector.assign_from).push_back(i);
      (vector_written[zi] ? vector.add_to : vector.assign_to).push_back(zi);
      vector_written[zi] = 1;
      for (int j = 0; j < ns; ++j) {
        const int to = zi * n + sub.z_index[j];
        (mass_written[to] ? mass.add_from : mass.assign_from).push_back(i * ns + j);
        (mass_written[to] ? mass.add_to : mass.assign_to).push_back(to);
        mass_written[to] = 1;
      }
    }
    mass_scatter_.push_back(std::move(mass));
    vector_scatter_.push_back(std::move(vector));
  }
  // One subsystem in its own coordinate order: z is its coordinate vector, and the kernel's
  // row-major arrays are already laid out as the Kinematics workspace's.
  single_in_order_ = subsystems_.size() == 1;
  for (int i = 0; single_in_order_ && i < subsystems_[0].model->n_coords; ++i)
    single_in_order_ = subsystems_[0].z_index[i] == i;
  single_in_order_ = single_in_order_ && subsystems_[0].model->n_coords == n_coords();
  for (const Owned& o : points_) {
    const ModelDescriptor& m = *subsystems_[o.subsystem].model;
    int slot = -1;
    for (int c = 0; c < m.n_foot_points; ++c)
      if (std::string(m.foot_points[c]) == m.point_names[o.index]) slot = c;
    foot_slot_.push_back(slot);
  }
}

namespace {
int find_name(const std::vector<std::string>& names, const std::string& name, const char* what) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw ParameterError(std::string("unknown ") + what + " '" + name + "'");
  return static_cast<int>(it - names.begin());
}
}  // namespace

int MultibodySystem::coord(const std::string& name) const { return find_name(coord_names_, name, "coordinate"); }
int MultibodySystem::point(const std::string& name) const { return find_name(point_names_, name, "point"); }
int MultibodySystem::force(const std::string& name) const { return find_name(force_names_, name, "force element"); }
int MultibodySystem::joint(const std::string& name) const { return find_name(joint_names_, name, "joint"); }

int MultibodySystem::set_parameter(const std::string& name, double value, const std::string& unit) {
  int changed = 0;
  for (auto& sub : subsystems_)
    for (int k = 0; k < sub.model->n_params; ++k) {
      if (name != sub.model->param_names[k]) continue;
      if (unit != sub.model->param_units[k])
        throw ParameterError("parameter '" + name + "' has unit '" + sub.model->param_units[k] + "' in " +
                             sub.model->source + ", not '" + unit + "'");
      if (sub.model->parameters_folded)
        throw ParameterError("model '" + std::string(sub.model->name) + "' was generated with folded parameters");
      sub.params[k] = value;
      ++changed;
    }
  if (!changed) throw ParameterError("no subsystem has a parameter '" + name + "'");
  return changed;
}

double MultibodySystem::parameter(const std::string& name) const {
  for (const auto& sub : subsystems_)
    for (int k = 0; k < sub.model->n_params; ++k)
      if (name == sub.model->param_names[k]) return sub.params[k];
  throw ParameterError("no subsystem has a parameter '" + name + "'");
}

bool MultibodySystem::has_parameter(const std::string& name) const {
  for (const auto& sub : subsystems_)
    for (int k = 0; k < sub.model->n_params; ++k)
      if (name == sub.model->param_names[k]) return true;
  return false;
}

const char* MultibodySystem::parameter_unit(const std::string& name) const {
  for (const auto& sub : subsystems_)
    for (int k = 0; k < sub.model->n_params; ++k)
      if (name == sub.model->param_names[k]) return sub.model->param_units[k];
  throw ParameterError("no subsystem has a parameter '" + name + "'");
}

void MultibodySystem::apply_parameters(const ParameterSet& set) {
  for (const std::string& name : set.names())
    for (const auto& sub : subsystems_)
      for (int k = 0; k < sub.model->n_params; ++k)
        if (name == sub.model->param_names[k])
          set_parameter(name, set.get(name, sub.model->param_units[k]), sub.model->param_units[k]);
}

std::vector<int> MultibodySystem::every_point() const {
  std::vector<int> all(n_points());
  for (int p = 0; p < n_points(); ++p) all[p] = p;
  return all;
}

Kinematics MultibodySystem::make_workspace() const { return make_workspace(every_point()); }

Kinematics MultibodySystem::make_workspace(const std::vector<int>& jacobian_points) const {
  const int n = n_coords(), nc = n_constraints_;
  Kinematics k;
  for (int p : jacobian_points)
    if (p < 0 || p >= n_points()) throw ParameterError("point index " + std::to_string(p) + " out of range");
  k.jacobian_points = jacobian_points;
  k.M.setZero(n, n);
  k.h.setZero(n);
  k.N.setZero(n);
  k.Phi.setZero(nc, n);
  k.xi.setZero(nc);
  k.cbias.setZero(nc);
  k.r.assign(2 * n_points(), 0);
  k.v.assign(2 * n_points(), 0);
  k.J.assign(2 * n_points() * n, 0);
  k.l.assign(n_forces(), 0);
  k.dl.assign(n_forces() * n, 0);
  k.theta.assign(n_joints(), 0);
  k.theta_rate.assign(n_joints(), 0);
  k.G.assign(n_joints() * n, 0);
  for (const auto& sub : subsystems_) {
    const ModelDescriptor& m = *sub.model;
    const int ns = m.n_coords;
    Kinematics::Scratch s;
    s.q.assign(ns, 0);
    s.qd.assign(ns, 0);
    s.M.assign(ns * ns, 0);
    s.h.assign(ns, 0);
    s.N.assign(ns, 0);
    s.Phi.assign(std::max(1, m.n_constraints * ns), 0);
    s.xi.assign(std::max(1, m.n_constraints), 0);
    s.cbias.assign(std::max(1, m.n_constraints), 0);
    s.r.assign(std::max(1, 2 * m.n_points), 0);
    s.v.assign(std::max(1, 2 * m.n_points), 0);
    s.J.assign(std::max(1, 2 * m.n_points * ns), 0);
    s.l.assign(std::max(1, m.n_forces), 0);
    s.dl.assign(std::max(1, m.n_forces * ns), 0);
    s.theta.assign(std::max(1, m.n_joints), 0);
    s.G.assign(std::max(1, m.n_joints * ns), 0);
    k.scratch.push_back(std::move(s));
  }
  return k;
}

bool MultibodySystem::rhs_terms_cover(const std::vector<int>& points) const {
  for (int p : points)
    if (p < 0 || p >= n_points() || foot_slot_[p] < 0) return false;
  return true;
}

void MultibodySystem::evaluate(const double* q, const double* qd, Kinematics& k) const {
  evaluate_terms(q, qd, k, false);
}

void MultibodySystem::evaluate_for_rhs(const double* q, const double* qd, Kinematics& k) const {
  evaluate_terms(q, qd, k, true);
}

void MultibodySystem::evaluate_terms(const double* q, const double* qd, Kinematics& k, bool for_rhs) const {
  if (single_in_order_ && !for_rhs) {  // the kernel writes every entry of k directly: no zero-fill, no scatter
    const Subsystem& sub = subsystems_[0];
    sub.model->dynamics_terms(q, qd, sub.params.data(), k.M.data(), k.h.data(), k.N.data(), k.xi.data(),
                              k.Phi.data(), k.cbias.data(), k.r.data(), k.v.data(), k.J.data(), k.l.data(),
                              k.dl.data(), k.theta.data(), k.G.data());
    joint_rates(qd, k);
    return;
  }
  if (single_in_order_) {  // all but the points directly; the contact points through the scratch
    const Subsystem& sub = subsystems_[0];
    Kinematics::Scratch& w = k.scratch[0];
    sub.model->rhs_terms(q, qd, sub.params.data(), k.M.data(), k.h.data(), k.N.data(), k.xi.data(), k.Phi.data(),
                         k.cbias.data(), w.r.data(), w.v.data(), w.J.data(), k.l.data(), k.dl.data(), k.theta.data(),
                         k.G.data());
  } else {
    subsystem_terms(q, qd, k, for_rhs);
  }
  point_terms(k, for_rhs);
  if (!single_in_order_) force_and_joint_terms(k);
  joint_rates(qd, k);
}

// evaluate_terms' stages are `inline` so that GCC inlines them into it (the right-hand side's
// hot path); only this file calls them.
inline void MultibodySystem::subsystem_terms(const double* q, const double* qd, Kinematics& k, bool for_rhs) const {
  // M, h and N are sums over the subsystems (mass_scatter_, vector_scatter_). Phi, J, dl and G
  // are not: each entry belongs to one subsystem and is overwritten at every call. The entries
  // no subsystem has keep the zeros of make_workspace, so nothing needs a zero-fill.
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const Subsystem& sub = subsystems_[s];
    const ModelDescriptor& m = *sub.model;
    Kinematics::Scratch& w = k.scratch[s];
    const int ns = m.n_coords;
    const int* z = sub.z_index.data();
    for (int i = 0; i < ns; ++i) w.q[i] = q[z[i]], w.qd[i] = qd[z[i]];
    // One fused kernel per subsystem (sines and cosines of each angle once, shared subexpressions).
    (for_rhs ? m.rhs_terms : m.dynamics_terms)(w.q.data(), w.qd.data(), sub.params.data(), w.M.data(), w.h.data(),
                                               w.N.data(), w.xi.data(), w.Phi.data(), w.cbias.data(), w.r.data(),
                                               w.v.data(), w.J.data(), w.l.data(), w.dl.data(), w.theta.data(),
                                               w.G.data());
    scatter_subsystem_terms(s, k);
  }
}

// Eq. (15): subsystem s's M_s, h_s, N_s scattered onto z (M_z = sum P_s' M_s P_s), its
// constraint rows (xi, cbias, Phi) placed at its offset.
inline void MultibodySystem::scatter_subsystem_terms(std::size_t s, Kinematics& k) const {
  const Subsystem& sub = subsystems_[s];
  const ModelDescriptor& m = *sub.model;
  const Kinematics::Scratch& w = k.scratch[s];
  const int ns = m.n_coords;
  const int* z = sub.z_index.data();
  const Scatter& mass = mass_scatter_[s];
  const Scatter& vec = vector_scatter_[s];
  double* M = k.M.data();
  for (std::size_t e = 0; e < mass.assign_to.size(); ++e) M[mass.assign_to[e]] = w.M[mass.assign_from[e]];
  for (std::size_t e = 0; e < mass.add_to.size(); ++e) M[mass.add_to[e]] += w.M[mass.add_from[e]];
  for (std::size_t e = 0; e < vec.assign_to.size(); ++e) {
    k.h[vec.assign_to[e]] = w.h[vec.assign_from[e]];
    k.N[vec.assign_to[e]] = w.N[vec.assign_from[e]];
  }
  for (std::size_t e = 0; e < vec.add_to.size(); ++e) {
    k.h[vec.add_to[e]] += w.h[vec.add_from[e]];
    k.N[vec.add_to[e]] += w.N[vec.add_from[e]];
  }
  const int row0 = constraint_offset_[s];
  for (int c = 0; c < m.n_constraints; ++c) {
    k.xi[row0 + c] = w.xi[c];
    k.cbias[row0 + c] = w.cbias[c];
    for (int i = 0; i < ns; ++i) k.Phi(row0 + c, z[i]) = w.Phi[c * ns + i];
  }
}

// The points' r and v from their subsystems' kernel rows (every point, or for rhs_terms those of
// k.jacobian_points and NaN for the others), and the Jacobians of k.jacobian_points onto z.
inline void MultibodySystem::point_terms(Kinematics& k, bool for_rhs) const {
  const int n = n_coords();
  if (for_rhs) {  // the points rhs_terms does not compute (Kinematics::r, v)
    std::fill(k.r.begin(), k.r.end(), std::numeric_limits<double>::quiet_NaN());
    std::fill(k.v.begin(), k.v.end(), std::numeric_limits<double>::quiet_NaN());
  }
  auto copy_point = [&](int p) {
    const Owned& o = points_[p];
    const Kinematics::Scratch& w = k.scratch[o.subsystem];
    const int row = kernel_row(p, for_rhs);
    for (int d = 0; d < 2; ++d) {
      k.r[2 * p + d] = w.r[2 * row + d];
      k.v[2 * p + d] = w.v[2 * row + d];
    }
  };
  if (for_rhs)
    for (int p : k.jacobian_points) copy_point(p);
  else
    for (int p = 0; p < n_points(); ++p) copy_point(p);
  for (int p : k.jacobian_points) {
    const Owned& o = points_[p];
    const Kinematics::Scratch& w = k.scratch[o.subsystem];
    const int ns = subsystems_[o.subsystem].model->n_coords, row = kernel_row(p, for_rhs);
    const int* z = subsystems_[o.subsystem].z_index.data();
    for (int d = 0; d < 2; ++d)
      for (int i = 0; i < ns; ++i) k.J[(2 * p + d) * n + z[i]] = w.J[(2 * row + d) * ns + i];
  }
}

// The force elements' lengths and length gradients, the joints' angles and angle gradients.
inline void MultibodySystem::force_and_joint_terms(Kinematics& k) const {
  using S = Kinematics::Scratch;
  owned_item_terms(forces_, &S::l, &S::dl, k.l, k.dl, k);
  owned_item_terms(joints_, &S::theta, &S::G, k.theta, k.G, k);
}

inline void MultibodySystem::owned_item_terms(const std::vector<Owned>& owned,
                                       const std::vector<double> Kinematics::Scratch::*value,
                                       const std::vector<double> Kinematics::Scratch::*gradient,
                                       std::vector<double>& values, std::vector<double>& gradients,
                                       const Kinematics& k) const {
  const int n = n_coords();
  for (std::size_t item = 0; item < owned.size(); ++item) {
    const Owned& o = owned[item];
    const Kinematics::Scratch& w = k.scratch[o.subsystem];
    const int ns = subsystems_[o.subsystem].model->n_coords;
    const int* z = subsystems_[o.subsystem].z_index.data();
    values[item] = (w.*value)[o.index];
    for (int i = 0; i < ns; ++i) gradients[item * n + z[i]] = (w.*gradient)[o.index * ns + i];
  }
}

void MultibodySystem::joint_rates(const double* qd, Kinematics& k) const {
  const int n = n_coords();
  for (int j = 0; j < n_joints(); ++j) {
    double rate = 0;
    for (int i = 0; i < n; ++i) rate += k.G[j * n + i] * qd[i];
    k.theta_rate[j] = rate;
  }
}

void MultibodySystem::point_positions(const double* q, Kinematics& k) const {
  if (single_in_order_) {
    if (n_points() > 0) subsystems_[0].model->point_positions(q, subsystems_[0].params.data(), k.r.data());
    return;
  }
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const Subsystem& sub = subsystems_[s];
    Kinematics::Scratch& w = k.scratch[s];
    for (int i = 0; i < sub.model->n_coords; ++i) w.q[i] = q[sub.z_index[i]];
    if (sub.model->n_points > 0) sub.model->point_positions(w.q.data(), sub.params.data(), w.r.data());
  }
  for (int p = 0; p < n_points(); ++p) {
    const Owned& o = points_[p];
    for (int d = 0; d < 2; ++d) k.r[2 * p + d] = k.scratch[o.subsystem].r[2 * o.index + d];
  }
}

KinematicsDerivatives MultibodySystem::make_derivative_workspace() const {
  return make_derivative_workspace(every_point());
}

KinematicsDerivatives MultibodySystem::make_derivative_workspace(const std::vector<int>& hessian_points) const {
  const int n = n_coords(), nc = n_constraints_;
  for (int p : hessian_points)
    if (p < 0 || p >= n_points()) throw ParameterError("point index " + std::to_string(p) + " out of range");
  KinematicsDerivatives d;
  d.hessian_points = hessian_points;
  for (CoordMatrix* m : {&d.dMa, &d.dh_dq, &d.dh_dqd, &d.dN, &d.dPhimu}) m->setZero(n, n);
  for (ConstraintMatrix* m : {&d.dPhib, &d.dcb_dq, &d.dcb_dqd}) m->setZero(nc, n);
  d.Hr.assign(2 * n_points() * n * n, 0);
  d.Hl.assign(n_forces() * n * n, 0);
  d.HG.assign(n_joints() * n * n, 0);
  for (const auto& sub : subsystems_) {
    const ModelDescriptor& m = *sub.model;
    const int ns = m.n_coords, ncs = std::max(1, m.n_constraints);
    KinematicsDerivatives::Scratch s;
    s.a.assign(ns, 0);
    s.b.assign(ns, 0);
    s.mu.assign(ncs, 0);
    for (auto* v : {&s.dMa, &s.dh_dq, &s.dh_dqd, &s.dN, &s.dPhimu}) v->assign(ns * ns, 0);
    for (auto* v : {&s.dPhib, &s.dcb_dq, &s.dcb_dqd}) v->assign(ncs * ns, 0);
    s.Hr.assign(std::max(1, 2 * m.n_points * ns * ns), 0);
    s.Hl.assign(std::max(1, m.n_forces * ns * ns), 0);
    s.HG.assign(std::max(1, m.n_joints * ns * ns), 0);
    d.scratch.push_back(std::move(s));
  }
  return d;
}

void MultibodySystem::evaluate_derivatives(const double* q, const double* qd, const double* a, const double* b,
                                           const double* mu, KinematicsDerivatives& d) const {
  const int n = n_coords();
  if (single_in_order_) {
    // The kernel is straight-line code that writes the same (structurally nonzero) entries at
    // every call, in the workspace's layout: the others keep the zeros of
    // make_derivative_workspace, so there is no zero-fill and no scatter.
    const Subsystem& sub = subsystems_[0];
    sub.model->jacobian_terms(q, qd, a, b, mu, sub.params.data(), d.dMa.data(), d.dh_dq.data(), d.dh_dqd.data(),
                              d.dN.data(), d.dPhimu.data(), d.dPhib.data(), d.dcb_dq.data(), d.dcb_dqd.data(),
                              d.Hr.data(), d.Hl.data(), d.HG.data());
    return;
  }
  // The n x n derivatives are sums over the subsystems (the shared hip coordinates), so they start
  // from zero. The second derivatives of the named items are not: each entry belongs to one
  // subsystem and is overwritten below at every call, and the entries outside its coordinates
  // keep the zeros of make_derivative_workspace. Likewise each subsystem's sparse kernel writes
  // the same entries at every call and its scratch keeps the zeros of the others.
  for (CoordMatrix* m : {&d.dMa, &d.dh_dq, &d.dh_dqd, &d.dN, &d.dPhimu}) m->setZero();
  for (ConstraintMatrix* m : {&d.dPhib, &d.dcb_dq, &d.dcb_dqd}) m->setZero();
  double local_q[kMaxCoords], local_qd[kMaxCoords];
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const Subsystem& sub = subsystems_[s];
    const ModelDescriptor& m = *sub.model;
    KinematicsDerivatives::Scratch& w = d.scratch[s];
    const int ns = m.n_coords, row0 = constraint_offset_[s];
    const int* z = sub.z_index.data();
    for (int i = 0; i < ns; ++i) local_q[i] = q[z[i]], local_qd[i] = qd[z[i]], w.a[i] = a[z[i]], w.b[i] = b[z[i]];
    for (int c = 0; c < m.n_constraints; ++c) w.mu[c] = mu[row0 + c];
    m.jacobian_terms(local_q, local_qd, w.a.data(), w.b.data(), w.mu.data(), sub.params.data(), w.dMa.data(),
                     w.dh_dq.data(), w.dh_dqd.data(), w.dN.data(), w.dPhimu.data(), w.dPhib.data(), w.dcb_dq.data(),
                     w.dcb_dqd.data(), w.Hr.data(), w.Hl.data(), w.HG.data());
    for (int i = 0; i < ns; ++i)
      for (int j = 0; j < ns; ++j) {
        const int ij = i * ns + j;
        d.dMa(z[i], z[j]) += w.dMa[ij];
        d.dh_dq(z[i], z[j]) += w.dh_dq[ij];
        d.dh_dqd(z[i], z[j]) += w.dh_dqd[ij];
        d.dN(z[i], z[j]) += w.dN[ij];
        d.dPhimu(z[i], z[j]) += w.dPhimu[ij];
      }
    for (int c = 0; c < m.n_constraints; ++c)
      for (int j = 0; j < ns; ++j) {
        d.dPhib(row0 + c, z[j]) = w.dPhib[c * ns + j];
        d.dcb_dq(row0 + c, z[j]) = w.dcb_dq[c * ns + j];
        d.dcb_dqd(row0 + c, z[j]) = w.dcb_dqd[c * ns + j];
      }
  }
  // Second derivatives of the named items, from the subsystem that owns each: the points only
  // those of d.hessian_points (what the force elements read), every force element and joint.
  auto scatter = [&](const std::vector<Owned>& owned, int item, int rows,
                     const std::vector<double> KinematicsDerivatives::Scratch::*src, std::vector<double>& dst) {
    const Owned& o = owned[item];
    const std::vector<double>& w = d.scratch[o.subsystem].*src;
    const int ns = subsystems_[o.subsystem].model->n_coords;
    const int* z = subsystems_[o.subsystem].z_index.data();
    for (int r = 0; r < rows; ++r)
      for (int i = 0; i < ns; ++i)
        for (int j = 0; j < ns; ++j)
          dst[((rows * item + r) * n + z[i]) * n + z[j]] = w[((rows * o.index + r) * ns + i) * ns + j];
  };
  for (int p : d.hessian_points) scatter(points_, p, 2, &KinematicsDerivatives::Scratch::Hr, d.Hr);
  for (int f = 0; f < n_forces(); ++f) scatter(forces_, f, 1, &KinematicsDerivatives::Scratch::Hl, d.Hl);
  for (int j = 0; j < n_joints(); ++j) scatter(joints_, j, 1, &KinematicsDerivatives::Scratch::HG, d.HG);
}

void MultibodySystem::constraint(const double* q, ConstraintVector& xi, ConstraintMatrix& Phi) const {
  const int n = n_coords();
  if (single_in_order_) {
    xi.resize(n_constraints_);
    Phi.resize(n_constraints_, n);
    if (n_constraints_ > 0) {
      subsystems_[0].model->constraint_residual(q, subsystems_[0].params.data(), xi.data());
      subsystems_[0].model->constraint_jacobian(q, subsystems_[0].params.data(), Phi.data());
    }
    return;
  }
  xi.setZero(n_constraints_);
  Phi.setZero(n_constraints_, n);
  double local_q[kMaxCoords], local_xi[kMaxConstraints], local_phi[kMaxConstraints * kMaxCoords];
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const Subsystem& sub = subsystems_[s];
    const ModelDescriptor& m = *sub.model;
    if (m.n_constraints == 0) continue;
    for (int i = 0; i < m.n_coords; ++i) local_q[i] = q[sub.z_index[i]];
    m.constraint_residual(local_q, sub.params.data(), local_xi);
    m.constraint_jacobian(local_q, sub.params.data(), local_phi);
    for (int c = 0; c < m.n_constraints; ++c) {
      xi[constraint_offset_[s] + c] = local_xi[c];
      for (int i = 0; i < m.n_coords; ++i) Phi(constraint_offset_[s] + c, sub.z_index[i]) = local_phi[c * m.n_coords + i];
    }
  }
}

void MultibodySystem::energies(const double* q, const double* qd, double& T, double& V) const {
  T = V = 0;
  double local_q[kMaxCoords], local_qd[kMaxCoords];
  for (const auto& sub : subsystems_) {
    for (int i = 0; i < sub.model->n_coords; ++i) local_q[i] = q[sub.z_index[i]], local_qd[i] = qd[sub.z_index[i]];
    double Ts = 0, Vs = 0;
    sub.model->energies(local_q, local_qd, sub.params.data(), &Ts, &Vs);
    T += Ts;
    V += Vs;
  }
}

}  // namespace gait
