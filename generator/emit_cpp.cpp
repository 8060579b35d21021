#include "emit_cpp.hpp"

#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gaitgen {
using GiNaC::ex;

namespace {

const char* kBanner =
    "// ===========================================================================================\n"
    "// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from %s.\n"
    "// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails\n"
    "// when this copy is stale.\n"
    "// ===========================================================================================\n";

std::string banner(const std::string& source) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kBanner, source.c_str());
  return buf;
}

// One kernel: a function over (q, qd, p) writing a flat row-major output array.
struct KernelSpec {
  std::string name, doc, size_doc;
  bool uses_qd = false;
  std::vector<std::pair<std::string, std::vector<ex>>> outputs;  // output array name, values
  // Further input arrays after qd: array name, then (symbol, index) of each element.
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> inputs = {};
  bool sparse = false;  // only the nonzero outputs are written (the caller zero-fills)
};

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

std::string c_string_array(const std::vector<std::string>& names) {
  if (names.empty()) return "{nullptr}";
  std::string s = "{";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + std::string("\"") + names[i] + "\"";
  return s + "}";
}

std::string double_literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string signature(const KernelSpec& k) {
  std::string s = "void " + k.name + "(const double* q, ";
  if (k.uses_qd) s += "const double* qd, ";
  for (const auto& in : k.inputs) s += "const double* " + in.first + ", ";
  s += "const double* p";
  for (const auto& o : k.outputs) s += ", double* " + o.first;
  return s + ")";
}

// The names of a model's items in array order: its enums (coord::, param::, ...) and the
// descriptor's name arrays.
struct ItemNames {
  std::vector<std::string> coords, params, points, forces, joints, bodies;
};

ItemNames item_names(const Description& desc) {
  ItemNames names;
  for (const auto& c : desc.coordinates) names.coords.push_back(c.name);
  for (const auto& p : desc.parameters) names.params.push_back(p.name);
  for (const auto& p : desc.points) names.points.push_back(p.name);
  for (const auto& f : desc.force_elements) names.forces.push_back(f.name);
  for (const auto& j : desc.joints) names.joints.push_back(j.name);
  for (const auto& b : desc.bodies) names.bodies.push_back(b.name);
  return names;
}

// The values a kernel writes: the derived expressions, with the default parameter values
// substituted when the options fold them (gaitgen --fold-parameters).
struct OutputValues {
  const Derived& d;
  bool fold;
  std::vector<ex> operator()(std::vector<ex> v) const {
    if (fold)
      for (ex& e : v) e = fold_parameters(d, e);
    return v;
  }
};

// The kernels of one quantity each (derivation.hpp), in the descriptor's order.
std::vector<KernelSpec> quantity_kernels(const Derived& d, const ItemNames& names, const OutputValues& fold) {
  const std::string nn = std::to_string(d.n), nc = std::to_string(d.n_constraints);
  const std::string npt = std::to_string(names.points.size()), nf = std::to_string(names.forces.size()),
                    nj = std::to_string(names.joints.size());
  return {
      {"mass_matrix", "M(q), symmetric positive definite", "M (" + nn + " x " + nn + ")", false,
       {{"M", fold(d.mass_matrix)}}},
      {"bias_forces", "h(q, qd) = C(q, qd) qd, Coriolis and centrifugal forces", "h (" + nn + ")", true,
       {{"h", fold(d.bias_forces)}}},
      {"gravity_forces", "N(q) = dV/dq", "N (" + nn + ")", false, {{"N", fold(d.gravity_forces)}}},
      {"constraint_residual", "xi(q), loop closure (0 when closed)", "xi (" + nc + ")", false,
       {{"xi", fold(d.constraint_residual)}}},
      {"constraint_jacobian", "Phi(q) = d xi / d q", "Phi (" + nc + " x " + nn + ")", false,
       {{"Phi", fold(d.constraint_jacobian)}}},
      {"constraint_bias", "dPhi/dt qd, the velocity part of the constraint acceleration", "out (" + nc + ")", true,
       {{"out", fold(d.constraint_bias)}}},
      {"point_positions", "positions of the named points", "r (" + npt + " x 2)", false,
       {{"r", fold(d.point_positions)}}},
      {"point_velocities", "velocities of the named points", "v (" + npt + " x 2)", true,
       {{"v", fold(d.point_velocities)}}},
      {"point_jacobians", "d r / d q of the named points", "J (" + npt + " x 2 x " + nn + ")", false,
       {{"J", fold(d.point_jacobians)}}},
      {"force_lengths", "lengths of the force elements", "l (" + nf + ")", false, {{"l", fold(d.force_lengths)}}},
      {"force_gradients", "dl/dq of the force elements", "dl (" + nf + " x " + nn + ")", false,
       {{"dl", fold(d.force_gradients)}}},
      {"joint_angles", "joint angles (MODEL.md: flexion positive)", "theta (" + nj + ")", false,
       {{"theta", fold(d.joint_angles)}}},
      {"joint_gradients", "d theta / d q", "G (" + nj + " x " + nn + ")", false, {{"G", fold(d.joint_gradients)}}},
      {"assembly_guess", "where the closure's Newton starts for the assembly unknowns (the branch)",
       "guess (" + std::to_string(d.desc.assembly.size()) + ")", false, {{"guess", fold(d.assembly_guess)}}},
      {"assembly_branch", "positive on the assembly branch the guess aims at (1 when the description names none)",
       "branch (1)", false, {{"branch", fold({d.assembly_branch})}}},
      {"energies", "kinetic and potential energy", "T (1), V (1)", true,
       {{"T", fold({d.kinetic_energy})}, {"V", fold({d.potential_energy})}}},
  };
}

// The kernels that compute several quantities in one call, sines, cosines and subexpressions
// shared across them.
std::vector<KernelSpec> combined_kernels(const Derived& d, const OutputValues& fold) {
  const std::string nn = std::to_string(d.n);
  return {
      // The unconstrained equations of motion M qdd + h + N = Q in one call (what MuJoCo's
      // crb + rne pipeline gives, bench/mujoco).
      {"equations_of_motion", "M, h = C qd and N together", "M (" + nn + " x " + nn + "), h (" + nn + "), N (" + nn + ")",
       true, {{"M", fold(d.mass_matrix)}, {"h", fold(d.bias_forces)}, {"N", fold(d.gravity_forces)}}},
      // Everything one right-hand-side evaluation needs: the sines and cosines of each angle are
      // computed once for all of them.
      {"dynamics_terms",
       "M, h, N, xi, Phi, dPhi/dt qd, point positions, velocities and Jacobians, force lengths and dl/dq, joint "
       "angles and d theta/dq",
       "as in the separate kernels", true,
       {{"M", fold(d.mass_matrix)},
        {"h", fold(d.bias_forces)},
        {"N", fold(d.gravity_forces)},
        {"xi", fold(d.constraint_residual)},
        {"Phi", fold(d.constraint_jacobian)},
        {"cbias", fold(d.constraint_bias)},
        {"r", fold(d.point_positions)},
        {"v", fold(d.point_velocities)},
        {"J", fold(d.point_jacobians)},
        {"l", fold(d.force_lengths)},
        {"dl", fold(d.force_gradients)},
        {"theta", fold(d.joint_angles)},
        {"G", fold(d.joint_gradients)}}},
  };
}

// A right-hand side reads the points its force elements act at, the feet's ground contacts,
// and no other: rhs_terms is dynamics_terms with the positions, velocities and Jacobians of the
// foot points alone (drawing: foot), in that order. Every output is the same expression as in
// dynamics_terms, so the same bits (the shared subexpressions are whole subtrees, cse.hpp).
KernelSpec rhs_terms_kernel(const KernelSpec& dynamics_terms, const Derived& d, const ItemNames& names,
                            const OutputValues& fold) {
  const std::size_t n = static_cast<std::size_t>(d.n);
  std::vector<ex> contact_r, contact_v, contact_J;
  for (const std::string& foot_point : d.desc.foot) {
    const std::size_t k = static_cast<std::size_t>(
        std::find(names.points.begin(), names.points.end(), foot_point) - names.points.begin());
    for (std::size_t e = 2 * k; e < 2 * k + 2; ++e) {
      contact_r.push_back(d.point_positions[e]);
      contact_v.push_back(d.point_velocities[e]);
    }
    for (std::size_t e = 2 * k * n; e < (2 * k + 2) * n; ++e) contact_J.push_back(d.point_jacobians[e]);
  }
  KernelSpec rhs = dynamics_terms;  // its outputs in the same order
  assert(rhs.name == "dynamics_terms");
  const std::string nn = std::to_string(d.n), nfoot = std::to_string(d.desc.foot.size());
  rhs.name = "rhs_terms";
  rhs.doc = "dynamics_terms for a right-hand side, with only the foot's ground-contact points (foot_points, in "
            "their order)";
  rhs.size_doc = "as dynamics_terms, with r, v (" + nfoot + " x 2) and J (" + nfoot + " x 2 x " + nn + ")";
  for (auto& [array, values] : rhs.outputs) {
    if (array == "r") values = fold(contact_r);
    if (array == "v") values = fold(contact_v);
    if (array == "J") values = fold(contact_J);
  }
  return rhs;
}

// The derivatives the analytic Jacobian of the right-hand side needs (derivation.hpp), for given
// a, b (one per coordinate) and mu (one per closure row).
KernelSpec jacobian_terms_kernel(const Derived& d, const ItemNames& names, const OutputValues& fold) {
  const std::string nn = std::to_string(d.n), nc = std::to_string(d.n_constraints);
  const std::string np = std::to_string(names.points.size()), nfs = std::to_string(names.forces.size()),
                    njs = std::to_string(names.joints.size());
  KernelSpec jac{"jacobian_terms",
                 "derivatives for the analytic Jacobian: d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq, d(Phi "
                 "b)/dq, d(dPhi/dt qd)/dq and /dqd, and the second derivatives of the point positions, force "
                 "lengths and joint angles; only the nonzero entries are written (the caller zero-fills)",
                 "dMa, dh_dq, dh_dqd, dN (" + nn + " x " + nn + "), dPhimu (" + nn + " x " + nn + "), dPhib, dcb_dq, dcb_dqd (" + nc +
                     " x " + nn + "), Hr (" + np + " x 2 x " + nn + " x " + nn + "), Hl (" + nfs + " x " + nn + " x " + nn +
                     "), HG (" + njs + " x " + nn + " x " + nn + ")",
                 true,
                 {{"dMa", fold(d.mass_matrix_a_dq)},
                  {"dh_dq", fold(d.bias_forces_dq)},
                  {"dh_dqd", fold(d.bias_forces_dqd)},
                  {"dN", fold(d.gravity_forces_dq)},
                  {"dPhimu", fold(d.constraint_mu_dq)},
                  {"dPhib", fold(d.constraint_b_dq)},
                  {"dcb_dq", fold(d.constraint_bias_dq)},
                  {"dcb_dqd", fold(d.constraint_bias_dqd)},
                  {"Hr", fold(d.point_hessians)},
                  {"Hl", fold(d.force_hessians)},
                  {"HG", fold(d.joint_hessians)}}};
  std::vector<std::pair<std::string, std::string>> a_in, b_in, mu_in;
  for (int i = 0; i < d.n; ++i) {
    a_in.push_back({d.a[i].get_name(), "coord::" + names.coords[i]});
    b_in.push_back({d.b[i].get_name(), "coord::" + names.coords[i]});
  }
  for (int r = 0; r < d.n_constraints; ++r) mu_in.push_back({d.mu[r].get_name(), std::to_string(r)});
  jac.inputs = {{"a", a_in}, {"b", b_in}, {"mu", mu_in}};
  jac.sparse = true;
  return jac;
}

// Every kernel of a model, in the descriptor's order.
std::vector<KernelSpec> model_kernels(const Derived& d, const ItemNames& names, const EmitOptions& options) {
  const OutputValues fold{d, options.fold_parameters};
  std::vector<KernelSpec> kernels = quantity_kernels(d, names, fold);
  for (KernelSpec& k : combined_kernels(d, fold)) kernels.push_back(std::move(k));
  kernels.push_back(rhs_terms_kernel(kernels.back(), d, names, fold));
  kernels.push_back(jacobian_terms_kernel(d, names, fold));
  return kernels;
}

void write_enum(std::ostream& hdr, const char* ns, const std::vector<std::string>& names) {
  hdr << "namespace " << ns << " {\nenum : int { ";
  for (std::size_t i = 0; i < names.size(); ++i) hdr << names[i] << " = " << i << ", ";
  hdr << "count = " << names.size() << " };\n}  // namespace " << ns << "\n";
}

// The header up to its kernel declarations: what the model is, its index enums and sizes.
void write_header_preamble(std::ostream& hdr, const Derived& d, const ItemNames& names, const std::string& name,
                           const EmitOptions& options) {
  const Description& desc = d.desc;
  hdr << banner(desc.source) << "// Model '" << name << "'" << (options.fold_parameters ? " (parameters folded to their defaults)" : "")
      << ": subsystems " << join_names(desc.subsystems) << ".\n"
      << "// Coordinates (" << d.n << "): " << join_names(names.coords) << "; rates qd in the same order.\n"
      << "// All arrays are row-major doubles; q, qd (" << d.n << "), p (" << names.params.size()
      << ", see param::), SI units.\n"
      << "#pragma once\n#include \"model_descriptor.hpp\"\n\nnamespace gait_generated {\nnamespace " << name << " {\n\n";
  write_enum(hdr, "coord", names.coords);
  write_enum(hdr, "param", names.params);
  write_enum(hdr, "point", names.points);
  write_enum(hdr, "force", names.forces);
  write_enum(hdr, "joint", names.joints);
  hdr << "constexpr int n_coords = " << d.n << ", n_params = " << names.params.size()
      << ", n_constraints = " << d.n_constraints << ", n_points = " << names.points.size()
      << ", n_forces = " << names.forces.size() << ", n_joints = " << names.joints.size() << ";\n\n";
}

// A kernel's first lines: a local for each coordinate, rate, input element and parameter its
// code reads (`used`).
void write_input_loads(std::ostream& src, const KernelSpec& k, const ItemNames& names,
                       const std::set<std::string>& used) {
  for (const auto& c : names.coords)
    if (used.count(c)) src << "  const double " << c << " = q[coord::" << c << "];\n";
  if (k.uses_qd)
    for (const auto& c : names.coords)
      if (used.count("qd_" + c)) src << "  const double qd_" << c << " = qd[coord::" << c << "];\n";
  for (const auto& in : k.inputs)
    for (const auto& e : in.second)
      if (used.count(e.first)) src << "  const double " << e.first << " = " << in.first << "[" << e.second << "];\n";
  for (const auto& pn : names.params)
    if (used.count(pn)) src << "  const double " << pn << " = p[param::" << pn << "];\n";
}

// `(void)array;` for each argument of the common signature that the kernel's code does not
// read, so that the kernel compiles without an unused-parameter warning under any flags.
void write_unused_arguments(std::ostream& src, const KernelSpec& k, const ItemNames& names,
                            const std::set<std::string>& used) {
  bool uses_q = false, uses_qdv = false, uses_p = false;
  for (const auto& c : names.coords) uses_q = uses_q || used.count(c), uses_qdv = uses_qdv || used.count("qd_" + c);
  for (const auto& pn : names.params) uses_p = uses_p || used.count(pn);
  if (!uses_q) src << "  (void)q;\n";
  if (k.uses_qd && !uses_qdv) src << "  (void)qd;\n";
  for (const auto& in : k.inputs) {
    bool any = false;
    for (const auto& e : in.second) any = any || used.count(e.first);
    if (!any) src << "  (void)" << in.first << ";\n";
  }
  if (!uses_p) src << "  (void)p;\n";
  if (k.sparse)
    for (const auto& o : k.outputs) {
      bool any = false;
      for (const ex& e : o.second) any = any || !e.is_zero();
      if (!any) src << "  (void)" << o.first << ";\n";
    }
}

// The temporaries in dependency order with the batched sines and cosines at their place, then
// the outputs (cse.hpp).
void write_code_block(std::ostream& src, const CodeBlock& block) {
  for (std::size_t i = 0; i <= block.temporaries.size(); ++i) {
    if (i == block.trig_position && !block.trig_arguments.empty()) {
      const std::string count = std::to_string(block.trig_arguments.size());
      src << "  // The sines and cosines of " << count << " angles in one vectorisable call (trig_batch.hpp).\n"
          << "  const double trig_argument[" << count << "] = {";
      for (std::size_t a = 0; a < block.trig_arguments.size(); ++a) src << (a ? ", " : "") << block.trig_arguments[a];
      src << "};\n  double sin_of[" << count << "], cos_of[" << count << "];\n"
          << "  sincos_batch<" << count << ">(trig_argument, sin_of, cos_of);\n";
    }
    if (i < block.temporaries.size())
      src << "  const double " << block.temporaries[i].first << " = " << block.temporaries[i].second << ";\n";
  }
  for (const auto& o : block.outputs) src << "  " << o.first << " = " << o.second << ";\n";
}

// Declares kernel `k` in the header and defines it in the source; returns its operation count.
KernelReport write_kernel(const KernelSpec& k, const ItemNames& names, std::ostream& hdr, std::ostream& src) {
  std::vector<Assignment> assigns;
  for (const auto& o : k.outputs)
    for (std::size_t i = 0; i < o.second.size(); ++i)
      if (!k.sparse || !o.second[i].is_zero()) assigns.push_back({o.first + "[" + std::to_string(i) + "]", o.second[i]});
  const CodeBlock block = eliminate_common_subexpressions(assigns);
  hdr << "// " << k.doc << ". Writes " << k.size_doc << ". Operations: " << block.ops.str() << ".\n"
      << signature(k) << ";\n";
  src << "\n// " << k.doc << ".\n// Writes " << k.size_doc << ". Operations: " << block.ops.str() << ".\n"
      << "GAIT_KERNEL " << signature(k) << " {\n";
  const std::set<std::string> used(block.symbols_used.begin(), block.symbols_used.end());
  write_input_loads(src, k, names, used);
  write_unused_arguments(src, k, names, used);
  write_code_block(src, block);
  src << "}\n";
  return {k.name, block.ops};
}

// The mechanism's flat arrays: the assembly unknowns, the passive elements (their constants
// flattened, element e's at [offsets[e], offsets[e + 1])) and the stick figure's segments.
struct MechanismArrays {
  std::vector<std::string> unknowns, element_names, element_laws, element_targets, element_fields, element_parameters,
      segments;
  std::vector<int> element_offsets = {0};
};

MechanismArrays mechanism_arrays(const Description& desc) {
  MechanismArrays m;
  for (const auto& u : desc.assembly) m.unknowns.push_back(u.name);
  for (const auto& e : desc.passive_elements) {
    m.element_names.push_back(e.name), m.element_laws.push_back(e.law), m.element_targets.push_back(e.target);
    for (const auto& [field, parameter] : e.constants)
      m.element_fields.push_back(field), m.element_parameters.push_back(parameter);
    m.element_offsets.push_back(static_cast<int>(m.element_fields.size()));
  }
  for (const auto& [a, b] : desc.drawing) m.segments.push_back(a), m.segments.push_back(b);
  return m;
}

// The descriptor's arrays, in the source's anonymous namespace.
void write_descriptor_arrays(std::ostream& src, const Description& desc, const ItemNames& names,
                             const MechanismArrays& m) {
  std::vector<std::string> units;
  std::vector<double> defaults;
  for (const auto& p : desc.parameters) units.push_back(p.unit), defaults.push_back(p.value);
  std::vector<std::string> constraint_names;
  for (const auto& c : desc.constraints) constraint_names.push_back(c.name);
  std::vector<std::string> body_subsystems;
  for (const auto& b : desc.bodies) body_subsystems.push_back(b.subsystem);
  std::string offsets = "{";
  for (std::size_t i = 0; i < m.element_offsets.size(); ++i) offsets += (i ? ", " : "") + std::to_string(m.element_offsets[i]);
  offsets += "}";
  src << "\nnamespace {\n"
      << "const char* const coord_names[] = " << c_string_array(names.coords) << ";\n"
      << "const char* const param_names[] = " << c_string_array(names.params) << ";\n"
      << "const char* const param_units[] = " << c_string_array(units) << ";\n"
      << "const double param_defaults[] = {";
  for (std::size_t i = 0; i < defaults.size(); ++i) src << (i ? ", " : "") << double_literal(defaults[i]);
  if (defaults.empty()) src << "0.0";
  src << "};\n"
      << "const char* const point_names[] = " << c_string_array(names.points) << ";\n"
      << "const char* const force_names[] = " << c_string_array(names.forces) << ";\n"
      << "const char* const joint_names[] = " << c_string_array(names.joints) << ";\n"
      << "const char* const constraint_names[] = " << c_string_array(constraint_names) << ";\n"
      << "const char* const body_names[] = " << c_string_array(names.bodies) << ";\n"
      << "const char* const body_subsystems[] = " << c_string_array(body_subsystems) << ";\n"
      << "const char* const assembly_unknowns[] = " << c_string_array(m.unknowns) << ";\n"
      << "const char* const passive_element_names[] = " << c_string_array(m.element_names) << ";\n"
      << "const char* const passive_element_laws[] = " << c_string_array(m.element_laws) << ";\n"
      << "const char* const passive_element_targets[] = " << c_string_array(m.element_targets) << ";\n"
      << "const int passive_element_offsets[] = " << offsets << ";\n"
      << "const char* const passive_element_fields[] = " << c_string_array(m.element_fields) << ";\n"
      << "const char* const passive_element_parameters[] = " << c_string_array(m.element_parameters) << ";\n"
      << "const char* const segment_points[] = " << c_string_array(m.segments) << ";\n"
      << "const char* const foot_points[] = " << c_string_array(desc.foot) << ";\n"
      << "}  // namespace\n\n";
}

// Descriptor: names, defaults and kernels, so the runtime can bind any model by name.
void write_descriptor(std::ostream& src, const Description& desc, const ItemNames& names, const std::string& name,
                      const EmitOptions& options) {
  const MechanismArrays m = mechanism_arrays(desc);
  write_descriptor_arrays(src, desc, names, m);
  src << "const ModelDescriptor descriptor = {\n"
      << "    \"" << name << "\", \"" << desc.source << "\", " << (options.fold_parameters ? "true" : "false") << ",\n"
      << "    n_coords, n_params, n_constraints, n_points, n_forces, n_joints, " << names.bodies.size() << ",\n"
      << "    coord_names, param_names, param_units, param_defaults, point_names, force_names, joint_names,\n"
      << "    constraint_names, body_names, body_subsystems,\n"
      << "    mass_matrix, bias_forces, gravity_forces, constraint_residual, constraint_jacobian, constraint_bias,\n"
      << "    point_positions, point_velocities, point_jacobians, force_lengths, force_gradients, joint_angles,\n"
      << "    joint_gradients, energies, equations_of_motion, dynamics_terms, rhs_terms, jacobian_terms,\n"
      << "    " << m.unknowns.size() << ", assembly_unknowns, assembly_guess, assembly_branch,\n"
      << "    " << m.element_names.size() << ", passive_element_names, passive_element_laws, passive_element_targets,\n"
      << "    passive_element_offsets, passive_element_fields, passive_element_parameters,\n"
      << "    " << desc.drawing.size() << ", segment_points, " << desc.foot.size() << ", foot_points, \"" << desc.knee_stiffness << "\", \"" << desc.knee_damping << "\"};\n\n"
      << "}  // namespace " << name << "\n}  // namespace gait_generated\n";
}

// model_descriptor.hpp after its banner: the descriptor type every generated model fills in.
const char* const kModelDescriptorHeader = R"(// The descriptor of one generated model: sizes, names (in array order), parameter defaults and
// units, and the kernels. All arrays are row-major; q, qd (n_coords), p (n_params); SI units.
#pragma once

namespace gait_generated {

struct ModelDescriptor {
  const char* name;
  const char* source;  // description file it was generated from
  bool parameters_folded;
  int n_coords, n_params, n_constraints, n_points, n_forces, n_joints, n_bodies;
  const char* const* coord_names;       // (n_coords)
  const char* const* param_names;       // (n_params)
  const char* const* param_units;       // (n_params)
  const double* param_defaults;         // (n_params)
  const char* const* point_names;       // (n_points)
  const char* const* force_names;       // (n_forces)
  const char* const* joint_names;       // (n_joints)
  const char* const* constraint_names;  // (n_constraints / 2): each a coincidence of two points
  const char* const* body_names;        // (n_bodies)
  const char* const* body_subsystems;   // (n_bodies)
  void (*mass_matrix)(const double* q, const double* p, double* M);                           // (n x n)
  void (*bias_forces)(const double* q, const double* qd, const double* p, double* h);         // C qd (n)
  void (*gravity_forces)(const double* q, const double* p, double* N);                        // (n)
  void (*constraint_residual)(const double* q, const double* p, double* xi);                  // (nc)
  void (*constraint_jacobian)(const double* q, const double* p, double* Phi);                 // (nc x n)
  void (*constraint_bias)(const double* q, const double* qd, const double* p, double* out);   // (nc)
  void (*point_positions)(const double* q, const double* p, double* r);                       // (npt x 2)
  void (*point_velocities)(const double* q, const double* qd, const double* p, double* v);    // (npt x 2)
  void (*point_jacobians)(const double* q, const double* p, double* J);                       // (npt x 2 x n)
  void (*force_lengths)(const double* q, const double* p, double* l);                         // (nf)
  void (*force_gradients)(const double* q, const double* p, double* dl);                      // (nf x n)
  void (*joint_angles)(const double* q, const double* p, double* theta);                      // (nj)
  void (*joint_gradients)(const double* q, const double* p, double* G);                       // (nj x n)
  void (*energies)(const double* q, const double* qd, const double* p, double* T, double* V); // (1), (1)
  // M, h and N in one call.
  void (*equations_of_motion)(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
  // Everything one right-hand side needs at once: M, h, N, xi, Phi, dPhi/dt qd, point positions,
  // velocities and Jacobians, force lengths and gradients, joint angles and gradients.
  void (*dynamics_terms)(const double* q, const double* qd, const double* p, double* M, double* h, double* N,
                         double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l,
                         double* dl, double* theta, double* G);
  // The same with the points restricted to the foot's ground-contact points (foot_points, in that
  // order): r, v (n_foot_points x 2), J (n_foot_points x 2 x n). The same bits as dynamics_terms.
  void (*rhs_terms)(const double* q, const double* qd, const double* p, double* M, double* h, double* N,
                    double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl,
                    double* theta, double* G);
  // Derivatives for the analytic Jacobian of the right-hand side, for given a, b (n) and mu (nc):
  // d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq (n x n); d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd
  // (nc x n); d^2 r/dq^2 of the points (npt x 2 x n x n), of the force lengths (nf x n x n) and of
  // the joint angles (nj x n x n); entry [i][j] is d(row i)/d q_j. Only nonzero entries are
  // written: the caller zero-fills the arrays.
  void (*jacobian_terms)(const double* q, const double* qd, const double* a, const double* b, const double* mu,
                         const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu,
                         double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);
  // The mechanism (the description's assembly, passive_elements, drawing and knee_fit sections).
  // The coordinates the loop closure fixes, and the guess its Newton starts from (the branch).
  int n_assembly_unknowns;
  const char* const* assembly_unknowns;                                                      // (n_assembly_unknowns)
  void (*assembly_guess)(const double* q, const double* p, double* guess);                   // (n_assembly_unknowns)
  void (*assembly_branch)(const double* q, const double* p, double* branch);                 // (1): > 0 on the branch
  // Passive elements: name, force law, the force element or joint it acts on, and its constants:
  // element e's law fields are passive_element_fields[offsets[e] .. offsets[e + 1]), each read
  // from the parameter-file entry of the same index in passive_element_parameters.
  int n_passive_elements;
  const char* const* passive_element_names;       // (n_passive_elements)
  const char* const* passive_element_laws;        // (n_passive_elements)
  const char* const* passive_element_targets;     // (n_passive_elements)
  const int* passive_element_offsets;             // (n_passive_elements + 1)
  const char* const* passive_element_fields;      // (offsets[n_passive_elements])
  const char* const* passive_element_parameters;  // (offsets[n_passive_elements])
  int n_segments;
  const char* const* segment_points;  // (2 n_segments): the stick figure's segments, point names
  int n_foot_points;
  const char* const* foot_points;     // (n_foot_points): the drawn foot's ground-contact points
  const char* knee_stiffness;         // parameter-file names fit_knee's k and c stand for ("" if none)
  const char* knee_damping;
};

// The layout of ModelDescriptor, for a model compiled and loaded at run time
// (runtime/mechanics/model_loading.hpp): its object exports gaitgen_descriptor_abi(), which must
// return this number, and gaitgen_model(), its descriptor. Raised with every change of the struct.
constexpr int kDescriptorAbi = 1;

// The models emitted together with this file (model_registry.cpp); nullptr for an unknown name.
const ModelDescriptor* find_model(const char* name);
extern const ModelDescriptor* const all_models[];
extern const int n_models;

}  // namespace gait_generated
)";

// trig_batch.hpp after its banner: the batched sines and cosines the kernels call.
const char* const kTrigBatchHeader = R"(// sin and cos of N angles at once, for the generated kernels: one branch-free loop the compiler
// vectorises (SSE2 at -O3): 4.5 ns per angle against 13.4 ns for libm's sincos in one
// bench/bench_kernels run (BM_TrigBatch, BM_TrigLibm; 10 angles). Cody-Waite reduction by pi/2 in three parts (exact for
// |k| < 2^20), fdlibm's minimax polynomials on [-pi/4, pi/4], the quadrant applied by arithmetic
// selects. Within 2.3e-16 of libm over |x| <= 1000 (tests/test_generator_models.cpp, TrigBatch). Arguments
// beyond 1e5 rad (never an angle of a walking model, but a diverging simulation can produce
// them) take libm's exact reduction instead. Must not be compiled with -ffast-math: the
// rounding constant 1.5 * 2^52 relies on IEEE round-to-nearest of every operation.
#pragma once
#include <cmath>

#ifdef __FAST_MATH__
#error "trig_batch.hpp needs IEEE arithmetic: compile the generated kernels without -ffast-math"
#endif

// Every kernel is compiled three times, for x86-64-v4 (AVX-512: the batched sines and cosines
// eight angles at a time), x86-64-v3 (AVX2: four) and the baseline x86-64 (SSE2: two), and the
// dynamic loader picks the best clone the CPU can run (GCC's target_clones, an ifunc): the
// portable build gets the wider vectors where they exist. The
// kernels are compiled with -ffp-contract=off (generator/CMakeLists.txt), so neither clone fuses
// a multiply and an add and both give the same bits on every machine. GAIT_NO_KERNEL_CLONES, or
// a compiler without the attribute, compiles the baseline alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GAIT_NO_KERNEL_CLONES)
#define GAIT_KERNEL __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAIT_KERNEL
#endif

namespace gait_generated {

template <int N>
inline void sincos_batch(const double* x, double* s, double* c) {
  bool large = false;
  for (int i = 0; i < N; ++i) large = large || !(std::fabs(x[i]) <= 1e5);
  if (large) {  // rare: libm, which reduces any argument exactly (and passes NaN through)
    for (int i = 0; i < N; ++i) s[i] = std::sin(x[i]), c[i] = std::cos(x[i]);
    return;
  }
  constexpr double two_over_pi = 0.63661977236758134308;
  constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double pio2_2 = 6.07710050650619224932e-11;   // next 33 bits
  constexpr double pio2_3 = 2.02226624879595063154e-21;   // the rest
  constexpr double round_constant = 6755399441055744.0;   // 1.5 * 2^52: x + it - it rounds x to an integer
  for (int i = 0; i < N; ++i) {
    const double k = (x[i] * two_over_pi + round_constant) - round_constant;  // nearest multiple of pi/2
    const double r = ((x[i] - k * pio2_1) - k * pio2_2) - k * pio2_3;        // |r| <= pi/4
    const double z = r * r;
    const double sin_r =
        r + r * z * (-1.66666666666666324348e-01 +
                     z * (8.33333333332248946124e-03 +
                          z * (-1.98412698298579493134e-04 +
                               z * (2.75573137070700676789e-06 +
                                    z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
    const double cos_r =
        1.0 - 0.5 * z +
        z * z * (4.16666666666666019037e-02 +
                 z * (-1.38888888888741095749e-03 +
                      z * (2.48015872894767294178e-05 +
                           z * (-2.75573143513906633035e-07 +
                                z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
    const double k_div_4 = ((k * 0.25 - 0.375) + round_constant) - round_constant;  // floor(k / 4)
    const double quadrant = k - 4.0 * k_div_4;                                      // k mod 4: 0..3
    const double upper = ((quadrant * 0.5 - 0.25) + round_constant) - round_constant;  // quadrant 2 or 3
    const double odd = quadrant - 2.0 * upper;                                      // quadrant 1 or 3
    // Exact selects (one product is 0, the other 1 * value): quadrants 1, 3 swap sin and cos;
    // sin is negative in 2, 3 and cos in 1, 2.
    const double sin_value = odd * cos_r + (1.0 - odd) * sin_r;
    const double cos_value = odd * sin_r + (1.0 - odd) * cos_r;
    s[i] = (1.0 - 2.0 * upper) * sin_value;
    c[i] = (1.0 - 2.0 * (upper + odd - 2.0 * upper * odd)) * cos_value;
  }
}

}  // namespace gait_generated
)";

// model_registry.cpp: the list of the models emitted together and the lookup by name.
std::string registry_source(const std::vector<std::string>& model_names) {
  std::ostringstream r;
  r << banner("generator/emit_cpp.cpp (the list of models generated together)")
    << "#include <cstring>\n\n#include \"model_descriptor.hpp\"\n";
  for (const auto& m : model_names) r << "#include \"" << m << ".hpp\"\n";
  r << "\nnamespace gait_generated {\n\nconst ModelDescriptor* const all_models[] = {";
  for (std::size_t i = 0; i < model_names.size(); ++i) r << (i ? ", " : "") << "&" << model_names[i] << "::descriptor";
  r << "};\nconst int n_models = " << model_names.size() << ";\n\n"
    << "const ModelDescriptor* find_model(const char* name) {\n"
    << "  for (const ModelDescriptor* m : all_models)\n"
    << "    if (std::strcmp(m->name, name) == 0) return m;\n"
    << "  return nullptr;\n}\n\n}  // namespace gait_generated\n";
  return r.str();
}

}  // namespace

void write_if_changed(const std::string& path, const std::string& content) {
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream os;
      os << in.rdbuf();
      if (os.str() == content) return;
    }
  }
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

ModelReport emit_model(const Derived& d, const std::string& out_dir, const EmitOptions& options) {
  const std::string name = d.desc.model + options.name_suffix;
  const ItemNames names = item_names(d.desc);
  const std::vector<KernelSpec> kernels = model_kernels(d, names, options);
  ModelReport report;
  report.model = name;
  std::ostringstream hdr, src;
  write_header_preamble(hdr, d, names, name, options);
  src << banner(d.desc.source) << "#include \"" << name << ".hpp\"\n\n#include <cmath>\n\n#include \"trig_batch.hpp\"\n\n"
      << "namespace gait_generated {\nnamespace " << name << " {\n";
  for (const KernelSpec& k : kernels) report.kernels.push_back(write_kernel(k, names, hdr, src));
  hdr << "\nextern const ModelDescriptor descriptor;\n\n}  // namespace " << name << "\n}  // namespace gait_generated\n";
  write_descriptor(src, d.desc, names, name, options);
  write_if_changed(out_dir + "/" + name + ".hpp", hdr.str());
  write_if_changed(out_dir + "/" + name + ".cpp", src.str());
  return report;
}

void emit_shared(const std::vector<std::string>& model_names, const std::string& out_dir) {
  const std::string shared = banner("generator/emit_cpp.cpp (the same for every model)");
  write_if_changed(out_dir + "/model_descriptor.hpp", shared + kModelDescriptorHeader);
  write_if_changed(out_dir + "/trig_batch.hpp", shared + kTrigBatchHeader);
  write_if_changed(out_dir + "/model_registry.cpp", registry_source(model_names));
}

}  // namespace gaitgen
