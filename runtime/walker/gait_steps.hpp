// Steps and strides of a walk from its contact events (heel and toe strikes and lifts).
#pragma once
#include <string>
#include <vector>

#include "runtime/walker/coupled_gait.hpp"

namespace gait {

// Height at which the contact events fire: 1e-9 m, not 0. A point height is the difference of
// O(1) terms, so near the ground it is a multiple of about 2^-54 m and is exactly 0.0 whenever
// the true height is below that; where a foot point lifts slowly, CVODE then sees g = 0 both at
// the root and a rounding step later and fails ("root found at and very near t", cvRcheck2),
// and the Eq. (18) state itself has toe1 and heel2 at exactly 0. The double nearest to 1e-9 is
// not on that grid, so height - level is never exactly zero; the offset is physically nil.
constexpr double kContactEventLevel = 1e-9;
// Adds rising and falling ground-crossing events of heel1, toe1, heel2, toe2 (names
// "strike:<point>" and "lift:<point>", level kContactEventLevel) and the model's fall event.
void add_gait_events(Simulator& sim, const CoupledGaitModel& model);

struct GaitStep {
  int foot = 0;          // 0 healthy, 1 prosthetic
  double t = 0;          // s, first ground contact of the foot after a swing
  std::string point;     // the point that touched first (heel1, toe1, heel2, toe2)
  double hip_x = 0;      // m at t (NaN without a trajectory)
};
struct Stride {           // prosthetic step to prosthetic step with a healthy step between
  double t_start = 0, t_end = 0, duration = 0;
  double hip_x_start = 0, hip_x_end = 0, length = 0, speed = 0;
};
struct GaitSteps {
  std::vector<GaitStep> steps;      // both feet, in time order; the t0 state counts as a prosthetic step
  std::vector<Stride> strides;
  double mean_stride_time = 0, mean_speed = 0;  // over `strides` (0 when none)
};
// Steps from the events "strike:/lift:<point>" of a run starting at t0 with the initial contact
// status of each point given by its height at t0 (<= kContactEventLevel touching). A foot is
// airborne while both its points are above the ground; a step is its first touch after at least
// settings.min_swing_time in the air, with the touching point at least settings.min_step_reach
// ahead of the hip (a swing foot scuffing the ground under or behind the hip is not a step). The
// state at t0 is the first prosthetic step (the Poincare section G of Eq. 16). Strides with hip
// progress below settings.min_stride_length are not counted (the next one starts there). Without
// a trajectory (rows at the event times) the reach and length checks are skipped, hip_x is NaN.
GaitSteps detect_steps(const CoupledGaitModel& model, const SimulationResult& run, const std::vector<double>& y0,
                       double t0, const WalkSettings& settings);

}  // namespace gait
