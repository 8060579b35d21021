// The knee-angle comparison of a driven prosthesis run with its measured cycle (prosthesis_sim,
// the knee fit's report).
#pragma once
#include <cmath>
#include <string>

#include "runtime/prosthesis/prosthesis_experiment.hpp"

namespace gait {

// <out>/<stem>.csv and <stem>.png: computed and measured knee angle over the last cycle. The title
// gives `rms_deg` when given (a fit's own RMS for this cycle, as its report states it), else the
// run's.
void write_knee_comparison(const std::string& out, const std::string& stem, const ProsthesisRun& run,
                           const ProsthesisExperiment& experiment, const std::string& label,
                           double rms_deg = std::nan(""));

}  // namespace gait
