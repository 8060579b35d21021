#include "runtime/design/design_space.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/support/shared_files.hpp"

namespace gait {

namespace {

// The constants the model walks with today: the file's, with a given k and c folded in (they are
// the subject's current setting).
ParameterSet current_constants(const CoupledGaitOptions& base) {
  const std::string params = base.params_dir.empty() ? default_params_dir() : base.params_dir;
  const ParameterSet file =
      base.prosthesis_parameters ? *base.prosthesis_parameters : prosthesis_constants(params, base.prosthesis_model);
  return with_knee_constants(prosthesis_model(base.prosthesis_model), file, base.hydraulic_stiffness, base.hydraulic_damping);
}

std::vector<std::string> default_free(const ParameterSet& constants) {
  std::vector<std::string> free = {"k", "c"};
  if (constants.has("cylinder_lower_offset") && constants.fit_range("cylinder_lower_offset")) free.push_back("cylinder_lower_offset");
  return free;
}

DesignParameter design_parameter(const ParameterSet& constants, const ModelDescriptor& knee, const std::string& given) {
  DesignParameter p;
  p.name = given == "k" ? knee.knee_stiffness : given == "c" ? knee.knee_damping : given;
  if (p.name.empty()) throw ParameterError("the prosthesis has no knee constant for '" + given + "'");
  if (!constants.has(p.name))
    throw ParameterError(constants.source() + ": no prosthesis constant '" + p.name + "' (a free design parameter)");
  const auto range = constants.fit_range(p.name);
  p.where = constants.where(p.name);
  if (!range) throw ParameterError(p.where + ": '" + p.name + "' has no fit_range, so it cannot be a free design parameter");
  p.unit = constants.unit(p.name);
  p.current = constants.get(p.name, p.unit);
  std::tie(p.lower, p.upper) = *range;
  if (!(p.lower < p.upper)) throw ParameterError(p.where + ": the fit_range of '" + p.name + "' is empty");
  if (p.current < p.lower || p.current > p.upper)
    throw ParameterError(p.where + ": the current " + p.name + " = " + format_field(p.current) + " is outside its fit_range");
  p.log_scale = p.lower > 0;
  return p;
}

}  // namespace

DesignSpace::DesignSpace(const CoupledGaitOptions& base, std::vector<std::string> free) : base_(base) {
  const ParameterSet constants = current_constants(base);
  if (free.empty()) free = default_free(constants);
  const ModelDescriptor& knee = prosthesis_model(base.prosthesis_model);
  knee_stiffness_ = knee.knee_stiffness, knee_damping_ = knee.knee_damping;
  for (const std::string& name : free) {
    DesignParameter p = design_parameter(constants, knee, name);
    for (const DesignParameter& q : parameters_)
      if (q.name == p.name) throw ParameterError("the free design parameter '" + p.name + "' is given twice");
    parameters_.push_back(p);
  }
  constants_ = std::make_shared<const ParameterSet>(constants);
  base_.hydraulic_stiffness = 0;  // folded into the constants: a design's values replace them
  base_.hydraulic_damping = -1;
}

void DesignSpace::set_range(const std::string& given, double lower, double upper) {
  const std::string name = given == "k" ? knee_stiffness_ : given == "c" ? knee_damping_ : given;
  for (DesignParameter& p : parameters_) {
    if (p.name != name) continue;
    const ParameterSet& file = *constants_;
    const auto fit = *file.fit_range(name);
    if (!(lower < upper) || lower < fit.first || upper > fit.second)
      throw ParameterError("the range [" + format_field(lower) + ", " + format_field(upper) + "] of '" + name +
                           "' is empty or outside its fit_range [" + format_field(fit.first) + ", " +
                           format_field(fit.second) + "] (" + p.where + ")");
    p.lower = lower, p.upper = upper;
    p.log_scale = lower > 0;
    return;
  }
  throw ParameterError("a range for '" + given + "', which is not a free design parameter");
}

std::vector<std::string> DesignSpace::names() const {
  std::vector<std::string> n;
  for (const DesignParameter& p : parameters_) n.push_back(p.name);
  return n;
}

std::vector<double> DesignSpace::current() const {
  std::vector<double> v;
  for (const DesignParameter& p : parameters_) v.push_back(p.current);
  return v;
}

std::vector<double> DesignSpace::to_unit(const std::vector<double>& values) const {
  std::vector<double> u(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const DesignParameter& p = parameters_.at(i);
    u[i] = p.log_scale ? std::log(values[i] / p.lower) / std::log(p.upper / p.lower) : (values[i] - p.lower) / (p.upper - p.lower);
  }
  return u;
}

std::vector<double> DesignSpace::from_unit(const std::vector<double>& u) const {
  std::vector<double> v(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const DesignParameter& p = parameters_.at(i);
    const double t = std::clamp(u[i], 0.0, 1.0);
    v[i] = p.log_scale ? p.lower * std::pow(p.upper / p.lower, t) : p.lower + t * (p.upper - p.lower);
  }
  return v;
}

double DesignSpace::distance(const std::vector<double>& a, const std::vector<double>& b) const {
  const std::vector<double> ua = to_unit(a), ub = to_unit(b);
  double d2 = 0;
  for (std::size_t i = 0; i < ua.size(); ++i) d2 += (ua[i] - ub[i]) * (ua[i] - ub[i]);
  return std::sqrt(d2);
}

CoupledGaitOptions DesignSpace::model_at(const std::vector<double>& values) const {
  if (values.size() != parameters_.size()) throw std::invalid_argument("a design needs one value per free parameter");
  auto constants = std::make_shared<ParameterSet>(*constants_);
  for (std::size_t i = 0; i < values.size(); ++i) constants->set(parameters_[i].name, values[i], parameters_[i].unit);
  CoupledGaitOptions o = base_;
  o.prosthesis_parameters = constants;
  return o;
}

}  // namespace gait
