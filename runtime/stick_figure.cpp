#include "runtime/stick_figure.hpp"

#include <algorithm>

namespace gait {

namespace {

struct LimbSpec {
  const char* name;
  std::vector<std::pair<const char*, const char*>> segments;
  std::vector<std::string> foot;
};

// healthy.yaml and prosthesis.yaml: the healthy thigh, shank and foot (the ankle lies on the
// heel-toe line); the socket, the four-bar (A-B, A-D, B-C, C-D; C drawn where link BC ends),
// the pylon from D and the foot.
const std::vector<LimbSpec>& limb_specs() {
  static const std::vector<LimbSpec> specs = {
      {"healthy", {{"H", "knee1"}, {"knee1", "ankle1"}, {"heel1", "toe1"}}, {"heel1", "toe1"}},
      {"prosthesis",
       {{"H", "A"}, {"A", "B"}, {"A", "D"}, {"B", "C_via_B"}, {"C_via_B", "D"}, {"D", "ankle2"}, {"heel2", "toe2"}},
       {"heel2", "toe2"}},
  };
  return specs;
}

bool has_trunk(const MultibodySystem& sys) {
  for (const Subsystem& s : sys.subsystems())
    for (int b = 0; b < s.model->n_bodies; ++b)
      if (std::string(s.model->body_names[b]) == "trunk") return true;
  return false;
}

}  // namespace

StickFigure::StickFigure(const MultibodySystem& system) {
  const std::vector<std::string>& names = system.point_names();
  auto has = [&](const std::string& p) { return std::find(names.begin(), names.end(), p) != names.end(); };
  auto index = [&](const std::string& p) {
    const auto it = std::find(points_.begin(), points_.end(), p);
    if (it != points_.end()) return static_cast<int>(it - points_.begin());
    points_.push_back(p);
    model_point_.push_back(p == kTrunkTop ? -1 : system.point(p));
    return static_cast<int>(points_.size()) - 1;
  };
  for (const LimbSpec& spec : limb_specs()) {
    const bool complete = std::all_of(spec.segments.begin(), spec.segments.end(),
                                      [&](const auto& s) { return has(s.first) && has(s.second); });
    if (!complete) continue;
    StickLimb limb{spec.name, {}, spec.foot};
    for (const auto& [a, b] : spec.segments) limb.segments.push_back({index(a), index(b)});
    limbs_.push_back(limb);
  }
  if (has_trunk(system)) {
    hip_ = system.point("H");
    limbs_.push_back({"trunk", {{index("H"), index(kTrunkTop)}}, {}});
  }
  if (limbs_.empty()) throw ParameterError("the model has none of the stick figure's limbs (healthy leg, prosthesis, trunk)");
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
