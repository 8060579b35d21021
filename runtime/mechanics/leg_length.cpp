#include "runtime/mechanics/leg_length.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/mechanics/assembly.hpp"
#include "runtime/mechanics/constrained_dynamics.hpp"

namespace gait {

const std::array<const char*, 4>& prosthetic_leg_length_parameters() {
  static const std::array<const char*, 4> names = {"l_t2", "c_t2", "l_s2", "c_s2"};
  return names;
}

double straight_leg_depth(const MultibodySystem& sys, double a2, bool sole, double ankle_neutral) {
  ConstrainedDynamics dyn(sys, {});
  std::vector<double> y(dyn.state_size(), 0.0);
  y[sys.coord("y")] = 1.0;
  y[sys.coord("a2")] = a2;
  y[sys.coord("a22")] = a2;
  y[sys.coord("b2")] = a2 + ankle_neutral;  // ankle angle b2 - a22 at neutral
  if (!assemble(dyn, 0, y.data(), 1e-13))
    throw std::runtime_error("the knee mechanism does not assemble for a straight leg at thigh angle " + std::to_string(a2));
  DynamicsWorkspace work(dyn);
  const Kinematics& k = dyn.evaluate(work, 0, y.data());
  const FootPoints foot = feet(sys).back();  // the prosthetic foot
  const int ankle = sys.point("ankle2"), heel = sys.point(foot.heel), toe = sys.point(foot.toe);
  if (!sole) return 1.0 - k.r[2 * ankle + 1];
  return 1.0 - std::min(k.r[2 * heel + 1], k.r[2 * toe + 1]);
}

void scale_prosthetic_leg(MultibodySystem& sys, double f, const std::array<double, 4>& base) {
  const auto& names = prosthetic_leg_length_parameters();
  for (std::size_t i = 0; i < names.size(); ++i) sys.set_parameter(names[i], base[i] * f, "m");
}

double match_prosthetic_leg_length(MultibodySystem& sys, double target) {
  if (!(target > 0)) throw std::invalid_argument("match_prosthetic_leg_length: the hip-to-ankle length must be positive");
  std::array<double, 4> base{};
  const auto& names = prosthetic_leg_length_parameters();
  for (std::size_t i = 0; i < names.size(); ++i) base[i] = sys.parameter(names[i]);
  double f = 1.0;
  for (int it = 0; it < 8; ++it) {  // depth is affine in f (the linkage is not scaled)
    scale_prosthetic_leg(sys, f, base);
    const double d1 = straight_leg_depth(sys, 0.0);
    scale_prosthetic_leg(sys, f + 1e-3, base);
    const double d2 = straight_leg_depth(sys, 0.0);
    f += (target - d1) / ((d2 - d1) / 1e-3);
  }
  scale_prosthetic_leg(sys, f, base);
  return f;
}

}  // namespace gait
