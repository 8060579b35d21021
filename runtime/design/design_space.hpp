// The design space of a prosthesis design study: the knee settings a prosthetist may change, each
// a constant of the prosthesis' constants file (<params>/<model>.yaml) with a fit_range there,
// e.g. the knee's stiffness k and damping c or the cylinder's lower mount of the four-bar.
//
// A design is one value per free parameter, in the file's units. The search works in coordinates
// u scaled to the unit cube: log p for a parameter whose fit_range is positive (k and c span
// decades), p itself otherwise (a mount offset that may be negative), each mapped linearly onto
// [0, 1]; so one step of the search means the same for every parameter, and the nearest evaluated
// design (the start of the next one's gait) is nearest in that cube.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "runtime/support/parameters.hpp"
#include "runtime/walker/coupled_gait.hpp"

namespace gait {

struct DesignParameter {
  std::string name;         // as in the constants file (k and c resolved to the knee's names)
  std::string unit;
  double current = 0;       // the constants file's value: the subject's current setting
  double lower = 0, upper = 0;  // its fit_range
  bool log_scale = false;   // searched in log p (a positive fit_range)
  std::string where;        // file:line, for messages
};

class DesignSpace {
 public:
  // The free parameters `free` (names of the constants file, or k and c for the knee's stiffness
  // and damping) of the model `base` (its parameter folder and prosthesis). Empty `free`: the
  // default, k and c, and the cylinder's lower mount when the constants file gives it a fit_range
  // (the four-bar knee). ParameterError naming the file for an unknown name, a parameter without
  // fit_range, a repeated one, or a current value outside its range.
  DesignSpace(const CoupledGaitOptions& base, std::vector<std::string> free);

  // The search range of free parameter `name` (by its file name, or k, c) narrowed to [lower,
  // upper], inside its fit_range; ParameterError naming it otherwise.
  void set_range(const std::string& name, double lower, double upper);

  std::size_t size() const { return parameters_.size(); }
  const std::vector<DesignParameter>& parameters() const { return parameters_; }
  std::vector<std::string> names() const;
  std::vector<double> current() const;  // the subject's current setting

  // The unit-cube coordinates of a design and back.
  std::vector<double> to_unit(const std::vector<double>& values) const;
  std::vector<double> from_unit(const std::vector<double>& u) const;
  // Euclidean distance of two designs in the unit cube.
  double distance(const std::vector<double>& a, const std::vector<double>& b) const;

  // The model options of a design: `base` with these constants in place of the file's.
  CoupledGaitOptions model_at(const std::vector<double>& values) const;
  // The constants file the model reads (its path), for fingerprints.
  const std::string& constants_source() const { return constants_->source(); }

 private:
  std::string knee_stiffness_, knee_damping_;  // what k and c stand for
  CoupledGaitOptions base_;
  std::shared_ptr<const ParameterSet> constants_;
  std::vector<DesignParameter> parameters_;
};

}  // namespace gait
