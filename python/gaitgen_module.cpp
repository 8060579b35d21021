// The Python module `gaitgen`: the apps' analyses in-process, for scripts and notebooks.
//
//   import gaitgen                      # PYTHONPATH=build/python
//   r = gaitgen.evaluate("prosthesis", {"a2": 0.3})           # M, h, N, Phi, ... as numpy arrays
//   run = gaitgen.simulate_prosthesis(k=20400, c=1020)         # knee angle, trajectory, section
//   fit = gaitgen.fit_knee()                                   # k, c, standard errors, RMS
//   sweep = gaitgen.period_sweep(start=20400, stop=14000, points=4, cycles=8, transient=4)
//   w = gaitgen.walk(strides=3)                                # the coupled walker
//
// Options are the apps' command-line options as keyword arguments, with the same defaults (None:
// the parameter folder's value, as in the apps). Bad input raises gaitgen.BadInput (a ValueError)
// with the apps' message; a simulation that ends early is a result (`outcome`, `message`), as the
// apps' partial outputs are. Every simulation runs without the GIL, so Python threads can run
// several at once, and under an interrupt guard: Ctrl-C stops it as it stops the apps, and raises
// KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "apps/reference_options.hpp"
#include "apps/walk_start.hpp"
#include "runtime/walker/named_gait.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/mechanics/kernel_evaluation.hpp"
#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/prosthesis/period_sweep.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

namespace py = pybind11;
using namespace py::literals;
using nlohmann::json;

namespace {

// ---- conversions ----

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data()); }

bool numeric_list(const json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const auto& e : j)
    if (!e.is_number()) return false;
  return true;
}

// JSON to Python: vectors of numbers become 1-D numpy arrays, lists of equal-length vectors
// (M, Phi, a point's Jacobian) 2-D arrays, objects dicts.
py::object to_python(const json& j) {
  if (j.is_object()) {
    py::dict d;
    for (const auto& [key, value] : j.items()) d[py::str(key)] = to_python(value);
    return std::move(d);
  }
  if (j.is_array()) {
    if (numeric_list(j)) return array(j.get<std::vector<double>>());
    bool matrix = !j.empty();
    for (const auto& row : j) matrix = matrix && numeric_list(row) && row.size() == j[0].size();
    if (matrix) {
      py::array_t<double> a({static_cast<py::ssize_t>(j.size()), static_cast<py::ssize_t>(j[0].size())});
      auto m = a.mutable_unchecked<2>();
      for (std::size_t r = 0; r < j.size(); ++r)
        for (std::size_t c = 0; c < j[r].size(); ++c) m(r, c) = j[r][c].get<double>();
      return std::move(a);
    }
    py::list l;
    for (const auto& e : j) l.append(to_python(e));
    return std::move(l);
  }
  if (j.is_boolean()) return py::bool_(j.get<bool>());
  if (j.is_number_integer()) return py::int_(j.get<long long>());
  if (j.is_number()) return py::float_(j.get<double>());
  if (j.is_string()) return py::str(j.get<std::string>());
  return py::none();
}

py::dict trajectory_dict(const gait::Trajectory& tr) {
  py::dict d;
  for (std::size_t c = 0; c < tr.names.size(); ++c) {
    std::vector<double> column(tr.rows.size());
    for (std::size_t r = 0; r < tr.rows.size(); ++r) column[r] = tr.rows[r][c];
    d[py::str(tr.names[c])] = array(column);
  }
  return d;
}

py::dict stats_dict(const gait::IntegratorStats& s) {
  return py::dict("steps"_a = s.steps, "rhs_evals"_a = s.rhs_evals, "jacobian_evals"_a = s.jac_evals,
                  "newton_iterations"_a = s.newton_iters, "error_test_failures"_a = s.error_test_fails,
                  "newton_convergence_failures"_a = s.newton_conv_fails, "root_evals"_a = s.root_evals);
}

// A state's q or qd: a dict by coordinate name, or an array in the model's order.
json named_values(const py::object& values, const char* what, const gait_generated::ModelDescriptor& m) {
  json out = json::object();
  if (values.is_none()) return out;
  if (py::isinstance<py::dict>(values)) {
    for (const auto& [key, value] : values.cast<py::dict>()) {
      if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) &&
          !py::hasattr(value, "__float__"))
        throw gait::DataError(std::string(what) + "." + py::str(key).cast<std::string>() + " must be a number");
      out[py::str(key).cast<std::string>()] = value.cast<double>();
    }
    return out;
  }
  const std::vector<double> v = values.cast<std::vector<double>>();
  if (static_cast<int>(v.size()) != m.n_coords)
    throw gait::DataError(std::string(what) + " has " + std::to_string(v.size()) + " values, the model '" + m.name +
                          "' has " + std::to_string(m.n_coords) + " coordinates");
  for (int i = 0; i < m.n_coords; ++i) out[m.coord_names[i]] = v[i];
  return out;
}

// ---- running C++ work from Python ----

// Runs `work` without the GIL and under an interrupt guard; Ctrl-C during it raises
// KeyboardInterrupt once the work has stopped.
template <class Work>
auto interruptible(Work&& work) {
  std::optional<decltype(work())> result;
  bool stopped = false;
  {
    py::gil_scoped_release release;
    gait::InterruptGuard guard;
    result.emplace(work());
    stopped = gait::interrupted();
  }
  if (stopped) {
    gait::clear_interrupt();
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return std::move(*result);
}

std::string text_or_empty(const std::optional<std::string>& s) { return s ? *s : std::string(); }

gait::ProsthesisExperimentOptions experiment_options(const std::optional<std::string>& data, const std::optional<std::string>& events,
                                                     const std::optional<std::string>& subject, const std::optional<std::string>& params,
                                                     int cycle, int harmonics, double hip_y_scale, double thigh_scale,
                                                     std::optional<double> hip_y_offset, std::optional<double> leg_length_scale, const std::string& events_method,
                                                     const std::string& model) {
  gait::ProsthesisExperimentOptions o;
  o.model = model;
  o.gait_csv = text_or_empty(data);
  o.events_csv = text_or_empty(events);
  o.subject_file = text_or_empty(subject);
  o.params_dir = text_or_empty(params);
  o.cycle = cycle;
  o.harmonics = harmonics;
  o.drive.hip_y_scale = hip_y_scale;
  o.drive.thigh_scale = thigh_scale;
  o.drive.hip_y_offset = hip_y_offset.value_or(NAN);
  o.leg_length_scale = leg_length_scale.value_or(NAN);
  o.events_method = events_method;
  return o;
}

py::dict run_dict(const gait::ProsthesisRun& run, const gait::ProsthesisExperiment& e) {
  std::vector<double> section_flat;
  for (const auto& s : run.section) section_flat.insert(section_flat.end(), s.begin(), s.end());
  py::array_t<double> section({static_cast<py::ssize_t>(run.section.size()), static_cast<py::ssize_t>(3)});
  std::copy(section_flat.begin(), section_flat.end(), section.mutable_data());
  return py::dict("outcome"_a = gait::outcome_name(run.sim.outcome), "message"_a = run.sim.message,
                  "period"_a = run.period, "phase"_a = array(run.cycle_phase), "knee_model"_a = array(run.knee_model),
                  "knee_measured"_a = array(run.knee_measured), "rms_deg"_a = run.rms_deg, "section"_a = section,
                  "trajectory"_a = trajectory_dict(run.sim.trajectory), "stats"_a = stats_dict(run.sim.stats),
                  "experiment"_a = e.describe());
}

// ---- the module's functions ----

py::dict evaluate(const std::string& model_name, const py::object& q, const py::object& qd, const py::object& params) {
  const gait_generated::ModelDescriptor& m = gait::model_by_name(model_name);
  json state = json::object();
  state["q"] = named_values(q, "q", m);
  state["qd"] = named_values(qd, "qd", m);
  json p = json::object();
  if (!params.is_none())
    for (const auto& [key, value] : params.cast<py::dict>()) p[py::str(key).cast<std::string>()] = value.cast<double>();
  state["params"] = p;
  const gait::KernelState s = gait::read_kernel_state(state, "evaluate(" + model_name + ")", m);
  json out = gait::evaluate_kernels(m, s);
  out["names"] = gait::model_names(m);
  return to_python(out).cast<py::dict>();
}

py::dict simulate_prosthesis(std::optional<double> k, std::optional<double> c, int cycles, int output_per_cycle,
                             std::optional<std::string> data, std::optional<std::string> events,
                             std::optional<std::string> subject, std::optional<std::string> params, int cycle, int harmonics,
                             double hip_y_scale, double thigh_scale, std::optional<double> hip_y_offset,
                             std::optional<double> leg_length_scale, const std::string& events_method, const std::string& model) {
  if (cycles < 1) throw gait::ParameterError("cycles must be at least 1");
  const auto options = experiment_options(data, events, subject, params, cycle, harmonics, hip_y_scale, thigh_scale,
                                          hip_y_offset, leg_length_scale, events_method, model);
  double kk = 0, cc = 0;
  auto result = interruptible([&] {
    auto e = std::make_shared<const gait::ProsthesisExperiment>(options);
    std::tie(kk, cc) = e->hydraulic(k, c);  // the parameter folder's unless given
    return std::make_pair(e, e->simulate(kk, cc, cycles, output_per_cycle));
  });
  py::dict d = run_dict(result.second, *result.first);
  d["k"] = kk;
  d["c"] = cc;
  return d;
}

// Per free parameter: value, std_error and the 95 % interval ends (NaN: not defined / open), at_bound, verdict.
py::dict fitted_parameters(const gait::KneeFitResult& f) {
  py::dict d;
  for (const gait::FittedParameter& p : f.parameters)
    d[py::str(p.name)] = py::dict("value"_a = p.value, "unit"_a = p.unit, "std_error"_a = p.std_error,
                                  "interval_lower"_a = p.interval_lower, "interval_upper"_a = p.interval_upper,
                                  "at_bound"_a = p.at_bound, "identified"_a = p.identified, "verdict"_a = p.verdict);
  return d;
}

py::dict fit_knee(const std::vector<std::string>& free, bool sensitivities, std::optional<double> k_start, std::optional<double> c_start, int cycles, int grid_points, unsigned threads, bool progress,
                  std::optional<std::string> journal, std::optional<std::string> data, std::optional<std::string> events,
                  std::optional<std::string> subject, std::optional<std::string> params, int cycle, int harmonics,
                  double hip_y_scale, double thigh_scale, std::optional<double> hip_y_offset,
                  std::optional<double> leg_length_scale, const std::string& events_method, const std::string& model) {
  const auto options = experiment_options(data, events, subject, params, cycle, harmonics, hip_y_scale, thigh_scale,
                                          hip_y_offset, leg_length_scale, events_method, model);
  gait::KneeFitOptions fo;
  fo.free = free;
  fo.sensitivities = sensitivities;
  fo.start.clear();
  fo.cycles = cycles, fo.grid_points = grid_points;
  fo.run.threads = threads, fo.run.progress = progress;
  fo.journal_path = text_or_empty(journal);
  auto result = interruptible([&] {
    auto e = std::make_shared<const gait::ProsthesisExperiment>(options);
    gait::set_knee_start(*e, k_start, c_start, fo);
    return std::make_pair(e, gait::fit_knee(*e, fo));
  });
  const gait::KneeFitResult& f = result.second;
  return py::dict("k"_a = f.k, "c"_a = f.c, "c_over_k"_a = f.c_over_k, "se_k"_a = f.se_k, "se_c"_a = f.se_c,
                  "rms_deg"_a = f.rms_deg, "converged"_a = f.converged, "simulations"_a = f.simulations,
                  "reused_simulations"_a = f.reused_simulations, "iterations"_a = f.iterations,
                  "wall_seconds"_a = f.wall_seconds, "report"_a = f.report, "cost_history"_a = array(f.cost_history),
                  "parameters"_a = fitted_parameters(f), "best"_a = run_dict(f.best.front(), *result.first));
}

py::dict period_sweep(const std::string& param, double start, double stop, int points, std::optional<double> k, double c_over_k,
                      std::optional<double> c, int cycles, int transient, int output_per_cycle, unsigned threads,
                      std::optional<std::string> data, std::optional<std::string> events, std::optional<std::string> subject,
                      std::optional<std::string> params, int cycle, int harmonics, double hip_y_scale, double thigh_scale,
                      std::optional<double> hip_y_offset, std::optional<double> leg_length_scale, const std::string& events_method,
                      const std::string& model) {
  gait::PeriodSweepSettings s;
  s.axis = {gait::parse_sweep_parameter(param), start, stop, points};
  s.k = k.value_or(NAN), s.c_over_k = c_over_k, s.c = c.value_or(NAN);  // k: the parameter folder's unless given
  s.cycles = cycles, s.transient = transient, s.output_per_cycle = output_per_cycle;
  s.validate();
  const auto options = experiment_options(data, events, subject, params, cycle, harmonics, hip_y_scale, thigh_scale,
                                          hip_y_offset, leg_length_scale, events_method, model);
  const std::vector<gait::SweepPoint> result = interruptible([&] {
    const gait::PeriodSweep sweep(options, s);
    gait::ProgressReporter line("period_sweep: point", static_cast<std::size_t>(sweep.size()));
    std::vector<gait::SweepPoint> out(static_cast<std::size_t>(sweep.size()));
    gait::parallel_for(out.size(), threads, [&](std::size_t i) {
      out[i] = sweep.evaluate(static_cast<long>(i));
      line.advance();
    }, gait::interrupted);
    return out;
  });
  std::vector<double> value, period, spread, rms, kk, cc, offset;
  py::list outcome, message;
  for (const auto& p : result) {
    value.push_back(p.value1), period.push_back(p.period), spread.push_back(p.spread), rms.push_back(p.rms_deg);
    kk.push_back(p.parameters.k), cc.push_back(p.parameters.c), offset.push_back(p.hip_y_offset);
    outcome.append(gait::outcome_name(p.outcome)), message.append(p.message);
  }
  return py::dict("parameter"_a = param, "value"_a = array(value), "period"_a = array(period), "spread"_a = array(spread),
                  "rms_deg"_a = array(rms), "k"_a = array(kk), "c"_a = array(cc), "hip_y_offset"_a = array(offset),
                  "outcome"_a = outcome, "message"_a = message);
}

py::dict walk(int strides, std::optional<std::string> state_file, std::optional<std::vector<double>> eta,
              std::optional<std::string> eta_file, bool paper_g, std::optional<double> cpg_phase,
              std::optional<std::string> params, const std::string& cpg, std::optional<double> k, std::optional<double> c,
              bool healthy_joint_limits, const std::string& model, std::optional<std::string> subject,
              std::optional<std::string> gait_name) {
  if (strides < 1) throw gait::ParameterError("strides must be at least 1");
  gait::CoupledGaitOptions mo;
  mo.prosthesis_model = model;
  mo.params_dir = text_or_empty(params);
  mo.cpg_file = cpg;
  std::string subject_file = text_or_empty(subject);
  if (gait_name) {  // a named gait (walk --gait): its model, folder, CPG, start and person
    const gait::NamedGait g = gait::load_named_gait(*gait_name);
    mo.prosthesis_model = g.model, mo.cpg_file = g.cpg_file;
    if (!params) mo.params_dir = g.params_dir;
    if (!state_file && !eta && !eta_file && !paper_g) state_file = g.state_file;
    if (!subject && !g.reference.empty()) subject_file = g.reference + ".subject.yaml";
  }
  mo.body = gait::subject_body_option(subject_file, mo.prosthesis_model, mo.params_dir);
  mo.healthy_joint_limits = healthy_joint_limits;
  if (k) mo.hydraulic_stiffness = gait::checked_knee_stiffness("k", *k);
  if (c) mo.hydraulic_damping = gait::checked_knee_damping("c", *c);
  gait::WalkStartOptions so;
  if (eta) {
    if (eta->size() != 10) throw gait::ParameterError("eta must have 10 numbers (Eq. 18), got " + std::to_string(eta->size()));
    gait::Eq18Vector e{};
    std::copy(eta->begin(), eta->end(), e.begin());
    so.eta = e;
  }
  so.eta_file = text_or_empty(eta_file);
  so.state_file = text_or_empty(state_file);
  so.paper_g = paper_g;
  so.cpg_phase = cpg_phase.value_or(-1);
  so.params_dir = mo.params_dir;
  const gait::WalkResult w = interruptible([&] {
    const gait::CoupledGaitModel walker(mo);
    const gait::WalkStart start = gait::choose_walk_start(walker, so);
    return gait::simulate_walk(walker, start.y0, strides, start.settings);
  });
  py::list steps;
  for (const auto& s : w.gait.steps)
    steps.append(py::dict("foot"_a = s.foot == 0 ? "healthy" : "prosthetic", "t"_a = s.t, "point"_a = s.point, "hip_x"_a = s.hip_x));
  std::vector<double> stride_times, stride_lengths;
  for (const auto& s : w.gait.strides) stride_times.push_back(s.duration), stride_lengths.push_back(s.length);
  return py::dict("outcome"_a = gait::outcome_name(w.outcome), "message"_a = w.message, "strides"_a = w.gait.strides.size(),
                  "stride_time"_a = array(stride_times), "stride_length"_a = array(stride_lengths),
                  "mean_stride_time"_a = w.gait.mean_stride_time, "mean_speed"_a = w.gait.mean_speed, "steps"_a = steps,
                  "trajectory"_a = trajectory_dict(w.run.trajectory), "stats"_a = stats_dict(w.run.stats),
                  "wall_seconds"_a = w.wall_seconds);
}

}  // namespace

PYBIND11_MODULE(gaitgen, m) {
  m.doc() = "The heterogeneous gait model of a transfemoral amputee on a passive prosthesis: generated kernels, "
            "the driven prosthesis, the knee fit, period sweeps and the coupled walker, in-process.";
  static py::exception<gait::DataError> bad_input(m, "BadInput", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gait::DataError& e) {
      PyErr_SetString(bad_input.ptr(), e.what());
    } catch (const gait::ParameterError& e) {
      PyErr_SetString(bad_input.ptr(), e.what());
    }
  });
  m.def("models", [] {
    std::vector<std::string> names;
    for (int i = 0; i < gait_generated::n_models; ++i) names.push_back(gait_generated::all_models[i]->name);
    return names;
  }, "Names of the generated models.");
  m.def("evaluate", &evaluate, "model"_a, "q"_a = py::none(), "qd"_a = py::none(), "params"_a = py::none(),
        "Every generated kernel of `model` at one state (gait_eval's result): q, qd as dicts by coordinate name or "
        "arrays in the model's order (missing: 0), params a dict of parameter overrides. Returns a dict with M, h, N, "
        "xi, Phi, dPhi_dt_qd (numpy arrays), energies, points, force_elements, joints and the model's names.");
  m.def("simulate_prosthesis", &simulate_prosthesis, "k"_a = py::none(), "c"_a = py::none(), "cycles"_a = 10,
        "output_per_cycle"_a = 400, "data"_a = py::none(), "events"_a = py::none(), "subject"_a = py::none(),
        "params"_a = py::none(), "cycle"_a = 2, "harmonics"_a = 8, "hip_y_scale"_a = 1.0, "thigh_scale"_a = 1.0,
        "hip_y_offset"_a = py::none(), "leg_length_scale"_a = py::none(), "events_method"_a = "grf_20N",
        "model"_a = "prosthesis",
        "The prosthesis driven by the measured hip motion (prosthesis_sim): k, c default to the parameter folder's "
        "prosthesis.yaml. Returns the knee angle of the last cycle against the measured one (rad), the RMS (deg), the "
        "stroboscopic section, the trajectory (dict of arrays) and the outcome.");
  m.def("fit_knee", &fit_knee, "free"_a = std::vector<std::string>{"k", "c"}, "sensitivities"_a = false, "k_start"_a = py::none(), "c_start"_a = py::none(), "cycles"_a = 6, "grid_points"_a = 5,
        "threads"_a = 0, "progress"_a = false, "journal"_a = py::none(), "data"_a = py::none(), "events"_a = py::none(),
        "subject"_a = py::none(), "params"_a = py::none(), "cycle"_a = 2, "harmonics"_a = 8, "hip_y_scale"_a = 1.0,
        "thigh_scale"_a = 1.0, "hip_y_offset"_a = py::none(), "leg_length_scale"_a = py::none(), "events_method"_a = "grf_20N",
        "model"_a = "prosthesis",
        "Fits the free parameters (default k, c; any name with a fit_range in prosthesis.yaml) to the measured knee "
        "angle (fit_knee): k, c, standard errors, per free parameter its value, standard error, 95 % profile interval, "
        "at_bound and verdict ('parameters'), RMS (deg), the cost history and the best run (as simulate_prosthesis "
        "returns it).");
  m.def("period_sweep", &period_sweep, "param"_a = "k", "start"_a = 20400.0, "stop"_a = 12000.0, "points"_a = 60,
        "k"_a = py::none(), "c_over_k"_a = 0.05, "c"_a = py::none(), "cycles"_a = 60, "transient"_a = 30,
        "output_per_cycle"_a = 100, "threads"_a = 0, "data"_a = py::none(), "events"_a = py::none(),
        "subject"_a = py::none(), "params"_a = py::none(), "cycle"_a = 2, "harmonics"_a = 8, "hip_y_scale"_a = 1.0,
        "thigh_scale"_a = 1.0, "hip_y_offset"_a = py::none(), "leg_length_scale"_a = py::none(), "events_method"_a = "grf_20N",
        "model"_a = "prosthesis",
        "A sweep of the driven prosthesis over one parameter (period_sweep --param --from --to --points): per point "
        "the value, the detected period (0: none), its spread, the knee RMS and the outcome.");
  m.def("walk", &walk, "strides"_a = 5, "state_file"_a = py::none(), "eta"_a = py::none(), "eta_file"_a = py::none(),
        "paper_g"_a = false, "cpg_phase"_a = py::none(), "params"_a = py::none(), "cpg"_a = "cpg_human.yaml",
        "k"_a = py::none(), "c"_a = py::none(), "healthy_joint_limits"_a = true, "model"_a = "prosthesis",
        "subject"_a = py::none(), "gait"_a = py::none(),
        "The coupled walker (walk): from the human-like periodic gait by default; subject: a person's file (height, "
        "body_mass: the body scaled, walk --subject); gait: a named gait of params/gaits (walk --gait, e.g. "
        "'amputee_tf19'), whose model, folder, CPG, start and person replace the defaults. Returns the outcome, the strides "
        "(times, lengths), the steps, the trajectory (dict of arrays) and the integrator statistics.");
}
