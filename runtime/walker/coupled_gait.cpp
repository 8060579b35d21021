#include "runtime/walker/coupled_gait.hpp"

#include "runtime/mechanics/assembly.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>


namespace gait {

using gait_generated::find_model;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kContactPoints = {"heel1", "toe1", "heel2", "toe2"};
}  // namespace

const std::array<const char*, 10>& eq18_names() {
  static const std::array<const char*, 10> names = {"a1",  "a2",  "knee1",  "knee2",  "b1",
                                                    "da1", "da2", "dknee1", "dknee2", "db1"};
  return names;
}

const std::vector<std::string>& coupled_coordinate_order() {
  static const std::vector<std::string> order = {"x", "y", "a1", "a2", "a11", "b1", "a22", "thA", "thB", "b2"};
  return order;
}

WalkSettings WalkSettings::from(const ParameterSet& s) {
  WalkSettings w;
  w.contact_force_scale = s.get_positive("contact_force_scale", "N");
  w.cpg_phase = check_range(s.source() + ": parameter 'cpg_initial_phase'", s.get("cpg_initial_phase", "1"), 0, 0.999999);
  w.min_swing_time = s.get_nonnegative("min_swing_time", "s");
  w.min_step_reach = s.get("min_step_reach", "m");
  w.max_stride_time = s.get_positive("max_stride_time", "s");
  w.min_stride_length = s.get_nonnegative("min_stride_length", "m");
  w.max_initial_penetration = s.get_nonnegative("max_initial_penetration", "m");
  w.output_dt = s.get_nonnegative("output_dt", "s");
  w.chunk = s.get_positive("chunk", "s");
  return w;
}

// ---- the model ----------------------------------------------------------------------------------

CoupledGaitModel::CoupledGaitModel(const CoupledGaitOptions& o) {
  params_dir_ = o.params_dir.empty() ? default_params_dir() : o.params_dir;
  // z: the healthy subsystem's coordinates, then the prosthesis' new ones (the four-bar:
  // coupled_coordinate_order()).
  const ModelDescriptor* prosthesis_model = find_model(o.prosthesis_model.c_str());
  if (!is_prosthesis_model(prosthesis_model))
    throw ParameterError("--model '" + o.prosthesis_model + "' is not a generated prosthesis model (a description " +
                         "with a knee_fit section); known: " + prosthesis_model_names());
  system_ = std::make_unique<MultibodySystem>(std::vector<const ModelDescriptor*>{find_model("healthy"), prosthesis_model});
  contact_ = ContactParameters::from(o.contact_parameters ? *o.contact_parameters : load_params(params_dir_, "contact.yaml"));
  walk_ = o.walk_settings ? *o.walk_settings : WalkSettings::from(load_params(params_dir_, "walk.yaml"));
  solver_ = o.solver_options ? *o.solver_options : SolverOptions::from(load_params(params_dir_, "solver.yaml"));

  const ParameterSet prosthesis = load_params(params_dir_, o.prosthesis_model + ".yaml");
  system_->apply_parameters(prosthesis);  // its description parameters (the cylinder's mounts), as the driven prosthesis does
  ForceList forces = ground_contacts(*system_, kContactPoints, contact_);
  for (auto& f : prosthesis_passive_elements(*system_, prosthesis, o.hydraulic_stiffness, o.hydraulic_damping))
    forces.push_back(f);
  if (o.healthy_joint_limits)
    for (auto& f : healthy_joint_limits(*system_, load_params(params_dir_, "healthy_joints.yaml"))) forces.push_back(f);
  if (o.cpg_drive) {
    CpgDriveOptions d;
    d.contact = contact_;
    d.contact_force_scale = walk_.contact_force_scale;
    drive_ = std::make_shared<CpgJointDrive>(
        *system_,
        o.cpg_parameters ? MatsuokaCpg::from_params(*o.cpg_parameters) : MatsuokaCpg::from_file(params_dir_ + "/" + o.cpg_file),
        d);
    forces.push_back(drive_);
    // The CPG starts on its own limit cycle at the walking phase (params/walk.yaml), so that
    // complete_eq18(model, eta) without an explicit CPG state starts a walk, not a transient.
    drive_->set_initial_state(drive_->limit_cycle_state(walk_.cpg_phase));
  }
  if (o.extra_forces)
    for (auto& f : o.extra_forces(*system_)) forces.push_back(f);
  dynamics_ = std::make_unique<ConstrainedDynamics>(*system_, forces, PrescribedMotion{}, solver_.stabilisation);
}

void CoupledGaitModel::set_cpg_initial_state(const std::vector<double>& s) {
  if (!drive_) throw std::logic_error("model has no CPG drive");
  drive_->set_initial_state(s);
}

double CoupledGaitModel::total_mass() const {
  double m = 0;
  std::vector<std::string> seen;
  for (const auto& sub : system_->subsystems())
    for (int k = 0; k < sub.model->n_params; ++k) {
      if (std::string(sub.model->param_units[k]) != "kg") continue;
      if (std::find(seen.begin(), seen.end(), sub.model->param_names[k]) != seen.end()) continue;
      seen.push_back(sub.model->param_names[k]);
      m += sub.params[k];
    }
  return m;
}

int CoupledGaitModel::y_index(const std::string& coord) const {
  const int z = system_->coord(coord);
  const auto& f = dynamics_->free_coords();
  return static_cast<int>(std::find(f.begin(), f.end(), z) - f.begin());
}

std::vector<std::string> CoupledGaitModel::state_names() const {
  std::vector<std::string> names;
  for (const std::string prefix : {"", "d"})
    for (int z : dynamics_->free_coords()) names.push_back(prefix + system_->coord_names()[z]);
  const std::vector<std::string> cpg = drive_ ? cpg_state_names() : std::vector<std::string>{};
  for (int i = 0; i < dynamics_->n_internal(); ++i)
    names.push_back(i < static_cast<int>(cpg.size()) ? cpg[i] : "internal" + std::to_string(i));
  return names;
}

// ---- Eq. (18) -------------------------------------------------------------------------------------

void linkage_branch_start(const MultibodySystem& sys, std::vector<double>& q) {
  // The description's guess (models/prosthesis.yaml assembly): the working assembly near the
  // straight knee, rotated with the thigh and shank; Newton on the closure converges from here.
  assembly_guess(sys, q.data());
}


Completion complete_eq18(const CoupledGaitModel& model, const Eq18Vector& eta, double tolerance,
                         const std::vector<double>& cpg_state) {
  const MultibodySystem& sys = model.system();
  const ConstrainedDynamics& dyn = model.dynamics();
  const int n = sys.n_coords(), nc = sys.n_constraints();
  Completion out;
  for (double v : eta)
    if (!std::isfinite(v)) {
      out.message = "eta has a non-finite entry";
      return out;
    }
  const std::vector<int> closure_unknowns = assembly_coordinates(sys);
  if (static_cast<int>(closure_unknowns.size()) != nc) {
    out.message = "the prosthesis description's assembly fixes " + std::to_string(closure_unknowns.size()) +
                  " coordinates for " + std::to_string(nc) + " closure rows";
    return out;
  }
  const int ix = sys.coord("x"), iy = sys.coord("y"), ia1 = sys.coord("a1"), ia2 = sys.coord("a2"),
            ia11 = sys.coord("a11"), ib1 = sys.coord("b1"), ia22 = sys.coord("a22"), ib2 = sys.coord("b2");
  const int ptoe1 = sys.point("toe1"), pheel2 = sys.point("heel2");
  std::vector<double> q(n, 0.0), qd(n, 0.0);
  q[ia1] = eta[0];
  q[ia2] = eta[1];
  q[ia11] = eta[0] - eta[2];
  q[ia22] = eta[1] - eta[3];
  q[ib1] = eta[4];
  qd[ia1] = eta[5];
  qd[ia2] = eta[6];
  qd[ia11] = eta[5] - eta[7];
  qd[ia22] = eta[6] - eta[8];
  qd[ib1] = eta[9];
  // Start: hip above the toe by the closed form of section 3.3, linkage on its working branch
  // rotated with the thigh, prosthetic foot perpendicular to the pylon.
  const double lt1 = sys.parameter("l_t1"), ls1 = sys.parameter("l_s1"), lf1 = sys.parameter("l_f1"),
               rf1 = sys.parameter("r_f1");
  q[ix] = -lf1 * (1 - rf1) * std::cos(q[ib1]) - ls1 * std::sin(q[ia11]) - lt1 * std::sin(q[ia1]);
  q[iy] = -lf1 * (1 - rf1) * std::sin(q[ib1]) + ls1 * std::cos(q[ia11]) + lt1 * std::cos(q[ia1]);
  linkage_branch_start(sys, q);
  q[ib2] = q[ia22];

  // Unknowns: the hip position and the prosthetic foot angle, then the closure's (the
  // description's assembly unknowns, none for a single-axis knee). Rows: toe1 at the origin, heel2
  // on the ground, then the closure.
  std::vector<int> unknown = {ix, iy, ib2};
  unknown.insert(unknown.end(), closure_unknowns.begin(), closure_unknowns.end());
  const int m = static_cast<int>(unknown.size());
  Kinematics k = sys.make_workspace();
  auto residual = [&](double* F) {
    F[0] = k.r[2 * ptoe1];
    F[1] = k.r[2 * ptoe1 + 1];
    F[2] = k.r[2 * pheel2 + 1];
    for (int r = 0; r < nc; ++r) F[3 + r] = k.xi[r];
  };
  // Row r of the m constraint gradients with respect to z coordinate i.
  auto grad = [&](int r, int i) {
    switch (r) {
      case 0: return k.J[(2 * ptoe1) * n + i];
      case 1: return k.J[(2 * ptoe1 + 1) * n + i];
      case 2: return k.J[(2 * pheel2 + 1) * n + i];
      default: return k.Phi(r - 3, i);
    }
  };
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3 + kMaxConstraints, 3 + kMaxConstraints>;
  using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 + kMaxConstraints, 1>;
  Square A(m, m);
  Column F(m);
  double worst = 0;
  bool converged = false;
  for (int it = 0; it < 50; ++it) {
    sys.evaluate(q.data(), qd.data(), k);
    residual(F.data());
    worst = F.lpNorm<Eigen::Infinity>();
    out.iterations = it;
    if (worst < tolerance) {
      converged = true;
      break;
    }
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) A(r, c) = grad(r, unknown[c]);
    Column dq = A.fullPivLu().solve(-F);
    // Damped: no angle (every unknown but x, y) moves more than 0.2 rad per iteration.
    const double biggest = dq.tail(m - 2).lpNorm<Eigen::Infinity>();
    if (biggest > 0.2) dq *= 0.2 / biggest;
    for (int c = 0; c < m; ++c) q[unknown[c]] += dq[c];
  }
  out.position_residual = worst;
  if (!converged) {
    std::ostringstream os;
    os << "Eq. (18) completion: Newton did not converge (residual " << worst << " after 50 iterations)";
    out.message = os.str();
    return out;
  }
  if (!on_assembly_branch(sys, q.data())) {
    out.message = "Eq. (18) completion landed on the wrong assembly branch of the knee (the four-bar: D above A)";
    return out;
  }

  out.lowest_height = 0;
  for (const auto& p : kContactPoints) {
    const double h = k.r[2 * sys.point(p) + 1];
    if (h < out.lowest_height) out.lowest_height = h, out.lowest_point = p;
  }
  if (-out.lowest_height > model.walk_settings().max_initial_penetration) {
    std::ostringstream os;
    os << "Eq. (18) completion: " << out.lowest_point << " is " << -out.lowest_height * 1000
       << " mm below the ground (more than max_initial_penetration = " << model.walk_settings().max_initial_penetration * 1000
       << " mm); the foot is tilted through the ground";
    out.message = os.str();
    return out;
  }
  // Rates: the same five rows, linear in qd.
  for (int i : unknown) qd[i] = 0;
  sys.evaluate(q.data(), qd.data(), k);
  Column b(m);
  for (int r = 0; r < m; ++r) {
    double s = 0;
    for (int i = 0; i < n; ++i) s += grad(r, i) * qd[i];
    b[r] = -s;
    for (int c = 0; c < m; ++c) A(r, c) = grad(r, unknown[c]);
  }
  Eigen::FullPivLU<Square> lu(A);
  if (!lu.isInvertible()) {
    out.message = "Eq. (18) completion: the velocity equations are singular (locked linkage?)";
    return out;
  }
  const Column v = lu.solve(b);
  for (int c = 0; c < m; ++c) qd[unknown[c]] = v[c];
  sys.evaluate(q.data(), qd.data(), k);
  double vres = 0;
  for (int r = 0; r < m; ++r) {
    double s = 0;
    for (int i = 0; i < n; ++i) s += grad(r, i) * qd[i];
    vres = std::max(vres, std::abs(s));
  }
  out.velocity_residual = vres;

  out.y.assign(dyn.state_size(), 0.0);
  const int nf = dyn.n_free();
  for (int a = 0; a < nf; ++a) {
    out.y[a] = q[dyn.free_coords()[a]];
    out.y[nf + a] = qd[dyn.free_coords()[a]];
  }
  if (dyn.n_internal() > 0) {
    if (!cpg_state.empty()) {
      if (static_cast<int>(cpg_state.size()) != dyn.n_internal()) {
        out.message = "CPG state has " + std::to_string(cpg_state.size()) + " values, the model " +
                      std::to_string(dyn.n_internal());
        return out;
      }
      std::copy(cpg_state.begin(), cpg_state.end(), out.y.begin() + 2 * nf);
    } else {
      dyn.initial_internal_state(out.y.data());
    }
  }
  out.ok = true;
  return out;
}

Eq18Vector eq18_of_state(const CoupledGaitModel& model, const std::vector<double>& y) {
  const int nf = model.dynamics().n_free();
  auto q = [&](const char* c) { return y[model.y_index(c)]; };
  auto qd = [&](const char* c) { return y[nf + model.y_index(c)]; };
  return {q("a1"),  q("a2"),  q("a1") - q("a11"),   q("a2") - q("a22"),   q("b1"),
          qd("a1"), qd("a2"), qd("a1") - qd("a11"), qd("a2") - qd("a22"), qd("b1")};
}

// ---- steps ------------------------------------------------------------------------------------

void add_gait_events(Simulator& sim) {
  const MultibodySystem& sys = sim.dynamics().system();
  for (const auto& p : kContactPoints) {
    sim.add_event({"strike:" + p, EventSpec::Kind::point_height, sys.point(p), kContactEventLevel, -1, false});
    sim.add_event({"lift:" + p, EventSpec::Kind::point_height, sys.point(p), kContactEventLevel, +1, false});
  }
  sim.add_fall_event();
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
  const Kinematics& k = model.dynamics().evaluate(t0, y0.data());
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
  // Point p of foot f: 0 heel, 1 toe.
  const std::string names[2][2] = {{"heel1", "toe1"}, {"heel2", "toe2"}};
  bool down[2][2];
  double airborne_since[2];
  for (int f = 0; f < 2; ++f) {
    for (int p = 0; p < 2; ++p) down[f][p] = k.r[2 * sys.point(names[f][p]) + 1] <= kContactEventLevel;
    airborne_since[f] = (!down[f][0] && !down[f][1]) ? t0 : kNaN;
  }
  GaitSteps g;
  g.steps.push_back({1, t0, "heel2", hip_x(t0)});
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

// ---- walk driver ---------------------------------------------------------------------------------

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

WalkResult simulate_walk(const CoupledGaitModel& model, const std::vector<double>& y0, int strides,
                         const WalkSettings& settings, const std::function<void(const WalkProgress&)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const ConstrainedDynamics& dyn = model.dynamics();
  Simulator sim(dyn, model.solver_options());
  add_gait_events(sim);
  WalkResult w;
  SimulationResult& m = w.run;
  double t = 0;
  std::vector<double> y = y0;
  while (true) {
    double t_stop = std::floor(t / settings.chunk + 1e-9) * settings.chunk + settings.chunk;
    if (settings.max_time > 0) t_stop = std::min(t_stop, settings.max_time);
    SimulationResult r = sim.run(t, y, t_stop, settings.output_dt);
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
    m.stats.root_evals += r.stats.root_evals;
    m.stats.jac_rhs_evals += r.stats.jac_rhs_evals;
    m.stats.root_restarts += r.stats.root_restarts;
    m.stats.linear_solver = r.stats.linear_solver;
    m.t_end = r.t_end;
    m.y_end = r.y_end;
    m.outcome = r.outcome;
    m.message = r.message;
    w.gait = detect_steps(model, m, y0, 0.0, settings);
    if (static_cast<int>(w.gait.strides.size()) >= strides) {
      w.gait.strides.resize(strides);
      const double t_cut = w.gait.strides.back().t_end;
      // Cut at the end of the last stride; the state there (the row recorded at its event).
      while (!m.trajectory.rows.empty() && m.trajectory.rows.back()[0] > t_cut) m.trajectory.rows.pop_back();
      while (!m.events.empty() && m.events.back().t > t_cut) m.events.pop_back();
      while (!w.gait.steps.empty() && w.gait.steps.back().t > t_cut) w.gait.steps.pop_back();
      if (!m.trajectory.rows.empty() && m.trajectory.rows.back()[0] == t_cut) {
        m.y_end = state_of_row(model, m.trajectory.rows.back());
        m.t_end = t_cut;
      }
      w.outcome = Outcome::completed;
      m.outcome = Outcome::completed;
      break;
    }
    if (!r.ok()) {
      w.outcome = r.outcome;
      w.message = r.message;
      break;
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
      break;
    }
    if (settings.max_time > 0 && r.t_end >= settings.max_time - 1e-9) {
      w.outcome = Outcome::time_limit;
      w.message = "time limit of " + std::to_string(settings.max_time) + " s reached";
      break;
    }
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
