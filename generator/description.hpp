// The multibody description a user writes (models/*.yaml) and its validation.
//
// A description names parameters (with default values and units), generalized coordinates,
// points built along the kinematic chain of MODEL.md (a root point at given coordinates, then
// each point `from` another along a segment direction u(angle) = (sin, -cos) or a foot direction
// e(angle) = (cos, sin), or the midpoint of two points), bodies (mass at a centre-of-mass point,
// orientation angle and inertia; no angle/inertia = a point mass), loop-closure constraints (two
// points that must coincide), force elements between two points, and joint angles. The mechanism
// is in it too: the assembly unknowns of the closure with their starting guess (the branch), the
// passive elements bound to force laws with the names of their constants, the stick figure's
// segments, and the knee parameters a knee fit calls k and c. A description
// may instead `compose` other descriptions (the coupled model): their union over shared names.
//
// Expressions are strings parsed by GiNaC's parser against the declared symbols. Every error is a
// DescriptionError whose message starts with "<file>:<line>:".
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitgen {

struct DescriptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Located {
  std::string file;
  int line = 0;  // 1-based
  std::string where() const { return file + ":" + std::to_string(line); }
};

struct Parameter : Located {
  std::string name, unit, kind, doc;
  double value = 0;  // in SI (degrees are converted to radians)
};

struct Coordinate : Located {
  std::string name, unit, doc;
};

struct Point : Located {
  enum class Kind { root, segment, foot, midpoint } kind = Kind::root;
  std::string name;
  std::string at_x, at_y;        // root: expressions of the position
  std::string from;              // segment/foot: proximal point
  std::string length, angle;     // segment/foot: distance and direction angle
  std::string mid_a, mid_b;      // midpoint
  std::string signature() const; // canonical text, used to merge composed descriptions
};

struct Body : Located {
  std::string name, subsystem, mass, com, angle, inertia;  // angle/inertia empty: point mass
};

struct Constraint : Located {
  std::string name, point_a, point_b;
};

struct ForceElement : Located {
  std::string name, point_a, point_b;
};

struct Joint : Located {
  std::string name, angle;
};

// A coordinate the loop closure fixes (`assembly: {unknowns: {name: guess}}`), with the
// expression of the other coordinates Newton starts from; the guess picks the assembly branch.
struct AssemblyUnknown : Located {
  std::string name, guess;
};

// A passive element bound to a force law (`passive_elements:`): `law` is one of passive_laws(),
// `target` the force element (linear_spring_damper) or joint (joint_spring) it acts on, and each
// constant of the law names the parameter-file entry (params/<model>.yaml) that holds its value.
struct PassiveElement : Located {
  std::string name, law, target;
  std::vector<std::pair<std::string, std::string>> constants;  // law field -> parameter-file name
};

// The laws a passive element may have, their target section, and their constant fields
// (required ones first): linear_spring_damper F = -k (l - l0) - c dl/dt along a force element;
// joint_spring, a rotational spring-damper about a neutral angle with one-sided stops.
struct PassiveLaw {
  const char* name;
  const char* target;  // the field naming what it acts on: "element" (force element) or "joint"
  std::vector<const char*> required, optional;
};
const std::vector<PassiveLaw>& passive_laws();

struct Description {
  std::string model, source;  // source: "models/<file>.yaml" as shown in banners
  std::vector<Coordinate> coordinates;
  std::vector<Parameter> parameters;
  std::vector<Point> points;
  std::vector<Body> bodies;
  std::vector<Constraint> constraints;
  std::vector<ForceElement> force_elements;
  std::vector<Joint> joints;
  std::vector<AssemblyUnknown> assembly;            // (n_constraints of the closure, when it has one)
  // An expression of the coordinates that is positive on the assembly branch the guess aims at
  // (the four-bar: cos(thA), D below A); empty: every assembly is accepted.
  std::string assembly_branch;
  int assembly_branch_line = 0;
  std::vector<PassiveElement> passive_elements;
  std::vector<std::pair<std::string, std::string>> drawing;  // segments of the stick figure
  std::vector<std::string> foot;                             // its foot's ground-contact points
  std::string knee_stiffness, knee_damping;  // the parameter-file names fit_knee's k and c stand for
  std::vector<std::string> subsystems;  // in order of first appearance
};

// Reads and validates a description file (following `compose` relative to its folder).
Description load_description(const std::string& path);
// Same, from text in memory (used by the fuzzer and the bad-input tests); `name` stands in for
// the file name in messages and `base_dir` resolves `compose`.
Description parse_description(const std::string& text, const std::string& name,
                              const std::string& base_dir = ".");

}  // namespace gaitgen
