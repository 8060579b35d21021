#include "runtime/signals/periodic_signal.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <sstream>

#include "runtime/support/parameters.hpp"

namespace gait {

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

}  // namespace

PeriodicSignal::PeriodicSignal(double period, double constant, std::vector<double> cos_coeffs,
                               std::vector<double> sin_coeffs, double trend)
    : period_(period),
      constant_(constant),
      cos_(std::move(cos_coeffs)),
      sin_(std::move(sin_coeffs)),
      trend_(trend) {
  if (!(std::isfinite(period_) && period_ > 0))
    throw DataError("periodic signal: period " + std::to_string(period_) + " s must be > 0");
  if (cos_.size() != sin_.size())
    throw DataError("periodic signal: " + std::to_string(cos_.size()) + " cosine and " +
                    std::to_string(sin_.size()) + " sine coefficients");
  if (cos_.size() > static_cast<std::size_t>(Harmonics::kMax))
    throw DataError("periodic signal: " + std::to_string(cos_.size()) + " harmonics, at most " +
                    std::to_string(Harmonics::kMax));
}

PeriodicSignal PeriodicSignal::fit(const std::vector<double>& t,
                                   const std::vector<double>& values, double period,
                                   int harmonics, bool with_trend, const std::string& what) {
  if (t.size() != values.size())
    throw DataError(what + ": " + std::to_string(t.size()) + " times but " +
                    std::to_string(values.size()) + " values");
  if (harmonics < 0) throw DataError(what + ": negative number of harmonics");
  if (harmonics > Harmonics::kMax)
    throw DataError(what + ": " + std::to_string(harmonics) + " harmonics, at most " + std::to_string(Harmonics::kMax));
  if (!(std::isfinite(period) && period > 0))
    throw DataError(what + ": period " + std::to_string(period) + " s must be > 0");
  const std::size_t unknowns = 2 * static_cast<std::size_t>(harmonics) + 1 + (with_trend ? 1 : 0);
  if (t.size() < unknowns) {
    throw DataError(what + ": fitting " + std::to_string(harmonics) + " harmonics" +
                    (with_trend ? " and a trend" : "") + " needs at least " +
                    std::to_string(unknowns) + " samples, got " + std::to_string(t.size()));
  }

  // Design matrix columns: [1, (t), cos(k w t), sin(k w t) for k = 1..H].
  const double w = kTwoPi / period;
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd A(n, static_cast<Eigen::Index>(unknowns));
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index c = 0;
    A(i, c++) = 1.0;
    if (with_trend) A(i, c++) = t[i];
    for (int k = 1; k <= harmonics; ++k) {
      A(i, c++) = std::cos(k * w * t[i]);
      A(i, c++) = std::sin(k * w * t[i]);
    }
    b(i) = values[i];
  }
  // Enough samples can still be degenerate (all at a few phases of the period): refuse a
  // rank-deficient problem rather than return an arbitrary one of many exact fits.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < A.cols()) {
    throw DataError(what + ": the " + std::to_string(t.size()) + " samples do not determine " +
                    std::to_string(harmonics) + " harmonics (rank " + std::to_string(qr.rank()) +
                    " of " + std::to_string(A.cols()) + "); they do not cover the period");
  }
  const Eigen::VectorXd x = qr.solve(b);

  Eigen::Index c = 0;
  const double constant = x(c++);
  const double trend = with_trend ? x(c++) : 0.0;
  std::vector<double> a(harmonics), s(harmonics);
  for (int k = 0; k < harmonics; ++k) {
    a[k] = x(c++);
    s[k] = x(c++);
  }
  return PeriodicSignal(period, constant, std::move(a), std::move(s), trend);
}

void PeriodicSignal::harmonics_at(double t, double period, int count, Harmonics& table) {
  if (count > Harmonics::kMax)
    throw std::invalid_argument("PeriodicSignal: " + std::to_string(count) + " harmonics, at most " +
                                std::to_string(Harmonics::kMax));
  const double w = kTwoPi / period;
  // Reduce the phase to one period so long simulations keep full trigonometric accuracy.
  const double phase = w * (t - period * std::floor(t / period));
  const double c1 = std::cos(phase), s1 = std::sin(phase);
  double ck = c1, sk = s1;  // cos(k phase), sin(k phase) by the angle-addition recurrence
  for (int i = 0; i < count; ++i) {
    table.cos[i] = ck;
    table.sin[i] = sk;
    const double next_c = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = next_c;
  }
}

void PeriodicSignal::evaluate(double t, const Harmonics& table, double& value, double& rate,
                              double& acceleration) const {
  const double w = kTwoPi / period_;
  value = constant_ + trend_ * t;
  rate = trend_;
  acceleration = 0;
  for (std::size_t i = 0; i < cos_.size(); ++i) {
    const double kw = static_cast<double>(i + 1) * w, ck = table.cos[i], sk = table.sin[i];
    value += cos_[i] * ck + sin_[i] * sk;
    rate += kw * (-cos_[i] * sk + sin_[i] * ck);
    acceleration -= kw * kw * (cos_[i] * ck + sin_[i] * sk);
  }
}

void PeriodicSignal::evaluate(double t, double& value, double& rate, double& acceleration) const {
  Harmonics table;
  harmonics_at(t, period_, harmonics(), table);
  evaluate(t, table, value, rate, acceleration);
}

double PeriodicSignal::value(double t) const {
  double v, d, dd;
  evaluate(t, v, d, dd);
  return v;
}

double PeriodicSignal::rate(double t) const {
  double v, d, dd;
  evaluate(t, v, d, dd);
  return d;
}

double PeriodicSignal::acceleration(double t) const {
  double v, d, dd;
  evaluate(t, v, d, dd);
  return dd;
}

void PeriodicSignal::scale_about_mean(double factor) {
  check_range("excursion scale factor", factor, 0.0, 100.0);
  for (auto& a : cos_) a *= factor;
  for (auto& b : sin_) b *= factor;
}

double rms_error(const PeriodicSignal& signal, const std::vector<double>& t,
                 const std::vector<double>& values) {
  if (t.size() != values.size() || t.empty())
    throw DataError("rms_error: " + std::to_string(t.size()) + " times and " +
                    std::to_string(values.size()) + " values");
  double sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = signal.value(t[i]) - values[i];
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(t.size()));
}

PeriodicSignal fit_cycle_column(const GaitCycle& cycle, const std::string& column, int harmonics,
                                bool with_trend) {
  return PeriodicSignal::fit(cycle.t, cycle.column(column), cycle.period(), harmonics,
                             with_trend, cycle.describe() + ", column '" + column + "'");
}

namespace {

HipDriveOptions checked(const HipDriveOptions& o) {
  check_range("hip drive harmonics", o.harmonics, 1, 200);
  check_range("hip_y_scale", o.drive.hip_y_scale, 0.0, 10.0);
  check_range("thigh_scale", o.drive.thigh_scale, 0.0, 10.0);
  check_range("hip_y_offset [m]", o.drive.hip_y_offset, -1.0, 1.0);
  return o;
}

PeriodicSignal fit_hip_y(const GaitCycle& cycle, const HipDriveOptions& o) {
  PeriodicSignal y = fit_cycle_column(cycle, "hip_y", o.harmonics);
  y.scale_about_mean(o.drive.hip_y_scale);
  y.add_constant(-o.drive.hip_y_offset);
  return y;
}

PeriodicSignal fit_thigh(const GaitCycle& cycle, const HipDriveOptions& o) {
  PeriodicSignal a2 = fit_cycle_column(cycle, "thigh_angle", o.harmonics);
  a2.scale_about_mean(o.drive.thigh_scale);
  return a2;
}

}  // namespace

HipDrive::HipDrive(const GaitCycle& cycle, const HipDriveOptions& opts)
    : options(checked(opts)),
      source(cycle.describe()),
      x(PeriodicSignal::fit(cycle.t, cycle.hip_x_ground, cycle.period(), options.harmonics, true,
                            cycle.describe() + ", hip x in the ground frame (" +
                                cycle.hip_x_ground_origin + ")")),
      y(fit_hip_y(cycle, options)),
      thigh(fit_thigh(cycle, options)) {}

void HipDrive::evaluate(double t, double pos[3], double vel[3], double acc[3]) const {
  const PeriodicSignal* signals[3] = {&x, &y, &thigh};
  if (!(x.period() == y.period() && x.period() == thigh.period())) {
    for (int i = 0; i < 3; ++i) signals[i]->evaluate(t, pos[i], vel[i], acc[i]);
    return;
  }
  PeriodicSignal::Harmonics table;  // the three are fitted to one cycle: one table for all
  PeriodicSignal::harmonics_at(t, x.period(), std::max({x.harmonics(), y.harmonics(), thigh.harmonics()}), table);
  for (int i = 0; i < 3; ++i) signals[i]->evaluate(t, table, pos[i], vel[i], acc[i]);
}

}  // namespace gait
