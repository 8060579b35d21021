// Assembling a closed mechanism (the four-bar knee): the coordinates its loop closure fixes (the
// description's `assembly: unknowns`) are set from the description's guess, which picks the
// assembly branch, and then solved by Gauss-Newton on the closure xi(q) = 0 moving only them
// (ConstrainedDynamics::project); velocities are made consistent (Phi qd = 0) the same way.
// A mechanism without a closure (the single-axis knee) has no unknowns and nothing to do.
// Every initial state of the driven prosthesis and of the walker is assembled here.
#pragma once
#include <vector>

#include "runtime/mechanics/constrained_dynamics.hpp"

namespace gait {

// The z indices of every subsystem's assembly unknowns, in subsystem order.
std::vector<int> assembly_coordinates(const MultibodySystem& system);
// Overwrites the assembly unknowns of q (n, z coordinates) with their guesses, computed from the
// other coordinates of q (generated assembly_guess kernels).
void assembly_guess(const MultibodySystem& system, double* q);
// True when q (n, z coordinates) is on every subsystem's assembly branch (the description's
// `assembly: branch` expression positive: the four-bar's working assembly, D below A).
bool on_assembly_branch(const MultibodySystem& system, const double* q);
// Assembles the state y of `dynamics` at time t: the unknowns (which must be free coordinates)
// from their guess, then the closure solved to `tolerance` moving only them. False if Gauss-Newton
// does not converge (the mechanism cannot be assembled at these coordinates).
bool assemble(const ConstrainedDynamics& dynamics, double t, double* y, double tolerance);

}  // namespace gait
