#include "runtime/walker/poincare_map.hpp"

#include "runtime/support/parallel_map.hpp"

#include "runtime/mechanics/assembly.hpp"

#include <cmath>

namespace gait {

Eigen::VectorXd to_vector(const Eq18Vector& eta) {
  Eigen::VectorXd v(10);
  for (int i = 0; i < 10; ++i) v[i] = eta[i];
  return v;
}

Eq18Vector to_eta(const Eigen::VectorXd& v) {
  Eq18Vector eta{};
  for (int i = 0; i < 10; ++i) eta[i] = v[i];
  return eta;
}

void paper_search_box(Eigen::VectorXd& lo, Eigen::VectorXd& hi) {
  const double d = M_PI / 180;
  lo.resize(10);
  hi.resize(10);
  // a1, a2, a1 - a11, a2 - a22, b1 [rad]; then their rates [rad/s] (section 3.3).
  lo << -20 * d, 20 * d, 0, 0, -10 * d, -1, -3, 0, 0, -1;
  hi << -10 * d, 30 * d, 10 * d, 10 * d, 0, 2, 0, 1, 1, 0;
}

namespace {
// Both maps' options (ParameterError naming the value).
const PoincareOptions& checked(const PoincareOptions& o) {
  check_range("Poincare min_time [s]", o.min_time, 0.0, 10.0);
  check_range("Poincare max_time [s]", o.max_time, o.min_time, 100.0);
  check_range("Poincare velocity_scale [s]", o.velocity_scale, 1e-6, 10.0);
  return o;
}
}  // namespace

PoincareMap::PoincareMap(PoincareOptions options)
    : options_(checked(options)), model_(std::make_shared<const CoupledGaitModel>(options_.model)) {}

Eigen::VectorXd PoincareMap::scales() const {
  Eigen::VectorXd s(10);
  for (int i = 0; i < 10; ++i) s[i] = i < 5 ? 1.0 : options_.velocity_scale;
  return s;
}

namespace {

// The coupled model simulated from (0, y0) to the next prosthetic heel strike: the downward
// crossing of heel2 through y = 0 that ends the prosthetic foot's swing (after toe-off, toe2
// rising with heel2 already in the air after `min_time`, and min_swing_time into the swing), so a
// bounce of the heel that just struck or a scuff early in the swing does not end the stride.
struct StrikeRun {
  Outcome outcome = Outcome::solver_failure;
  std::string message;
  double t = 0;            // s, time of the strike
  std::vector<double> y;   // state there (on G)
  double heel_height = 0;  // m, heel2 height at y
  // With start-state directions: d y / d y0 along each, carried to the strike (each run starts
  // from the last one's end; the flow is autonomous, so where the runs stop does not matter),
  // before the section's saltation.
  std::vector<std::vector<double>> directions;
};

// The section G's event: heel2 through y = 0, falling, ending the run.
EventSpec prosthetic_heel_strike_event(const MultibodySystem& sys) {
  const std::string heel = feet(sys)[1].heel;
  return {"heel_strike:" + heel, EventSpec::Kind::point_height, sys.point(heel), 0.0, -1, true};
}

StrikeRun next_prosthetic_heel_strike(const CoupledGaitModel& model, const std::vector<double>& y0,
                                      const PoincareOptions& options, const SolverOptions& solver,
                                      std::vector<std::vector<double>> directions = {}) {
  StrikeRun r;
  // Each run carries the directions on as start-state sensitivities.
  const auto run_from = [&](const Simulator& sim, double t0, const std::vector<double>& y, double t_end) {
    std::vector<SensitivitySpec> specs;
    for (std::vector<double>& d : directions) specs.push_back(SensitivitySpec::of_start_state(std::move(d)));
    SimulationResult run = sim.run(t0, y, t_end, 0.0, specs);
    directions = std::move(run.end_sensitivities);
    return run;
  };
  const MultibodySystem& sys = model.system();
  const FootPoints prosthetic_foot = feet(sys)[1];
  const int heel2 = sys.point(prosthetic_foot.heel), toe2 = sys.point(prosthetic_foot.toe);
  DynamicsWorkspace work(model.dynamics());
  const auto height = [&](const SimulationResult& run, int point) {
    return model.dynamics().evaluate(work, run.t_end, run.y_end.data()).r[2 * point + 1];
  };
  // A run's failure as the map's outcome; true when the run ended without reaching its target.
  const auto failed = [&](const SimulationResult& run, const std::string& phase) {
    if (run.ok()) return false;
    r.outcome = run.outcome == Outcome::fall ? Outcome::fall : Outcome::solver_failure;
    r.message = phase + ": " + run.message;
    return true;
  };
  const auto stalled = [&](const std::string& what) {
    r.outcome = Outcome::stalled;
    r.message = "no " + what + " within " + std::to_string(options.max_time) + " s";
    return r;
  };
  // 1. to toe-off: the first rising crossing of toe2 after min_time with heel2 already airborne;
  Simulator to_toe_off(model.dynamics(), solver);
  to_toe_off.add_event({"toe_off:toe2", EventSpec::Kind::point_height, toe2, kContactEventLevel, +1, true});
  to_toe_off.add_event(model.fall_event());
  SimulationResult run = run_from(to_toe_off, 0, y0, options.max_time);
  while (true) {
    if (failed(run, "before toe-off")) return r;
    if (run.outcome != Outcome::terminal_event) return stalled("prosthetic toe-off");
    if (run.t_end >= options.min_time && height(run, heel2) > kContactEventLevel) break;
    run = run_from(to_toe_off, run.t_end, run.y_end, options.max_time);
  }
  // 2. through the first min_swing_time of the swing (touches there are scuffs, not strikes);
  const double swing_from = run.t_end + model.walk_settings().min_swing_time;
  if (swing_from >= options.max_time) return stalled("prosthetic heel strike");
  Simulator swing(model.dynamics(), solver);
  swing.add_event(model.fall_event());
  run = run_from(swing, run.t_end, run.y_end, swing_from);
  if (failed(run, "in swing")) return r;
  // 3. to the heel strike: the downward crossing of heel2 through y = 0, which ends the run on G.
  Simulator strike(model.dynamics(), solver);
  strike.add_event(prosthetic_heel_strike_event(sys));
  strike.add_event(model.fall_event());
  run = run_from(strike, run.t_end, run.y_end, options.max_time);
  if (failed(run, "to heel strike")) return r;
  if (run.outcome != Outcome::terminal_event) return stalled("prosthetic heel strike");
  r.outcome = Outcome::completed;
  r.t = run.t_end;
  r.heel_height = height(run, heel2);
  r.y = std::move(run.y_end);
  r.directions = std::move(directions);
  return r;
}

}  // namespace

MapResult PoincareMap::operator()(const Eq18Vector& eta) const {
  MapResult r;
  for (double v : eta)
    if (!std::isfinite(v)) {
      r.message = "non-finite eta";
      return r;
    }
  const CoupledGaitModel& model = *model_;
  const Completion start = complete_eq18(model, eta);
  if (!start.ok) {
    r.message = "completion failed: " + start.message;
    return r;
  }
  const StrikeRun strike = next_prosthetic_heel_strike(model, start.y, options_, model.solver_options());
  r.outcome = strike.outcome;
  r.message = strike.message;
  if (strike.outcome != Outcome::completed) return r;
  r.heel_height = strike.heel_height;
  r.hip_advance = strike.y[model.y_index("x")] - start.y[model.y_index("x")];
  r.stride_time = strike.t;
  r.eta_next = eq18_of_state(model, strike.y);
  return r;
}

double PoincareMap::cost(const Eq18Vector& eta) const {
  const MapResult r = (*this)(eta);
  if (!r.ok()) return options_.failure_cost;
  const Eigen::VectorXd d = (to_vector(r.eta_next) - to_vector(eta)).cwiseProduct(scales());
  const double f = d.norm();
  return std::isfinite(f) ? f : options_.failure_cost;
}

// ---- StrideStateMap -------------------------------------------------------------------------

namespace {
const std::vector<std::string> kSectionPositions = {"a1", "a2", "a11", "b1", "a22", "b2"};
const std::vector<std::string> kSectionRates = {"x", "y", "a1", "a2", "a11", "b1", "a22", "b2"};
}  // namespace

StrideStateMap::StrideStateMap(PoincareOptions options)
    : options_(checked(options)), model_(std::make_shared<const CoupledGaitModel>(options_.model)) {
  const CoupledGaitModel& model = *model_;
  const int nf = model.dynamics().n_free();
  for (const auto& c : kSectionPositions) names_.push_back(c), y_of_s_.push_back(model.y_index(c));
  for (const auto& c : kSectionRates) names_.push_back("d" + c), y_of_s_.push_back(nf + model.y_index(c));
  n_positions_ = static_cast<int>(kSectionPositions.size());
  n_rates_ = static_cast<int>(kSectionRates.size());
  const std::vector<std::string> state = model.state_names();
  for (int i = 0; i < model.dynamics().n_internal(); ++i) names_.push_back(state[2 * nf + i]), y_of_s_.push_back(2 * nf + i);
  // The monodromy's tolerances are the walker's walking ones whatever the map's: sensitivities
  // need no map smooth in its start, and at the committed gait they give the largest multiplier
  // of the fixed-point tolerances to 1e-6, 3.5x faster (tests/test_gait_stability.cpp, Monodromy).
  const SolverOptions walking = CoupledGaitModel::walking_solver_options(model.params_dir());
  monodromy_solver_ = model.solver_options();
  monodromy_solver_.take_tolerances(walking);
  monodromy_solver_.internal_states_in_newton_matrix = walking.internal_states_in_newton_matrix;
}

Eigen::VectorXd StrideStateMap::scales() const {
  Eigen::VectorXd w = Eigen::VectorXd::Ones(size());
  w.segment(n_positions_, n_rates_).setConstant(options_.velocity_scale);
  return w;
}

Eigen::VectorXd StrideStateMap::perturbations() const {
  Eigen::VectorXd h = Eigen::VectorXd::Constant(size(), 1e-5);
  h.segment(n_positions_, n_rates_).setConstant(1e-4);
  return h;
}

Eigen::VectorXd StrideStateMap::coordinates(const std::vector<double>& y) const {
  Eigen::VectorXd s(size());
  for (int i = 0; i < size(); ++i) s[i] = y[y_of_s_[i]];
  return s;
}

bool StrideStateMap::state(const Eigen::VectorXd& s, std::vector<double>& y, std::string* why) const {
  const CoupledGaitModel& model = *model_;
  const auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (s.size() != size()) return fail("expected " + std::to_string(size()) + " section coordinates");
  for (int i = 0; i < size(); ++i)
    if (!std::isfinite(s[i])) return fail("section coordinate " + names_[i] + " is not finite");
  const MultibodySystem& sys = model.system();
  const ConstrainedDynamics& dyn = model.dynamics();
  y.assign(dyn.state_size(), 0.0);
  for (int i = 0; i < size(); ++i) y[y_of_s_[i]] = s[i];
  // The closure from the description's guess (the working branch), solved moving its unknowns.
  if (!assemble(dyn, 0, y.data(), 1e-13))
    return fail("the four-bar does not close at a2 = " + std::to_string(s[1]) + ", a22 = " + std::to_string(s[4]));
  const int heel2 = sys.point(feet(sys)[1].heel);
  DynamicsWorkspace work(dyn);
  const Kinematics& k = dyn.evaluate(work, 0, y.data());
  if (!on_assembly_branch(sys, y.data())) return fail("the four-bar closed on the crossed assembly");
  // heel2 height = y + (terms without y): one exact shift puts the heel on the ground.
  y[model.y_index("y")] -= k.r[2 * heel2 + 1];
  return true;
}

namespace {
// F's value from a stride from y0 that ended in `strike`.
StateMapResult map_result(const StrideStateMap& F, const CoupledGaitModel& model, const StrikeRun& strike,
                          const std::vector<double>& y0) {
  StateMapResult r;
  r.outcome = strike.outcome;
  r.message = strike.message;
  if (!r.ok()) return r;
  r.stride_time = strike.t;
  r.heel_height = strike.heel_height;
  r.hip_advance = strike.y[model.y_index("x")] - y0[model.y_index("x")];
  r.y_next = strike.y;
  r.s_next = F.coordinates(strike.y);
  return r;
}
}  // namespace

StateMapResult StrideStateMap::simulate(const std::vector<double>& y0) const {
  return map_result(*this, *model_, next_prosthetic_heel_strike(*model_, y0, options_, model_->solver_options()), y0);
}

StateMapResult StrideStateMap::operator()(const Eigen::VectorXd& s) const {
  StateMapResult r;
  std::vector<double> y0;
  if (!state(s, y0, &r.message)) return r;
  return simulate(y0);
}

StateMapResult StrideStateMap::from_eq18(const Eq18Vector& eta) const {
  StateMapResult r;
  const Completion start = complete_eq18(*model_, eta);
  if (!start.ok) {
    r.message = "completion failed: " + start.message;
    return r;
  }
  return simulate(start.y);
}

StateMapJacobian StrideStateMap::monodromy(const Eigen::VectorXd& s, unsigned threads) const {
  StateMapJacobian m;
  std::vector<double> y0;
  if (!state(s, y0, &m.message)) return m;
  // d y0 / d s: the section's state by central differences of state() (y, thA, thB and their
  // rates follow s through the heel and closure conditions, solved to 1e-13).
  const Eigen::VectorXd h = perturbations();
  std::vector<std::vector<double>> directions(size());
  for (int j = 0; j < size(); ++j) {
    std::vector<double> up, down;
    Eigen::VectorXd moved = s;
    moved[j] = s[j] + h[j];
    const bool ok_up = state(moved, up, &m.message);
    moved[j] = s[j] - h[j];
    if (!ok_up || !state(moved, down, &m.message)) {
      m.message = "the section's state at " + names_[j] + " +- " + std::to_string(h[j]) + ": " + m.message;
      return m;
    }
    directions[j].resize(y0.size());
    for (std::size_t i = 0; i < y0.size(); ++i) directions[j][i] = (up[i] - down[i]) / (2 * h[j]);
  }
  // The directions in kMonodromyGroups fixed groups, each a stride of its own on its own thread:
  // the same result on any number of threads.
  const CoupledGaitModel& model = *model_;
  const int groups = std::min(kMonodromyGroups, size());
  std::vector<StrikeRun> strikes(groups);
  std::vector<int> first(groups + 1);
  for (int g = 0; g <= groups; ++g) first[g] = g * size() / groups;
  parallel_for(groups, threads, [&](std::size_t g) {
    std::vector<std::vector<double>> group(directions.begin() + first[g], directions.begin() + first[g + 1]);
    strikes[g] = next_prosthetic_heel_strike(model, y0, options_, monodromy_solver_, std::move(group));
  });
  m.value = map_result(*this, model, strikes[0], y0);
  for (const StrikeRun& other : strikes)
    if (other.outcome != Outcome::completed) {
      m.message = other.message;
      return m;
    }
  m.J.resize(size(), size());
  for (int g = 0; g < groups; ++g) {
    StrikeRun& run = strikes[g];
    if (!apply_section_saltation(model.dynamics(), prosthetic_heel_strike_event(model.system()), run.t, run.y,
                                 run.directions)) {
      m.message = "the flow does not cross the section transversally at the heel strike";
      return m;
    }
    for (int j = first[g]; j < first[g + 1]; ++j)
      for (int i = 0; i < size(); ++i) m.J(i, j) = run.directions[j - first[g]][y_of_s_[i]];
  }
  m.ok = true;
  return m;
}

double StrideStateMap::cost(const Eigen::VectorXd& s) const {
  const StateMapResult r = (*this)(s);
  if (!r.ok()) return options_.failure_cost;
  const double f = (r.s_next - s).cwiseProduct(scales()).norm();
  return std::isfinite(f) ? f : options_.failure_cost;
}

}  // namespace gait
