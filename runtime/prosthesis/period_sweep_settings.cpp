#include "runtime/prosthesis/period_sweep_settings.hpp"

#include <cmath>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

namespace {

const SweepParameter kAllParameters[] = {SweepParameter::k,           SweepParameter::c,
                                         SweepParameter::c_over_k,    SweepParameter::hip_y_scale,
                                         SweepParameter::thigh_scale, SweepParameter::hip_y_offset};

void check_axis_values(const SweepAxis& a, const std::string& what) {
  check_range(what + " points", a.points, 1, 1e6);
  const std::string name = std::string(what) + " (" + parameter_name(a.parameter) + ") ";
  InputRange range = kKneeStiffnessRange;
  switch (a.parameter) {
    case SweepParameter::k: range = kKneeStiffnessRange; break;
    case SweepParameter::c: range = kKneeDampingRange; break;
    case SweepParameter::c_over_k: range = kDampingOverStiffnessRange; break;
    case SweepParameter::hip_y_scale:
    case SweepParameter::thigh_scale: range = kDriveScaleRange; break;
    case SweepParameter::hip_y_offset: range = kHipHeightOffsetRange; break;
  }
  range.check(name + "from", a.from);
  range.check(name + "to", a.to);
}

}  // namespace

const char* parameter_name(SweepParameter p) {
  switch (p) {
    case SweepParameter::k: return "k";
    case SweepParameter::c: return "c";
    case SweepParameter::c_over_k: return "c_over_k";
    case SweepParameter::hip_y_scale: return "hip_y_scale";
    case SweepParameter::thigh_scale: return "thigh_scale";
    case SweepParameter::hip_y_offset: return "hip_y_offset";
  }
  return "?";
}

std::string parameter_unit(SweepParameter p, const PeriodSweepSettings& settings) {
  switch (p) {
    case SweepParameter::k: return settings.stiffness_unit;
    case SweepParameter::c: return settings.damping_unit;
    case SweepParameter::c_over_k: return "s";
    case SweepParameter::hip_y_scale:
    case SweepParameter::thigh_scale: return "1";
    case SweepParameter::hip_y_offset: return "m";
  }
  return "?";
}

SweepParameter parse_sweep_parameter(const std::string& name) {
  if (name == "c/k") return SweepParameter::c_over_k;
  std::string valid;
  for (SweepParameter p : kAllParameters) {
    if (name == parameter_name(p)) return p;
    valid += std::string(valid.empty() ? "" : ", ") + parameter_name(p);
  }
  throw ParameterError("unknown sweep parameter '" + name + "' (valid: " + valid + ", c/k)");
}

double SweepAxis::value(int i) const {
  if (points <= 1) return from;
  if (i == points - 1) return to;  // exact end point
  return from + (to - from) * static_cast<double>(i) / static_cast<double>(points - 1);
}

void PeriodSweepSettings::validate() const {
  check_axis_values(axis, "sweep axis 1");
  if (axis2) {
    check_axis_values(*axis2, "sweep axis 2");
    if (axis2->parameter == axis.parameter)
      throw ParameterError(std::string("both sweep axes are ") + parameter_name(axis.parameter));
    const bool c1 = axis.parameter == SweepParameter::c || axis.parameter == SweepParameter::c_over_k;
    const bool c2 = axis2->parameter == SweepParameter::c || axis2->parameter == SweepParameter::c_over_k;
    if (c1 && c2) throw ParameterError("c and c/k cannot both be swept");
  }
  if (!std::isnan(k)) kKneeStiffnessRange.check("base k [N/m]", k);
  kDampingOverStiffnessRange.check("c/k [s]", c_over_k);
  if (!std::isnan(c)) kKneeDampingRange.check("fixed c [N s/m]", c);
  kDrivenCyclesRange.check("cycles", cycles);
  check_range("transient cycles", transient, 0, cycles - 1);
  check_range("output rows per cycle", output_per_cycle, 1, 100000);
  check_range("section phase", section_phase, 0, 0.999999);
  for (int i = 0; i < 3; ++i) check_range("section scale " + std::to_string(i), scales[i], 1e-300, 1e300);
  check_range("period detection max_period", period.max_period, 1, 1000);
  check_range("period detection tolerance", period.tolerance, 0, 1e300);
  check_range("period detection min_repetitions", period.min_repetitions, 2, 1000);
  if (n_samples() < period.min_repetitions)
    throw ParameterError("only " + std::to_string(n_samples()) + " section samples after the transient: period 1 needs " +
                         std::to_string(period.min_repetitions) + " (more cycles or a shorter transient)");
  const long n = static_cast<long>(axis.points) * (axis2 ? axis2->points : 1);
  if (n > 10000000) throw ParameterError("too many sweep points: " + std::to_string(n));
}

int PeriodSweepSettings::n_samples() const { return cycles - transient + (section_phase == 0 ? 1 : 0); }

std::string PeriodSweepSettings::describe() const {
  auto axis_text = [this](const SweepAxis& a) {
    return std::string(parameter_name(a.parameter)) + " from " + format_field(a.from) + " to " + format_field(a.to) +
           " [" + parameter_unit(a.parameter, *this) + "] in " + std::to_string(a.points) + " points";
  };
  std::string s = "sweep " + axis_text(axis);
  if (axis2) s += " x " + axis_text(*axis2);
  s += "; base k " + format_field(k) + " " + stiffness_unit + "; ";
  s += std::isnan(c) ? "c = " + format_field(c_over_k) + " s * k" : "c fixed " + format_field(c) + " " + damping_unit;
  s += "; cycles " + std::to_string(cycles) + ", transient " + std::to_string(transient) + ", " +
       std::to_string(output_per_cycle) + " rows per cycle, section phase " + format_field(section_phase);
  s += "; scales " + format_field(scales[0]) + " rad, " + format_field(scales[1]) + " rad/s, " +
       format_field(scales[2]) + " rad; max period " + std::to_string(period.max_period) + ", tolerance " +
       format_field(period.tolerance) + ", bound " + format_field(period.bound) + ", repetitions " +
       std::to_string(period.min_repetitions);
  return s;
}

}  // namespace gait
