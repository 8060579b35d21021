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

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/support/atomic_file.hpp"

namespace gait {

SolverOptions SolverOptions::from(const ParameterSet& s) {
  SolverOptions o;
  o.relative_tolerance = s.get_positive("relative_tolerance", "1");
  o.absolute_tolerance = s.get_positive("absolute_tolerance", "1");
  o.max_step = s.get_positive("max_step", "s");
  o.max_steps = static_cast<long>(s.get_positive("max_steps", "1"));
  o.project_constraints = s.get("project_constraints", "1") != 0;
  o.projection_tolerance = s.get_positive("projection_tolerance", "m");
  o.stabilisation.alpha = s.get_nonnegative("baumgarte_alpha", "1/s");
  o.stabilisation.beta = s.get_nonnegative("baumgarte_beta", "1/s");
  o.fall_hip_height = s.get("fall_hip_height", "m");
  if (s.has("analytic_jacobian")) o.analytic_jacobian = s.get("analytic_jacobian", "1") != 0;
  if (s.has("eigen_linear_solver")) o.eigen_linear_solver = s.get("eigen_linear_solver", "1") != 0;
  if (s.has("own_vector_arithmetic")) o.own_vector_arithmetic = s.get("own_vector_arithmetic", "1") != 0;
  if (s.has("jacobian_max_age")) o.jacobian_max_age = static_cast<long>(s.get_positive("jacobian_max_age", "1"));
  if (s.has("newton_convergence_coefficient"))
    o.newton_convergence_coefficient = s.get_positive("newton_convergence_coefficient", "1");
  return o;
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

// CVSensRhs1Fn: sensitivity iS's right-hand side by the directional difference quotient of
// SensitivitySpec (tmp1 holds y + h s).
int sensitivity_rhs_callback(int /*Ns*/, realtype t, N_Vector y, N_Vector ydot, int iS, N_Vector yS, N_Vector ySdot,
                             void* user, N_Vector tmp1, N_Vector /*tmp2*/) {
  auto* d = static_cast<CallbackData*>(user);
  const SensitivitySpec& spec = (*d->sensitivities)[iS];
  const int size = d->dyn->state_size();
  const double *yy = N_VGetArrayPointer(y), *f = N_VGetArrayPointer(ydot), *s = N_VGetArrayPointer(yS);
  double* moved = N_VGetArrayPointer(tmp1);
  double* out = N_VGetArrayPointer(ySdot);
  for (int k = 0; k < size; ++k) moved[k] = yy[k] + spec.h * s[k];
  const DynamicsStatus status = spec.perturbed->derivatives((*d->perturbed_work)[iS], t, moved, out);
  if (status != DynamicsStatus::ok) {
    d->last_failure = status;
    return 1;  // recoverable: CVODE retries with a smaller step
  }
  for (int k = 0; k < size; ++k) out[k] = (out[k] - f[k]) / spec.h;
  return 0;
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
  for (int j = 0; j < size; ++j) {
    realtype* col = SUNDenseMatrix_Column(J, j);
    for (int i = 0; i < size; ++i) col[i] = d->jbuf[static_cast<std::size_t>(i) * size + j];
  }
  return 0;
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
  for (std::size_t i = 0; i < d->events->size(); ++i) {
    const EventSpec& e = (*d->events)[i];
    g[i] = (e.kind == EventSpec::Kind::point_height ? (*r)[2 * e.index + 1] : d->qbuf[e.index]) - e.level;
  }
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

void Simulator::add_fall_event() {
  add_event({"fall", EventSpec::Kind::coordinate_value, dyn_.system().coord("y"), opt_.fall_hip_height, -1, true});
}

SimulationResult Simulator::run(double t0, const std::vector<double>& y0, double t_end, double output_dt,
                               const std::vector<SensitivitySpec>& sensitivities) const {
  SimulationResult result;
  const int size = dyn_.state_size();
  if (static_cast<int>(y0.size()) != size) throw std::invalid_argument("initial state has the wrong size");
  const int ns = static_cast<int>(sensitivities.size());
  for (const SensitivitySpec& spec : sensitivities)
    if (!spec.perturbed || spec.perturbed->state_size() != size || static_cast<int>(spec.initial.size()) != size ||
        !(spec.h != 0) || !std::isfinite(spec.h))
      throw std::invalid_argument("a sensitivity needs a perturbed model of the same state size, d y0/dp and h != 0");
  SUNContext ctx = static_cast<SUNContext>(sun_context_);
  DynamicsWorkspace work(dyn_);
  std::vector<DynamicsWorkspace> perturbed_work;
  for (const SensitivitySpec& spec : sensitivities) perturbed_work.emplace_back(*spec.perturbed);
  CallbackData data;
  data.dyn = &dyn_, data.work = &work, data.events = &events_, data.opt = &opt_;
  for (const auto& e : events_) {
    data.events_need_points = data.events_need_points || e.kind == EventSpec::Kind::point_height;
    data.events_need_coords = data.events_need_coords || e.kind == EventSpec::Kind::coordinate_value;
  }

  const std::vector<std::string> out_names = dyn_.output_names();
  const int n = dyn_.system().n_coords();
  result.trajectory.names.push_back("t");
  for (const auto& c : dyn_.system().coord_names()) result.trajectory.names.push_back(c);
  for (const auto& c : dyn_.system().coord_names()) result.trajectory.names.push_back("d" + c);
  for (const auto& o : out_names) result.trajectory.names.push_back(o);
  for (int i = 2 * dyn_.n_free(); i < size; ++i)
    result.trajectory.names.push_back("internal" + std::to_string(i - 2 * dyn_.n_free()));
  std::vector<double> qfull(2 * n), outs(out_names.size());
  auto row_of = [&](const ConstrainedDynamics& dyn, DynamicsWorkspace& w, double t, const double* y) {
    std::vector<double> row;
    row.reserve(result.trajectory.names.size());
    row.push_back(t);
    dyn.full_state(w, t, y, qfull.data(), qfull.data() + n);
    row.insert(row.end(), qfull.begin(), qfull.end());
    dyn.outputs(w, t, y, outs.data());
    row.insert(row.end(), outs.begin(), outs.end());
    for (int i = 2 * dyn.n_free(); i < size; ++i) row.push_back(y[i]);
    return row;
  };
  result.sensitivities.assign(ns, Trajectory{result.trajectory.names, {}});
  N_Vector* yS = nullptr;  // the sensitivities, CVODES' (allocated below, with CVODE's memory)
  std::vector<double> moved(size);
  auto record = [&](double t, const double* y) {
    result.trajectory.rows.push_back(row_of(dyn_, work, t, y));
    // d(row)/dp by the same difference quotient as the sensitivity right-hand side: the row of
    // the perturbed model at y + h s, less the row, over h (t stays in column 0).
    for (int i = 0; i < ns; ++i) {
      const SensitivitySpec& spec = sensitivities[i];
      const double* s = N_VGetArrayPointer(yS[i]);
      for (int k = 0; k < size; ++k) moved[k] = y[k] + spec.h * s[k];
      std::vector<double> d = row_of(*spec.perturbed, perturbed_work[i], t, moved.data());
      const std::vector<double>& base = result.trajectory.rows.back();
      for (std::size_t c = 1; c < d.size(); ++c) d[c] = (d[c] - base[c]) / spec.h;
      result.sensitivities[i].rows.push_back(std::move(d));
    }
  };

  // CVODE's own vectors are clones of y, and its saved Jacobian a clone of A.
  N_Vector y = opt_.own_vector_arithmetic ? make_state_vector(size, ctx) : N_VNew_Serial(size, ctx);
  if (y == nullptr) throw std::runtime_error("cannot allocate the CVODE state vector");
  for (int i = 0; i < size; ++i) NV_Ith_S(y, i) = y0[i];
  void* mem = CVodeCreate(CV_BDF, ctx);
  SUNMatrix A = opt_.own_vector_arithmetic ? make_newton_matrix(size, ctx) : SUNDenseMatrix(size, size, ctx);
  // The first n_free derivatives are q' = qd: the Eigen solver factors only the rest.
  SUNLinearSolver LS = A == nullptr               ? nullptr
                       : opt_.eigen_linear_solver ? make_eigen_dense_solver(size, ctx, dyn_.n_free())
                                                  : SUNLinSol_Dense(y, A, ctx);
  result.stats.linear_solver = opt_.eigen_linear_solver ? "eigen_lu" : "sundials_dense";
  if (LS == nullptr) {
    if (A != nullptr) SUNMatDestroy(A);
    N_VDestroy(y);
    throw std::runtime_error("cannot create the CVODE linear solver");
  }
  auto cleanup = [&] {
    if (yS) N_VDestroyVectorArray(yS, ns);
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
  };
  auto check = [&](int flag, const char* what) {
    if (flag < 0) {
      cleanup();
      throw std::runtime_error(std::string("CVODE set-up failed in ") + what + " (flag " + std::to_string(flag) + ")");
    }
  };
  check(CVodeInit(mem, rhs_callback, t0, y), "CVodeInit");
  check(CVodeSetUserData(mem, &data), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(mem, error_handler, &data), "CVodeSetErrHandlerFn");
  check(CVodeSStolerances(mem, opt_.relative_tolerance, opt_.absolute_tolerance), "CVodeSStolerances");
  check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
  if (opt_.analytic_jacobian) check(CVodeSetJacFn(mem, jacobian_callback), "CVodeSetJacFn");
  check(CVodeSetMaxStep(mem, opt_.max_step), "CVodeSetMaxStep");
  check(CVodeSetMaxNumSteps(mem, opt_.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetJacEvalFrequency(mem, opt_.jacobian_max_age), "CVodeSetJacEvalFrequency");
  check(CVodeSetNonlinConvCoef(mem, opt_.newton_convergence_coefficient), "CVodeSetNonlinConvCoef");
  if (opt_.project_constraints && dyn_.system().n_constraints() > 0) {
    check(CVodeSetProjFn(mem, projection_callback), "CVodeSetProjFn");
    check(CVodeSetProjErrEst(mem, SUNFALSE), "CVodeSetProjErrEst");
  }
  if (!events_.empty()) {
    check(CVodeRootInit(mem, static_cast<int>(events_.size()), root_callback), "CVodeRootInit");
    std::vector<int> dirs;
    for (const auto& e : events_) dirs.push_back(e.direction);
    check(CVodeSetRootDirection(mem, dirs.data()), "CVodeSetRootDirection");
    check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
  }

  if (ns > 0) {
    yS = N_VCloneVectorArray(ns, y);
    if (yS == nullptr) check(-1, "N_VCloneVectorArray");
    for (int i = 0; i < ns; ++i) std::copy(sensitivities[i].initial.begin(), sensitivities[i].initial.end(), N_VGetArrayPointer(yS[i]));
    data.sensitivities = &sensitivities;
    data.perturbed_work = &perturbed_work;
    check(CVodeSensInit1(mem, ns, CV_STAGGERED, sensitivity_rhs_callback, yS), "CVodeSensInit1");
    check(CVodeSensEEtolerances(mem), "CVodeSensEEtolerances");
    check(CVodeSetSensErrCon(mem, SUNTRUE), "CVodeSetSensErrCon");
  }
  // The sensitivities at the state CVODE returned (t), into yS.
  auto fetch_sensitivities = [&] {
    double ts = 0;
    if (ns > 0) check(CVodeGetSens(mem, &ts, yS), "CVodeGetSens");
  };
  std::vector<std::vector<double>> root_sensitivities(ns);

  double t = t0;
  if (output_dt > 0) record(t, N_VGetArrayPointer(y));
  long n_out = 1;  // outputs at t0 + k output_dt, counted to avoid accumulating round-off
  double next_out = output_dt > 0 ? t0 + output_dt : t_end;
  std::vector<int> roots(events_.size());
  result.outcome = Outcome::completed;
  // After a root return CVODE first checks that no root function is still zero just past the
  // root (cvRcheck2). Two contact events within round-off of each other (a free foot tapping:
  // heel and toe, or a touch-and-leave) fail that check with "Root found at and very near t"
  // (CV_ILL_INPUT), although the state is fine. The integration then restarts from the root's
  // state: CVodeReInit keeps every setting, and a root function that starts at zero is inactive
  // until it moves away. Bounded, so a genuinely ill-posed run still ends.
  auto add_counters = [&] {  // CVODE's counters since the last (re)initialisation
    long v = 0;
    IntegratorStats& s = result.stats;
    CVodeGetNumSteps(mem, &v), s.steps += v;
    CVodeGetNumRhsEvals(mem, &v), s.rhs_evals += v;
    CVodeGetNumJacEvals(mem, &v), s.jac_evals += v;
    CVodeGetNumLinRhsEvals(mem, &v), s.jac_rhs_evals += v;
    CVodeGetNumNonlinSolvIters(mem, &v), s.newton_iters += v;
    CVodeGetNumErrTestFails(mem, &v), s.error_test_fails += v;
    CVodeGetNumNonlinSolvConvFails(mem, &v), s.newton_conv_fails += v;
    CVodeGetNumLinSolvSetups(mem, &v), s.linear_setups += v;
    CVodeGetNumGEvals(mem, &v), s.root_evals += v;
  };
  bool after_root = false;
  int root_restarts = 0;
  constexpr int kMaxRootRestarts = 20;
  std::vector<double> root_state;
  double root_time = t0;
  while (t < t_end) {
    // An output time the integration already stands on (a root exactly at it, then a restart
    // there): recorded without calling CVode, which refuses tout == t0 after a (re)initialisation
    // ("tout too close to t0", flag -27).
    if (output_dt > 0 && next_out <= t) {
      record(t, N_VGetArrayPointer(y));
      next_out = t0 + static_cast<double>(++n_out) * output_dt;
      continue;
    }
    const double target = std::min(next_out, t_end);
    const int flag = CVode(mem, target, y, &t, CV_NORMAL);
    if (flag == CV_ILL_INPUT && after_root && root_restarts < kMaxRootRestarts) {
      ++root_restarts;
      t = root_time;
      std::copy(root_state.begin(), root_state.end(), N_VGetArrayPointer(y));
      add_counters();
      check(CVodeReInit(mem, t, y), "CVodeReInit");
      if (ns > 0) {
        for (int i = 0; i < ns; ++i)
          std::copy(root_sensitivities[i].begin(), root_sensitivities[i].end(), N_VGetArrayPointer(yS[i]));
        check(CVodeSensReInit(mem, CV_STAGGERED, yS), "CVodeSensReInit");
      }
      after_root = false;
      continue;
    }
    after_root = flag == CV_ROOT_RETURN;
    if (flag >= 0) fetch_sensitivities();
    if (after_root) {
      root_time = t;
      root_state.assign(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + size);
      for (int i = 0; i < ns; ++i)
        root_sensitivities[i].assign(N_VGetArrayPointer(yS[i]), N_VGetArrayPointer(yS[i]) + size);
    }
    if (flag < 0) {
      if (data.last_failure == DynamicsStatus::singular_constraint) result.outcome = Outcome::singular_constraint;
      else if (data.last_failure == DynamicsStatus::non_finite) result.outcome = Outcome::non_finite;
      else result.outcome = Outcome::solver_failure;
      std::vector<double> ycur(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + size);
      result.message = std::string(outcome_name(result.outcome)) + " at " + describe_state(dyn_, t, ycur) +
                       (data.error_message.empty() ? "" : "; CVODE: " + data.error_message);
      break;
    }
    if (flag == CV_ROOT_RETURN) {
      CVodeGetRootInfo(mem, roots.data());
      bool stop = false;
      for (std::size_t i = 0; i < events_.size(); ++i) {
        if (roots[i] == 0) continue;
        if (events_[i].direction != 0 && roots[i] != events_[i].direction) continue;
        result.events.push_back({events_[i].name, t, static_cast<int>(i)});
        if (events_[i].terminal) stop = true;
        if (events_[i].name == "fall") result.outcome = Outcome::fall;
      }
      if (output_dt > 0) record(t, N_VGetArrayPointer(y));
      if (stop) {
        if (result.outcome != Outcome::fall) result.outcome = Outcome::terminal_event;
        else {
          std::vector<double> ycur(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + size);
          result.message = "fall (hip below " + std::to_string(opt_.fall_hip_height) + " m) at " +
                           describe_state(dyn_, t, ycur);
        }
        break;
      }
      continue;
    }
    if (output_dt > 0 && target == next_out) {  // CV_NORMAL returns exactly at tout
      record(t, N_VGetArrayPointer(y));
      next_out = t0 + static_cast<double>(++n_out) * output_dt;
    }
  }
  result.t_end = t;
  result.y_end.assign(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + size);
  add_counters();
  result.stats.root_restarts = root_restarts;
  cleanup();
  return result;
}

}  // namespace gait
