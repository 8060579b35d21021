// Smooth periodic representation of measured motion. The isolated-prosthesis analysis (MODEL.md,
// "Analyses in the paper", item 1) prescribes x(t), y(t), a2(t) from one measured gait cycle
// repeated forever, and the integrator needs their first and second time derivatives at any t.
// Differentiating 100 Hz samples directly amplifies noise and leaves a jump where the cycle's
// end meets its start, so each coordinate is replaced by a least-squares truncated Fourier series
// over the cycle period T, which is smooth and exactly periodic by construction:
//
//   s(t) = c0 + v t + sum_{k=1..H} [ a_k cos(k w t) + b_k sin(k w t) ],   w = 2 pi / T,
//
// with the linear trend v t only for x, whose forward progression makes it non-periodic.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "runtime/signals/gait_data.hpp"

namespace gait {

class PeriodicSignal {
 public:
  // Builds the series from its coefficients: period T [s] > 0, constant c0, a_k = cos_coeffs[k-1],
  // b_k = sin_coeffs[k-1] (same length H), trend v [signal unit / s].
  PeriodicSignal(double period, double constant, std::vector<double> cos_coeffs,
                 std::vector<double> sin_coeffs, double trend = 0);

  // Least-squares fit of H = `harmonics` harmonics (and the trend v when `with_trend`) to the
  // samples (t[i], values[i]), t in s. The fitted v is the mean rate over the samples: for x over
  // one cycle it takes up the end-minus-start mismatch, so the periodic remainder closes and x
  // advances by exactly v T per cycle. Needs at least 2H+1 samples (2H+2 with the trend) spread
  // over the period; otherwise DataError naming `what` and the counts.
  static PeriodicSignal fit(const std::vector<double>& t, const std::vector<double>& values,
                            double period, int harmonics, bool with_trend,
                            const std::string& what);

  // s(t), ds/dt, d2s/dt2 at any t [s]; the harmonics repeat with period T (periodic extension),
  // the trend continues.
  double value(double t) const;
  double rate(double t) const;
  double acceleration(double t) const;
  void evaluate(double t, double& value, double& rate, double& acceleration) const;

  // cos(k w t), sin(k w t) for k = 1..harmonics (w = 2 pi / period), the table every signal of
  // that period uses: several signals of one period share it (HipDrive: one sine and cosine per
  // t instead of three), with the same values evaluate() computes to the last bit.
  struct Harmonics {
    static constexpr int kMax = 32;
    double cos[kMax], sin[kMax];
  };
  static void harmonics_at(double t, double period, int count, Harmonics& table);
  // evaluate() from a table of this signal's period with at least harmonics() entries.
  void evaluate(double t, const Harmonics& table, double& value, double& rate, double& acceleration) const;

  // Multiplies the oscillating part (all harmonics) by `factor` >= 0 and keeps c0 and v, so the
  // mean over a period is unchanged and the peak-to-peak excursion scales by `factor`. Used for
  // the paper's 6 % amplification of the vertical hip excursion (FIGURE 6, --hip-y-scale 1.06)
  // and for scaling the thigh motion.
  void scale_about_mean(double factor);
  // Adds a constant (same unit as the signal), e.g. minus the hip-height offset of MODEL.md item 1b.
  void add_constant(double offset) { constant_ += offset; }

  double period() const { return period_; }                    // s
  int harmonics() const { return static_cast<int>(cos_.size()); }
  double constant() const { return constant_; }                // c0
  double trend() const { return trend_; }                      // v, unit / s
  double mean_over_period() const { return constant_ + 0.5 * trend_ * period_; }  // over [0, T]
  const std::vector<double>& cos_coeffs() const { return cos_; }
  const std::vector<double>& sin_coeffs() const { return sin_; }

 private:
  double period_;
  double constant_;
  std::vector<double> cos_, sin_;
  double trend_;
};

// Root-mean-square of signal(t[i]) - values[i] over the samples.
double rms_error(const PeriodicSignal& signal, const std::vector<double>& t,
                 const std::vector<double>& values);

// Fits one column of a cycle over its period (time from the cycle's heel strike), e.g. the
// measured knee angle to compare the simulated one with at arbitrary times.
PeriodicSignal fit_cycle_column(const GaitCycle& cycle, const std::string& column, int harmonics,
                                bool with_trend = false);

// The changes to the measured drive that the period-doubling analyses make (FIGURE 6: a 6 %
// larger vertical hip excursion), declared once: HipDriveOptions, ProsthesisExperimentOptions and
// a sweep point (PointParameters) each carry one.
struct DriveChanges {
  double hip_y_scale = 1.0;  // factor on the vertical hip excursion about its mean (FIGURE 6: 1.06)
  double thigh_scale = 1.0;  // factor on the thigh angle excursion about its mean
  // m, subtracted from the measured hip marker height: the marker height includes the ankle's
  // height above the sole while the model's foot is a rod through the ankle (MODEL.md item 1b).
  // NaN: from the data (ProsthesisExperiment's model matching, step b); HipDrive needs a number.
  double hip_y_offset = NAN;
};

struct HipDriveOptions {
  int harmonics = 8;  // H per coordinate; on cycle 2: hip_y 0.24 mm, thigh 0.06 deg RMS
  DriveChanges drive{1.0, 1.0, 0.0};  // no change, no offset
};

// The prescribed motion of the isolated prosthesis (MODEL.md item 1): hip position (x, y) and
// residual-thigh angle a2, each a PeriodicSignal fitted to one measured cycle. The time axis
// starts at the cycle's heel strike: t = 0 is the opening heel strike, t = T the closing one.
// x is in the ground frame (forward progression included, GaitCycle::hip_x_ground) with a
// fitted trend equal to the mean walking speed; y and a2 are periodic.
struct HipDrive {
  HipDrive(const GaitCycle& cycle, const HipDriveOptions& options = {});

  // Coordinates (x [m], y [m], a2 [rad]) at time t [s since heel strike] with their first and
  // second time derivatives. Each array holds 3 values.
  void evaluate(double t, double pos[3], double vel[3], double acc[3]) const;
  double period() const { return x.period(); }  // s
  double walking_speed() const { return x.trend(); }  // m/s, mean forward speed of the hip

  HipDriveOptions options;
  std::string source;  // GaitCycle::describe() of the cycle fitted
  PeriodicSignal x;      // m, ground frame
  PeriodicSignal y;      // m, hip height minus hip_y_offset, excursion scaled by hip_y_scale
  PeriodicSignal thigh;  // rad, a2, excursion scaled by thigh_scale
};

}  // namespace gait
