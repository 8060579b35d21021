// The walker's initial states from the paper's 10-number vector eta (Eq. 18), completed by the
// ground constraints and the knee's closure, and eta of a state.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "runtime/walker/coupled_gait.hpp"

namespace gait {

// Eq. (18): (a1, a2, a1 - a11, a2 - a22, b1, and the five rates).
using Eq18Vector = std::array<double, 10>;
// The paper's optimal particle g (section 3.3).
constexpr Eq18Vector kPaperOptimalEta = {-0.2201, 0.3805, 0.0211, 0.0388, -0.0120,
                                         -0.1344, -1.9049, 0.6274, 0.6219, 0.1438};
// "a1", "a2", "knee1", "knee2", "b1", "da1", "da2", "dknee1", "dknee2", "db1".
const std::array<const char*, 10>& eq18_names();

// Eq. (18) completion. Given eta, the state y (dynamics().state_size()) with
//   a1, a2, a11 = a1 - eta[2], a22 = a2 - eta[3], b1 and their rates from eta,
//   x, y, b2 and the knee's assembly unknowns (the four-bar: thA, thB) from Newton on: toe1 = (0, 0),
//   heel2 height = 0 and the closure (3 + its rows),
//   their rates from the linear velocity equations: toe1 velocity = 0, heel2 vertical velocity = 0,
//   Phi qd = 0,
// and the internal (CPG) states from `cpg_state` (32 values) or, when empty, the model's
// initial internal state. The ground constraints pin only toe1 and heel2; a state that puts heel1
// or toe2 deeper than walk_settings().max_initial_penetration into the ground (a foot tilted
// through it, with a kilonewton contact force at t = 0) is refused (ok = false, message names it).
// Newton starts from the description's assembly guess and the foot flat, so it lands on the
// description's branch (the four-bar: D below A), which is checked.
struct Completion {
  std::vector<double> y;
  bool ok = false;
  double position_residual = 0;  // max |constraint| after Newton [m]
  double velocity_residual = 0;  // max |constraint rate| [m/s]
  double lowest_height = 0;      // m, lowest of heel1, toe1, heel2, toe2 (<= 0)
  std::string lowest_point;
  int iterations = 0;
  std::string message;  // why it failed
};
Completion complete_eq18(const CoupledGaitModel& model, const Eq18Vector& eta, double tolerance = 1e-12,
                         const std::vector<double>& cpg_state = {});
// Newton start for the knee's assembly unknowns (the four-bar's thA, thB on its working branch),
// from the other coordinates of q (z order): the description's guess.
void linkage_branch_start(const MultibodySystem& sys, std::vector<double>& q);
// eta of a state (the inverse of complete_eq18's free part).
Eq18Vector eq18_of_state(const CoupledGaitModel& model, const std::vector<double>& y);

}  // namespace gait
