#include "runtime/signals/knee_features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gait {

KneeFeatures knee_features(const std::vector<double>& phase, const std::vector<double>& knee, double stance_end) {
  if (phase.size() != knee.size() || phase.empty())
    throw std::invalid_argument("knee_features: the phases and the knee curve differ in length");
  KneeFeatures f;
  f.stance_max_deg = f.swing_peak_deg = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < phase.size(); ++i) {
    const double deg = knee[i] * 180 / M_PI;
    if (phase[i] <= stance_end) f.stance_max_deg = std::max(f.stance_max_deg, deg);
    if (deg > f.swing_peak_deg) f.swing_peak_deg = deg, f.swing_peak_phase = phase[i];
  }
  return f;
}

}  // namespace gait
