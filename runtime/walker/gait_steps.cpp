#include "runtime/walker/gait_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gait {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace


void add_gait_events(Simulator& sim, const CoupledGaitModel& model) {
  const MultibodySystem& sys = sim.dynamics().system();
  for (const auto& p : foot_contact_points(sys)) {
    sim.add_event({"strike:" + p, EventSpec::Kind::point_height, sys.point(p), kContactEventLevel, -1, false});
    sim.add_event({"lift:" + p, EventSpec::Kind::point_height, sys.point(p), kContactEventLevel, +1, false});
  }
  sim.add_event(model.fall_event());
}

namespace {
// Hip x at time t from the trajectory (exact row at events, else linear interpolation).
double hip_x_at(const Trajectory& tr, int cx, double t) {
  if (tr.rows.empty()) return kNaN;
  auto it = std::lower_bound(tr.rows.begin(), tr.rows.end(), t,
                             [](const std::vector<double>& r, double v) { return r[0] < v; });
  if (it == tr.rows.end()) return tr.rows.back()[cx];
  if (it->at(0) == t || it == tr.rows.begin()) return (*it)[cx];
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double w = (t - a[0]) / (b[0] - a[0]);
  return a[cx] + w * (b[cx] - a[cx]);
}
}  // namespace

GaitSteps detect_steps(const CoupledGaitModel& model, const SimulationResult& run, const std::vector<double>& y0,
                       double t0, const WalkSettings& settings) {
  const double min_swing_time = settings.min_swing_time, min_stride_length = settings.min_stride_length;
  const MultibodySystem& sys = model.system();
  DynamicsWorkspace work(model.dynamics());
  const Kinematics& k = model.dynamics().evaluate(work, t0, y0.data());
  const int cx = run.trajectory.rows.empty() ? -1 : run.trajectory.column("x");
  auto hip_x = [&](double t) { return cx < 0 ? kNaN : hip_x_at(run.trajectory, cx, t); };
  // How far point p is ahead of the hip at event time t (NaN without a row at t).
  Kinematics kw = sys.make_workspace();
  const int n = sys.n_coords(), H = sys.point("H");
  auto reach = [&](const std::string& p, double t) {
    if (cx < 0) return kNaN;
    const auto& rows = run.trajectory.rows;
    auto it = std::lower_bound(rows.begin(), rows.end(), t, [](const std::vector<double>& r, double v) { return r[0] < v; });
    if (it == rows.end() || (*it)[0] != t) return kNaN;
    sys.evaluate(&(*it)[1], &(*it)[1 + n], kw);
    return kw.r[2 * sys.point(p)] - kw.r[2 * H];
  };
  // Point p of foot f (0 healthy, 1 prosthetic): 0 heel, 1 toe.
  const std::vector<FootPoints> both_feet = feet(sys);
  const std::string names[2][2] = {{both_feet[0].heel, both_feet[0].toe}, {both_feet[1].heel, both_feet[1].toe}};
  bool down[2][2];
  double airborne_since[2];
  for (int f = 0; f < 2; ++f) {
    for (int p = 0; p < 2; ++p) down[f][p] = k.r[2 * sys.point(names[f][p]) + 1] <= kContactEventLevel;
    airborne_since[f] = (!down[f][0] && !down[f][1]) ? t0 : kNaN;
  }
  GaitSteps g;
  g.steps.push_back({1, t0, both_feet[1].heel, hip_x(t0)});
  for (const Event& e : run.events) {
    const auto colon = e.name.find(':');
    if (colon == std::string::npos) continue;
    const std::string kind = e.name.substr(0, colon), point = e.name.substr(colon + 1);
    int foot = -1, which = -1;
    for (int f = 0; f < 2; ++f)
      for (int p = 0; p < 2; ++p)
        if (names[f][p] == point) foot = f, which = p;
    if (foot < 0) continue;
    const bool airborne = !down[foot][0] && !down[foot][1];
    if (kind == "strike") {
      if (airborne && e.t - airborne_since[foot] >= min_swing_time && !(reach(point, e.t) < settings.min_step_reach))
        g.steps.push_back({foot, e.t, point, hip_x(e.t)});
      down[foot][which] = true;
    } else if (kind == "lift") {
      down[foot][which] = false;
      if (!down[foot][0] && !down[foot][1]) airborne_since[foot] = e.t;
    }
  }
  // Strides: prosthetic step to prosthetic step with a healthy step between.
  const GaitStep* start = nullptr;
  bool healthy_between = false;
  for (const GaitStep& s : g.steps) {
    if (s.foot == 0) {
      healthy_between = true;
      continue;
    }
    if (start && healthy_between && !(s.hip_x - start->hip_x < min_stride_length)) {
      Stride st;
      st.t_start = start->t;
      st.t_end = s.t;
      st.duration = s.t - start->t;
      st.hip_x_start = start->hip_x;
      st.hip_x_end = s.hip_x;
      st.length = s.hip_x - start->hip_x;
      st.speed = st.length / st.duration;
      g.strides.push_back(st);
    }
    start = &s;
    healthy_between = false;
  }
  if (!g.strides.empty()) {
    double T = 0, L = 0;
    for (const auto& s : g.strides) T += s.duration, L += s.length;
    g.mean_stride_time = T / g.strides.size();
    g.mean_speed = L / T;
  }
  return g;
}

}  // namespace gait
