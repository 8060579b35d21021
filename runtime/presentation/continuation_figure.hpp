// The figure of the gait continuation in the knee stiffness (runtime/walker/gait_continuation.hpp).
#pragma once
#include <string>
#include <vector>

#include "runtime/walker/gait_continuation.hpp"

namespace gait {

// continuation.png: the largest multiplier modulus against the stability limit 1, and the stride
// time and walking speed, against k, over the converged points (the others have no fixed point).
// `knee_k` names the axis.
void write_continuation_figure(const std::vector<ContinuationPoint>& points, const CoupledGaitModel::KneeConstant& knee_k,
                               const std::string& png_path);

}  // namespace gait
