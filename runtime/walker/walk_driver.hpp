// The chunked walk driver: simulate until N strides, a fall, a stall or a failure.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "runtime/walker/gait_steps.hpp"

namespace gait {

struct WalkProgress {
  double t;
  int strides;
  double hip_x, hip_y;
};
struct WalkResult {
  SimulationResult run;   // merged chunks: trajectory, events, stats, final state
  GaitSteps gait;
  // completed, fall, stalled, time_limit, solver_failure, singular_constraint or non_finite.
  Outcome outcome = Outcome::completed;
  std::string message;
  double wall_seconds = 0;
};
// The state y of a row of a walk's trajectory (t, coordinates, rates, outputs, internal states
// last), e.g. the row recorded at a strike event.
std::vector<double> state_of_row(const CoupledGaitModel& model, const std::vector<double>& row);
// The strides of a walk: walk --strides, gait_continuation --strides, Python's strides.
constexpr InputRange kWalkStridesRange{1, 1e6};
// Simulates from y0 at t = 0 until `strides` strides are complete (the trajectory is cut at the
// end of the last one), a fall, no new stride within settings.max_stride_time, settings.max_time
// (when set), or a failure.
// `output_dt` 0 records no trajectory (events only; steps then have NaN hip_x).
WalkResult simulate_walk(const CoupledGaitModel& model, const std::vector<double>& y0, int strides,
                         const WalkSettings& settings, const std::function<void(const WalkProgress&)>& progress = {});

}  // namespace gait
