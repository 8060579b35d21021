#include "runtime/signals/period_detection.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "runtime/support/parameters.hpp"

namespace gait {

double scaled_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& scales) {
  if (a.size() != scales.size() || b.size() != scales.size())
    throw std::invalid_argument("scaled_distance: sample sizes " + std::to_string(a.size()) + ", " +
                                std::to_string(b.size()) + " differ from the " +
                                std::to_string(scales.size()) + " scales");
  return ((a - b).cwiseAbs().array() / scales.array()).maxCoeff();
}

PeriodResult detect_period(const std::vector<Eigen::VectorXd>& samples,
                           const Eigen::VectorXd& scales, const PeriodOptions& options) {
  check_range("period detection max_period", options.max_period, 1, 1e6);
  check_range("period detection tolerance", options.tolerance, 0, 1e300);
  check_range("period detection bound", options.bound, 0, 1e300);
  check_range("period detection min_repetitions", options.min_repetitions, 2, 1e6);
  if (scales.size() == 0) throw std::invalid_argument("detect_period: no scales given");
  for (Eigen::Index i = 0; i < scales.size(); ++i)
    check_range("period detection scale[" + std::to_string(i) + "]", scales[i],
                std::numeric_limits<double>::min(), 1e300);

  const double inf = std::numeric_limits<double>::infinity();
  PeriodResult result;
  result.samples_used = static_cast<int>(samples.size());
  result.bounded = true;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Eigen::VectorXd& s = samples[k];
    if (s.size() != scales.size())
      throw std::invalid_argument("detect_period: sample " + std::to_string(k) + " has " +
                                  std::to_string(s.size()) + " components, the scales " +
                                  std::to_string(scales.size()));
    // The comparison is written so that NaN fails it (NaN <= bound is false).
    bool ok = ((s.cwiseAbs().array() / scales.array()) <= options.bound).all() && s.allFinite();
    if (!ok) result.bounded = false;
  }
  result.spread = inf;
  // An unbounded response (diverged or failed simulation) has no meaningful period.
  if (!result.bounded) return result;

  const long N = static_cast<long>(samples.size());
  for (int n = 1; n <= options.max_period; ++n) {
    // "2 full repetitions": the n-sample pattern must be seen at least min_repetitions times.
    if (N < static_cast<long>(options.min_repetitions) * n) break;
    double spread = 0;
    for (long k = 0; k + n < N; ++k)
      spread = std::max(spread, scaled_distance(samples[k], samples[k + n], scales));
    if (spread <= options.tolerance) {
      result.period = n;
      result.spread = spread;
      return result;
    }
    // Remember the closest miss (smallest n wins ties) to report how far from periodic it is.
    if (spread < result.spread) result.spread = spread;
  }
  return result;
}

}  // namespace gait
