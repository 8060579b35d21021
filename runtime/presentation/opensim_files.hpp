// A simulated motion as OpenSim files, for analyses in OpenSim (the walk's and the driven
// prosthesis' --opensim): the coordinates as a motion file and the ground reactions as an
// external-loads data file, both in OpenSim's Storage format: a header (the file name, version=1,
// nRows=, nColumns= counting the time column, inDegrees=, endheader), then a tab-separated table
// whose first column is `time`.
//
// Frames: this project's x forward, y up are OpenSim's ground x (forward) and y (up); OpenSim's z
// points to the walker's right, and this planar model has nothing along it (z = 0). The values
// are copied without a transformation. Rows are the trajectory's, except those that repeat a time
// (an event at an output time); a run that ended in a non-finite state stops at its last finite row.
#pragma once
#include <string>

#include "runtime/mechanics/multibody.hpp"
#include "runtime/integration/simulator.hpp"

namespace gait {

// The motion (.mot, inDegrees=yes): time, then every coordinate of `system` under its name, the
// angles in degrees and the translations (the hip's x and y) in m. A coordinate counts as a
// translation when it moves every point of the model alike (the same dr/dq of unit length).
void write_opensim_coordinates(const MultibodySystem& system, const Trajectory& trajectory, const std::string& path);

// The ground reactions (.sto, inDegrees=no), OpenSim's ExternalLoads convention: for each foot of
// the stick figure (stick_figure.hpp; "healthy", "prosthesis") whose contact points the trajectory
// reports (<point>_normal, <point>_friction), the columns
//   <foot>_ground_force_vx, _vy, _vz [N]: the sum of its points' friction, normal force, 0;
//   <foot>_ground_force_px, _py, _pz [m]: the centre of pressure on the ground (y = 0), x the
//     normal-force-weighted mean of the points' x (their plain mean while the foot is unloaded);
//   <foot>_ground_torque_x, _y, _z [N m]: 0, 0 and the moment of the point forces about the centre
//     of pressure (the friction acting at the points' penetration depth below y = 0).
void write_opensim_ground_reactions(const MultibodySystem& system, const Trajectory& trajectory, const std::string& path);

// Both into `folder`: coordinates.mot and ground_reactions.sto.
void write_opensim_files(const MultibodySystem& system, const Trajectory& trajectory, const std::string& folder);

}  // namespace gait
