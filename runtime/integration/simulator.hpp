// Integration of the constrained dynamics with SUNDIALS CVODE 6.4.
//
//   dy/dt = f(t, y),  y = [q_f, qd_f, internal states]   (ConstrainedDynamics::derivatives)
//
// BDF with Newton iterations and the dense direct linear solver, with the analytic Jacobian of
// ConstrainedDynamics::jacobian (option analytic_jacobian; 0 falls back to CVODE's
// difference-quotient Jacobian); tolerances and step limits from params/solver.yaml. After
// each step CVODE calls the projection (CVodeSetProjFn) that puts q and qd back on xi = 0 and
// Phi qd = 0. Root functions locate events: a named point crossing the ground (y = 0) falling
// (heel strike) or rising (toe-off), and a fall (hip below a threshold). Every CVODE return flag
// is checked; a failure ends the run with an Outcome, the time and the state, never an abort.
#pragma once
#include <string>
#include <vector>

#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/support/outcome.hpp"

namespace gait {

struct SolverOptions {
  double relative_tolerance = 1e-7, absolute_tolerance = 1e-9;
  double max_step = 0.005;
  long max_steps = 200000;
  bool project_constraints = true;
  double projection_tolerance = 1e-12;
  StabilisationOptions stabilisation;
  double fall_hip_height = 0.5;
  bool analytic_jacobian = true;  // CVodeSetJacFn(ConstrainedDynamics::jacobian); false: CVODE's difference quotients
  long jacobian_max_age = 51;       // steps between Jacobian evaluations at most (CVodeSetJacEvalFrequency; CVODE's default 51)
  double newton_convergence_coefficient = 0.1;  // CVodeSetNonlinConvCoef (CVODE's default 0.1)
  bool eigen_linear_solver = true;  // Newton systems by Eigen's LU (eigen_linear_solver.hpp); false: SUNLinSol_Dense
  // State vectors and Newton matrix with the arithmetic compiled in this project
  // (fast_nvector.hpp, make_newton_matrix); false: the serial vector and dense matrix of the
  // SUNDIALS the build links (same numbers, for comparison).
  bool own_vector_arithmetic = true;
  static SolverOptions from(const ParameterSet& set);  // params/solver.yaml
};

struct EventSpec {
  enum class Kind { point_height, coordinate_value };
  std::string name;
  Kind kind = Kind::point_height;
  int index = 0;       // point index (point_height) or z index (coordinate_value)
  double level = 0;    // the root is height/value - level = 0
  int direction = -1;  // -1 falling, +1 rising, 0 both
  bool terminal = false;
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

// Forward sensitivity of a run with respect to one parameter p (CVODES, staggered corrector, the
// sensitivities in the error test): the same model with p moved by h, and d y0 / d p. The
// sensitivity right-hand side is the directional difference quotient of the right-hand side,
// f_y s + f_p = [f_perturbed(t, y + h s) - f(t, y)] / h (CVODES' own DQ method, with the
// perturbed model standing in for its in-place parameter change).
struct SensitivitySpec {
  const ConstrainedDynamics* perturbed = nullptr;  // same state layout as the simulator's dynamics
  double h = 0;
  std::vector<double> initial;  // d y0 / d p (state size)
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
  IntegratorStats stats;
  bool ok() const { return outcome == Outcome::completed || outcome == Outcome::terminal_event; }
};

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
  void add_fall_event();  // hip height y below options.fall_hip_height

  // Integrates from (t0, y0) to t_end. Records a trajectory row every `output_dt` (0: none) and
  // at every event. The first event whose spec is terminal ends the run (Outcome::terminal_event).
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
