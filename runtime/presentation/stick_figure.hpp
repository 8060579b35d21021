// The walking models as drawn: one limb per subsystem, joining the named points its description's
// `drawing` section lists, with its foot's ground-contact points; a trunk stroke when the model
// has the body "trunk". Used by the snapshots (walk), the animation page and the
// ground-reaction files (one centre of pressure per foot).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "runtime/mechanics/multibody.hpp"
#include "runtime/integration/simulator.hpp"

namespace gait {

struct StickLimb {
  std::string name;                           // "healthy", "prosthesis", "trunk"
  std::vector<std::pair<int, int>> segments;  // joined points, indices into StickFigure::points()
  std::vector<std::string> foot;              // the foot's ground-contact points (model point names)
};

class StickFigure {
 public:
  // The trunk is a point mass at H (healthy.yaml); it is drawn as a vertical stroke this long.
  static constexpr double kTrunkStroke = 0.45;  // m
  static constexpr const char* kTrunkTop = "trunk_top";

  // The limbs of the subsystems with a drawing; the trunk when the model has the body "trunk".
  explicit StickFigure(const MultibodySystem& system);

  // The drawn points: model points, then kTrunkTop when the trunk is drawn.
  const std::vector<std::string>& points() const { return points_; }
  const std::vector<StickLimb>& limbs() const { return limbs_; }
  // Index of a drawn point by name; throws ParameterError naming it.
  int point(const std::string& name) const;
  // x, y of every drawn point (2 per point, in points() order) from k.r (point_positions filled).
  std::vector<double> positions(const Kinematics& k) const;

 private:
  std::vector<std::string> points_;
  std::vector<int> model_point_;  // (points) index in the system, -1 for kTrunkTop
  int hip_ = -1;                  // model index of H (the trunk's base)
  std::vector<StickLimb> limbs_;
};

// A foot's contact point whose ground force a trajectory reports (<point>_normal, <point>_friction).
struct ContactColumns {
  std::string limb;      // the StickLimb's name
  std::string point;     // the model point
  int normal, friction;  // trajectory columns
};
// The figure's foot contact points that `trajectory` reports, limb by limb in the figure's order
// (the animation page's arrows, the OpenSim ground reactions).
std::vector<ContactColumns> contact_columns(const StickFigure& figure, const Trajectory& trajectory);

}  // namespace gait
