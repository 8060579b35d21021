// The files of a simulated motion beside its trajectory.csv (apps walk and prosthesis_sim):
// <out>/animation.html (the stick figure over time, in a browser) and, with opensim,
// <out>/coordinates.mot and ground_reactions.sto (runtime/presentation/opensim_files.hpp).
#pragma once
#include <string>

#include "runtime/integration/simulator.hpp"
#include "runtime/mechanics/multibody.hpp"

namespace gait {

// Nothing is written when the run ended before its first finite output.
void write_motion_files(const MultibodySystem& system, const Trajectory& trajectory, const std::string& out,
                        const std::string& title, const std::string& note, bool opensim);

}  // namespace gait
