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
// the parameter folder's value, as in the apps); help(gaitgen.fit_knee) documents each. Bad input,
// an argument of the wrong type included, raises gaitgen.BadInput (a ValueError) with the apps'
// message in the Python parameters' names; a simulation that ends early is a result (`outcome`,
// `message`), as the apps' partial outputs are. Every simulation runs without the GIL, so Python
// threads can run several at once, and under an interrupt guard: Ctrl-C stops it as it stops the
// apps, and raises KeyboardInterrupt.
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "runtime/design/design_study.hpp"
#include "runtime/presentation/design_report.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/walker/subject_body.hpp"
#include "runtime/walker/walk_start.hpp"
#include "runtime/walker/named_gait.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/mechanics/kernel_evaluation.hpp"
#include "runtime/mechanics/model_loading.hpp"
#include "runtime/prosthesis/knee_fit_study.hpp"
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

double number(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) && !py::hasattr(value, "__float__"))
    throw gait::DataError(what + " must be a number, got " + py::repr(value).cast<std::string>());
  return value.cast<double>();
}

// A state's q or qd: a dict by coordinate name, or an array in the model's order.
json named_values(const py::object& values, const char* what, const gait_generated::ModelDescriptor& m) {
  json out = json::object();
  if (values.is_none()) return out;
  if (py::isinstance<py::dict>(values)) {
    for (const auto& [key, value] : values.cast<py::dict>())
      out[py::str(key).cast<std::string>()] = number(value, std::string(what) + "." + py::str(key).cast<std::string>());
    return out;
  }
  std::vector<double> v;
  try {
    v = values.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw gait::DataError(std::string(what) + " must be a dict by coordinate name or " + std::to_string(m.n_coords) +
                          " numbers in the model's order, got " + py::repr(values).cast<std::string>());
  }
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

// A thread count from Python, where a negative one is bad input rather than a huge unsigned one.
unsigned thread_count(int threads) {
  return static_cast<unsigned>(gait::kThreadsRange.check("threads (0: all cores)", threads));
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
  if (!params.is_none()) {
    if (!py::isinstance<py::dict>(params))
      throw gait::DataError("params must be a dict of parameter values by name, got " + py::repr(params).cast<std::string>());
    for (const auto& [key, value] : params.cast<py::dict>())
      p[py::str(key).cast<std::string>()] = number(value, "params." + py::str(key).cast<std::string>());
  }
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
  gait::kDrivenCyclesRange.check("cycles", cycles);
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

py::object landscape_dict(const gait::KneeFitResult& f) {
  const gait::KneeFitLandscape& l = f.landscape;
  if (l.xs.empty()) return py::none();
  return py::dict("x"_a = f.parameters[l.x].name, "y"_a = f.parameters[l.y].name, "xs"_a = array(l.xs),
                  "ys"_a = array(l.ys), "rms_deg"_a = to_python(json(l.rms_deg)));
}

py::dict fit_knee(const std::vector<std::string>& free, bool sensitivities, std::optional<double> k_start,
                  std::optional<double> c_start, const std::optional<std::map<std::string, double>>& start,
                  const std::optional<std::vector<int>>& fit_cycles, int validation_cycle, int cycles, int max_iterations,
                  int grid_points, int landscape, std::pair<double, double> fit_window, bool profiles, int threads,
                  bool progress, std::optional<std::string> journal, bool fresh, std::optional<std::string> data,
                  std::optional<std::string> events, std::optional<std::string> subject, std::optional<std::string> params,
                  int cycle, int harmonics, double hip_y_scale, double thigh_scale, std::optional<double> hip_y_offset,
                  std::optional<double> leg_length_scale, const std::string& events_method, const std::string& model) {
  const auto options = experiment_options(data, events, subject, params, cycle, harmonics, hip_y_scale, thigh_scale,
                                          hip_y_offset, leg_length_scale, events_method, model);
  gait::KneeFitOptions fo;
  fo.free = free;
  fo.sensitivities = sensitivities;
  fo.start.clear();
  if (start) fo.start.insert(start->begin(), start->end());
  fo.cycles = cycles, fo.max_iterations = max_iterations, fo.grid_points = grid_points, fo.landscape_points = landscape;
  fo.phase_window = {fit_window.first / 100, fit_window.second / 100};
  fo.profiles = profiles;
  fo.run.threads = thread_count(threads), fo.run.progress = progress;
  fo.journal_path = text_or_empty(journal), fo.journal_overwrite = fresh;
  const gait::KneeFitInputNames names{"cycle", "fit_cycles", "validation_cycle", "start", "free: "};
  const gait::KneeFitStudy study = interruptible([&] {
    gait::KneeFitCycles chosen = gait::fitted_knee_cycles(options, fit_cycles.value_or(std::vector<int>{}), names);
    gait::choose_validation_cycle(chosen, validation_cycle, names);
    gait::KneeFitStudy s = gait::knee_fit_study(options, chosen, fo, k_start, c_start, names);
    gait::run_knee_fit(s);
    return s;
  });
  const gait::KneeFitResult& f = study.result;
  py::list best;
  for (std::size_t i = 0; i < f.best.size(); ++i) best.append(run_dict(f.best[i], *study.fitted[i]));
  py::object lower_minimum = py::none();
  if (!f.lower_minimum.empty()) {
    py::dict values;
    for (std::size_t i = 0; i < f.parameters.size(); ++i) values[py::str(f.parameters[i].name)] = f.lower_minimum[i];
    lower_minimum = values;
  }
  return py::dict("k"_a = f.k, "c"_a = f.c, "c_over_k"_a = f.c_over_k, "se_k"_a = f.se_k, "se_c"_a = f.se_c,
                  "parameters"_a = fitted_parameters(f), "correlation"_a = to_python(json(f.correlation)),
                  "rms_deg"_a = f.rms_deg, "fit_cycles"_a = study.cycles.fitted, "rms_per_cycle"_a = array(f.rms_per_cycle),
                  "validation_cycle"_a = study.cycles.validation, "validation_rms_deg"_a = f.validation_rms_deg,
                  "lower_minimum"_a = lower_minimum, "lower_minimum_rms_deg"_a = f.lower_minimum_rms_deg,
                  "nested_rms_deg"_a = f.nested_rms_deg, "converged"_a = f.converged, "simulations"_a = f.simulations,
                  "reused_simulations"_a = f.reused_simulations, "iterations"_a = f.iterations,
                  "wall_seconds"_a = f.wall_seconds, "report"_a = f.report, "cost_history"_a = array(f.cost_history),
                  "path"_a = to_python(json(f.path)), "landscape"_a = landscape_dict(f), "best"_a = best[0],
                  "best_per_cycle"_a = best,
                  "validation"_a = study.held_out ? py::object(run_dict(f.validation, *study.held_out)) : py::none());
}

py::dict period_sweep(const std::string& param, double start, double stop, int points, std::optional<double> k, double c_over_k,
                      std::optional<double> c, int cycles, int transient, int output_per_cycle, int threads,
                      std::optional<std::string> data, std::optional<std::string> events, std::optional<std::string> subject,
                      std::optional<std::string> params, int cycle, int harmonics, double hip_y_scale, double thigh_scale,
                      std::optional<double> hip_y_offset, std::optional<double> leg_length_scale, const std::string& events_method,
                      const std::string& model) {
  gait::PeriodSweepSettings s;
  s.axis = {gait::parse_sweep_parameter(param), start, stop, points};
  s.k = k.value_or(NAN), s.c_over_k = c_over_k, s.c = c.value_or(NAN);  // k: the parameter folder's unless given
  s.cycles = cycles, s.transient = transient, s.output_per_cycle = output_per_cycle;
  s.validate();
  const unsigned workers = thread_count(threads);
  const auto options = experiment_options(data, events, subject, params, cycle, harmonics, hip_y_scale, thigh_scale,
                                          hip_y_offset, leg_length_scale, events_method, model);
  const std::vector<gait::SweepPoint> result = interruptible([&] {
    const gait::PeriodSweep sweep(options, s);
    gait::ProgressReporter line("period_sweep: point", static_cast<std::size_t>(sweep.size()));
    std::vector<gait::SweepPoint> out(static_cast<std::size_t>(sweep.size()));
    gait::parallel_for(out.size(), workers, [&](std::size_t i) {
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
  gait::kWalkStridesRange.check("strides", strides);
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
  if (cpg_phase) so.cpg_phase = gait::kCpgPhaseRange.check("cpg_phase", *cpg_phase);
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

py::dict tune_prosthesis(const std::string& gait_name, int designs, const std::vector<std::string>& free,
                         const std::map<std::string, std::pair<double, double>>& ranges, int grid, unsigned seed,
                         unsigned threads, std::optional<std::string> subject, std::optional<std::string> model,
                         std::optional<std::string> settings, const std::string& out, bool overwrite) {
  gait::DesignStudyOptions o = gait::named_gait_study(gait_name, text_or_empty(subject), text_or_empty(model));
  o.free = free;
  for (const auto& [name, range] : ranges) o.ranges.push_back({name, range});
  o.designs = designs, o.grid = grid, o.seed = seed, o.threads = threads;
  o.settings_file = text_or_empty(settings);
  o.out = out, o.overwrite = overwrite;
  gait::ensure_directory(out);
  const gait::DesignStudyResult result = interruptible([&] { return gait::run_design_study(o); });
  if (result.interrupted) throw py::error_already_set();
  gait::write_design_study_report(result, out, "gaitgen.tune_prosthesis(gait='" + gait_name + "', designs=" + std::to_string(designs) + ")");
  std::ifstream report_file(out + "/report.json");
  py::dict report = to_python(json::parse(report_file));
  report["designs_csv"] = out + "/designs.csv";
  return report;
}

std::string set_model_cache(const std::string& folder) {
  gait::set_model_cache_dir(folder);
  return gait::model_cache_dir();
}

std::vector<std::string> models() {
  std::vector<std::string> names;
  for (int i = 0; i < gait_generated::n_models; ++i) names.push_back(gait_generated::all_models[i]->name);
  return names;
}

// ---- errors as Python sees them ----

// The runtime's messages name the apps' options (--hip-y-scale); from Python they name the
// parameter, whose name is the option's with '_' for '-' (hip_y_scale).
std::string python_names(std::string s) {
  const auto lower = [](char ch) { return ch >= 'a' && ch <= 'z'; };
  const auto option_char = [&](char ch) { return lower(ch) || (ch >= '0' && ch <= '9') || ch == '-'; };
  for (std::size_t i = s.find("--"); i != std::string::npos; i = s.find("--", i + 1)) {
    const bool starts_word = i == 0 || !(option_char(s[i - 1]) || (s[i - 1] >= 'A' && s[i - 1] <= 'Z'));
    if (!starts_word || i + 2 >= s.size() || !lower(s[i + 2])) continue;
    s.erase(i, 2);
    for (; i < s.size() && option_char(s[i]); ++i)
      if (s[i] == '-') s[i] = '_';
  }
  return s;
}

// One function per parameter of f that converts a Python value to the parameter's C++ type as
// pybind11 does for the call, raising TypeError where the call would: the wrapper below uses them
// to name the parameter that failed.
template <class R, class... Args>
py::tuple converters(R (*)(Args...)) {
  return py::make_tuple(py::cpp_function([](std::decay_t<Args>) {})...);
}

// pybind11 reports an argument of the wrong type as a TypeError that lists the whole signature;
// each function of the module is called through this wrapper, which names the parameter and the
// value instead (gaitgen.BadInput), and shows pybind11's signature line as a Python signature.
constexpr const char* kWrapper = R"~(
import functools, inspect, typing

def checked(f, converters, BadInput):
    head, _, doc = f.__doc__.partition("\n")  # pybind11's first line: "name(a: int = 1, ...) -> dict"
    scope = dict(vars(typing))
    exec("def " + head + ": pass", scope)
    signature = inspect.signature(scope[f.__name__])
    convert = dict(zip(signature.parameters, converters))

    @functools.wraps(f)
    def call(*args, **kwargs):
        try:
            bound = signature.bind(*args, **kwargs)
        except TypeError as e:
            raise TypeError(f"{f.__name__}(): {e}") from None
        try:
            return f(*args, **kwargs)
        except TypeError as e:
            if "incompatible function arguments" not in str(e):
                raise
            error = e
        for name, value in bound.arguments.items():
            try:
                convert[name](value)
            except TypeError:
                shown = " ".join(repr(value).split())
                shown = shown if len(shown) <= 60 else shown[:57] + "..."
                expected = inspect.formatannotation(signature.parameters[name].annotation)
                raise BadInput(f"{f.__name__}: {name} must be {expected}, got {shown} ({type(value).__name__})") from None
        raise error

    call.__signature__ = signature
    call.__doc__ = doc.lstrip("\n")
    return call
)~";

// ---- docstrings (numpydoc) ----

constexpr const char* kModuleDoc = R"~(The gait model of a transfemoral amputee on a passive prosthesis, in-process.

The command-line apps' analyses as Python functions, with the apps' options as keyword arguments
and the apps' defaults: the generated kernels (``gait_eval``), the prosthesis driven by measured hip
motion (``prosthesis_sim``), the knee fit (``fit_knee``), period sweeps (``period_sweep``), the
coupled walker (``walk``) and design by simulation (``tune_prosthesis``). Results are dicts of numbers, strings and numpy arrays; ``help()`` of
each function lists every parameter with its unit and every key of its result.

Bad input (an unknown model, a missing file, a value out of range, an argument of the wrong type)
raises `BadInput`, a ValueError, with one line naming the parameter. A simulation that ends early
is a result (its ``outcome`` and ``message``), as the apps' partial outputs are. Every simulation
runs without the GIL, so Python threads can run several at once, and stops on Ctrl-C, which raises
KeyboardInterrupt.

Routine listings
----------------
models
    The generated models' names.
set_model_cache
    Where description files given as ``model`` are compiled to (the apps' ``--cache``).
evaluate
    Every generated kernel at one state (``gait_eval``).
simulate_prosthesis
    The prosthesis driven by the measured hip motion (``prosthesis_sim``).
fit_knee
    The prosthesis' parameters fitted to the measured knee angle (``fit_knee``).
period_sweep
    The period of the driven prosthesis over one parameter (``period_sweep``).
walk
    The coupled walker (``walk``).
tune_prosthesis
    The prosthesis settings that make a person walk best (``tune_prosthesis``).
BadInput
    The exception of bad input (a ValueError).

Examples
--------
>>> import gaitgen                            # PYTHONPATH=build/python
>>> run = gaitgen.simulate_prosthesis(k=20400, c=1020)
>>> round(run["rms_deg"], 1)
13.7
)~";

constexpr const char* kModelsDoc = R"~(The names of the generated models.

The models compiled into the module from models/*.yaml, as ``gait_eval --model`` accepts them
(the prosthesis descriptions among them are what `simulate_prosthesis` and the others take as
``model``).

Returns
-------
list of str
    The model names, e.g. 'coupled', 'double_pendulum', 'healthy', 'prosthesis'.

Raises
------
TypeError
    When given an argument (it takes none).

Examples
--------
>>> "prosthesis" in gaitgen.models()
True
)~";

constexpr const char* kSetModelCacheDoc = R"~(Sets where description files given as ``model`` are compiled to.

The apps' ``--cache`` for this process: a ``model="PATH.yaml"`` of `evaluate`, `simulate_prosthesis`,
`fit_knee`, `period_sweep` or `walk` is a description of one's own, generated and compiled into a
shared object at its first use and cached in this folder (keyed by the description and the
generator's output), so that later runs and processes compile nothing.

Parameters
----------
folder : str
    The cache folder (made when needed). An empty string restores the default: $GAIT_MODEL_CACHE,
    else $XDG_CACHE_HOME/gaitgen, else ~/.cache/gaitgen.

Returns
-------
str
    The cache folder now in use.

Raises
------
BadInput
    When `folder` is not a string.

Examples
--------
>>> import tempfile
>>> gaitgen.set_model_cache(tempfile.mkdtemp()) != ""
True
>>> _ = gaitgen.set_model_cache("")
)~";

constexpr const char* kEvaluateDoc = R"~(Every generated kernel of a model at one state.

The in-process ``gait_eval --model MODEL --states FILE`` for one state: the mass matrix, the bias
and gravity forces, the loop closure, the points, force elements and joints, as the generated C++
kernels compute them. Units are SI: lengths m, angles rad, masses kg, forces N, torques N m; the
entries of vectors and matrices over the coordinates have the unit of their coordinate (m or rad).

Parameters
----------
model : str
    The model's name (`models` lists them), e.g. 'prosthesis', 'coupled', 'double_pendulum', or a
    description file 'PATH.yaml', compiled at its first use and cached (`set_model_cache`)
    (``--model``).
q : dict or array_like, optional
    The generalized coordinates [m or rad]: a dict by coordinate name (coordinates not named: 0) or
    one number per coordinate in the model's order (``names['coordinates']`` of the result).
    Default None: all 0.
qd : dict or array_like, optional
    The coordinates' rates [m/s or rad/s], as `q`. Default None: all 0.
params : dict, optional
    Parameter values by name that replace the description's (in the units of
    ``names['parameter_units']``, e.g. l_t2 [m]). Default None: the description's values.

Returns
-------
dict
    The kernels' values, with the keys

    q, qd : dict
        The state used, by coordinate name [m or rad; m/s or rad/s].
    params : dict
        Every parameter's value used, by name (units: ``names['parameter_units']``).
    M : numpy.ndarray
        The mass matrix M(q), n x n [kg, kg m, kg m^2].
    h : numpy.ndarray
        The Coriolis and centrifugal forces h = C(q, qd) qd, n [N or N m].
    N : numpy.ndarray
        The gravity forces N(q) = dV/dq, n [N or N m].
    xi : numpy.ndarray
        The loop-closure residual xi(q) (0 when closed) [m].
    Phi : numpy.ndarray
        The constraint Jacobian d xi / d q, constraints x n.
    dPhi_dt_qd : numpy.ndarray
        The velocity part of the constraint acceleration, dPhi/dt qd [m/s^2].
    kinetic_energy, potential_energy : float
        T and V [J].
    points : dict
        Per named point: ``position`` (x, y) [m], ``velocity`` [m/s] and ``jacobian`` d r / d q
        (2 x n).
    force_elements : dict
        Per force element: ``length`` [m], ``gradient`` dl/dq (n) and ``rate`` dl/dt [m/s].
    joints : dict
        Per joint: ``angle`` [rad, flexion positive], ``gradient`` d theta / d q (n) and ``rate``
        [rad/s].
    names : dict
        The model's names: ``model``, ``source`` (its description file), ``parameters_folded``,
        ``coordinates``, ``parameters``, ``parameter_units``, ``points``, ``force_elements``,
        ``joints``, ``constraints``.

Raises
------
BadInput
    An unknown model, coordinate or parameter, a value that is not a finite number, a q or qd with
    the wrong number of values, or an argument of the wrong type.

Examples
--------
>>> r = gaitgen.evaluate("double_pendulum", {"th1": 0.3})
>>> r["M"].shape
(2, 2)
>>> r = gaitgen.evaluate("prosthesis", {"a2": 0.3, "a22": 0.1})
>>> round(r["joints"]["knee2"]["angle"], 3)
0.2
)~";

// The options of the driven prosthesis that simulate_prosthesis, fit_knee and period_sweep share
// (runtime/interface/shared_options.hpp's add_experiment_options).
constexpr const char* kExperimentParameters = R"~(data : str, optional
    The measured gait record that drives the model: a CSV with the columns t [s], hip_x, hip_y
    [m], thigh_angle and knee_angle [rad] (``--data``). Default None: the bundled record,
    data/gait_primary.csv.
events : str, optional
    Its gait events: a CSV with the columns event, t [s], method (``--events``). Default None: the
    bundled record's, data/gait_primary_events.csv.
subject : str, optional
    The subject file: segment lengths [m] (they set the leg length scale), the stance penetration
    [m] (it sets the hip offset), belt_speed [m/s] for a treadmill record without hip_x_ground
    (``--subject``). Default None: data/gait_primary.subject.yaml.
params : str, optional
    The parameter folder (``--params``). Default None: the project's params/.
cycle : int, default 2
    The measured cycle that drives the model, heel strike n to n + 1, 1-based (``--cycle``).
harmonics : int, default 8
    Fourier harmonics of the drive, 1 to 40 (``--harmonics``).
hip_y_scale : float, default 1.0
    Factor on the vertical hip excursion about its mean, 0 to 3 (the paper's FIGURE 6: 1.06;
    ``--hip-y-scale``).
thigh_scale : float, default 1.0
    Factor on the thigh angle's excursion about its mean, 0 to 3 (``--thigh-scale``).
hip_y_offset : float, optional
    Offset subtracted from the measured hip height [m], -0.5 to 0.5 (``--hip-y-offset``). Default
    None: from the data (the straight leg's sole penetrates the ground by the subject's stance
    penetration, centred over stance).
leg_length_scale : float, optional
    Factor on the socket and pylon lengths, 0.5 to 1.5 (``--leg-length-scale``). Default None: from
    the data (the straight leg as long as the subject's thigh and shank).
events_method : str, default 'grf_20N'
    Which heel strikes of the events file count: 'grf_20N' (force plate) or 'kinematic'
    (``--events-method``).
model : str, default 'prosthesis'
    The prosthesis description models/<model>.yaml with its constants <params>/<model>.yaml:
    'prosthesis' (the four-bar knee with a hydraulic cylinder) or 'prosthesis_single_axis' (a
    single-axis knee with a rotational hydraulic unit), or a description file 'PATH.yaml' of one's
    own, compiled at its first use and cached (`set_model_cache`), with its constants
    <params>/<stem>.yaml (``--model``).
)~";

// The keys of one run of the driven prosthesis (run_dict).
constexpr const char* kRunKeys = R"~(    outcome : str
        'completed', or why the simulation stopped early ('solver_failure', 'singular_constraint',
        'non_finite', ...).
    message : str
        Empty when completed, else what stopped it.
    period : float
        The driving cycle's period T [s].
    phase : numpy.ndarray
        t / T of the measured samples of the cycle [1].
    knee_model : numpy.ndarray
        The model's knee angle over the last simulated cycle at those samples [rad].
    knee_measured : numpy.ndarray
        The measured knee angle at the same samples [rad].
    rms_deg : float
        RMS of knee_model - knee_measured [deg].
    section : numpy.ndarray
        The stroboscopic section once per driving cycle at the drive's heel strike, (cycles + 1) x
        3: knee angle [rad], knee rate [rad/s], prosthetic foot angle b2 [rad].
    trajectory : dict
        The recorded trajectory, one numpy array per column: t [s], the coordinates [m, rad] and
        their rates (d...), joint angles and rates, contact forces [N], force-element lengths [m]
        and forces [N], joint torques [N m].
    stats : dict
        The integrator's counts: steps, rhs_evals, jacobian_evals, newton_iterations,
        error_test_failures, newton_convergence_failures, root_evals.
    experiment : str
        The experiment in one line: the cycle, its period, harmonics, scales and hip offset.
)~";

constexpr const char* kSimulateHead = R"~(The prosthesis driven by the measured hip motion.

The in-process ``prosthesis_sim``: the hip's position and the thigh's angle of one measured cycle
(a Fourier series) drive the prosthesis for `cycles` cycles; the last simulated cycle's knee angle
is compared with the measured one. No files are written.

Parameters
----------
k : float, optional
    The knee stiffness: the four-bar's hydraulic k [N/m] (the paper: 20400), the single-axis
    knee's knee_stiffness [N m/rad] (``--k``). Default None: the parameter folder's
    <model>.yaml (hydraulic_stiffness 20400 N/m; knee_stiffness 20 N m/rad).
c : float, optional
    The knee damping: the four-bar's hydraulic c [N s/m] (the paper: c/k = 0.05 s), the single-axis
    knee's knee_damping [N m s/rad] (``--c``). Default None: the parameter folder's <model>.yaml
    (hydraulic_damping 1020 N s/m; knee_damping 1 N m s/rad).
cycles : int, default 10
    Driving cycles to simulate, at least 1 (``--cycles``).
output_per_cycle : int, default 400
    Trajectory rows per driving cycle (does not change the integration).
)~";

constexpr const char* kSimulateTail = R"~(
Returns
-------
dict
    The run, with the keys

    k, c : float
        The knee stiffness and damping simulated (given or the file's), in the units above.
)~";

constexpr const char* kSimulateEnd = R"~(
Raises
------
BadInput
    A missing or malformed file, an unknown model or events method, a value out of its range (k,
    c, cycles, the scales), or an argument of the wrong type.

Examples
--------
>>> run = gaitgen.simulate_prosthesis(k=20400, c=1020, cycles=10)
>>> run["outcome"], round(run["rms_deg"], 1)
('completed', 13.7)
>>> knee = gaitgen.simulate_prosthesis(cycles=2, model="prosthesis_single_axis")
>>> knee["k"], knee["c"]
(20.0, 1.0)
)~";

constexpr const char* kFitHead = R"~(The prosthesis' parameters fitted to the measured knee angle.

The in-process ``fit_knee``: a log grid over up to three free parameters around the start, then
Levenberg-Marquardt (Ceres) on the knee angle of the last of `cycles` simulated cycles against the
measured one, over every fitted cycle together; per free parameter a standard error, a 95 %
profile interval, whether it sits at a bound and a verdict in words; the RMS on a held-out cycle.
The app's ``--out`` files are not written (the result holds their numbers); a journal is written
only when `journal` is given.

Parameters
----------
free : list of str, default ['k', 'c']
    The free parameters: 'k' and 'c' (the knee's stiffness and damping) or any name of the
    parameter folder's <model>.yaml or of the prosthesis description with a fit_range there, e.g.
    ['k', 'c', 'cylinder_lower_offset'] (``--free``). The others keep their file values.
sensitivities : bool, default False
    Levenberg-Marquardt's Jacobian from CVODES forward sensitivities (one run) instead of forward
    differences (``--sensitivities``).
k_start : float, optional
    Start of k: the four-bar's hydraulic k [N/m], the single-axis knee's knee_stiffness [N m/rad]
    (``--k-start``). Default None: half the parameter file's value (four-bar: 10200 N/m).
c_start : float, optional
    Start of c: the four-bar's hydraulic c [N s/m], the single-axis knee's knee_damping
    [N m s/rad] (``--c-start``). Default None: half the parameter file's value (four-bar: 510 N s/m).
start : dict, optional
    Start values of other free parameters by name, in their file units, e.g.
    {'cylinder_lower_offset': 0.01} [m] or {'knee_stiffness': 0.6} [N m/rad] (``--start
    name=value,...``); a name that is not free is bad input. Default None: their file values.
fit_cycles : list of int, optional
    The measured cycles fitted together, 1-based (``--fit-cycles``). Default None: [cycle].
validation_cycle : int, default -1
    The held-out measured cycle whose RMS at the fitted values is reported
    (``--validation-cycle``); -1: the first cycle of the record that is not fitted, if any; 0: none.
cycles : int, default 6
    Simulated driving cycles per evaluation, 1 to 10000; the last one is compared (``--cycles``).
max_iterations : int, default 25
    Levenberg-Marquardt iterations, 0 to 10000 (``--max-iterations``).
grid_points : int, default 5
    Points per free parameter of the start grid over the first three free parameters (log-spaced
    over start / 3 to start * 3 for a positive fit_range, else evenly over the fit_range); 0: no
    grid, Levenberg-Marquardt from the start itself. The app always uses 5.
landscape : int, default 11
    n x n cost landscape over the two most correlated free parameters, the others at their fitted
    values (``--landscape``); 0: none (it needs two free parameters).
fit_window : tuple of float, default (0.0, 100.0)
    The part of each cycle fitted, from and to in % of the cycle from heel strike (``--fit-window
    from,to``), e.g. (60, 100): the swing alone.
profiles : bool, default True
    Compute the 95 % profile intervals (a few dozen simulations per side); False: standard errors
    only (``--no-profiles``).
threads : int, default 0
    Threads for the simulations; 0: all cores (``--threads``).
progress : bool, default False
    Progress lines on stderr (the grid, the iterations, the profiles), as the app prints them.
journal : str, optional
    A CSV file that journals every simulation (the app writes <out>/fit_journal.csv): a fit
    stopped with Ctrl-C and called again with the same arguments resumes from it and reaches the
    identical result. A journal of another configuration is replaced, with a line on stderr.
    Default None: no journal.
fresh : bool, default False
    Ignore and replace the journal instead of resuming from it (``--fresh``).
)~";

constexpr const char* kFitEnd = R"~(
Returns
-------
dict
    The fit, with the keys

    k, c : float
        The knee's stiffness and damping at the fit (fitted, or the file's when not free):
        four-bar N/m and N s/m, single-axis knee N m/rad and N m s/rad.
    c_over_k : float
        c / k [s for the four-bar].
    se_k, se_c : float
        Their standard errors (NaN when not free or not defined), in the units of k and c.
    parameters : dict
        Per free parameter by its file name (k: hydraulic_stiffness or knee_stiffness, c:
        hydraulic_damping or knee_damping): ``value`` and ``unit`` (its file unit), ``std_error``
        (NaN: not defined), ``interval_lower``, ``interval_upper`` (the 95 % profile interval; NaN:
        open on that side, or profiles off), ``at_bound``, ``identified`` (a standard error and
        both interval ends) and ``verdict`` (in words).
    correlation : numpy.ndarray
        The free parameters' correlation matrix, in the order of `free` (NaN where a standard
        error is not defined).
    rms_deg : float
        The RMS of the knee angle over every fitted cycle at the fit [deg].
    fit_cycles : list of int
        The measured cycles fitted.
    rms_per_cycle : numpy.ndarray
        The RMS per fitted cycle [deg].
    validation_cycle : int
        The held-out cycle (0: none).
    validation_rms_deg : float
        The RMS on the held-out cycle at the fitted values [deg] (NaN: none).
    lower_minimum : dict or None
        When a profile met a cost clearly below the fit's (the fit is a local minimum): the free
        parameters' values there, by name (a `start` for another fit); else None.
    lower_minimum_rms_deg : float
        The RMS there [deg] (NaN: none).
    nested_rms_deg : float
        With k, c and more free: the RMS of the nested k, c fit it also starts from [deg] (NaN:
        none run).
    converged : bool
        Ceres' convergence.
    simulations : int
        The simulations this fit ran (the nested fit's not counted).
    reused_simulations : int
        The simulations taken from the journal instead.
    iterations : int
        Levenberg-Marquardt iterations.
    wall_seconds : float
        The fit's wall time [s].
    report : str
        Ceres' brief report.
    cost_history : numpy.ndarray
        The cost (half the sum of squared residuals [rad^2]) per iteration.
    path : numpy.ndarray
        The free parameters' values at the start of the refinement and after each iteration,
        iterations x free.
    landscape : dict or None
        The cost landscape (None when `landscape` is 0 or fewer than two parameters are free):
        ``x``, ``y`` (the two parameters' names), ``xs``, ``ys`` (their grid values, file units)
        and ``rms_deg`` (the RMS [deg] at (xs[i], ys[j]) in row j, column i; NaN where a
        simulation failed).
    best : dict
        The run at the fitted values on the first fitted cycle, with the keys of
        `simulate_prosthesis`'s result but k and c.
    best_per_cycle : list of dict
        Those runs, one per fitted cycle.
    validation : dict or None
        The held-out cycle's run at the fitted values (as `best`), or None.

Raises
------
BadInput
    A free parameter or start name that is unknown, has no fit_range or is free twice, a start
    outside its fit_range, a measured cycle the record does not have, a value out of its range, a
    missing or malformed file, or an argument of the wrong type.

Examples
--------
The fit of the README (k identified, c not), in about 20 s:

>>> fit = gaitgen.fit_knee(k_start=10200, c_start=510)  # doctest: +SKIP
>>> fit["parameters"]["hydraulic_stiffness"]["identified"]  # doctest: +SKIP
True

A quick one over both measured cycles of the bundled record (none is left to hold out):

>>> quick = gaitgen.fit_knee(cycles=3, grid_points=2, landscape=0, profiles=False, fit_cycles=[1, 2])
>>> quick["fit_cycles"], quick["validation_cycle"], quick["rms_per_cycle"].shape
([1, 2], 0, (2,))
)~";

constexpr const char* kSweepHead = R"~(The period of the driven prosthesis over one swept parameter.

The in-process ``period_sweep --param P --from START --to STOP --points N``: per point the
prosthesis driven as `simulate_prosthesis` drives it for `cycles` cycles; after `transient`
cycles the stroboscopic section (knee angle, knee rate, foot angle at the drive's heel strike) is
sampled once per cycle and its period detected (1 to 8; the samples n cycles apart agree to 0.02 in
units of 1 deg, 10 deg/s and 1 deg). The points run in parallel. No files are written.

Parameters
----------
param : str, default 'k'
    The swept parameter: 'k' [N/m], 'c' [N s/m], 'c_over_k' or 'c/k' [s], 'hip_y_scale' [1],
    'thigh_scale' [1], 'hip_y_offset' [m] (``--param``); k and c of the single-axis knee in
    N m/rad and N m s/rad.
start : float, default 20400.0
    The first value of `param`, in its unit (``--from``).
stop : float, default 12000.0
    The last value of `param` (``--to``).
points : int, default 60
    The number of values, linearly spaced from start to stop, both included (``--points``).
k : float, optional
    The knee stiffness when k is not swept [N/m; single-axis knee N m/rad] (``--k``). Default
    None: the parameter folder's <model>.yaml.
c_over_k : float, default 0.05
    The damping follows k: c = c_over_k * k [s] (the paper: 0.05), unless c or c/k is swept or c
    is given (``--c-over-k``).
c : float, optional
    A fixed damping instead of c = c_over_k * k [N s/m; single-axis knee N m s/rad] (``--c``).
    Default None: c follows k.
cycles : int, default 60
    Driving cycles per point (``--cycles``).
transient : int, default 30
    Cycles dropped before the section is sampled, below `cycles` (``--transient``).
output_per_cycle : int, default 100
    Trajectory rows per cycle, which does not change the integration (``--rows-per-cycle``).
threads : int, default 0
    Worker threads; 0: all cores (``--threads``).
)~";

constexpr const char* kSweepEnd = R"~(
Returns
-------
dict
    The sweep, one entry per point in every array and list, with the keys

    parameter : str
        The swept parameter's name, as given.
    value : numpy.ndarray
        Its value at each point, in its unit.
    period : numpy.ndarray
        The detected period in driving cycles (1 to 8; 0: none found: quasi-periodic, chaotic or
        still converging).
    spread : numpy.ndarray
        The scaled distance of the samples of that period, or the closest miss [1, in units of
        1 deg, 10 deg/s, 1 deg].
    rms_deg : numpy.ndarray
        The knee angle against the measured one over the last cycle [deg] (NaN: failed).
    k, c : numpy.ndarray
        The knee stiffness and damping of each point [N/m, N s/m; single-axis knee N m/rad,
        N m s/rad].
    hip_y_offset : numpy.ndarray
        The hip offset used [m] (from the data unless given or swept).
    outcome : list of str
        Each simulation's outcome ('completed', 'solver_failure', ...; 'error': the point's input
        was refused).
    message : list of str
        Empty when completed, else what stopped it.

Raises
------
BadInput
    An unknown parameter, inconsistent settings (transient >= cycles, too few section samples),
    values out of their range, a missing or malformed file, or an argument of the wrong type.

Examples
--------
>>> sweep = gaitgen.period_sweep(start=20400, stop=14000, points=4, cycles=8, transient=4)
>>> sweep["period"]
array([1., 1., 1., 1.])
)~";

constexpr const char* kTuneDoc = R"~(Design by simulation: the prosthesis settings that make a person walk best.

The in-process ``tune_prosthesis`` (``build/apps/tune_prosthesis``): NSGA-II over the knee's free
settings of a named gait's subject, each design's periodic gait continued from its nearest
evaluated neighbour with the subject's CPG fixed, judged by five objectives (step-time and
step-length asymmetry [%], the sound foot's peak vertical force [body weights], the CPG torques'
squared integral per metre [(N m)^2 s/m], the healthy leg's RMS distance from the sound side
[deg]) under the constraints periodic, stable with a margin and at the subject's speed
(params/design_study.yaml). Writes the app's files into `out` (designs.csv, report.json, figures,
animation.html) and resumes from its journal there.

Parameters
----------
gait : str, default 'amputee_tf19'
    The named gait of params/gaits: the subject at its current setting (``--gait``).
designs : int, default 200
    Designs the search evaluates, a multiple of the population (``--designs``); the current setting
    is one more.
free : list of str, default []
    Free parameters: 'k', 'c' or names of the knee's constants file with a fit_range (``--free``);
    empty: k, c and the four-bar's cylinder_lower_offset.
ranges : dict of str to (float, float), default {}
    Search ranges inside the fit_range, e.g. {'k': (10, 300)} (``--range``); empty: the fit_range.
grid : int, default 0
    The brute-force check: also an N x N grid of the two free parameters (``--grid``).
seed : int, default 1
    NSGA-II's seed (``--seed``).
threads : int, default 0
    Threads (0: all cores); the designs.csv is the same for any number (``--threads``).
subject : str, optional
    The person's subject file (``--subject``). Default: the gait's reference record's.
model : str, optional
    The knee description (``--model``). Default: the gait's.
settings : str, optional
    The study's settings file (``--settings``). Default: params/design_study.yaml.
out : str, default 'out/tune_prosthesis'
    The output folder (``--out``).
overwrite : bool, default False
    Replace journals of another study in `out` (``--overwrite``).

Returns
-------
dict
    report.json as a dict: the study, `current` and `recommended` (parameters, objectives,
    largest_modulus, gait-quality targets, the change against the current setting), the outcome
    counts, the Pareto set, `brute_force` with a grid; and ``designs_csv``, the table's path.

Raises
------
BadInput
    For an unknown gait or parameter, a range outside its fit_range, or a budget that is not a
    multiple of the population.

Examples
--------
>>> import tempfile
>>> try:
...     gaitgen.tune_prosthesis(designs=30, out=tempfile.mkdtemp())
... except gaitgen.BadInput as e:
...     print(e)
designs 30 must be a positive multiple of the population (20, design_study.yaml)
)~";

constexpr const char* kWalkDoc = R"~(The coupled walker: the healthy leg, the prosthesis and the CPG.

The in-process ``walk``: the coupled model walks `strides` strides (prosthetic heel strike to
prosthetic heel strike) from the human-like periodic gait (params/human_gait_state.json with
cpg_human.yaml) unless another start is given. No files are written.

Parameters
----------
strides : int, default 5
    Strides to walk, at least 1 (``--strides``).
state_file : str, optional
    A JSON file with a full state {"names": [...], "y": [...]} (find_gait's
    fixed_point_state.json), CPG state included (``--state-file``). Default None: the default
    start (see above; another knee or a person's body starts from params/human_gait_start.json).
eta : list of float, optional
    The Eq. (18) start vector: a1, a2, a1 - a11, a2 - a22, b1 [rad] and their rates [rad/s], 10
    numbers (``--eta``). Default None.
eta_file : str, optional
    A JSON file with the Eq. (18) vector ([10 numbers] or {"eta": [...], "cpg_phase": p})
    (``--eta-file``). Default None.
paper_g : bool, default False
    Start from the paper's optimal particle g, section 3.3 (``--paper-g``). Give at most one of
    state_file, eta, eta_file and paper_g.
cpg_phase : float, optional
    The initial CPG phase in [0, 1), a fraction of the CPG's period (``--cpg-phase``). Default
    None: the eta file's cpg_phase, else params/walk.yaml's cpg_initial_phase.
params : str, optional
    The parameter folder (``--params``). Default None: the project's params/ (or the named gait's).
cpg : str, default 'cpg_human.yaml'
    The CPG parameter file in the parameter folder: cpg_human.yaml (the human-like gait search's),
    cpg_walk.yaml (the earlier walking network) or cpg.yaml (fitted to the measured gait)
    (``--cpg``).
k : float, optional
    The knee stiffness: the four-bar's hydraulic k [N/m], the single-axis knee's knee_stiffness
    [N m/rad] (``--k``). Default None: the constants file's.
c : float, optional
    The knee damping: the four-bar's hydraulic c [N s/m], the single-axis knee's knee_damping
    [N m s/rad] (``--c``). Default None: the constants file's.
healthy_joint_limits : bool, default True
    The healthy knee's and ankle's stops of params/healthy_joints.yaml; False: without them
    (``--no-healthy-joint-limits``).
model : str, default 'prosthesis'
    The prosthesis description: 'prosthesis' (the four-bar knee), 'prosthesis_single_axis', or a
    description file 'PATH.yaml', compiled at its first use (``--model``).
subject : str, optional
    A person's file (height [m], body_mass [kg] with the prosthesis): the body is scaled from it by
    Winter's table, params/anthropometry.yaml (``--subject``). Default None: the descriptions'
    body (or the named gait's person).
gait : str, optional
    A named gait of params/gaits, e.g. 'human' or 'amputee_tf19': its model, parameter folder,
    CPG, periodic state and person replace the defaults, each unless given (``--gait``). Default
    None.

Returns
-------
dict
    The walk, with the keys

    outcome : str
        'completed', or why it ended early ('fall', 'stalled', 'time_limit', 'solver_failure',
        'singular_constraint', 'non_finite').
    message : str
        Empty when completed, else what ended it.
    strides : int
        The complete strides walked.
    stride_time : numpy.ndarray
        Each stride's duration [s].
    stride_length : numpy.ndarray
        Each stride's length, the hip's advance [m].
    mean_stride_time : float
        Over the strides [s] (0: none).
    mean_speed : float
        Over the strides [m/s] (0: none).
    steps : list of dict
        Both feet's steps in time order (the start counts as a prosthetic step): ``foot``
        ('healthy' or 'prosthetic'), ``t`` [s], ``point`` (the point that touched first: heel1,
        toe1, heel2, toe2) and ``hip_x`` [m].
    trajectory : dict
        The recorded trajectory, one numpy array per column: t [s], the coordinates [m, rad], their
        rates (d...), joint angles and rates, contact forces [N], CPG states.
    stats : dict
        The integrator's counts: steps, rhs_evals, jacobian_evals, newton_iterations,
        error_test_failures, newton_convergence_failures, root_evals.
    wall_seconds : float
        The walk's wall time [s].

Raises
------
BadInput
    More than one start given, an eta without 10 numbers, an unknown model or named gait, a
    missing or malformed file, a value out of its range, or an argument of the wrong type.

Examples
--------
>>> w = gaitgen.walk(strides=2)
>>> w["outcome"], w["strides"]
('completed', 2)
>>> tf19 = gaitgen.walk(strides=2, gait="amputee_tf19")
)~";

}  // namespace

PYBIND11_MODULE(gaitgen, m) {
  m.doc() = kModuleDoc;
  static py::exception<gait::DataError> bad_input(m, "BadInput", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gait::DataError& e) {
      PyErr_SetString(bad_input.ptr(), python_names(e.what()).c_str());
    } catch (const gait::ParameterError& e) {
      PyErr_SetString(bad_input.ptr(), python_names(e.what()).c_str());
    } catch (const gait::ResultsFileError& e) {  // a malformed journal
      PyErr_SetString(bad_input.ptr(), python_names(e.what()).c_str());
    }
  });
  const std::string experiment = kExperimentParameters;
  m.def("models", &models, kModelsDoc);
  m.def("set_model_cache", &set_model_cache, "folder"_a, kSetModelCacheDoc);
  m.def("evaluate", &evaluate, "model"_a, "q"_a = py::none(), "qd"_a = py::none(), "params"_a = py::none(), kEvaluateDoc);
  m.def("simulate_prosthesis", &simulate_prosthesis, "k"_a = py::none(), "c"_a = py::none(), "cycles"_a = 10,
        "output_per_cycle"_a = 400, "data"_a = py::none(), "events"_a = py::none(), "subject"_a = py::none(),
        "params"_a = py::none(), "cycle"_a = 2, "harmonics"_a = 8, "hip_y_scale"_a = 1.0, "thigh_scale"_a = 1.0,
        "hip_y_offset"_a = py::none(), "leg_length_scale"_a = py::none(), "events_method"_a = "grf_20N",
        "model"_a = "prosthesis", (kSimulateHead + experiment + kSimulateTail + kRunKeys + kSimulateEnd).c_str());
  m.def("fit_knee", &fit_knee, "free"_a = std::vector<std::string>{"k", "c"}, "sensitivities"_a = false,
        "k_start"_a = py::none(), "c_start"_a = py::none(), "start"_a = py::none(), "fit_cycles"_a = py::none(),
        "validation_cycle"_a = -1, "cycles"_a = 6, "max_iterations"_a = 25, "grid_points"_a = 5, "landscape"_a = 11,
        "fit_window"_a = std::make_pair(0.0, 100.0), "profiles"_a = true, "threads"_a = 0, "progress"_a = false,
        "journal"_a = py::none(), "fresh"_a = false, "data"_a = py::none(), "events"_a = py::none(),
        "subject"_a = py::none(), "params"_a = py::none(), "cycle"_a = 2, "harmonics"_a = 8, "hip_y_scale"_a = 1.0,
        "thigh_scale"_a = 1.0, "hip_y_offset"_a = py::none(), "leg_length_scale"_a = py::none(),
        "events_method"_a = "grf_20N", "model"_a = "prosthesis", (kFitHead + experiment + kFitEnd).c_str());
  m.def("period_sweep", &period_sweep, "param"_a = "k", "start"_a = 20400.0, "stop"_a = 12000.0, "points"_a = 60,
        "k"_a = py::none(), "c_over_k"_a = 0.05, "c"_a = py::none(), "cycles"_a = 60, "transient"_a = 30,
        "output_per_cycle"_a = 100, "threads"_a = 0, "data"_a = py::none(), "events"_a = py::none(),
        "subject"_a = py::none(), "params"_a = py::none(), "cycle"_a = 2, "harmonics"_a = 8, "hip_y_scale"_a = 1.0,
        "thigh_scale"_a = 1.0, "hip_y_offset"_a = py::none(), "leg_length_scale"_a = py::none(),
        "events_method"_a = "grf_20N", "model"_a = "prosthesis", (kSweepHead + experiment + kSweepEnd).c_str());
  m.def("walk", &walk, "strides"_a = 5, "state_file"_a = py::none(), "eta"_a = py::none(), "eta_file"_a = py::none(),
        "paper_g"_a = false, "cpg_phase"_a = py::none(), "params"_a = py::none(), "cpg"_a = "cpg_human.yaml",
        "k"_a = py::none(), "c"_a = py::none(), "healthy_joint_limits"_a = true, "model"_a = "prosthesis",
        "subject"_a = py::none(), "gait"_a = py::none(), kWalkDoc);

  m.def("tune_prosthesis", &tune_prosthesis, "gait"_a = "amputee_tf19", "designs"_a = 200,
        "free"_a = std::vector<std::string>{}, "ranges"_a = std::map<std::string, std::pair<double, double>>{}, "grid"_a = 0,
        "seed"_a = 1u, "threads"_a = 0u, "subject"_a = py::none(), "model"_a = py::none(), "settings"_a = py::none(),
        "out"_a = "out/tune_prosthesis", "overwrite"_a = false, kTuneDoc);

  py::dict scope;
  py::exec(kWrapper, scope);
  const py::object checked = scope["checked"];
  const std::pair<const char*, py::tuple> functions[] = {
      {"models", converters(&models)}, {"set_model_cache", converters(&set_model_cache)}, {"evaluate", converters(&evaluate)},
      {"simulate_prosthesis", converters(&simulate_prosthesis)}, {"fit_knee", converters(&fit_knee)},
      {"period_sweep", converters(&period_sweep)}, {"walk", converters(&walk)},
      {"tune_prosthesis", converters(&tune_prosthesis)}};
  for (const auto& [name, convert] : functions) m.attr(name) = checked(m.attr(name), convert, bad_input);
}
