// The prosthetic leg's length and its fit to a person (MODEL.md "Body parameters": l_s2 makes the
// prosthetic hip-to-ankle length at full extension equal the healthy one; "Analyses in the paper",
// item 1, step a: the segment lengths scaled to the subject). A prosthetist fits the leg length by
// the socket and the pylon; the knee mechanism between them keeps its geometry. The matching is
// one factor f on the socket (l_t2, c_t2) and the pylon (l_s2, c_s2) of a prosthesis description
// (the four-bar or the single-axis knee), so that the straight leg (knee angle 0, the closure
// solved) reaches the target depth from the hip to the ankle.
#pragma once
#include <array>

#include "runtime/mechanics/multibody.hpp"

namespace gait {

// The socket and pylon parameters the leg-length factor scales, in this order (lengths [m]).
const std::array<const char*, 4>& prosthetic_leg_length_parameters();

// Straight-leg (knee angle 0) depth [m] below the hip, at socket angle a2 [rad], of the ankle
// (`sole` false) or of the lower of heel and toe with the foot at `ankle_neutral` [rad] from the
// pylon (`sole` true); the knee mechanism assembled. `system` must hold the prosthesis' x, y, a2,
// a22, b2 (a prosthesis description alone, or the coupled system). Throws std::runtime_error when
// the mechanism does not assemble.
double straight_leg_depth(const MultibodySystem& system, double a2, bool sole = false, double ankle_neutral = 0);

// Sets l_t2, c_t2, l_s2, c_s2 of `system` to f times `base` (their values before any scaling, in
// the order of prosthetic_leg_length_parameters()).
void scale_prosthetic_leg(MultibodySystem& system, double f, const std::array<double, 4>& base);

// The factor f on the socket and pylon of `system` (from their present values) that makes the
// straight leg's hip-to-ankle depth equal `hip_to_ankle` [m]; leaves `system` scaled by it. The
// depth is affine in f (the linkage is not scaled), so Newton's iterations converge at once.
double match_prosthetic_leg_length(MultibodySystem& system, double hip_to_ankle);

}  // namespace gait
