#include "runtime/presentation/stick_figure.hpp"

#include <algorithm>

namespace gait {

namespace {

bool has_trunk(const MultibodySystem& sys) {
  for (const Subsystem& s : sys.subsystems())
    for (int b = 0; b < s.model->n_bodies; ++b)
      if (std::string(s.model->body_names[b]) == "trunk") return true;
  return false;
}

}  // namespace

StickFigure::StickFigure(const MultibodySystem& system) {
  auto index = [&](const std::string& p) {
    const auto it = std::find(points_.begin(), points_.end(), p);
    if (it != points_.end()) return static_cast<int>(it - points_.begin());
    points_.push_back(p);
    model_point_.push_back(p == kTrunkTop ? -1 : system.point(p));
    return static_cast<int>(points_.size()) - 1;
  };
  // One limb per subsystem, drawn as its description's `drawing` says.
  for (const Subsystem& sub : system.subsystems()) {
    const ModelDescriptor& m = *sub.model;
    if (m.n_segments == 0) continue;
    StickLimb limb{m.n_bodies > 0 ? m.body_subsystems[0] : m.name, {}, {}};
    for (int s = 0; s < m.n_segments; ++s)
      limb.segments.push_back({index(m.segment_points[2 * s]), index(m.segment_points[2 * s + 1])});
    for (int f = 0; f < m.n_foot_points; ++f) limb.foot.push_back(m.foot_points[f]);
    limbs_.push_back(limb);
  }
  if (has_trunk(system)) {
    hip_ = system.point("H");
    limbs_.push_back({"trunk", {{index("H"), index(kTrunkTop)}}, {}});
  }
  if (limbs_.empty()) throw ParameterError("no subsystem of the model has a drawing (its description's 'drawing' section) or a trunk");
}

int StickFigure::point(const std::string& name) const {
  const auto it = std::find(points_.begin(), points_.end(), name);
  if (it == points_.end()) throw ParameterError("the stick figure has no point '" + name + "'");
  return static_cast<int>(it - points_.begin());
}

std::vector<double> StickFigure::positions(const Kinematics& k) const {
  std::vector<double> xy(2 * points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int p = model_point_[i];
    if (p >= 0) {
      xy[2 * i] = k.r[2 * p], xy[2 * i + 1] = k.r[2 * p + 1];
    } else {  // the trunk's stroke, up from the hip
      xy[2 * i] = k.r[2 * hip_], xy[2 * i + 1] = k.r[2 * hip_ + 1] + kTrunkStroke;
    }
  }
  return xy;
}

std::vector<ContactColumns> contact_columns(const StickFigure& figure, const Trajectory& tr) {
  std::vector<ContactColumns> out;
  for (const StickLimb& limb : figure.limbs())
    for (const std::string& p : limb.foot)
      if (tr.has_column(p + "_normal") && tr.has_column(p + "_friction"))
        out.push_back({limb.name, p, tr.column(p + "_normal"), tr.column(p + "_friction")});
  return out;
}

}  // namespace gait
