#include "description.hpp"

#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace gaitgen {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& msg) {
  throw DescriptionError(file + ":" + std::to_string(line) + ": " + msg);
}

int line_of(const YAML::Node& n) { return n.Mark().line + 1; }

// Reads the scalar field `key` of a mapping node as text; missing -> error naming the field.
// `owner_line` (when known) is the line naming the entity: a block mapping starts on the line
// after it, and a missing field is reported at the entity's name.
std::string scalar(const YAML::Node& node, const char* key, const std::string& file, const std::string& what,
                   bool required = true, int owner_line = 0) {
  const YAML::Node v = node[key];
  if (!v) {
    if (required) fail(file, owner_line ? owner_line : line_of(node), what + ": missing field '" + key + "'");
    return "";
  }
  if (!v.IsScalar()) fail(file, line_of(v), what + ": field '" + key + "' must be a single value");
  return v.Scalar();
}

void only_keys(const YAML::Node& node, std::initializer_list<const char*> allowed, const std::string& file,
               const std::string& what) {
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) fail(file, line_of(kv.first), what + ": unknown field '" + key + "'");
  }
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Names that would clash with the emitted C++ (array arguments, math functions, keywords).
bool is_reserved(const std::string& s) {
  static const std::set<std::string> reserved = {
      "q", "qd", "p", "out", "M", "h", "N", "xi", "Phi", "sin", "cos", "tan", "sqrt", "pow", "exp", "log",
      "atan", "atan2", "asin", "acos", "abs", "pi", "Pi", "I", "E", "double", "int", "const", "return",
      "if", "else", "for", "while", "namespace", "void", "auto", "static", "float", "char", "struct",
      "class", "enum", "template", "new", "delete", "this", "true", "false"};
  return reserved.count(s) != 0;
}

// A mapping whose keys are names (parameters:, points:, ...), iterated in file order.
template <class F>
void for_each_named(const YAML::Node& node, const std::string& file, const std::string& section, F&& f) {
  if (!node) return;
  if (!node.IsMap()) fail(file, line_of(node), "'" + section + "' must be a mapping of name: {...}");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const int line = line_of(kv.first);
    if (!is_identifier(name)) fail(file, line, section + ": '" + name + "' is not a valid name");
    if (is_reserved(name)) fail(file, line, section + ": '" + name + "' is a reserved name");
    if (!seen.insert(name).second) fail(file, line, section + ": duplicate name '" + name + "'");
    if (!kv.second.IsMap()) fail(file, line, section + " '" + name + "': expected a mapping {...}");
    f(name, line, kv.second);
  }
}

Description parse_one(const YAML::Node& root, const std::string& file, const std::string& base_dir);

std::string display_source(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string parent = p.parent_path().filename().string();
  return parent.empty() ? p.filename().string() : parent + "/" + p.filename().string();
}

YAML::Node load_yaml_text(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(file, e.mark.line + 1, "syntax error: " + e.msg);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DescriptionError(path + ":0: cannot open description file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Merges `part` into `into` for `compose`: same-named items must have identical definitions.
template <class T, class Sig>
void merge_named(std::vector<T>& into, const std::vector<T>& part, Sig signature, const std::string& what) {
  for (const T& item : part) {
    bool found = false;
    for (const T& existing : into) {
      if (existing.name != item.name) continue;
      found = true;
      if (signature(existing) != signature(item))
        fail(item.file, item.line,
             what + " '" + item.name + "' is defined differently in " + existing.where() + "; composed descriptions must agree");
    }
    if (!found) into.push_back(item);
  }
}

// The passive law named `name`, or null.
const PassiveLaw* find_passive_law(const std::string& name) {
  for (const PassiveLaw& l : passive_laws())
    if (name == l.name) return &l;
  return nullptr;
}

// The description's expressions read against its declared symbols (coordinates, parameters and
// pi), and their values at the default parameters.
class ExpressionReader {
 public:
  // Declares the coordinates and parameters: a name given twice is an error.
  explicit ExpressionReader(const Description& d) {
    std::set<std::string> names;
    auto declare = [&](const std::string& name, const Located& where, const char* what) {
      if (!names.insert(name).second)
        fail(where.file, where.line, std::string(what) + " '" + name + "' clashes with another coordinate or parameter");
      table_[name] = GiNaC::symbol(name);
    };
    table_["pi"] = GiNaC::Pi;
    for (const auto& c : d.coordinates) declare(c.name, c, "coordinate");
    for (const auto& p : d.parameters) declare(p.name, p, "parameter");
    for (const auto& p : d.parameters) defaults_[table_[p.name]] = p.value;
  }

  // The expression `text`; one that does not parse is an error at `where`.
  GiNaC::ex read(const std::string& text, const Located& where, const std::string& what) const {
    GiNaC::parser reader(table_, /*strict=*/true);
    try {
      return reader(text);
    } catch (const std::exception& e) {
      fail(where.file, where.line, what + ": cannot read expression '" + text + "': " + e.what());
    }
  }

  // Reads `text` and, when it depends on parameters only, checks its value at the default
  // parameters: finite, not negative, and not zero unless `zero_allowed`.
  void check_sign(const std::string& text, const Located& where, const std::string& what, const char* field,
                  bool zero_allowed) const {
    const GiNaC::ex e = read(text, where, what);
    GiNaC::ex v;
    try {
      v = GiNaC::evalf(e.subs(defaults_));
    } catch (const std::exception& ex) {
      fail(where.file, where.line, what + ": " + field + " '" + text + "' cannot be evaluated at the default parameters: " + ex.what());
    }
    // Depends on coordinates (or is complex): no range to check here.
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return;
    const double value = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    const std::string shown = what + ": " + field + " '" + text + "' = " + std::to_string(value);
    if (!std::isfinite(value)) fail(where.file, where.line, shown + " is not finite (at the default parameters)");
    if (value < 0 || (!zero_allowed && value == 0))
      fail(where.file, where.line,
           shown + (zero_allowed ? " is negative" : " must be positive") + " (at the default parameters)");
  }

  // The symbol of a declared coordinate or parameter.
  const GiNaC::ex& symbol(const std::string& name) const { return table_.at(name); }

 private:
  GiNaC::symtab table_;
  GiNaC::exmap defaults_;
};

// Physical ranges of the parameters by their kind.
void check_parameter_ranges(const Description& d) {
  for (const auto& p : d.parameters) {
    if ((p.kind == "mass" || p.kind == "length") && p.value < 0)
      fail(p.file, p.line, p.kind + " parameter '" + p.name + "' = " + std::to_string(p.value) + " is negative");
    if (p.kind == "inertia" && !(p.value > 0))
      fail(p.file, p.line, "inertia parameter '" + p.name + "' = " + std::to_string(p.value) + " must be positive");
    if (!std::isfinite(p.value)) fail(p.file, p.line, "parameter '" + p.name + "' is not finite");
  }
}

// The description's points by name.
class PointIndex {
 public:
  explicit PointIndex(const Description& d) {
    for (const auto& p : d.points) points_[p.name] = &p;
  }
  void need(const std::string& name, const Located& where, const std::string& what) const {
    if (!points_.count(name)) fail(where.file, where.line, what + ": unknown point '" + name + "'");
  }
  const Point& operator[](const std::string& name) const { return *points_.at(name); }

 private:
  std::map<std::string, const Point*> points_;
};

// Each point's expressions and the points it is built from.
void check_points(const Description& d, const ExpressionReader& reader, const PointIndex& points) {
  for (const auto& p : d.points) {
    const std::string what = "point '" + p.name + "'";
    switch (p.kind) {
      case Point::Kind::root:
        reader.read(p.at_x, p, what);
        reader.read(p.at_y, p, what);
        break;
      case Point::Kind::segment:
      case Point::Kind::foot:
        points.need(p.from, p, what);
        reader.check_sign(p.length, p, what, "length", /*zero_allowed=*/true);
        reader.read(p.angle, p, what);
        break;
      case Point::Kind::midpoint:
        points.need(p.mid_a, p, what);
        points.need(p.mid_b, p, what);
        break;
    }
  }
}

// Every chain must end at a root point: walk parents, detecting cycles.
void check_point_chains(const Description& d, const PointIndex& points) {
  std::map<std::string, int> state;  // 0 unvisited, 1 on stack, 2 done
  std::function<void(const Point&)> visit = [&](const Point& p) {
    int& s = state[p.name];
    if (s == 2) return;
    if (s == 1) fail(p.file, p.line, "point '" + p.name + "': its chain loops back on itself and never reaches a root point");
    s = 1;
    if (p.kind == Point::Kind::segment || p.kind == Point::Kind::foot) visit(points[p.from]);
    if (p.kind == Point::Kind::midpoint) {
      visit(points[p.mid_a]);
      visit(points[p.mid_b]);
    }
    s = 2;
  };
  for (const auto& p : d.points) visit(p);
}

// Bodies (mass, centre of mass, orientation and inertia), then the constraints, force elements
// and joints.
void check_bodies_and_connections(const Description& d, const ExpressionReader& reader, const PointIndex& points) {
  std::set<std::string> seen_bodies;
  for (const auto& b : d.bodies) {
    const std::string what = "body '" + b.name + "'";
    if (!seen_bodies.insert(b.name).second) fail(b.file, b.line, "duplicate body '" + b.name + "'");
    reader.check_sign(b.mass, b, what, "mass", /*zero_allowed=*/false);
    points.need(b.com, b, what);
    if (b.angle.empty() != b.inertia.empty())
      fail(b.file, b.line, what + ": a rigid body needs both 'angle' and 'inertia' (a point mass neither)");
    if (!b.angle.empty()) {
      reader.read(b.angle, b, what);
      reader.check_sign(b.inertia, b, what, "inertia", /*zero_allowed=*/false);
    }
  }
  for (const auto& c : d.constraints) {
    points.need(c.point_a, c, "constraint '" + c.name + "'");
    points.need(c.point_b, c, "constraint '" + c.name + "'");
  }
  for (const auto& f : d.force_elements) {
    points.need(f.point_a, f, "force element '" + f.name + "'");
    points.need(f.point_b, f, "force element '" + f.name + "'");
  }
  for (const auto& j : d.joints) reader.read(j.angle, j, "joint '" + j.name + "'");
}

// The assembly unknowns are coordinates, one per closure row, each with a guess in the other
// coordinates; a closed mechanism with passive elements must have them.
void check_assembly(const Description& d, const ExpressionReader& reader) {
  std::set<std::string> coordinate_names, unknown_names;
  for (const auto& c : d.coordinates) coordinate_names.insert(c.name);
  const int closure_rows = 2 * static_cast<int>(d.constraints.size());
  for (const auto& u : d.assembly) {
    const std::string what = "assembly unknown '" + u.name + "'";
    if (!coordinate_names.count(u.name)) fail(u.file, u.line, what + " is not a coordinate");
    if (!unknown_names.insert(u.name).second) fail(u.file, u.line, "duplicate " + what);
  }
  for (const auto& u : d.assembly) {
    const GiNaC::ex guess = reader.read(u.guess, u, "assembly unknown '" + u.name + "'");
    for (const auto& other : d.assembly)
      if (guess.has(reader.symbol(other.name)))
        fail(u.file, u.line, "assembly unknown '" + u.name + "': its guess '" + u.guess + "' uses the unknown '" +
                                 other.name + "'; a guess may use only the other coordinates and parameters");
  }
  if (!d.assembly_branch.empty()) {
    Located where;
    where.file = d.assembly.empty() ? d.source : d.assembly[0].file;
    where.line = d.assembly_branch_line;
    reader.read(d.assembly_branch, where, "assembly branch");
  }
  if (!d.assembly.empty() && static_cast<int>(d.assembly.size()) != closure_rows)
    fail(d.assembly[0].file, d.assembly[0].line,
         "assembly: " + std::to_string(d.assembly.size()) + " unknowns for " + std::to_string(closure_rows) +
             " closure equations (two per constraint); the closure fixes exactly as many coordinates as it has rows");
  if (d.assembly.empty() && closure_rows > 0 && !d.passive_elements.empty())
    fail(d.constraints[0].file, d.constraints[0].line,
         "a closed mechanism with passive elements needs 'assembly: {unknowns: {coordinate: guess, ...}}' to be assembled");
}

// Each passive element has a known law, acts on a declared force element or joint, and gives
// the law's required constants; a load_point names a point.
void check_passive_elements(const Description& d) {
  std::set<std::string> force_names, joint_names;
  for (const auto& f : d.force_elements) force_names.insert(f.name);
  for (const auto& j : d.joints) joint_names.insert(j.name);
  for (const auto& e : d.passive_elements) {
    const PassiveLaw* law = find_passive_law(e.law);
    std::string laws;
    for (const PassiveLaw& l : passive_laws()) laws += (laws.empty() ? "" : ", ") + std::string(l.name);
    const std::string what = "passive element '" + e.name + "'";
    if (!law) fail(e.file, e.line, what + ": unknown law '" + e.law + "' (known: " + laws + ")");
    const bool on_joint = std::string(law->target) == "joint";
    if (!(on_joint ? joint_names : force_names).count(e.target))
      fail(e.file, e.line, what + ": '" + e.target + "' is not a " + (on_joint ? "joint" : "force element") + " of the description");
    for (const char* field : law->required) {
      bool given = false;
      for (const auto& c : e.constants) given = given || c.first == field;
      if (!given) fail(e.file, e.line, what + ": law " + e.law + " needs '" + field + "'");
    }
    for (const auto& c : e.constants)
      if (c.first == "load_point" && std::none_of(d.points.begin(), d.points.end(), [&](const Point& p) { return p.name == c.second; }))
        fail(e.file, e.line, what + ": load_point '" + c.second + "' is not a point of the description");
  }
}

// Checks every expression against the declared symbols, every point reference, that the
// point chain reaches a root without cycles, physical ranges of the parameters, and the
// mechanism: the assembly, the passive elements' laws and targets.
void validate(const Description& d) {
  const ExpressionReader reader(d);
  check_parameter_ranges(d);
  const PointIndex points(d);
  check_points(d, reader, points);
  check_point_chains(d, points);
  check_bodies_and_connections(d, reader, points);
  check_assembly(d, reader);
  check_passive_elements(d);
  if (d.coordinates.empty()) throw DescriptionError(d.source + ":1: no coordinates declared");
  if (d.bodies.empty()) throw DescriptionError(d.source + ":1: no bodies declared");
}

std::pair<std::string, std::string> two_points(const YAML::Node& node, const char* key, const std::string& file,
                                               const std::string& what, int owner_line = 0) {
  const YAML::Node v = node[key];
  if (!v) fail(file, owner_line ? owner_line : line_of(node), what + ": missing field '" + key + "'");
  if (!v.IsSequence() || v.size() != 2 || !v[0].IsScalar() || !v[1].IsScalar())
    fail(file, line_of(v), what + ": field '" + key + "' must be a list of two names");
  return {v[0].Scalar(), v[1].Scalar()};
}

// assembly: {unknowns: {coordinate: guess, ...}, branch: expression}.
void parse_assembly(const YAML::Node& root, const std::string& file, Description& d) {
  const YAML::Node assembly = root["assembly"];
  if (!assembly) return;
  if (!assembly.IsMap()) fail(file, line_of(assembly), "'assembly' must be a mapping {unknowns: {coordinate: guess}}");
  only_keys(assembly, {"unknowns", "branch"}, file, "assembly");
  if (assembly["branch"]) {
    d.assembly_branch = scalar(assembly, "branch", file, "assembly");
    d.assembly_branch_line = line_of(assembly["branch"]);
  }
  const YAML::Node unknowns = assembly["unknowns"];
  if (!unknowns || !unknowns.IsMap() || unknowns.size() == 0)
    fail(file, line_of(assembly), "assembly: 'unknowns' must map each coordinate the closure fixes to its guess");
  for (const auto& kv : unknowns) {
    AssemblyUnknown u;
    u.file = file;
    u.line = line_of(kv.first);
    u.name = kv.first.Scalar();
    if (!kv.second.IsScalar()) fail(file, u.line, "assembly unknown '" + u.name + "': the guess must be one expression");
    u.guess = kv.second.Scalar();
    d.assembly.push_back(u);
  }
}

// passive_elements: {name: {law: ..., <target>: ..., <constant>: parameter-file name, ...}}.
void parse_passive_elements(const YAML::Node& root, const std::string& file, Description& d) {
  for_each_named(root["passive_elements"], file, "passive_elements",
                 [&](const std::string& name, int line, const YAML::Node& n) {
                   PassiveElement e;
                   e.file = file;
                   e.line = line;
                   e.name = name;
                   const std::string what = "passive element '" + name + "'";
                   e.law = scalar(n, "law", file, what, true, line);
                   const PassiveLaw* law = find_passive_law(e.law);
                   if (!law) return d.passive_elements.push_back(e);  // validate() names the known laws
                   e.target = scalar(n, law->target, file, what, true, line);
                   for (const auto& kv : n) {
                     const std::string key = kv.first.Scalar();
                     if (key == "law" || key == law->target) continue;
                     bool known = false;
                     for (const auto* fields : {&law->required, &law->optional})
                       for (const char* f : *fields) known = known || key == f;
                     if (!known) fail(file, line_of(kv.first), what + ": law " + e.law + " has no constant '" + key + "'");
                     if (!kv.second.IsScalar() || !is_identifier(kv.second.Scalar()))
                       fail(file, line_of(kv.second), what + ": '" + key + "' must name a parameter-file entry");
                     e.constants.push_back({key, kv.second.Scalar()});
                   }
                   d.passive_elements.push_back(e);
                 });
}

// drawing: {segments: [[point, point], ...], foot: [point, ...]}.
void parse_drawing(const YAML::Node& root, const std::string& file, Description& d) {
  const YAML::Node drawing = root["drawing"];
  if (!drawing) return;
  if (!drawing.IsMap()) fail(file, line_of(drawing), "'drawing' must be a mapping {segments: [[point, point], ...], foot: [point, ...]}");
  only_keys(drawing, {"segments", "foot"}, file, "drawing");
  const YAML::Node segments = drawing["segments"], foot = drawing["foot"];
  if (!segments || !segments.IsSequence()) fail(file, line_of(drawing), "drawing: 'segments' must be a list of [point, point]");
  if (foot) {
    if (!foot.IsSequence()) fail(file, line_of(foot), "drawing: 'foot' must be a list of point names");
    for (const auto& p : foot) d.foot.push_back(p.Scalar());
  }
  // Points are parsed before the mechanism sections, so a drawn name is checked where it is written.
  auto need_point = [&](const YAML::Node& name) {
    for (const auto& p : d.points)
      if (p.name == name.Scalar()) return;
    fail(file, line_of(name), "drawing: unknown point '" + name.Scalar() + "'");
  };
  if (foot)
    for (const auto& p : foot) need_point(p);
  for (const auto& segment : segments) {
    if (!segment.IsSequence() || segment.size() != 2 || !segment[0].IsScalar() || !segment[1].IsScalar())
      fail(file, line_of(segment), "drawing: each segment must be a list of two point names");
    need_point(segment[0]);
    need_point(segment[1]);
    d.drawing.push_back({segment[0].Scalar(), segment[1].Scalar()});
  }
}

// knee_fit: {k: name, c: name}.
void parse_knee_fit(const YAML::Node& root, const std::string& file, Description& d) {
  const YAML::Node knee = root["knee_fit"];
  if (!knee) return;
  if (!knee.IsMap()) fail(file, line_of(knee), "'knee_fit' must be a mapping {k: name, c: name}");
  only_keys(knee, {"k", "c"}, file, "knee_fit");
  d.knee_stiffness = scalar(knee, "k", file, "knee_fit", true, line_of(knee));
  d.knee_damping = scalar(knee, "c", file, "knee_fit", true, line_of(knee));
}

// The mechanism sections: assembly, passive_elements, drawing, knee_fit.
void parse_mechanism(const YAML::Node& root, const std::string& file, Description& d) {
  parse_assembly(root, file, d);
  parse_passive_elements(root, file, d);
  parse_drawing(root, file, d);
  parse_knee_fit(root, file, d);
}

// Merges the composed description `part` into `d`: same-named items must agree.
void merge_part(Description& d, const Description& part) {
  merge_named(d.coordinates, part.coordinates, [](const Coordinate& c) { return c.unit; }, "coordinate");
  merge_named(d.parameters, part.parameters, [](const Parameter& p) { return std::to_string(p.value) + p.unit; },
              "parameter");
  merge_named(d.points, part.points, [](const Point& p) { return p.signature(); }, "point");
  merge_named(d.bodies, part.bodies, [](const Body& b) { return std::string("\x01") + b.file; }, "body");
  merge_named(d.constraints, part.constraints, [](const Constraint& c) { return c.point_a + "," + c.point_b; },
              "constraint");
  merge_named(d.force_elements, part.force_elements,
              [](const ForceElement& f) { return f.point_a + "," + f.point_b; }, "force element");
  merge_named(d.joints, part.joints, [](const Joint& j) { return j.angle; }, "joint");
  merge_named(d.assembly, part.assembly, [](const AssemblyUnknown& u) { return u.guess; }, "assembly unknown");
  if (!part.assembly_branch.empty()) {
    if (!d.assembly_branch.empty())
      fail(part.assembly[0].file, part.assembly_branch_line, "only one composed part may have an assembly branch");
    d.assembly_branch = part.assembly_branch, d.assembly_branch_line = part.assembly_branch_line;
  }
  merge_named(d.passive_elements, part.passive_elements,
              [](const PassiveElement& e) { return std::string("\x01") + e.file; }, "passive element");
  for (const auto& segment : part.drawing) d.drawing.push_back(segment);
  for (const auto& p : part.foot) d.foot.push_back(p);
  if (d.knee_stiffness.empty()) d.knee_stiffness = part.knee_stiffness, d.knee_damping = part.knee_damping;
  for (const auto& s : part.subsystems) d.subsystems.push_back(s);
}

// `coordinates: [name, ...]` of a composing description: the order of the parts' coordinates.
void order_coordinates(const YAML::Node& root, const std::string& file, Description& d) {
  const YAML::Node order = root["coordinates"];
  if (!order) return;
  if (!order.IsSequence()) fail(file, line_of(order), "'coordinates' must be a list");
  std::vector<Coordinate> ordered;
  for (const auto& c : order) {
    auto it = std::find_if(d.coordinates.begin(), d.coordinates.end(),
                           [&](const Coordinate& k) { return k.name == c.Scalar(); });
    if (it == d.coordinates.end()) fail(file, line_of(c), "coordinate '" + c.Scalar() + "' is not in any composed part");
    ordered.push_back(*it);
  }
  if (ordered.size() != d.coordinates.size())
    fail(file, line_of(order), "'coordinates' must list every coordinate of the composed parts exactly once");
  d.coordinates = ordered;
}

// compose: [file, ...], the union of other descriptions (relative to `base_dir`); `coordinates`
// then only fixes the order.
void parse_composition(const YAML::Node& root, const std::string& file, const std::string& base_dir,
                       Description& d) {
  const YAML::Node compose = root["compose"];
  if (!compose.IsSequence() || compose.size() == 0)
    fail(file, line_of(compose), "'compose' must be a list of description files");
  for (const auto& part_node : compose) {
    const std::string part_path = (std::filesystem::path(base_dir) / part_node.Scalar()).string();
    std::ifstream probe(part_path);
    if (!probe) fail(file, line_of(part_node), "cannot open composed description '" + part_node.Scalar() + "'");
    merge_part(d, load_description(part_path));
  }
  order_coordinates(root, file, d);
}

// coordinates: [{name, unit, doc}, ...].
void parse_coordinates(const YAML::Node& root, const std::string& file, Description& d) {
  const YAML::Node coords = root["coordinates"];
  if (!coords) fail(file, 1, "description: missing field 'coordinates'");
  if (!coords.IsSequence()) fail(file, line_of(coords), "'coordinates' must be a list of {name, unit}");
  std::set<std::string> seen;
  for (const auto& c : coords) {
    Coordinate k;
    k.file = file;
    k.line = line_of(c);
    if (!c.IsMap()) fail(file, k.line, "coordinate: expected {name: ..., unit: ...}");
    only_keys(c, {"name", "unit", "doc"}, file, "coordinate");
    k.name = scalar(c, "name", file, "coordinate");
    k.unit = scalar(c, "unit", file, "coordinate '" + k.name + "'");
    k.doc = scalar(c, "doc", file, "coordinate", false);
    if (!is_identifier(k.name) || is_reserved(k.name)) fail(file, k.line, "coordinate '" + k.name + "' is not a valid name");
    if (!seen.insert(k.name).second) fail(file, k.line, "duplicate coordinate '" + k.name + "'");
    d.coordinates.push_back(k);
  }
}

// parameters: {name: {value, unit, kind, doc}}; a value in degrees is converted to radians.
void parse_parameters(const YAML::Node& root, const std::string& file, Description& d) {
  for_each_named(root["parameters"], file, "parameters", [&](const std::string& name, int line, const YAML::Node& n) {
    only_keys(n, {"value", "unit", "kind", "doc"}, file, "parameter '" + name + "'");
    Parameter p;
    p.file = file;
    p.line = line;
    p.name = name;
    p.unit = scalar(n, "unit", file, "parameter '" + name + "'", true, line);
    p.kind = scalar(n, "kind", file, "parameter '" + name + "'", false);
    p.doc = scalar(n, "doc", file, "parameter '" + name + "'", false);
    const std::string text = scalar(n, "value", file, "parameter '" + name + "'", true, line);
    try {
      p.value = n["value"].as<double>();
    } catch (const YAML::Exception&) {
      fail(file, line_of(n["value"]), "parameter '" + name + "': value '" + text + "' is not a number");
    }
    if (p.unit == "deg") {  // angles may be written in degrees; kernels work in radians
      p.value *= M_PI / 180.0;
      p.unit = "rad";
    }
    d.parameters.push_back(p);
  });
}

// One entry of points: {at: [x, y]}, {midpoint: [a, b]} or {from, length, angle | foot_angle}.
Point parse_point(const std::string& name, int line, const YAML::Node& n, const std::string& file) {
  Point p;
  p.file = file;
  p.line = line;
  p.name = name;
  const std::string what = "point '" + name + "'";
  if (n["at"]) {
    only_keys(n, {"at"}, file, what);
    const auto xy = two_points(n, "at", file, what, line);
    p.kind = Point::Kind::root;
    p.at_x = xy.first;
    p.at_y = xy.second;
  } else if (n["midpoint"]) {
    only_keys(n, {"midpoint"}, file, what);
    const auto ab = two_points(n, "midpoint", file, what, line);
    p.kind = Point::Kind::midpoint;
    p.mid_a = ab.first;
    p.mid_b = ab.second;
  } else {
    only_keys(n, {"from", "length", "angle", "foot_angle"}, file, what);
    p.from = scalar(n, "from", file, what, true, line);
    p.length = scalar(n, "length", file, what, true, line);
    if (n["angle"] && n["foot_angle"]) fail(file, line, what + ": give either 'angle' or 'foot_angle', not both");
    if (n["foot_angle"]) {
      p.kind = Point::Kind::foot;
      p.angle = scalar(n, "foot_angle", file, what);
    } else {
      p.kind = Point::Kind::segment;
      p.angle = scalar(n, "angle", file, what + " (one of 'at', 'midpoint' or 'from' + 'length' + 'angle')", true, line);
    }
  }
  return p;
}

// bodies: {name: {mass, com, angle, inertia}}, all of the description's subsystem.
void parse_bodies(const YAML::Node& root, const std::string& file, const std::string& subsystem, Description& d) {
  for_each_named(root["bodies"], file, "bodies", [&](const std::string& name, int line, const YAML::Node& n) {
    only_keys(n, {"mass", "com", "angle", "inertia"}, file, "body '" + name + "'");
    Body b;
    b.file = file;
    b.line = line;
    b.name = name;
    b.subsystem = subsystem;
    b.mass = scalar(n, "mass", file, "body '" + name + "'", true, line);
    b.com = scalar(n, "com", file, "body '" + name + "'", true, line);
    b.angle = scalar(n, "angle", file, "body '" + name + "'", false);
    b.inertia = scalar(n, "inertia", file, "body '" + name + "'", false);
    d.bodies.push_back(b);
  });
}

// constraints: {name: {coincide: [a, b]}}, force_elements: {name: {between: [a, b]}} and
// joints: {name: {angle}}.
void parse_connections(const YAML::Node& root, const std::string& file, Description& d) {
  for_each_named(root["constraints"], file, "constraints", [&](const std::string& name, int line, const YAML::Node& n) {
    only_keys(n, {"coincide"}, file, "constraint '" + name + "'");
    Constraint c;
    c.file = file;
    c.line = line;
    c.name = name;
    std::tie(c.point_a, c.point_b) = two_points(n, "coincide", file, "constraint '" + name + "'", line);
    d.constraints.push_back(c);
  });

  for_each_named(root["force_elements"], file, "force_elements",
                 [&](const std::string& name, int line, const YAML::Node& n) {
                   only_keys(n, {"between"}, file, "force element '" + name + "'");
                   ForceElement f;
                   f.file = file;
                   f.line = line;
                   f.name = name;
                   std::tie(f.point_a, f.point_b) =
                       two_points(n, "between", file, "force element '" + name + "'", line);
                   d.force_elements.push_back(f);
                 });

  for_each_named(root["joints"], file, "joints", [&](const std::string& name, int line, const YAML::Node& n) {
    only_keys(n, {"angle"}, file, "joint '" + name + "'");
    Joint j;
    j.file = file;
    j.line = line;
    j.name = name;
    j.angle = scalar(n, "angle", file, "joint '" + name + "'", true, line);
    d.joints.push_back(j);
  });
}

Description parse_one(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  if (!root.IsMap()) fail(file, 1, "a description must be a mapping with 'model', 'coordinates', 'points', 'bodies'");
  only_keys(root, {"model", "subsystem", "compose", "coordinates", "parameters", "points", "bodies", "constraints",
                   "force_elements", "joints", "assembly", "passive_elements", "drawing", "knee_fit"},
            file, "description");
  Description d;
  d.source = display_source(file);
  d.model = scalar(root, "model", file, "description");
  if (!is_identifier(d.model)) fail(file, line_of(root["model"]), "model name '" + d.model + "' is not a valid name");

  if (root["compose"]) {
    parse_composition(root, file, base_dir, d);
    validate(d);
    return d;
  }
  const std::string subsystem = root["subsystem"] ? scalar(root, "subsystem", file, "description") : d.model;
  d.subsystems.push_back(subsystem);
  parse_coordinates(root, file, d);
  parse_parameters(root, file, d);
  for_each_named(root["points"], file, "points", [&](const std::string& name, int line, const YAML::Node& n) {
    d.points.push_back(parse_point(name, line, n, file));
  });
  parse_bodies(root, file, subsystem, d);
  parse_connections(root, file, d);
  parse_mechanism(root, file, d);
  if (!root["points"]) fail(file, 1, "description: missing field 'points'");
  if (!root["bodies"]) fail(file, 1, "description: missing field 'bodies'");
  validate(d);
  return d;
}

}  // namespace

const std::vector<PassiveLaw>& passive_laws() {
  static const std::vector<PassiveLaw> laws = {
      {"linear_spring_damper", "element", {"stiffness", "damping", "rest_length"}, {}},
      {"joint_spring", "joint", {},
       {"stiffness", "damping", "neutral", "lower", "upper", "stop_stiffness", "stop_damping", "stop_damping_depth"}},
      // load_point names a point of the description (the heel whose load closes the valve), the
      // others constants of the parameter file.
      {"weight_activated_damper", "joint", {"damping", "engage_depth", "load_point"}, {}},
  };
  return laws;
}

std::string Point::signature() const {
  switch (kind) {
    case Kind::root: return "at " + at_x + "," + at_y;
    case Kind::segment: return "seg " + from + "," + length + "," + angle;
    case Kind::foot: return "foot " + from + "," + length + "," + angle;
    case Kind::midpoint: return "mid " + mid_a + "," + mid_b;
  }
  return "";
}

Description parse_description(const std::string& text, const std::string& name, const std::string& base_dir) {
  const YAML::Node root = load_yaml_text(text, name);
  try {
    return parse_one(root, name, base_dir);
  } catch (const YAML::Exception& e) {  // e.g. a sequence where a scalar was expected
    fail(name, e.mark.line + 1, "malformed description: " + e.msg);
  }
}

Description load_description(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_description(read_file(path), path, base.empty() ? "." : base);
}

}  // namespace gaitgen
