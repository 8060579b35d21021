#include "runtime/walker/walk_driver.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace gait {


std::vector<double> state_of_row(const CoupledGaitModel& model, const std::vector<double>& row) {
  const ConstrainedDynamics& dyn = model.dynamics();
  const int n = model.system().n_coords(), nf = dyn.n_free();
  std::vector<double> y(dyn.state_size());
  for (int a = 0; a < nf; ++a) {
    y[a] = row[1 + dyn.free_coords()[a]];
    y[nf + a] = row[1 + n + dyn.free_coords()[a]];
  }
  const int off = static_cast<int>(row.size()) - dyn.n_internal();
  for (int i = 0; i < dyn.n_internal(); ++i) y[2 * nf + i] = row[off + i];
  return y;
}

namespace {

// Appends chunk r to the walk m: its trajectory rows (the first one dropped when it repeats m's
// last time), its events, its counters; its end state and outcome replace m's.
void append_chunk(SimulationResult& m, SimulationResult& r) {
  if (m.trajectory.names.empty()) m.trajectory.names = r.trajectory.names;
  for (std::size_t i = 0; i < r.trajectory.rows.size(); ++i) {
    if (i == 0 && !m.trajectory.rows.empty() && m.trajectory.rows.back()[0] == r.trajectory.rows[0][0]) continue;
    m.trajectory.rows.push_back(std::move(r.trajectory.rows[i]));
  }
  m.events.insert(m.events.end(), r.events.begin(), r.events.end());
  m.stats.steps += r.stats.steps;
  m.stats.rhs_evals += r.stats.rhs_evals;
  m.stats.jac_evals += r.stats.jac_evals;
  m.stats.newton_iters += r.stats.newton_iters;
  m.stats.error_test_fails += r.stats.error_test_fails;
  m.stats.newton_conv_fails += r.stats.newton_conv_fails;
  m.stats.linear_setups += r.stats.linear_setups;
  m.stats.root_evals += r.stats.root_evals;
  m.stats.jac_rhs_evals += r.stats.jac_rhs_evals;
  m.stats.root_restarts += r.stats.root_restarts;
  m.stats.linear_solver = r.stats.linear_solver;
  m.t_end = r.t_end;
  m.y_end = r.y_end;
  m.outcome = r.outcome;
  m.message = r.message;
}

// The walk cut at the end of its stride number `strides` (w.gait has at least that many): the
// trajectory, events and steps after it dropped, the end state the row recorded at its event.
void cut_at_last_stride(const CoupledGaitModel& model, int strides, WalkResult& w) {
  SimulationResult& m = w.run;
  w.gait.strides.resize(strides);
  const double t_cut = w.gait.strides.back().t_end;
  while (!m.trajectory.rows.empty() && m.trajectory.rows.back()[0] > t_cut) m.trajectory.rows.pop_back();
  while (!m.events.empty() && m.events.back().t > t_cut) m.events.pop_back();
  while (!w.gait.steps.empty() && w.gait.steps.back().t > t_cut) w.gait.steps.pop_back();
  if (!m.trajectory.rows.empty() && m.trajectory.rows.back()[0] == t_cut) {
    m.y_end = state_of_row(model, m.trajectory.rows.back());
    m.t_end = t_cut;
  }
  w.outcome = Outcome::completed;
  m.outcome = Outcome::completed;
}

// After a chunk that ended at r's end without completing the walk: whether the walk stops there
// (the chunk failed, no stride for max_stride_time, or the time limit), with w's outcome and
// message set.
bool walk_ends(const CoupledGaitModel& model, const SimulationResult& r, const WalkSettings& settings, WalkResult& w) {
  if (!r.ok()) {
    w.outcome = r.outcome;
    w.message = r.message;
    return true;
  }
  // Stalled: no complete stride for max_stride_time (standing, shuffling, or one foot never
  // leaving the ground while the other steps).
  const double last_stride = w.gait.strides.empty() ? 0.0 : w.gait.strides.back().t_end;
  if (r.t_end - last_stride > settings.max_stride_time) {
    std::ostringstream os;
    os << "stalled: no complete stride for " << settings.max_stride_time << " s (last ended at t = " << last_stride
       << " s, now " << r.t_end << " s, hip at x = " << r.y_end[model.y_index("x")]
       << " m, y = " << r.y_end[model.y_index("y")] << " m)";
    w.outcome = Outcome::stalled;
    w.message = os.str();
    return true;
  }
  if (settings.max_time > 0 && r.t_end >= settings.max_time - 1e-9) {
    w.outcome = Outcome::time_limit;
    w.message = "time limit of " + std::to_string(settings.max_time) + " s reached";
    return true;
  }
  return false;
}

}  // namespace

WalkResult simulate_walk(const CoupledGaitModel& model, const std::vector<double>& y0, int strides,
                         const WalkSettings& settings, const std::function<void(const WalkProgress&)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const ConstrainedDynamics& dyn = model.dynamics();
  Simulator sim(dyn, model.solver_options());
  add_gait_events(sim, model);
  WalkResult w;
  double t = 0;
  std::vector<double> y = y0;
  while (true) {
    double t_stop = std::floor(t / settings.chunk + 1e-9) * settings.chunk + settings.chunk;
    if (settings.max_time > 0) t_stop = std::min(t_stop, settings.max_time);
    SimulationResult r = sim.run(t, y, t_stop, settings.output_dt);
    append_chunk(w.run, r);
    w.gait = detect_steps(model, w.run, y0, 0.0, settings);
    if (static_cast<int>(w.gait.strides.size()) >= strides) {
      cut_at_last_stride(model, strides, w);
      break;
    }
    if (walk_ends(model, r, settings, w)) break;
    if (progress)
      progress({r.t_end, static_cast<int>(w.gait.strides.size()), r.y_end[model.y_index("x")],
                r.y_end[model.y_index("y")]});
    t = r.t_end;
    y = r.y_end;
  }
  w.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return w;
}

}  // namespace gait
