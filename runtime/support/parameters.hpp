// Parameter files: every number a user may change (body, contact, hydraulic, CPG, solver
// constants) lives in a YAML file under params/ with its unit, e.g.
//
//   contact_stiffness: {value: 1.0e5, unit: N/m, note: "TABLE 2, K_N"}
//   hydraulic_stiffness: {value: 20400, unit: N/m, fit_range: [500, 2.0e5]}
//
// `fit_range` (optional) is where a fit may move the parameter (fit_knee --free): its bounds.
// The value must lie in it.
//
// Code asks for a value together with the unit it expects; a missing name, a wrong unit, a
// non-finite or out-of-range value is a ParameterError whose message names the file and line.
#pragma once
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gait {

struct ParameterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A measured record that cannot be read (a broken CSV, a missing column, non-finite numbers).
struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ParameterSet {
 public:
  ParameterSet() = default;
  // An empty set whose messages name `source` (values set in code, e.g. a description's defaults).
  explicit ParameterSet(std::string source) : source_(std::move(source)) {}
  // Reads a YAML mapping name -> {value, unit[, note]} or {text[, note]}. Throws ParameterError.
  static ParameterSet load(const std::string& path);

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  // Words rather than numbers (a subject's amputated side, the knee's make): `name: {text: left}`.
  bool has_text(const std::string& name) const { return texts_.count(name) != 0; }
  const std::string& text(const std::string& name) const;  // ParameterError naming the file if absent
  // The value of `name`, which must be stored with exactly `unit` ("1" for dimensionless).
  double get(const std::string& name, const std::string& unit) const;
  double get_positive(const std::string& name, const std::string& unit) const;      // > 0
  double get_nonnegative(const std::string& name, const std::string& unit) const;   // >= 0
  // Overrides (or adds) a value, e.g. from the command line; refuses NaN/inf. An existing entry
  // keeps its fit range and its line.
  void set(const std::string& name, double value, const std::string& unit);
  // The unit `name` is stored with; ParameterError if absent.
  const std::string& unit(const std::string& name) const;
  // The entry's fit_range [lower, upper], if the file gives one.
  std::optional<std::pair<double, double>> fit_range(const std::string& name) const;
  // "<file>:<line>" of `name` (or the file alone when it has no line).
  std::string where(const std::string& name) const;
  const std::string& source() const { return source_; }
  std::vector<std::string> names() const;
  int line(const std::string& name) const;  // 1-based line of `name` in source(); 0 if absent or set in code

 private:
  struct Entry {
    double value = 0;
    std::string unit;
    int line = 0;  // 1-based line in source_, 0 when set in code
    std::optional<std::pair<double, double>> fit_range;
  };
  const Entry& entry(const std::string& name, const std::string& unit) const;
  std::string where(const Entry& e) const;
  std::string source_ = "<in memory>";
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::pair<std::string, int>> texts_;  // name -> (text, line)
};

// The shared folder's params/ (runtime/support/shared_files.hpp), or $GAIT_PARAMS_DIR when set.
std::string default_params_dir();
// Loads `<dir>/<file>` (this and known_parameter_names: runtime/support/parameter_folder.cpp). A file of the parameter folder that the runtime knows (contact.yaml,
// prosthesis.yaml, solver.yaml, walk.yaml, healthy_joints.yaml, gait_quality.yaml,
// gait_search.yaml) may hold only its known names: another name is a ParameterError naming the
// file and line (a typo would otherwise leave the default acting, silently).
ParameterSet load_params(const std::string& dir, const std::string& file);
// The constants a file of the parameter folder may hold (prosthesis.yaml may hold the prosthesis
// description's parameters as well); empty for files without a fixed set (the CPG files, whose
// names follow the network).
const std::vector<std::string>& known_parameter_names(const std::string& file);

// Refuses NaN/inf and values outside [lo, hi] with a message naming `what`.
double check_range(const std::string& what, double value, double lo, double hi);

// The range of one user input, declared once beside the parameter it bounds and checked wherever
// the value comes from: a command-line flag, a Python argument, a parameter file. An end is
// excluded when its `*_open` flag is set ([0, 1) for a phase).
struct InputRange {
  double lower, upper;
  bool lower_open = false, upper_open = false;
  // `value`, or a ParameterError "<given_as> = <value> is outside the allowed range [lower, upper]"
  // (NaN and infinities are always outside).
  double check(const std::string& given_as, double value) const;
};

}  // namespace gait
