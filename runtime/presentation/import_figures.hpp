// The figure of an import of time-normalised strides (runtime/signals/stride_import.hpp): what the
// reconstruction assumed, to be looked at before any fit or comparison is trusted.
#pragma once
#include <string>

#include "runtime/signals/stride_import.hpp"

namespace gait {

// <png>: two panels over the prosthetic cycle. Top: each leg's chain depth below the hip and the
// hip height (the larger, then smoothed), with the estimated sound heel strike. Bottom: both
// sides' thigh, knee and ankle angles, the sound side shifted into the prosthetic cycle.
void write_import_figure(const StrideImport& import, const std::string& png);

}  // namespace gait
