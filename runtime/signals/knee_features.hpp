// What says whether a knee curve over a gait cycle behaves like a person's knee: its largest
// flexion in stance (a passive knee aligned for stance stays straight there) and its peak, the
// swing peak of a knee that does not buckle, with its phase. The knee fit's report (fit.json) and
// the gait-quality report against an amputee's record (runtime/walker/gait_quality.hpp) both use it.
#pragma once
#include <vector>

namespace gait {

struct KneeFeatures {
  double stance_max_deg = 0;                       // largest flexion at phases up to stance_end
  double swing_peak_deg = 0, swing_peak_phase = 0;  // largest flexion of the cycle, and where (phase's unit)
};

// `phase` in any unit (fraction or per cent of the cycle, stance_end in the same), `knee` [rad] at
// those phases; std::invalid_argument for curves of different or zero length.
KneeFeatures knee_features(const std::vector<double>& phase, const std::vector<double>& knee, double stance_end);

}  // namespace gait
