// What a period sweep of the driven prosthesis sweeps and how (period_sweep.hpp): the swept
// parameters and their axes, the simulation and section settings, and the one-line description
// that goes into the results' fingerprint.
#pragma once
#include <Eigen/Dense>

#include <cmath>
#include <optional>
#include <string>

#include "runtime/signals/period_detection.hpp"

namespace gait {

enum class SweepParameter { k, c, c_over_k, hip_y_scale, thigh_scale, hip_y_offset };

// "k", "c", "c_over_k", "hip_y_scale", "thigh_scale", "hip_y_offset".
const char* parameter_name(SweepParameter p);
// Accepts the names above and "c/k"; throws ParameterError listing the valid names.
SweepParameter parse_sweep_parameter(const std::string& name);

// One swept parameter: `points` values linearly spaced from `from` to `to` (both included; from > to
// is fine, the sweep then runs downwards; points = 1 gives `from`).
struct SweepAxis {
  SweepParameter parameter = SweepParameter::k;
  double from = 20400, to = 12000;
  int points = 60;
  double value(int i) const;
};

struct PeriodSweepSettings {
  SweepAxis axis;                  // first parameter (x of the figures)
  std::optional<SweepAxis> axis2;  // second parameter of a 2-D grid; point index = i2 * axis.points + i1
  double k = NAN;                  // N/m, when k is not swept; NaN: the parameter folder's hydraulic_stiffness
  double c_over_k = 0.05;          // s: c = c_over_k * k unless c is swept or fixed ...
  double c = NAN;                  // N s/m: ... fixed here (finite)
  // The units of the knee's k and c (the four-bar's cylinder; PeriodSweep sets the model's).
  std::string stiffness_unit = "N/m", damping_unit = "N s/m";
  int cycles = 60;                 // driving cycles per point
  int transient = 30;              // cycles dropped before sampling
  int output_per_cycle = 100;      // trajectory rows per cycle (does not change the integration)
  double section_phase = 0;        // [0, 1): section at t = (j + phase) T; 0 = drive heel strike
  Eigen::Vector3d scales = Eigen::Vector3d(M_PI / 180, 10 * M_PI / 180, M_PI / 180);  // rad, rad/s, rad
  PeriodOptions period = {8, 0.02, 360, 2};  // max_period, tolerance, bound (in scales), min_repetitions

  // Throws ParameterError for inconsistent settings (same parameter twice, c and c/k both swept,
  // transient >= cycles, too few samples for period 1, out-of-range axis values, ...).
  void validate() const;
  int n_points() const { return axis.points * (axis2 ? axis2->points : 1); }
  // Section samples per point: cycles - transient + 1 (phase 0) or cycles - transient.
  int n_samples() const;
  // One line with every setting (part of the results fingerprint).
  std::string describe() const;
};

// "N/m", "N s/m" (the settings' stiffness_unit, damping_unit), "s", "1", "1", "m".
std::string parameter_unit(SweepParameter p, const PeriodSweepSettings& settings);

}  // namespace gait
