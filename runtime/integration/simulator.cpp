#include "runtime/integration/simulator.hpp"

#include "runtime/support/csv_metadata.hpp"
#include "runtime/integration/eigen_linear_solver.hpp"
#include "runtime/integration/fast_nvector.hpp"

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_proj.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/support/atomic_file.hpp"

namespace gait {

SolverOptions SolverOptions::from(const ParameterSet& s) {
  SolverOptions o;
  o.relative_tolerance = s.get_positive("relative_tolerance", "1");
  o.rate_absolute_tolerance = o.internal_absolute_tolerance = o.absolute_tolerance = s.get_positive("absolute_tolerance", "1");
  o.max_step = s.get_positive("max_step", "s");
  o.max_steps = static_cast<long>(s.get_positive("max_steps", "1"));
  o.project_constraints = s.get("project_constraints", "1") != 0;
  o.projection_tolerance = s.get_positive("projection_tolerance", "m");
  o.stabilisation.alpha = s.get_nonnegative("baumgarte_alpha", "1/s");
  o.stabilisation.beta = s.get_nonnegative("baumgarte_beta", "1/s");
  if (s.has("analytic_jacobian")) o.analytic_jacobian = s.get("analytic_jacobian", "1") != 0;
  if (s.has("eigen_linear_solver")) o.eigen_linear_solver = s.get("eigen_linear_solver", "1") != 0;
  if (s.has("own_vector_arithmetic")) o.own_vector_arithmetic = s.get("own_vector_arithmetic", "1") != 0;
  if (s.has("jacobian_max_age")) o.jacobian_max_age = static_cast<long>(s.get_positive("jacobian_max_age", "1"));
  if (s.has("internal_states_in_newton_matrix"))
    o.internal_states_in_newton_matrix = s.get("internal_states_in_newton_matrix", "1") != 0;
  if (s.has("newton_convergence_coefficient"))
    o.newton_convergence_coefficient = s.get_positive("newton_convergence_coefficient", "1");
  if (s.has("max_newton_iterations"))
    o.max_newton_iterations = static_cast<int>(s.get_positive("max_newton_iterations", "1"));
  if (s.has("max_order")) o.max_order = static_cast<int>(s.get_positive("max_order", "1"));
  if (s.has("stability_limit_detection")) o.stability_limit_detection = s.get("stability_limit_detection", "1") != 0;
  if (s.has("linear_setup_max_age"))
    o.linear_setup_max_age = static_cast<long>(s.get_positive("linear_setup_max_age", "1"));
  if (s.has("linear_setup_gamma_change"))
    o.linear_setup_gamma_change = s.get_positive("linear_setup_gamma_change", "1");
  return o;
}

void SolverOptions::use_tolerances(const ParameterSet& s, const std::string& prefix) {
  const auto read = [&](const std::string& key, double& value) {
    if (s.has(prefix + "_" + key)) value = s.get_positive(prefix + "_" + key, "1");
  };
  read("relative_tolerance", relative_tolerance);
  if (s.has(prefix + "_absolute_tolerance")) set_uniform_tolerances(relative_tolerance, s.get_positive(prefix + "_absolute_tolerance", "1"));
  read("rate_absolute_tolerance", rate_absolute_tolerance);
  read("internal_absolute_tolerance", internal_absolute_tolerance);
  read("sensitivity_tolerance_factor", sensitivity_tolerance_factor);
}

int Trajectory::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  throw ParameterError("trajectory has no column '" + name + "'");
}

bool Trajectory::has_column(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<double> Trajectory::series(const std::string& name) const {
  const int c = column(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[c]);
  return out;
}

double Trajectory::interpolate(int c, double t) const {
  if (rows.empty()) throw std::runtime_error("interpolating an empty trajectory");
  auto it = std::lower_bound(rows.begin(), rows.end(), t,
                             [](const std::vector<double>& row, double value) { return row[0] < value; });
  if (it == rows.begin()) return rows.front()[c];
  if (it == rows.end()) return rows.back()[c];
  const auto& b = *it;
  const auto& a = *(it - 1);
  if (b[0] == a[0]) return b[c];
  const double w = (t - a[0]) / (b[0] - a[0]);
  return a[c] + w * (b[c] - a[c]);
}

void Trajectory::write_csv(const std::string& path, const std::string& note, const std::string& ended_early) const {
  nlohmann::json meta = {{"note", note}, {"partial", !ended_early.empty()}, {"columns", names}};
  if (!ended_early.empty()) meta["ended_early"] = ended_early;
  write_csv_metadata(path, meta);
  AtomicFile f(path);
  auto& os = f.stream();
  os.precision(10);
  for (std::size_t i = 0; i < names.size(); ++i) os << (i ? "," : "") << names[i];
  os << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) os << (i ? "," : "") << r[i];
    os << "\n";
  }
  f.commit();
}

namespace {

// Everything CVODE's callbacks need.
struct CallbackData {
  const ConstrainedDynamics* dyn = nullptr;
  DynamicsWorkspace* work = nullptr;  // the run's own: the dynamics is shared, its scratch is not
  const std::vector<EventSpec>* events = nullptr;
  const SolverOptions* opt = nullptr;
  bool events_need_points = false;  // some event watches a point height (set once per run)
  bool events_need_coords = false;  // some event watches a coordinate (set once per run)
  DynamicsStatus last_failure = DynamicsStatus::ok;  // the latest failed evaluation (kept)
  int failures_in_a_row = 0;
  std::string error_message;
  std::vector<double> qbuf, jbuf;
  const std::vector<SensitivitySpec>* sensitivities = nullptr;
  std::vector<DynamicsWorkspace>* perturbed_work = nullptr;  // one per sensitivity
  // The start-state sensitivities (their indices), f_y for them (row-major) and their product's
  // operands (state size x their number).
  std::vector<int> state_sensitivities;
  std::vector<double> state_jacobian, state_jacobian_y;  // f_y and the state it is of
  double state_jacobian_t = NAN;
  Eigen::MatrixXd directions, direction_rates;
};

int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* d = static_cast<CallbackData*>(user);
  const DynamicsStatus s = d->dyn->derivatives(*d->work, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  if (s == DynamicsStatus::ok) {
    d->failures_in_a_row = 0;
    return 0;
  }
  // A singular or non-finite evaluation is "recoverable" at first (CVODE retries with a smaller
  // step); if it persists it is not a step-size problem, and the run ends with its cause.
  d->last_failure = s;
  return ++d->failures_in_a_row > 20 ? -1 : 1;
}

// A parameter sensitivity's right-hand side by the directional difference quotient of
// SensitivitySpec (`moved` is scratch for y + h s).
int parameter_sensitivity_rhs(CallbackData* d, int iS, double t, const double* y, const double* f, const double* s,
                              double* moved, double* out) {
  const SensitivitySpec& spec = (*d->sensitivities)[iS];
  const int size = d->dyn->state_size();
  for (int k = 0; k < size; ++k) moved[k] = y[k] + spec.h * s[k];
  const DynamicsStatus status = spec.perturbed->derivatives((*d->perturbed_work)[iS], t, moved, out);
  if (status != DynamicsStatus::ok) {
    d->last_failure = status;
    return 1;  // recoverable: CVODE retries with a smaller step
  }
  for (int k = 0; k < size; ++k) out[k] = (out[k] - f[k]) / spec.h;
  return 0;
}

// The start-state sensitivities (SensitivitySpec::perturbed null) all at once: f_y [s_1 .. s_m]
// with the analytic Jacobian at y, as one matrix product (46 of them for the walker's monodromy:
// one product instead of 46 matrix-vector loops, which were 46 % of such a stride, perf). The
// rows of q are q' = qd, so theirs is a copy; f_y is evaluated once per state (CVODES's
// sensitivity iterations of a step all ask at the same y).
int state_sensitivities_rhs(CallbackData* d, double t, const double* y, N_Vector* yS, N_Vector* ySdot) {
  const std::vector<int>& columns = d->state_sensitivities;
  const int size = d->dyn->state_size(), m = static_cast<int>(columns.size()), nf = d->dyn->n_free();
  if (!(t == d->state_jacobian_t) || !std::equal(y, y + size, d->state_jacobian_y.begin())) {
    d->state_jacobian.resize(static_cast<std::size_t>(size) * size);
    const DynamicsStatus status = d->dyn->jacobian((*d->perturbed_work)[columns[0]], t, y, d->state_jacobian.data());
    if (status != DynamicsStatus::ok) {
      d->last_failure = status;
      d->state_jacobian_t = NAN;
      return 1;  // recoverable: CVODE retries with a smaller step
    }
    d->state_jacobian_y.assign(y, y + size);
    d->state_jacobian_t = t;
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> J(d->state_jacobian.data(), size, size);
  d->directions.resize(size, m);
  for (int c = 0; c < m; ++c) d->directions.col(c) = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yS[columns[c]]), size);
  d->direction_rates.resize(size, m);
  d->direction_rates.topRows(nf) = d->directions.middleRows(nf, nf);
  d->direction_rates.bottomRows(size - nf).noalias() = J.bottomRows(size - nf) * d->directions;
  for (int c = 0; c < m; ++c) Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ySdot[columns[c]]), size) = d->direction_rates.col(c);
  return 0;
}

// CVSensRhsFn: every sensitivity's right-hand side at (t, y); tmp1 is scratch.
int sensitivity_rhs_callback(int ns, realtype t, N_Vector y, N_Vector ydot, N_Vector* yS, N_Vector* ySdot, void* user,
                             N_Vector tmp1, N_Vector /*tmp2*/) {
  auto* d = static_cast<CallbackData*>(user);
  const double *yy = N_VGetArrayPointer(y), *f = N_VGetArrayPointer(ydot);
  for (int i = 0; i < ns; ++i) {
    if ((*d->sensitivities)[i].perturbed == nullptr) continue;
    const int flag = parameter_sensitivity_rhs(d, i, t, yy, f, N_VGetArrayPointer(yS[i]), N_VGetArrayPointer(tmp1),
                                               N_VGetArrayPointer(ySdot[i]));
    if (flag != 0) return flag;
  }
  return d->state_sensitivities.empty() ? 0 : state_sensitivities_rhs(d, t, yy, yS, ySdot);
}

int jacobian_callback(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector /*tmp1*/,
                      N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  auto* d = static_cast<CallbackData*>(user);
  const int size = d->dyn->state_size();
  d->jbuf.resize(static_cast<std::size_t>(size) * size);
  const DynamicsStatus s = d->dyn->jacobian(*d->work, t, N_VGetArrayPointer(y), d->jbuf.data());
  if (s != DynamicsStatus::ok) {
    d->last_failure = s;
    return 1;  // recoverable: CVODE retries with a smaller step
  }
  // Internal states kept out of the Newton matrix: their rows of J are dropped, so their rows of
  // I - gamma J are the identity (SolverOptions::internal_states_in_newton_matrix says why).
  if (!d->opt->internal_states_in_newton_matrix)
    std::fill(d->jbuf.begin() + static_cast<std::ptrdiff_t>(2 * d->dyn->n_free()) * size, d->jbuf.end(), 0.0);
  for (int j = 0; j < size; ++j) {
    realtype* col = SUNDenseMatrix_Column(J, j);
    for (int i = 0; i < size; ++i) col[i] = d->jbuf[static_cast<std::size_t>(i) * size + j];
  }
  return 0;
}

// g of an event at a state: the watched point's height or coordinate, less the level.
double event_value(const EventSpec& e, const std::vector<double>* points, const std::vector<double>& coords) {
  return (e.kind == EventSpec::Kind::point_height ? (*points)[2 * e.index + 1] : coords[e.index]) - e.level;
}

int root_callback(realtype t, N_Vector y, realtype* g, void* user) {
  auto* d = static_cast<CallbackData*>(user);
  const double* yy = N_VGetArrayPointer(y);
  const std::vector<double>* r = d->events_need_points ? &d->dyn->point_positions(*d->work, t, yy) : nullptr;
  if (d->events_need_coords) {
    const int n = d->dyn->system().n_coords();
    d->qbuf.resize(2 * n);
    d->dyn->full_state(*d->work, t, yy, d->qbuf.data(), d->qbuf.data() + n);
  }
  for (std::size_t i = 0; i < d->events->size(); ++i) g[i] = event_value((*d->events)[i], r, d->qbuf);
  return 0;
}

// CVODE asks for a projection accurate to eps in its weighted RMS norm, whose tightest weight is
// 1/absolute_tolerance: the closure is solved to eps * absolute_tolerance when that is below
// projection_tolerance. A looser projection leaves noise in the positions that the order-5
// predictor amplifies into the error estimate; at the fixed-point tolerances (atol 1e-12) with a
// 1e-12 m closure the step size then collapsed to 1e-322 s (prosthesis at rtol 1e-10, t = 0.2 s).
int projection_callback(realtype t, N_Vector ycur, N_Vector corr, realtype eps, N_Vector /*err*/, void* user) {
  auto* d = static_cast<CallbackData*>(user);
  const int size = d->dyn->state_size();
  const double* y = N_VGetArrayPointer(ycur);
  double* c = N_VGetArrayPointer(corr);
  std::vector<double>& projected = d->qbuf;
  projected.assign(y, y + size);
  const double tolerance = std::min(d->opt->projection_tolerance, eps * d->opt->absolute_tolerance);
  if (!d->dyn->project(*d->work, t, projected.data(), tolerance)) return 1;  // recoverable
  for (int i = 0; i < size; ++i) c[i] = projected[i] - y[i];
  return 0;
}

void error_handler(int code, const char* module, const char* function, char* msg, void* user) {
  auto* d = static_cast<CallbackData*>(user);
  std::ostringstream os;
  os << module << "/" << function << " (flag " << code << "): " << msg;
  d->error_message = os.str();
}

// The absolute tolerance of component i of y: positions, rates, internal states (in that order).
double absolute_tolerance(const SolverOptions& opt, int n_free, int i) {
  return i < n_free ? opt.absolute_tolerance : i < 2 * n_free ? opt.rate_absolute_tolerance : opt.internal_absolute_tolerance;
}

// The integrator's settings (SolverOptions), the projection and the root functions of a run,
// after CVodeInit; the first CVODE call that refused, if any.
struct SettingFailure {
  int flag = 0;
  const char* call = "";
};
SettingFailure apply_settings(void* mem, const SolverOptions& opt, const ConstrainedDynamics& dyn,
                              const std::vector<EventSpec>& events, N_Vector y, SUNLinearSolver LS, SUNMatrix A) {
  SettingFailure failure;
  const auto set = [&](int flag, const char* call) {
    if (flag < 0 && failure.flag == 0) failure = {flag, call};
  };
  const int size = dyn.state_size();
  N_Vector absolute_tolerances = N_VClone(y);
  for (int i = 0; i < size; ++i) NV_Ith_S(absolute_tolerances, i) = absolute_tolerance(opt, dyn.n_free(), i);
  set(CVodeSVtolerances(mem, opt.relative_tolerance, absolute_tolerances), "CVodeSVtolerances");
  N_VDestroy(absolute_tolerances);
  set(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
  if (opt.analytic_jacobian) set(CVodeSetJacFn(mem, jacobian_callback), "CVodeSetJacFn");
  set(CVodeSetMaxStep(mem, opt.max_step), "CVodeSetMaxStep");
  set(CVodeSetMaxNumSteps(mem, opt.max_steps), "CVodeSetMaxNumSteps");
  set(CVodeSetJacEvalFrequency(mem, opt.jacobian_max_age), "CVodeSetJacEvalFrequency");
  set(CVodeSetNonlinConvCoef(mem, opt.newton_convergence_coefficient), "CVodeSetNonlinConvCoef");
  set(CVodeSetMaxNonlinIters(mem, opt.max_newton_iterations), "CVodeSetMaxNonlinIters");
  set(CVodeSetMaxOrd(mem, opt.max_order), "CVodeSetMaxOrd");
  set(CVodeSetStabLimDet(mem, opt.stability_limit_detection ? SUNTRUE : SUNFALSE), "CVodeSetStabLimDet");
  set(CVodeSetLSetupFrequency(mem, opt.linear_setup_max_age), "CVodeSetLSetupFrequency");
  set(CVodeSetDeltaGammaMaxLSetup(mem, opt.linear_setup_gamma_change), "CVodeSetDeltaGammaMaxLSetup");
  if (opt.project_constraints && dyn.system().n_constraints() > 0) {
    set(CVodeSetProjFn(mem, projection_callback), "CVodeSetProjFn");
    set(CVodeSetProjErrEst(mem, SUNFALSE), "CVodeSetProjErrEst");
  }
  if (!events.empty()) {
    set(CVodeRootInit(mem, static_cast<int>(events.size()), root_callback), "CVodeRootInit");
    std::vector<int> dirs;
    for (const auto& e : events) dirs.push_back(e.direction);
    set(CVodeSetRootDirection(mem, dirs.data()), "CVodeSetRootDirection");
    set(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
  }
  return failure;
}

std::string describe_state(const ConstrainedDynamics& dyn, double t, const std::vector<double>& y) {
  const int n = dyn.system().n_coords();
  std::vector<double> q(n), qd(n);
  dyn.full_state(t, y.data(), q.data(), qd.data());
  std::ostringstream os;
  os.precision(6);
  os << "t = " << t << " s; state:";
  for (int i = 0; i < n; ++i) os << " " << dyn.system().coord_names()[i] << "=" << q[i];
  for (int i = 0; i < n; ++i) os << " d" << dyn.system().coord_names()[i] << "=" << qd[i];
  return os.str();
}

}  // namespace

bool apply_section_saltation(const ConstrainedDynamics& dynamics, const EventSpec& spec, double t,
                             const std::vector<double>& y, std::vector<std::vector<double>>& columns) {
  const int size = dynamics.state_size(), n = dynamics.system().n_coords();
  DynamicsWorkspace work(dynamics);
  std::vector<double> f(size), moved(size), coords(2 * n);
  if (dynamics.derivatives(work, t, y.data(), f.data()) != DynamicsStatus::ok) return false;
  auto g = [&](const std::vector<double>& at) {
    const std::vector<double>* points = spec.kind == EventSpec::Kind::point_height ? &dynamics.point_positions(work, t, at.data()) : nullptr;
    if (spec.kind == EventSpec::Kind::coordinate_value) dynamics.full_state(work, t, at.data(), coords.data(), coords.data() + n);
    return event_value(spec, points, coords);
  };
  // grad g' v by central differences along v, with a step of 1e-6 of the state's scale over |v|.
  auto directional = [&](const std::vector<double>& v) {
    double norm = 0, scale = 1;
    for (int i = 0; i < size; ++i) norm = std::max(norm, std::abs(v[i])), scale = std::max(scale, std::abs(y[i]));
    if (norm == 0) return 0.0;
    const double h = 1e-6 * scale / norm;
    for (int i = 0; i < size; ++i) moved[i] = y[i] + h * v[i];
    const double up = g(moved);
    for (int i = 0; i < size; ++i) moved[i] = y[i] - h * v[i];
    return (up - g(moved)) / (2 * h);
  };
  const double rate = directional(f);  // dg/dt along the flow
  if (!(std::abs(rate) > 0) || !std::isfinite(rate)) return false;
  for (std::vector<double>& column : columns) {
    const double dt = -directional(column) / rate;  // d t_event along the column
    for (int i = 0; i < size; ++i) column[i] += f[i] * dt;
  }
  return true;
}

Simulator::Simulator(const ConstrainedDynamics& dynamics, SolverOptions options) : dyn_(dynamics), opt_(options) {
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  sun_context_ = ctx;
}

Simulator::~Simulator() {
  SUNContext ctx = static_cast<SUNContext>(sun_context_);
  SUNContext_Free(&ctx);
}

void Simulator::add_contact_events(const std::vector<std::string>& heels, const std::vector<std::string>& toes) {
  for (const auto& h : heels)
    add_event({"heel_strike:" + h, EventSpec::Kind::point_height, dyn_.system().point(h), 0.0, -1, false});
  for (const auto& t : toes)
    add_event({"toe_off:" + t, EventSpec::Kind::point_height, dyn_.system().point(t), 0.0, +1, false});
}

namespace {

// CVODE(S)'s memory, vectors, matrix and linear solver of one run, freed with it (also when a
// set-up call fails half-way).
struct CvodeObjects {
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  N_Vector* yS = nullptr;  // the sensitivities, CVODES'
  int ns = 0;              // how many
  CvodeObjects() = default;
  CvodeObjects(const CvodeObjects&) = delete;
  CvodeObjects& operator=(const CvodeObjects&) = delete;
  ~CvodeObjects() {
    if (yS) N_VDestroyVectorArray(yS, ns);
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
  }
};

// One call of Simulator::run: the CVODE objects, the callbacks' data and the result being filled.
class SimulationRun {
 public:
  SimulationRun(const ConstrainedDynamics& dyn, const SolverOptions& opt, const std::vector<EventSpec>& events,
                const std::vector<SensitivitySpec>& sensitivities, SUNContext ctx, double t0, const std::vector<double>& y0)
      : dyn_(dyn), opt_(opt), events_(events), sensitivities_(sensitivities), size_(dyn.state_size()),
        ns_(static_cast<int>(sensitivities.size())), n_(dyn.system().n_coords()), out_names_(dyn.output_names()),
        work_(dyn), qfull_(2 * n_), outs_(out_names_.size()), moved_(size_), t_(t0), root_time_(t0) {
    check_inputs(y0);
    for (const SensitivitySpec& spec : sensitivities_) perturbed_work_.emplace_back(spec.perturbed ? *spec.perturbed : dyn_);
    data_.dyn = &dyn_, data_.work = &work_, data_.events = &events_, data_.opt = &opt_;
    for (const auto& e : events_) {
      data_.events_need_points = data_.events_need_points || e.kind == EventSpec::Kind::point_height;
      data_.events_need_coords = data_.events_need_coords || e.kind == EventSpec::Kind::coordinate_value;
    }
    name_columns();
    create_integrator(ctx, t0, y0);
    if (ns_ > 0) start_sensitivities();
  }
  SimulationRun(const SimulationRun&) = delete;
  SimulationRun& operator=(const SimulationRun&) = delete;

  // Integrates to t_end, recording a row every output_dt (0: none) and at every event; the
  // first terminal event ends the run.
  SimulationResult integrate(double t_end, double output_dt) {
    const double t0 = t_;
    if (output_dt > 0) record(t_, state());
    long n_out = 1;  // outputs at t0 + k output_dt, counted to avoid accumulating round-off
    double next_out = output_dt > 0 ? t0 + output_dt : t_end;
    result_.outcome = Outcome::completed;
    while (t_ < t_end) {
      // An output time the integration already stands on (a root exactly at it, then a restart
      // there): recorded without calling CVode, which refuses tout == t0 after a (re)initialisation
      // ("tout too close to t0", flag -27).
      if (output_dt > 0 && next_out <= t_) {
        record(t_, state());
        next_out = t0 + static_cast<double>(++n_out) * output_dt;
        continue;
      }
      const double target = std::min(next_out, t_end);
      const int flag = CVode(mem_, target, y_, &t_, CV_NORMAL);
      if (flag == CV_ILL_INPUT && after_root_ && root_restarts_ < kMaxRootRestarts) {
        restart_at_root();
        continue;
      }
      after_root_ = flag == CV_ROOT_RETURN;
      if (flag >= 0) fetch_sensitivities();
      if (after_root_) remember_root();
      if (flag < 0) {
        note_failure();
        break;
      }
      if (flag == CV_ROOT_RETURN) {
        const EventSpec* stop = note_events();
        if (output_dt > 0) record(t_, state());
        if (stop) {
          end_on_event(*stop);
          break;
        }
        continue;
      }
      if (output_dt > 0 && target == next_out) {  // CV_NORMAL returns exactly at tout
        record(t_, state());
        next_out = t0 + static_cast<double>(++n_out) * output_dt;
      }
    }
    return finish();
  }

 private:
  // After a root return CVODE first checks that no root function is still zero just past the
  // root (cvRcheck2). Two contact events within round-off of each other (a free foot tapping:
  // heel and toe, or a touch-and-leave) fail that check with "Root found at and very near t"
  // (CV_ILL_INPUT), although the state is fine. The integration then restarts from the root's
  // state: CVodeReInit keeps every setting, and a root function that starts at zero is inactive
  // until it moves away. Bounded, so a genuinely ill-posed run still ends.
  static constexpr int kMaxRootRestarts = 20;

  double* state() { return N_VGetArrayPointer(y_); }

  void check_inputs(const std::vector<double>& y0) const {
    if (static_cast<int>(y0.size()) != size_) throw std::invalid_argument("initial state has the wrong size");
    for (const SensitivitySpec& spec : sensitivities_) {
      if (static_cast<int>(spec.initial.size()) != size_)
        throw std::invalid_argument("a sensitivity needs d y0/dp of the state's size");
      if (spec.perturbed && (spec.perturbed->state_size() != size_ || !(spec.h != 0) || !std::isfinite(spec.h)))
        throw std::invalid_argument("a parameter sensitivity needs a perturbed model of the same state size and h != 0");
    }
  }

  // The trajectory's columns: t, q, qd, the dynamics' outputs, the internal states.
  void name_columns() {
    std::vector<std::string>& names = result_.trajectory.names;
    names.push_back("t");
    for (const auto& c : dyn_.system().coord_names()) names.push_back(c);
    for (const auto& c : dyn_.system().coord_names()) names.push_back("d" + c);
    for (const auto& o : out_names_) names.push_back(o);
    for (int i = 2 * dyn_.n_free(); i < size_; ++i) names.push_back("internal" + std::to_string(i - 2 * dyn_.n_free()));
    result_.sensitivities.assign(ns_, Trajectory{names, {}});
  }

  void check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(std::string("CVODE set-up failed in ") + what + " (flag " + std::to_string(flag) + ")");
  }

  // CVODE's own vectors are clones of y, and its saved Jacobian a clone of A.
  void create_integrator(SUNContext ctx, double t0, const std::vector<double>& y0) {
    y_ = opt_.own_vector_arithmetic ? make_state_vector(size_, ctx) : N_VNew_Serial(size_, ctx);
    if (y_ == nullptr) throw std::runtime_error("cannot allocate the CVODE state vector");
    for (int i = 0; i < size_; ++i) NV_Ith_S(y_, i) = y0[i];
    mem_ = CVodeCreate(CV_BDF, ctx);
    A_ = opt_.own_vector_arithmetic ? make_newton_matrix(size_, ctx) : SUNDenseMatrix(size_, size_, ctx);
    // The first n_free derivatives are q' = qd: the Eigen solver factors only the rest.
    LS_ = A_ == nullptr               ? nullptr
          : opt_.eigen_linear_solver ? make_eigen_dense_solver(size_, ctx, dyn_.n_free())
                                     : SUNLinSol_Dense(y_, A_, ctx);
    result_.stats.linear_solver = opt_.eigen_linear_solver ? "eigen_lu" : "sundials_dense";
    if (LS_ == nullptr) throw std::runtime_error("cannot create the CVODE linear solver");
    check(CVodeInit(mem_, rhs_callback, t0, y_), "CVodeInit");
    check(CVodeSetUserData(mem_, &data_), "CVodeSetUserData");
    check(CVodeSetErrHandlerFn(mem_, error_handler, &data_), "CVodeSetErrHandlerFn");
    const SettingFailure failure = apply_settings(mem_, opt_, dyn_, events_, y_, LS_, A_);
    check(failure.flag, failure.call);
  }

  // CVODES' forward sensitivities (staggered corrector, in the error test) from their d y0 / d p.
  void start_sensitivities() {
    yS_ = N_VCloneVectorArray(ns_, y_);
    cvode_.ns = ns_;
    if (yS_ == nullptr) check(-1, "N_VCloneVectorArray");
    for (int i = 0; i < ns_; ++i) std::copy(sensitivities_[i].initial.begin(), sensitivities_[i].initial.end(), N_VGetArrayPointer(yS_[i]));
    data_.sensitivities = &sensitivities_;
    data_.perturbed_work = &perturbed_work_;
    for (int i = 0; i < ns_; ++i)
      if (!sensitivities_[i].perturbed) data_.state_sensitivities.push_back(i);
    check(CVodeSensInit(mem_, ns_, CV_STAGGERED, sensitivity_rhs_callback, yS_), "CVodeSensInit");
    set_sensitivity_tolerances();
    check(CVodeSetSensErrCon(mem_, SUNTRUE), "CVodeSetSensErrCon");
    root_sensitivities_.assign(ns_, {});
  }

  // The state's tolerances (CVodeSensEEtolerances), or sensitivity_tolerance_factor times them.
  void set_sensitivity_tolerances() {
    const double factor = opt_.sensitivity_tolerance_factor;
    if (factor == 1) {
      check(CVodeSensEEtolerances(mem_), "CVodeSensEEtolerances");
      return;
    }
    N_Vector* absolute = N_VCloneVectorArray(ns_, y_);
    if (absolute == nullptr) check(-1, "N_VCloneVectorArray");
    for (int k = 0; k < ns_; ++k)
      for (int i = 0; i < size_; ++i) NV_Ith_S(absolute[k], i) = factor * absolute_tolerance(opt_, dyn_.n_free(), i);
    const int flag = CVodeSensSVtolerances(mem_, factor * opt_.relative_tolerance, absolute);
    N_VDestroyVectorArray(absolute, ns_);
    check(flag, "CVodeSensSVtolerances");
  }

  // The sensitivities at the state CVODE returned (t), into yS.
  void fetch_sensitivities() {
    double ts = 0;
    if (ns_ > 0) check(CVodeGetSens(mem_, &ts, yS_), "CVodeGetSens");
  }

  std::vector<double> row_of(const ConstrainedDynamics& dyn, DynamicsWorkspace& w, double t, const double* y) {
    std::vector<double> row;
    row.reserve(result_.trajectory.names.size());
    row.push_back(t);
    dyn.full_state(w, t, y, qfull_.data(), qfull_.data() + n_);
    row.insert(row.end(), qfull_.begin(), qfull_.end());
    dyn.outputs(w, t, y, outs_.data());
    row.insert(row.end(), outs_.begin(), outs_.end());
    for (int i = 2 * dyn.n_free(); i < size_; ++i) row.push_back(y[i]);
    return row;
  }

  void record(double t, const double* y) {
    result_.trajectory.rows.push_back(row_of(dyn_, work_, t, y));
    // d(row)/dp by the same difference quotient as the sensitivity right-hand side: the row of
    // the perturbed model at y + h s, less the row, over h (t stays in column 0).
    // A start-state sensitivity moves the state alone (h: a relative step of the rows' scale).
    for (int i = 0; i < ns_; ++i) {
      const SensitivitySpec& spec = sensitivities_[i];
      const double h = spec.perturbed ? spec.h : 1e-7;
      const double* s = N_VGetArrayPointer(yS_[i]);
      for (int k = 0; k < size_; ++k) moved_[k] = y[k] + h * s[k];
      std::vector<double> d = row_of(spec.perturbed ? *spec.perturbed : dyn_, perturbed_work_[i], t, moved_.data());
      const std::vector<double>& base = result_.trajectory.rows.back();
      for (std::size_t c = 1; c < d.size(); ++c) d[c] = (d[c] - base[c]) / h;
      result_.sensitivities[i].rows.push_back(std::move(d));
    }
  }

  void add_counters() {  // CVODE's counters since the last (re)initialisation
    long v = 0;
    IntegratorStats& s = result_.stats;
    CVodeGetNumSteps(mem_, &v), s.steps += v;
    CVodeGetNumRhsEvals(mem_, &v), s.rhs_evals += v;
    CVodeGetNumJacEvals(mem_, &v), s.jac_evals += v;
    CVodeGetNumLinRhsEvals(mem_, &v), s.jac_rhs_evals += v;
    CVodeGetNumNonlinSolvIters(mem_, &v), s.newton_iters += v;
    CVodeGetNumErrTestFails(mem_, &v), s.error_test_fails += v;
    CVodeGetNumNonlinSolvConvFails(mem_, &v), s.newton_conv_fails += v;
    CVodeGetNumLinSolvSetups(mem_, &v), s.linear_setups += v;
    CVodeGetNumGEvals(mem_, &v), s.root_evals += v;
  }

  void remember_root() {
    root_time_ = t_;
    root_state_.assign(state(), state() + size_);
    for (int i = 0; i < ns_; ++i)
      root_sensitivities_[i].assign(N_VGetArrayPointer(yS_[i]), N_VGetArrayPointer(yS_[i]) + size_);
  }

  void restart_at_root() {
    ++root_restarts_;
    t_ = root_time_;
    std::copy(root_state_.begin(), root_state_.end(), state());
    add_counters();
    check(CVodeReInit(mem_, t_, y_), "CVodeReInit");
    if (ns_ > 0) {
      for (int i = 0; i < ns_; ++i)
        std::copy(root_sensitivities_[i].begin(), root_sensitivities_[i].end(), N_VGetArrayPointer(yS_[i]));
      check(CVodeSensReInit(mem_, CV_STAGGERED, yS_), "CVodeSensReInit");
    }
    after_root_ = false;
  }

  // A failed CVode call: the outcome from the dynamics' last failure, and where it happened.
  void note_failure() {
    if (data_.last_failure == DynamicsStatus::singular_constraint) result_.outcome = Outcome::singular_constraint;
    else if (data_.last_failure == DynamicsStatus::non_finite) result_.outcome = Outcome::non_finite;
    else result_.outcome = Outcome::solver_failure;
    std::vector<double> ycur(state(), state() + size_);
    result_.message = std::string(outcome_name(result_.outcome)) + " at " + describe_state(dyn_, t_, ycur) +
                      (data_.error_message.empty() ? "" : "; CVODE: " + data_.error_message);
  }

  // The events found at this root return, in the order of their specs; the first terminal one
  // that is a stop condition's failure, else the first terminal one, or null.
  const EventSpec* note_events() {
    CVodeGetRootInfo(mem_, roots_.data());
    const EventSpec* stop = nullptr;
    for (std::size_t i = 0; i < events_.size(); ++i) {
      if (roots_[i] == 0) continue;
      if (events_[i].direction != 0 && roots_[i] != events_[i].direction) continue;
      result_.events.push_back({events_[i].name, t_, static_cast<int>(i)});
      if (!events_[i].terminal) continue;
      if (!stop || (stop->failure == Outcome::completed && events_[i].failure != Outcome::completed)) stop = &events_[i];
    }
    return stop;
  }

  void end_on_event(const EventSpec& stop) {
    if (stop.failure == Outcome::completed) {
      result_.outcome = Outcome::terminal_event;
      return;
    }
    result_.outcome = stop.failure;
    std::vector<double> ycur(state(), state() + size_);
    result_.message = stop.failure_message + " at " + describe_state(dyn_, t_, ycur);
  }

  SimulationResult finish() {
    result_.t_end = t_;
    result_.y_end.assign(state(), state() + size_);
    for (int i = 0; i < ns_; ++i)  // yS holds the sensitivities at t (fetched after every CVode return)
      result_.end_sensitivities.emplace_back(N_VGetArrayPointer(yS_[i]), N_VGetArrayPointer(yS_[i]) + size_);
    add_counters();
    result_.stats.root_restarts = root_restarts_;
    return std::move(result_);
  }

  const ConstrainedDynamics& dyn_;
  const SolverOptions& opt_;
  const std::vector<EventSpec>& events_;
  const std::vector<SensitivitySpec>& sensitivities_;
  const int size_, ns_, n_;
  const std::vector<std::string> out_names_;
  SimulationResult result_;
  DynamicsWorkspace work_;
  std::vector<DynamicsWorkspace> perturbed_work_;
  CallbackData data_;
  std::vector<double> qfull_, outs_, moved_;
  CvodeObjects cvode_;
  N_Vector& y_ = cvode_.y;
  void*& mem_ = cvode_.mem;
  SUNMatrix& A_ = cvode_.A;
  SUNLinearSolver& LS_ = cvode_.LS;
  N_Vector*& yS_ = cvode_.yS;
  std::vector<int> roots_ = std::vector<int>(events_.size());
  double t_;
  bool after_root_ = false;
  int root_restarts_ = 0;
  std::vector<double> root_state_;
  std::vector<std::vector<double>> root_sensitivities_;
  double root_time_;
};

}  // namespace

SimulationResult Simulator::run(double t0, const std::vector<double>& y0, double t_end, double output_dt,
                               const std::vector<SensitivitySpec>& sensitivities) const {
  SimulationRun run(dyn_, opt_, events_, sensitivities, static_cast<SUNContext>(sun_context_), t0, y0);
  return run.integrate(t_end, output_dt);
}

}  // namespace gait
