// Integration of the constrained dynamics with SUNDIALS CVODE 6.4.
//
//   dy/dt = f(t, y),  y = [q_f, qd_f, internal states]   (ConstrainedDynamics::derivatives)
//
// BDF with Newton iterations and the dense direct linear solver, with the analytic Jacobian of
// ConstrainedDynamics::jacobian (option analytic_jacobian; 0 falls back to CVODE's
// difference-quotient Jacobian); tolerances and step limits from params/solver.yaml. After
// each step CVODE calls the projection (CVodeSetProjFn) that puts q and qd back on xi = 0 and
// Phi qd = 0. Root functions locate events: a named point crossing the ground (y = 0) falling
// (heel strike) or rising (toe-off), or a coordinate crossing a level; a terminal event may be a
// stop condition that means the run failed (the walker's fall). Every CVODE return flag is
// checked; a failure ends the run with an Outcome, the time and the state, never an abort.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/support/outcome.hpp"

namespace gait {

struct SolverOptions {
  // CVodeSVtolerances: one relative tolerance; absolute ones for the positions q (m, rad), the
  // rates qd (m/s, rad/s) and the force elements' internal states, in that order of y.
  double relative_tolerance = 1e-7, absolute_tolerance = 1e-9;
  double rate_absolute_tolerance = 1e-9, internal_absolute_tolerance = 1e-9;
  // The same absolute tolerance for every component.
  void set_uniform_tolerances(double relative, double absolute) {
    relative_tolerance = relative;
    absolute_tolerance = rate_absolute_tolerance = internal_absolute_tolerance = absolute;
  }
  // Forward sensitivities' tolerances (SensitivitySpec runs): this factor times the state's, every
  // component (CVodeSensSVtolerances). 1: CVodeSensEEtolerances, the state's own. The walker's
  // monodromy takes 10 (params/solver.yaml walker_sensitivity_tolerance_factor, where the measured
  // accuracy that sets it is given).
  double sensitivity_tolerance_factor = 1;
  // The tolerances of a named set of solver.yaml: <prefix>_relative_tolerance,
  // <prefix>_absolute_tolerance (every component), then <prefix>_rate_absolute_tolerance and
  // <prefix>_internal_absolute_tolerance for those components, and
  // <prefix>_sensitivity_tolerance_factor; an absent key keeps its value.
  void use_tolerances(const ParameterSet& set, const std::string& prefix);
  // Every tolerance above (state and sensitivities) of `other`, the other settings kept.
  void take_tolerances(const SolverOptions& other) {
    relative_tolerance = other.relative_tolerance;
    absolute_tolerance = other.absolute_tolerance;
    rate_absolute_tolerance = other.rate_absolute_tolerance;
    internal_absolute_tolerance = other.internal_absolute_tolerance;
    sensitivity_tolerance_factor = other.sensitivity_tolerance_factor;
  }
  double max_step = 0.005;
  long max_steps = 200000;
  bool project_constraints = true;
  double projection_tolerance = 1e-12;
  StabilisationOptions stabilisation;
  bool analytic_jacobian = true;  // CVodeSetJacFn(ConstrainedDynamics::jacobian); false: CVODE's difference quotients
  long jacobian_max_age = 51;       // steps between Jacobian evaluations at most (CVodeSetJacEvalFrequency; CVODE's default 51)
  double newton_convergence_coefficient = 0.1;  // CVodeSetNonlinConvCoef (CVODE's default 0.1)
  int max_newton_iterations = 3;  // CVodeSetMaxNonlinIters: Newton iterations per step before a convergence failure (maxcor)
  // false: the rows of the internal states (the CPG's oscillators) are left out of the Newton
  // matrix, which is I there, a modified Newton iteration. Right when those states are slow
  // against the step (the CPG's time constants are 0.18 s, a step is ~0.2 ms: gamma |J_ss| ~ 1e-2),
  // so Newton still contracts at that rate, and cheaper: only the mechanics' rates are factored.
  // The converged BDF solution is the same; only the iteration to it differs.
  bool internal_states_in_newton_matrix = true;
  int max_order = 5;                       // CVodeSetMaxOrd: the highest BDF order (CVODE's default 5)
  bool stability_limit_detection = false;  // CVodeSetStabLimDet: BDF order cut on an oscillatory mode
  long linear_setup_max_age = 20;          // CVodeSetLSetupFrequency: steps between Newton-matrix set-ups at most (msbp)
  double linear_setup_gamma_change = 0.3;  // CVodeSetDeltaGammaMaxLSetup: change of gamma that forces a set-up (dgmax)
  bool eigen_linear_solver = true;  // Newton systems by Eigen's LU (eigen_linear_solver.hpp); false: SUNLinSol_Dense
  // State vectors and Newton matrix with the arithmetic compiled in this project
  // (fast_nvector.hpp, make_newton_matrix); false: the serial vector and dense matrix of the
  // SUNDIALS the build links (same numbers, for comparison).
  bool own_vector_arithmetic = true;
  static SolverOptions from(const ParameterSet& set);  // params/solver.yaml
};

struct EventSpec {
  enum class Kind { point_height, coordinate_value };
  EventSpec() = default;
  EventSpec(std::string name_, Kind kind_, int index_, double level_, int direction_, bool terminal_)
      : name(std::move(name_)), kind(kind_), index(index_), level(level_), direction(direction_), terminal(terminal_) {}
  std::string name;
  Kind kind = Kind::point_height;
  int index = 0;       // point index (point_height) or z index (coordinate_value)
  double level = 0;    // the root is height/value - level = 0
  int direction = -1;  // -1 falling, +1 rising, 0 both
  bool terminal = false;
  // A terminal event that is a failure of the run, a stop condition its user gives the simulator
  // (the walker's fall, runtime/walker/gait_steps.hpp): the run ends with this outcome and
  // failure_message (then " at <time and state>") instead of Outcome::terminal_event. completed:
  // not a failure.
  Outcome failure = Outcome::completed;
  std::string failure_message;
};

struct Event {
  std::string name;
  double t;
  int spec;  // index into the simulator's event list
};


struct IntegratorStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, newton_iters = 0, error_test_fails = 0, root_evals = 0;
  long jac_rhs_evals = 0;  // right-hand sides spent on difference-quotient Jacobians (0 when analytic)
  long newton_conv_fails = 0;  // nonlinear (Newton) convergence failures, each one shrinks the step
  long linear_setups = 0;      // factorizations of the Newton matrix (CVODE's lsetup calls)
  long root_restarts = 0;      // restarts after "root found at and very near t" (Simulator::run)
  const char* linear_solver = "";  // the Newton systems' solver: "eigen_lu" or "sundials_dense"
};

// The recorded trajectory: one row per output time (and per event), columns `names`.
struct Trajectory {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // throws on unknown
  bool has_column(const std::string& name) const;
  std::vector<double> series(const std::string& name) const;
  // Linear interpolation of a column at time t (rows sorted by t; clamped at the ends).
  double interpolate(int column, double t) const;
  // Writes the CSV (header line first) atomically, and beside it <name>.meta.json
  // (runtime/support/csv_metadata.hpp) with `note` (how the run was made) and, for a run that ended early,
  // "partial": true and `ended_early` (what happened, when and where).
  void write_csv(const std::string& path, const std::string& note = "", const std::string& ended_early = "") const;
};

// Forward sensitivity of a run (CVODES, staggered corrector, the sensitivities in the error test)
// with respect to one parameter p or to the start state:
// - a parameter: the same model with p moved by h, and d y0 / d p. The sensitivity right-hand
//   side is the directional difference quotient of the right-hand side, f_y s + f_p =
//   [f_perturbed(t, y + h s) - f(t, y)] / h (CVODES' own DQ method, with the perturbed model
//   standing in for its in-place parameter change);
// - the start state along a direction (perturbed = nullptr, h unused): s = (d y / d y0) initial,
//   whose right-hand side f_y s takes the analytic Jacobian (ConstrainedDynamics::jacobian, once
//   per state for all such sensitivities). Columns of d y0 / d s give a flow's monodromy.
struct SensitivitySpec {
  const ConstrainedDynamics* perturbed = nullptr;  // same state layout as the simulator's dynamics
  double h = 0;
  std::vector<double> initial;  // d y0 / d p (state size)
  static SensitivitySpec of_start_state(std::vector<double> direction) {
    SensitivitySpec s;
    s.initial = std::move(direction);
    return s;
  }
};

struct SimulationResult {
  Outcome outcome = Outcome::completed;
  std::string message;    // empty when completed; else what happened, when and where
  double t_end = 0;
  std::vector<double> y_end;
  std::vector<Event> events;
  Trajectory trajectory;
  // One per SensitivitySpec: d(row)/dp of every trajectory row, same columns (column 0 is t).
  std::vector<Trajectory> sensitivities;
  std::vector<std::vector<double>> end_sensitivities;  // one per SensitivitySpec: d y_end / dp at t_end
  IntegratorStats stats;
  bool ok() const { return outcome == Outcome::completed || outcome == Outcome::terminal_event; }
};

// The derivative of the state at an event with respect to the start, from that at the event's
// time: a flow stopped on the event surface g(y) = 0 (spec: a point's height or a coordinate, less
// its level) ends at a time that moves with the start, so d y_event = (I - f grad g' / (grad g' f))
// d y(t) (the saltation of the section; f the right-hand side at y). Applied to each column of
// `columns` (state size each) in place; grad g' v by central differences of g along v. False when
// the flow is tangent to the surface there (grad g' f = 0: no transversal crossing).
bool apply_section_saltation(const ConstrainedDynamics& dynamics, const EventSpec& spec, double t,
                             const std::vector<double>& y, std::vector<std::vector<double>>& columns);

class Simulator {
 public:
  Simulator(const ConstrainedDynamics& dynamics, SolverOptions options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  void add_event(const EventSpec& e) { events_.push_back(e); }
  const std::vector<EventSpec>& events() const { return events_; }
  // Heel-strike (falling) and toe-off (rising) events of named points.
  void add_contact_events(const std::vector<std::string>& heels, const std::vector<std::string>& toes);

  // Integrates from (t0, y0) to t_end. Records a trajectory row every `output_dt` (0: none) and
  // at every event. The first event whose spec is terminal ends the run (Outcome::terminal_event,
  // or the spec's failure; a failure wins over a plain terminal event found at the same root).
  // With `sensitivities`, also integrates d y / d p for each (result.sensitivities).
  SimulationResult run(double t0, const std::vector<double>& y0, double t_end, double output_dt,
                       const std::vector<SensitivitySpec>& sensitivities = {}) const;

  const ConstrainedDynamics& dynamics() const { return dyn_; }
  const SolverOptions& options() const { return opt_; }

 private:
  const ConstrainedDynamics& dyn_;
  SolverOptions opt_;
  std::vector<EventSpec> events_;
  void* sun_context_ = nullptr;
};

}  // namespace gait
