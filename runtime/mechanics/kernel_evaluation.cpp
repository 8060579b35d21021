#include "runtime/mechanics/kernel_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/mechanics/model_loading.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

using gait_generated::ModelDescriptor;
using nlohmann::json;

int descriptor_index(const char* const* names, int n, const std::string& name) {
  for (int i = 0; i < n; ++i)
    if (name == names[i]) return i;
  return -1;
}

namespace {

std::string join(const char* const* names, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::string(names[i]);
  return s;
}

// Fills `values` from a JSON object of name: number; `what` names the field in messages.
void read_named(const json& obj, const std::string& where, const char* what, const char* const* names, int n,
                std::vector<double>& values) {
  if (!obj.is_object()) throw DataError(where + ": '" + what + "' must be an object of name: number");
  for (const auto& [name, value] : obj.items()) {
    const int i = descriptor_index(names, n, name);
    if (i < 0)
      throw DataError(where + ": unknown " + (std::string(what) == "params" ? "parameter" : "coordinate") +
                      " '" + name + "' in '" + what + "' (the model has: " + join(names, n) + ")");
    if (!value.is_number()) throw DataError(where + ": " + what + "." + name + " must be a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) throw DataError(where + ": " + what + "." + name + " is not finite");
    values[i] = v;
  }
}

json rows(const std::vector<double>& a, int n_rows, int n_cols) {
  json out = json::array();
  for (int i = 0; i < n_rows; ++i)
    out.push_back(std::vector<double>(a.begin() + i * n_cols, a.begin() + (i + 1) * n_cols));
  return out;
}

json named(const char* const* names, const std::vector<double>& v) {
  json out = json::object();
  for (std::size_t i = 0; i < v.size(); ++i) out[names[i]] = v[i];
  return out;
}

double dot(const double* a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < b.size(); ++i) s += a[i] * b[i];
  return s;
}

std::vector<std::string> names(const char* const* list, int n) { return std::vector<std::string>(list, list + n); }

}  // namespace

const ModelDescriptor& model_by_name(const std::string& name) {
  if (is_description_path(name)) return load_model_description(name);  // compiled at its first use
  if (const ModelDescriptor* m = gait_generated::find_model(name.c_str())) return *m;
  std::string known;
  for (int i = 0; i < gait_generated::n_models; ++i) known += (i ? ", " : "") + std::string(gait_generated::all_models[i]->name);
  throw DataError("unknown model '" + name + "' (known: " + known + ")");
}

KernelState read_kernel_state(const json& s, const std::string& where, const ModelDescriptor& m) {
  if (!s.is_object()) throw DataError(where + ": a state must be an object with 'q', 'qd', 'params'");
  KernelState st;
  st.q.assign(m.n_coords, 0.0);
  st.qd.assign(m.n_coords, 0.0);
  st.p.assign(m.param_defaults, m.param_defaults + m.n_params);
  for (const auto& [key, value] : s.items()) {
    if (key == "q") read_named(value, where, "q", m.coord_names, m.n_coords, st.q);
    else if (key == "qd") read_named(value, where, "qd", m.coord_names, m.n_coords, st.qd);
    else if (key == "params") read_named(value, where, "params", m.param_names, m.n_params, st.p);
    else throw DataError(where + ": unknown field '" + key + "' (expected 'q', 'qd', 'params')");
  }
  return st;
}

json evaluate_kernels(const ModelDescriptor& m, const KernelState& s) {
  const int n = m.n_coords, nc = m.n_constraints, np = m.n_points, nf = m.n_forces, nj = m.n_joints;
  auto buf = [](int size) { return std::vector<double>(static_cast<std::size_t>(std::max(size, 1)), 0.0); };
  std::vector<double> M = buf(n * n), h = buf(n), N = buf(n), xi = buf(nc), Phi = buf(nc * n), cb = buf(nc);
  std::vector<double> r = buf(2 * np), v = buf(2 * np), J = buf(2 * np * n), l = buf(nf), dl = buf(nf * n);
  std::vector<double> th = buf(nj), G = buf(nj * n);
  double T = 0, V = 0;
  const double *q = s.q.data(), *qd = s.qd.data(), *p = s.p.data();
  m.mass_matrix(q, p, M.data());
  m.bias_forces(q, qd, p, h.data());
  m.gravity_forces(q, p, N.data());
  m.constraint_residual(q, p, xi.data());
  m.constraint_jacobian(q, p, Phi.data());
  m.constraint_bias(q, qd, p, cb.data());
  m.point_positions(q, p, r.data());
  m.point_velocities(q, qd, p, v.data());
  m.point_jacobians(q, p, J.data());
  m.force_lengths(q, p, l.data());
  m.force_gradients(q, p, dl.data());
  m.joint_angles(q, p, th.data());
  m.joint_gradients(q, p, G.data());
  m.energies(q, qd, p, &T, &V);
  h.resize(n), N.resize(n), xi.resize(nc), cb.resize(nc);

  json out;
  out["q"] = named(m.coord_names, s.q);
  out["qd"] = named(m.coord_names, s.qd);
  out["params"] = named(m.param_names, s.p);
  out["M"] = rows(M, n, n);
  out["h"] = h;
  out["N"] = N;
  out["xi"] = xi;
  out["Phi"] = rows(Phi, nc, n);
  out["dPhi_dt_qd"] = cb;
  out["kinetic_energy"] = T;
  out["potential_energy"] = V;
  json points = json::object();
  for (int k = 0; k < np; ++k) {
    json pt;
    pt["position"] = {r[2 * k], r[2 * k + 1]};
    pt["velocity"] = {v[2 * k], v[2 * k + 1]};
    pt["jacobian"] = {std::vector<double>(J.begin() + (2 * k) * n, J.begin() + (2 * k + 1) * n),
                      std::vector<double>(J.begin() + (2 * k + 1) * n, J.begin() + (2 * k + 2) * n)};
    points[m.point_names[k]] = pt;
  }
  out["points"] = points;
  json forces = json::object();
  for (int k = 0; k < nf; ++k) {
    const std::vector<double> grad(dl.begin() + k * n, dl.begin() + (k + 1) * n);
    forces[m.force_names[k]] = {{"length", l[k]}, {"gradient", grad}, {"rate", dot(grad.data(), s.qd)}};
  }
  out["force_elements"] = forces;
  json joints = json::object();
  for (int k = 0; k < nj; ++k) {
    const std::vector<double> grad(G.begin() + k * n, G.begin() + (k + 1) * n);
    joints[m.joint_names[k]] = {{"angle", th[k]}, {"gradient", grad}, {"rate", dot(grad.data(), s.qd)}};
  }
  out["joints"] = joints;
  return out;
}


json model_names(const ModelDescriptor& m) {
  json out;
  out["model"] = m.name;
  out["source"] = m.source;
  out["parameters_folded"] = m.parameters_folded;
  out["coordinates"] = names(m.coord_names, m.n_coords);
  out["parameters"] = names(m.param_names, m.n_params);
  out["parameter_units"] = names(m.param_units, m.n_params);
  out["points"] = names(m.point_names, m.n_points);
  out["force_elements"] = names(m.force_names, m.n_forces);
  out["joints"] = names(m.joint_names, m.n_joints);
  out["constraints"] = names(m.constraint_names, m.n_constraints / 2);
  return out;
}

}  // namespace gait
