#include "derivation.hpp"

#include <cmath>
#include <map>

namespace gaitgen {
using GiNaC::ex;

namespace {

struct Vec2 {
  ex x, y;
};

class Builder {
 public:
  explicit Builder(const Description& d) : d_(d) {
    for (const auto& c : d.coordinates) {
      out_.q.emplace_back(c.name);
      out_.qd.emplace_back("qd_" + c.name);
      table_[c.name] = out_.q.back();
    }
    for (const auto& p : d.parameters) {
      out_.p.emplace_back(p.name);
      table_[p.name] = out_.p.back();
    }
    out_.n = static_cast<int>(out_.q.size());
    table_["pi"] = GiNaC::Pi;
    for (const auto& p : d.points) points_[p.name] = &p;
  }

  ex parse(const std::string& text) {
    GiNaC::parser reader(table_, true);
    return shift_out_pi(reader(text));
  }

  // sin(a + n pi) = (-1)^n sin(a), cos likewise: the heel direction e(b + pi) = -e(b) and the
  // link CD angle a22 + pi + gamma2 then cost no extra sine or cosine.
  static ex shift_out_pi(const ex& e) {
    struct Shift : GiNaC::map_function {
      ex operator()(const ex& x) override {
        const ex y = x.map(*this);
        if (!GiNaC::is_a<GiNaC::function>(y) || y.nops() != 1) return y;
        const std::string fn = GiNaC::ex_to<GiNaC::function>(y).get_name();
        if (fn != "sin" && fn != "cos") return y;
        const ex arg = y.op(0).expand();
        const ex n = arg.coeff(GiNaC::Pi, 1);
        if (!GiNaC::is_a<GiNaC::numeric>(n) || !GiNaC::ex_to<GiNaC::numeric>(n).is_integer() || n.is_zero()) return y;
        const ex rest = arg - n * GiNaC::Pi;
        const int sign = GiNaC::ex_to<GiNaC::numeric>(n).is_even() ? 1 : -1;
        return sign * (fn == "sin" ? sin(rest) : cos(rest));
      }
    } shift;
    return shift(e);
  }

  // Position of a point along the kinematic chain of MODEL.md "Frame and conventions".
  const Vec2& position(const std::string& name) {
    auto it = pos_.find(name);
    if (it != pos_.end()) return it->second;
    const Point& p = *points_.at(name);
    Vec2 r;
    switch (p.kind) {
      case Point::Kind::root:
        r = {parse(p.at_x), parse(p.at_y)};
        break;
      case Point::Kind::segment: {  // distal = proximal + l u(a), u(a) = (sin a, -cos a)
        const Vec2 base = position(p.from);
        const ex l = parse(p.length), a = parse(p.angle);
        r = {base.x + l * sin(a), base.y - l * cos(a)};
        break;
      }
      case Point::Kind::foot: {  // along the foot: proximal + l e(b), e(b) = (cos b, sin b)
        const Vec2 base = position(p.from);
        const ex l = parse(p.length), b = parse(p.angle);
        r = {base.x + l * cos(b), base.y + l * sin(b)};
        break;
      }
      case Point::Kind::midpoint: {
        const Vec2 a = position(p.mid_a), b = position(p.mid_b);
        r = {(a.x + b.x) / 2, (a.y + b.y) / 2};
        break;
      }
    }
    r = {shift_out_pi(r.x), shift_out_pi(r.y)};
    return pos_.emplace(name, r).first->second;
  }

  // d e / d q (n)
  std::vector<ex> gradient(const ex& e) const {
    std::vector<ex> g;
    for (const auto& s : out_.q) g.push_back(e.diff(s));
    return g;
  }
  ex rate(const ex& e) const {  // de/dt = grad(e) . qd
    ex r = 0;
    for (int i = 0; i < out_.n; ++i) r += e.diff(out_.q[i]) * out_.qd[i];
    return r;
  }
  // The velocity-dependent part of d^2 e/dt^2: sum_k d(rate)/dq_k qd_k.
  ex rate_bias(const ex& e) const { return rate(rate(e)); }

  Derived run() {
    derive_inertial_terms();
    derive_constraints();
    derive_kinematics();
    for (const auto& u : d_.assembly) out_.assembly_guess.push_back(parse(u.guess));
    out_.assembly_branch = d_.assembly_branch.empty() ? ex(1) : parse(d_.assembly_branch);
    derive_jacobian_terms();
    out_.desc = d_;
    return out_;
  }

  // M, h = C qd and N from each body's mass at its centre of mass and, for a rigid body, its
  // inertia about its orientation angle; the kinetic and potential energies.
  void derive_inertial_terms() {
    const int n = out_.n;
    const ex g = table_.count("g") ? table_.at("g") : ex(0);
    out_.mass_matrix.assign(n * n, 0);
    out_.bias_forces.assign(n, 0);
    out_.gravity_forces.assign(n, 0);
    ex T = 0, V = 0;
    for (const auto& b : d_.bodies) {
      const ex m = parse(b.mass);
      check_positive(m, b, "mass");
      const Vec2& c = position(b.com);
      const std::vector<ex> Jx = gradient(c.x), Jy = gradient(c.y);
      const ex ax = rate_bias(c.x), ay = rate_bias(c.y);
      for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) out_.mass_matrix[i * n + j] += m * (Jx[i] * Jx[j] + Jy[i] * Jy[j]);
        out_.bias_forces[i] += m * (Jx[i] * ax + Jy[i] * ay);
        out_.gravity_forces[i] += m * g * Jy[i];
      }
      const ex vx = rate(c.x), vy = rate(c.y);
      T += m * (vx * vx + vy * vy) / 2;
      V += m * g * c.y;
      if (!b.angle.empty()) {
        const ex angle = parse(b.angle), inertia = parse(b.inertia);
        check_positive(inertia, b, "inertia");
        const std::vector<ex> ga = gradient(angle);
        const ex wbias = rate_bias(angle);
        for (int i = 0; i < n; ++i) {
          for (int j = i; j < n; ++j) out_.mass_matrix[i * n + j] += inertia * ga[i] * ga[j];
          out_.bias_forces[i] += inertia * ga[i] * wbias;
        }
        const ex w = rate(angle);
        T += inertia * w * w / 2;
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) out_.mass_matrix[i * n + j] = out_.mass_matrix[j * n + i];
    out_.kinetic_energy = T;
    out_.potential_energy = V;
  }

  // The loop closures and their derivatives.
  void derive_constraints() {
    for (const auto& c : d_.constraints) {  // xi = r_a - r_b (MODEL.md: the two routes to C agree)
      const Vec2 &a = position(c.point_a), &b = position(c.point_b);
      for (const ex& e : {a.x - b.x, a.y - b.y}) {
        out_.constraint_residual.push_back(e);
        for (const ex& gi : gradient(e)) out_.constraint_jacobian.push_back(gi);
        out_.constraint_bias.push_back(rate_bias(e));
      }
    }
    out_.n_constraints = static_cast<int>(out_.constraint_residual.size());
  }

  // The named points, the force elements' lengths and the joint angles, with their derivatives.
  void derive_kinematics() {
    const int n = out_.n;
    for (const auto& p : d_.points) {
      const Vec2& r = position(p.name);
      for (const ex& e : {r.x, r.y}) {
        out_.point_positions.push_back(e);
        out_.point_velocities.push_back(rate(e));
        for (const ex& gi : gradient(e)) out_.point_jacobians.push_back(gi);
      }
    }
    for (const auto& f : d_.force_elements) {  // l = |r_a - r_b|, dl/dq = (d . dd/dq) / l
      const Vec2 &a = position(f.point_a), &b = position(f.point_b);
      const ex dx = a.x - b.x, dy = a.y - b.y;
      const ex l = sqrt(dx * dx + dy * dy);
      out_.force_lengths.push_back(l);
      for (int i = 0; i < n; ++i)
        out_.force_gradients.push_back((dx * dx.diff(out_.q[i]) + dy * dy.diff(out_.q[i])) / l);
    }
    for (const auto& j : d_.joints) {
      const ex a = parse(j.angle);
      out_.joint_angles.push_back(a);
      for (const ex& gi : gradient(a)) out_.joint_gradients.push_back(gi);
    }
  }

  // Everything the analytic Jacobian of the right-hand side needs (Derived, last block).
  void derive_jacobian_terms() {
    const int n = out_.n, nc = out_.n_constraints;
    for (int i = 0; i < n; ++i) {
      out_.a.emplace_back("a_" + d_.coordinates[i].name);
      out_.b.emplace_back("b_" + d_.coordinates[i].name);
    }
    for (int r = 0; r < nc; ++r) out_.mu.emplace_back("mu_" + std::to_string(r));
    auto dq = [&](const ex& e, int j) { return e.diff(out_.q[j]); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        ex Ma = 0, Pm = 0;
        for (int k = 0; k < n; ++k) Ma += dq(out_.mass_matrix[i * n + k], j) * out_.a[k];
        for (int r = 0; r < nc; ++r) Pm += dq(out_.constraint_jacobian[r * n + i], j) * out_.mu[r];
        out_.mass_matrix_a_dq.push_back(Ma);
        out_.constraint_mu_dq.push_back(Pm);
        out_.bias_forces_dq.push_back(dq(out_.bias_forces[i], j));
        out_.bias_forces_dqd.push_back(out_.bias_forces[i].diff(out_.qd[j]));
        out_.gravity_forces_dq.push_back(dq(out_.gravity_forces[i], j));
      }
    for (int r = 0; r < nc; ++r)
      for (int j = 0; j < n; ++j) {
        ex Pb = 0;
        for (int i = 0; i < n; ++i) Pb += dq(out_.constraint_jacobian[r * n + i], j) * out_.b[i];
        out_.constraint_b_dq.push_back(Pb);
        out_.constraint_bias_dq.push_back(dq(out_.constraint_bias[r], j));
        out_.constraint_bias_dqd.push_back(out_.constraint_bias[r].diff(out_.qd[j]));
      }
    auto hessians = [&](const std::vector<ex>& gradients, std::vector<ex>& out) {
      for (const ex& g : gradients)
        for (int j = 0; j < n; ++j) out.push_back(dq(g, j));
    };
    hessians(out_.point_jacobians, out_.point_hessians);
    hessians(out_.force_gradients, out_.force_hessians);
    hessians(out_.joint_gradients, out_.joint_hessians);
  }

 private:
  void check_positive(const ex& e, const Body& b, const char* what) {
    GiNaC::exmap defaults;
    for (std::size_t k = 0; k < out_.p.size(); ++k) defaults[out_.p[k]] = d_.parameters[k].value;
    const ex v = GiNaC::evalf(e.subs(defaults));
    if (!GiNaC::is_a<GiNaC::numeric>(v))
      throw DescriptionError(b.where() + ": body '" + b.name + "': " + what + " must depend on parameters only");
    if (!(GiNaC::ex_to<GiNaC::numeric>(v).to_double() > 0))
      throw DescriptionError(b.where() + ": body '" + b.name + "': " + what + " must be positive");
  }

  const Description& d_;
  Derived out_;
  GiNaC::symtab table_;
  std::map<std::string, const Point*> points_;
  std::map<std::string, Vec2> pos_;
};

}  // namespace

Derived derive(const Description& description) { return Builder(description).run(); }

// The exact rational value of a double. Folding with floating-point numbers would let GiNaC
// combine the constants in its run-dependent operand order, so the folded kernels' constants
// differed in their last bits from run to run; exact arithmetic rounds once, when printed.
static GiNaC::numeric exact(double v) {
  if (v == 0) return 0;
  int e = 0;
  const double m = std::frexp(v, &e);  // v = m 2^e, 0.5 <= |m| < 1
  const long long mantissa = static_cast<long long>(std::ldexp(m, 53));
  return GiNaC::numeric(mantissa) * GiNaC::numeric(2).power(e - 53);
}

ex fold_parameters(const Derived& d, const ex& e) {
  GiNaC::exmap defaults;
  for (std::size_t k = 0; k < d.p.size(); ++k) defaults[d.p[k]] = exact(d.desc.parameters[k].value);
  return e.subs(defaults);
}

}  // namespace gaitgen
