// walk: the coupled heterogeneous model (healthy limb driven by the Matsuoka CPG + passive
// four-bar prosthesis, seed paper section 3.3, FIGURE 7) walking from an Eq. (18) initial state.
//
//   walk --strides 20 --out out/walk      # the human-like periodic gait (params/human_gait_state.json)
//   walk --eta-file params/human_gait_start.json --strides 20   # the search's start for it
//   walk --cpg cpg_walk.yaml --eta-file params/walk_best_eta.json --no-healthy-joint-limits   # the earlier gait
//   walk --paper-g --strides 5 --out out/walk                # the paper's optimal particle g
//   walk --eta -0.22,0.38,0.02,0.04,-0.01,-0.13,-1.9,0.63,0.62,0.14 --out out/walk
//   walk --eta-file eta.json --out out/walk   # {"eta": [10 numbers], "cpg_phase": p} or [10 numbers]
//   walk --state-file out/gait/fixed_point_state.json --strides 100   # a full state (find_gait's fixed point)
//   walk --subject person.subject.yaml --strides 5   # the body of a person (height, body_mass; Winter's table)
//   walk --reference out/amputees/TF19 --model prosthesis_single_axis   # against an amputee's record pair
//
// Simulates N strides (prosthetic heel strike to prosthetic heel strike) or until a fall, and
// writes into --out: trajectory.csv (coordinates, rates, joint angles, torques, contact forces,
// cylinder, CPG outputs and states), steps.csv (steps and strides), summary.json (strides walked,
// speed, stride time, outcome), snapshots.png (stick figures over one gait cycle),
// joint_angles.png (healthy knee and hip over the gait cycle against the measured data),
// animation.html (the walk in a browser: stick figure, ground reactions, joint angles) and, with
// --opensim, coordinates.mot and ground_reactions.sto (the motion for OpenSim).
//
// Exit status: 0 N strides walked, 2 bad input (named), 3 fall or stall before N strides,
// 4 CVODE failure, 5 singular linkage, 6 non-finite state (named); outputs are written in every case
// after the simulation started, the trajectory marked partial (trajectory.meta.json) when the walk ended early.
#include <CLI/CLI.hpp>

#include <optional>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/motion_files.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/walk_start.hpp"
#include "runtime/walker/named_gait.hpp"
#include "runtime/interface/reference_options.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/support/shared_files.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/walker/gait_quality.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/mechanics/assembly.hpp"
#include "runtime/presentation/stick_figure.hpp"

using namespace gait;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;

Eq18Vector parse_eta_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      throw ParameterError("--eta: '" + item + "' is not a number");
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos) throw ParameterError("--eta: '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != 10) throw ParameterError("--eta needs 10 comma-separated numbers (Eq. 18), got " + std::to_string(v.size()));
  Eq18Vector eta;
  for (int i = 0; i < 10; ++i) {
    if (!std::isfinite(v[i])) throw ParameterError(std::string("--eta: entry ") + eq18_names()[i] + " is not finite");
    eta[i] = v[i];
  }
  return eta;
}

// The gait cycle shown: the last complete stride, else the whole run (at most 1.5 s).
std::pair<double, double> shown_cycle(const WalkResult& w) {
  if (!w.gait.strides.empty()) return {w.gait.strides.back().t_start, w.gait.strides.back().t_end};
  const auto& rows = w.run.trajectory.rows;
  return {0.0, std::min(rows.empty() ? 0.0 : rows.back()[0], 1.5)};
}

void write_snapshots(const CoupledGaitModel& model, const WalkResult& w, const std::string& path, const std::string& note) {
  const MultibodySystem& sys = model.system();
  const Trajectory& tr = w.run.trajectory;
  if (tr.rows.empty()) return;
  const int n = sys.n_coords();
  const auto [t0, t1] = shown_cycle(w);
  const int shots = 10;
  Series trunk{"trunk (vertical, point mass at H)", {}, {}, "lines"}, healthy{"healthy leg", {}, {}, "lines"},
      prosthesis{std::string("prosthesis (") + (assembly_coordinates(sys).empty() ? "socket, knee, pylon, foot)" : "socket, four-bar, pylon, foot)"), {}, {}, "lines"},
      hip{"hip path over the stride (from the first figure's hip)", {}, {}, "lines"},
      mass{"", {}, {}, "points"};
  Kinematics k = sys.make_workspace();
  const StickFigure figure(sys);
  std::map<std::string, Series*> limb_series = {{"healthy", &healthy}, {"prosthesis", &prosthesis}, {"trunk", &trunk}};
  const int H = sys.point("H");
  // One figure per phase, left to right, each drawn about its own hip and spaced `spacing` apart
  // on a common scale (equal aspect), so the stride reads like a film strip; the hip path of the
  // stride is drawn relative to the first figure.
  const double spacing = 0.9;  // m between the figures' hips
  double xmin = 1e9, xmax = -1e9;
  std::size_t next = 0;
  Series ground{"ground", {}, {}, "lines"};
  for (int s = 0; s < shots; ++s) {
    const double ts = t0 + (t1 - t0) * s / (shots - 1);
    while (next + 1 < tr.rows.size() && tr.rows[next][0] < ts - 1e-12) ++next;
    const auto& row = tr.rows[next];
    sys.evaluate(&row[1], &row[1 + n], k);
    const double hx = k.r[2 * H], hy = k.r[2 * H + 1];
    const double dx = s * spacing - hx;
    const std::vector<double> xy = figure.positions(k);
    for (const StickLimb& limb : figure.limbs()) {
      Series& series = *limb_series.at(limb.name);
      for (const auto& [a, b] : limb.segments) {
        series.x.insert(series.x.end(), {xy[2 * a] + dx, xy[2 * b] + dx, kNaN});
        series.y.insert(series.y.end(), {xy[2 * a + 1], xy[2 * b + 1], kNaN});
      }
      for (const std::string& p : limb.foot) {
        const int i = figure.point(p);
        xmin = std::min(xmin, xy[2 * i] + dx), xmax = std::max(xmax, xy[2 * i] + dx);
      }
    }
    mass.x.push_back(hx + dx), mass.y.push_back(hy);
    xmin = std::min(xmin, hx + dx), xmax = std::max(xmax, hx + dx);
    ground.x.insert(ground.x.end(), {s * spacing - 0.4, s * spacing + 0.4, kNaN});
    ground.y.insert(ground.y.end(), {0.0, 0.0, kNaN});
  }
  double hip_x0 = kNaN;
  for (const auto& row : tr.rows)
    if (row[0] >= t0 && row[0] <= t1) {
      sys.evaluate(&row[1], &row[1 + n], k);
      if (!std::isfinite(hip_x0)) hip_x0 = k.r[2 * H];
      hip.x.push_back(k.r[2 * H] - hip_x0), hip.y.push_back(k.r[2 * H + 1]);
    }
  Figure f;
  char title[512];
  std::snprintf(title, sizeof title,
                "Coupled model over one stride, t = %.3f-%.3f s, %d figures at equal steps of the stride left to right, "
                "%.1f m apart (%s)", t0, t1, shots, spacing, note.c_str());
  f.title = title;
  f.xlabel = "x [m]";
  f.ylabel = "y [m]";
  f.series = {healthy, prosthesis, trunk, ground, hip, mass};  // gnuplot's default colours in this order: purple, green, blue, orange, yellow
  f.equal_aspect = true;
  f.width = 1800;
  f.height = 600;
  f.xrange = std::make_pair(xmin - 0.3, xmax + 0.3);
  f.key = "below";
  f.yrange = std::make_pair(-0.1, 1.45);
  write_png(f, path);
}

void write_joint_angles(const CoupledGaitModel& model, const WalkResult& w, const std::string& path) {
  (void)model;
  const Trajectory& tr = w.run.trajectory;
  if (tr.rows.empty()) return;
  const int ct = 0, ck = tr.column("knee1"), ch = tr.column("hip1"), ck2 = tr.column("knee2"), ch2 = tr.column("hip2");
  // Healthy gait cycles: healthy step to healthy step.
  std::vector<std::pair<double, double>> cycles;
  double last = kNaN;
  for (const auto& s : w.gait.steps)
    if (s.foot == 0) {
      if (std::isfinite(last)) cycles.push_back({last, s.t});
      last = s.t;
    }
  std::string xlabel = "healthy gait cycle [% from healthy-foot strike]";
  if (cycles.empty()) {
    const double T = w.gait.mean_stride_time > 0 ? w.gait.mean_stride_time : 1.2;
    cycles.push_back({0.0, std::min(tr.rows.back()[0], T)});
    xlabel = "no complete healthy cycle: time from t = 0 as % of " + std::to_string(T) + " s";
  }
  Series knee{"model healthy knee (each cycle)", {}, {}, "lines"}, hip{"model healthy hip a1 (each cycle)", {}, {}, "lines"};
  Series knee2{"model prosthetic knee (same cycles)", {}, {}, "lines"}, hip2{"model stump hip a2 (same cycles)", {}, {}, "lines"};
  for (const auto& [a, b] : cycles) {
    for (const auto& r : tr.rows)
      if (r[ct] >= a && r[ct] <= b) {
        const double ph = 100 * (r[ct] - a) / (b - a);
        knee.x.push_back(ph), knee.y.push_back(r[ck] * kDeg);
        hip.x.push_back(ph), hip.y.push_back(r[ch] * kDeg);
        knee2.x.push_back(ph), knee2.y.push_back(r[ck2] * kDeg);
        hip2.x.push_back(ph), hip2.y.push_back(r[ch2] * kDeg);
      }
    for (Series* s : {&knee, &hip, &knee2, &hip2}) s->x.push_back(kNaN), s->y.push_back(kNaN);
  }
  const GaitRecord rec = load_gait_csv(default_gait_csv_path());
  const GaitCycle cyc = extract_cycle(rec, load_gait_events(default_gait_events_path()), 2);
  Series mk{"measured knee (" + cyc.describe() + ")", {}, {}, "points"}, mh{"measured thigh angle (same cycle)", {}, {}, "points"};
  const auto& K = cyc.column("knee_angle");
  const auto& Th = cyc.column("thigh_angle");
  for (std::size_t i = 0; i < cyc.samples(); ++i) {
    const double ph = 100 * cyc.t[i] / cyc.period();
    mk.x.push_back(ph), mk.y.push_back(K[i] * kDeg);
    mh.x.push_back(ph), mh.y.push_back(Th[i] * kDeg);
  }
  Figure fk, fh;
  fk.title = "Knee angle over the gait cycle (" + std::to_string(cycles.size()) + " model cycle(s))";
  fk.xlabel = xlabel;
  fk.ylabel = "knee flexion [deg]";
  fk.series = {mk, knee, knee2};
  fk.xrange = std::make_pair(0.0, 100.0);
  fh.title = "Hip (thigh) angle over the gait cycle";
  fh.xlabel = xlabel;
  fh.ylabel = "thigh angle from vertical [deg], flexion positive";
  fh.series = {mh, hip, hip2};
  fh.xrange = std::make_pair(0.0, 100.0);
  fk.width = fh.width = 1100;
  fk.height = fh.height = 450;
  write_png(std::vector<Figure>{fk, fh}, path);
}

void write_steps_csv(const WalkResult& w, const std::string& path) {
  write_csv_metadata(path, {{"steps", "first touch of a foot after >= min_swing_time airborne, >= min_step_reach ahead of the "
                                      "hip (t = 0 is the initial prosthetic heel strike)"},
                             {"strides", "prosthetic step to prosthetic step with a healthy step between"}});
  AtomicFile f(path);
  auto& os = f.stream();
  os.precision(10);
  os << "type,index,foot,point,t_start,t_end,duration,hip_x_start,hip_x_end,length,speed\n";
  for (std::size_t i = 0; i < w.gait.steps.size(); ++i) {
    const auto& s = w.gait.steps[i];
    const double tp = i ? w.gait.steps[i - 1].t : kNaN, xp = i ? w.gait.steps[i - 1].hip_x : kNaN;
    os << "step," << i << "," << (s.foot ? "prosthetic" : "healthy") << "," << s.point << "," << tp << "," << s.t
       << "," << s.t - tp << "," << xp << "," << s.hip_x << "," << s.hip_x - xp << "," << (s.hip_x - xp) / (s.t - tp)
       << "\n";
  }
  for (std::size_t i = 0; i < w.gait.strides.size(); ++i) {
    const auto& s = w.gait.strides[i];
    os << "stride," << i << ",prosthetic,," << s.t_start << "," << s.t_end << "," << s.duration << ","
       << s.hip_x_start << "," << s.hip_x_end << "," << s.length << "," << s.speed << "\n";
  }
  f.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Simulate the coupled healthy-limb + prosthesis model walking from an Eq. (18) initial state"};
  gait::use_command_line_conventions(app);
  std::string eta_text, eta_file, state_file, out = "out/walk", params_dir, cpg_file = "cpg_human.yaml", model_name = "prosthesis";
  bool paper_g = false, no_healthy_limits = false;
  int strides = 5;
  double cpg_phase = -1;
  std::optional<double> hydraulic_k, hydraulic_c;  // default: the constants file's
  bool quiet = false, opensim = false;
  ReferenceOptions reference;
  add_reference_options(app, reference);
  app.add_option("--eta", eta_text, "Eq. (18) vector: a1,a2,a1-a11,a2-a22,b1 and their rates (10 numbers)");
  app.add_flag("--paper-g", paper_g, "start from the paper's optimal particle g (section 3.3) instead of the default gait");
  app.add_flag("--no-healthy-joint-limits", no_healthy_limits,
               "without the healthy knee and ankle stops of params/healthy_joints.yaml (the model before MODEL.md added them)");
  app.add_option("--eta-file", eta_file, "JSON file with the Eq. (18) vector ([10 numbers] or {\"eta\": [...], \"cpg_phase\": p})");
  app.add_option("--state-file", state_file, "JSON file with a full state {\"names\": [...], \"y\": [...]} (find_gait's fixed_point_state.json); CPG state included (default, without --eta, --eta-file or --paper-g: params/human_gait_state.json with cpg_human.yaml)");
  app.add_option("--strides", strides, "strides to walk (prosthetic heel strike to prosthetic heel strike)");
  app.add_option("--out", out, "output folder");
  app.add_option("--params", params_dir, "parameter folder (default: the project's params/)");
  app.add_option("--cpg-phase", cpg_phase, "initial CPG phase in [0, 1) (default: the eta file's cpg_phase, else params/walk.yaml cpg_initial_phase)");
  app.add_option("--cpg", cpg_file, "CPG parameter file in the parameter folder (default cpg_human.yaml, the human-like gait search's; cpg_walk.yaml: the earlier walking network; cpg.yaml: fitted to the measured gait)");
  add_prosthesis_model_options(app, model_name, " (a model other than prosthesis starts from params/human_gait_start.json)");
  app.add_option("--k", hydraulic_k, "knee stiffness (four-bar: hydraulic k [N/m]; default: the constants file's)");
  app.add_option("--c", hydraulic_c, "knee damping (four-bar: hydraulic c [N s/m]; default: the constants file's)");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  add_opensim_option(app, opensim);
  std::string gait_name;
  app.add_option("--gait", gait_name,
                 "a named gait of params/gaits (human: the default; amputee_tf19: TF19's): its model, parameter folder, "
                 "CPG, periodic state and reference record, each unless given");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return run_app([&]() -> int {
    if (strides < 1) throw ParameterError("--strides must be at least 1");
    if (!gait_name.empty()) {
      const NamedGait g = load_named_gait(gait_name);
      if (!app.count("--model")) model_name = g.model;
      if (!app.count("--params")) params_dir = g.params_dir;
      if (!app.count("--cpg")) cpg_file = g.cpg_file;
      if (!app.count("--state-file") && eta_text.empty() && eta_file.empty() && !paper_g) state_file = g.state_file;
      if (reference.reference.pair.empty() && !reference.data->count() && !g.reference.empty()) reference.reference.pair = g.reference;
    }
    const std::string subject_file = resolve_reference(reference);
    CoupledGaitOptions mo;
    mo.params_dir = params_dir;
    mo.prosthesis_model = model_name;
    if (hydraulic_k) mo.hydraulic_stiffness = checked_knee_stiffness("--k", *hydraulic_k);
    if (hydraulic_c) mo.hydraulic_damping = checked_knee_damping("--c", *hydraulic_c);
    mo.cpg_file = cpg_file;
    mo.healthy_joint_limits = !no_healthy_limits;
    mo.body = subject_body_option(subject_file, model_name, params_dir);
    CoupledGaitModel model(mo);
    if (model.body() && !quiet) std::fprintf(stderr, "walk: %s\n", model.body()->describe().c_str());
    WalkStartOptions so;
    if (!eta_text.empty()) so.eta = parse_eta_list(eta_text);
    so.eta_file = eta_file;
    so.state_file = state_file;
    so.paper_g = paper_g;
    so.cpg_phase = cpg_phase;
    so.params_dir = params_dir;
    const WalkStart start = choose_walk_start(model, so);
    const Eq18Vector& eta = start.eta;
    const std::string eta_source = gait::display_path(start.source);  // as the shared folder names it
    const WalkSettings& settings = start.settings;
    const std::vector<double>& y0 = start.y0;
    const double completion_residual = start.completion_residual;
    if (!quiet) {
      if (start.full_state)
        std::fprintf(stderr, "walk: full state from %s, %d strides\n", eta_source.c_str(), strides);
      else
        std::fprintf(stderr, "walk: eta from %s, CPG phase %.4f (CPG period %.4f s), %d strides; completion residual %.1e m\n",
                     eta_source.c_str(), settings.cpg_phase, start.cpg_period, strides, completion_residual);
    }
    load_measured_gait(reference.reference);  // a bad reference is refused before the simulation
    ensure_directory(out);

    WalkResult w = simulate_walk(model, y0, strides, settings, [&](const WalkProgress& p) {
      if (!quiet)
        std::fprintf(stderr, "walk: t = %.2f s, %d stride(s), hip at x = %.3f m, y = %.3f m\n", p.t, p.strides, p.hip_x, p.hip_y);
    });
    const int walked = static_cast<int>(w.gait.strides.size());
    const bool done = w.outcome == Outcome::completed;
    const std::string outcome = outcome_name(w.outcome);

    // Trajectory with named CPG states.
    Trajectory& tr = w.run.trajectory;
    const std::vector<std::string> cpg_names = cpg_state_names();
    const int first_internal = static_cast<int>(tr.names.size()) - static_cast<int>(cpg_names.size());
    for (std::size_t i = 0; i < cpg_names.size(); ++i) tr.names[first_internal + i] = cpg_names[i];
    std::ostringstream note;
    note << "coupled gait from eta = (";
    for (int i = 0; i < 10; ++i) note << (i ? " " : "") << eta[i];
    note << ") [" << eta_source << "], CPG " << cpg_file << " phase " << settings.cpg_phase << "; outcome " << outcome;
    tr.write_csv(out + "/trajectory.csv", note.str(), done ? "" : w.message.empty() ? outcome : w.message);
    write_steps_csv(w, out + "/steps.csv");
    char label[128];
    std::snprintf(label, sizeof label, "%d of %d strides, %s", walked, strides, outcome.c_str());
    const auto [knee_k, knee_c] = model.knee_constants();
    char knee[200];
    std::snprintf(knee, sizeof knee, "%s = %.6g %s, %s = %.6g %s", knee_k.name.c_str(), knee_k.value, knee_k.unit.c_str(),
                  knee_c.name.c_str(), knee_c.value, knee_c.unit.c_str());
    // Without --gait and without a start of the user's, the walk starts from the human gait's state.
    const bool default_start = state_file.empty() && eta_text.empty() && eta_file.empty() && !paper_g && model_name == "prosthesis";
    const std::string shown_gait = !gait_name.empty() ? gait_name : default_start ? "human" : "";
    const std::string page_title = "Coupled model walking" + (shown_gait.empty() ? std::string() : ", the " + shown_gait + " gait") +
                                   ": " + label;
    const std::string page_note = "side 1: the healthy leg (CPG-driven), side 2: the prosthesis (" + model_name + "; " + knee +
                                  "); start " + eta_source + "; CPG " + cpg_file;
    write_motion_files(model.system(), tr, out, page_title, page_note, opensim);

    nlohmann::json j;
    j["outcome"] = outcome;
    j["message"] = w.message;
    j["strides_requested"] = strides;
    j["strides_walked"] = walked;
    j["steps"] = static_cast<int>(w.gait.steps.size());
    j["walking_speed_m_per_s"] = walked ? w.gait.mean_speed : kNaN;
    j["stride_time_s"] = walked ? w.gait.mean_stride_time : kNaN;
    nlohmann::json per = nlohmann::json::array();
    for (const auto& s : w.gait.strides)
      per.push_back({{"t_start", s.t_start}, {"t_end", s.t_end}, {"duration", s.duration}, {"length", s.length}, {"speed", s.speed}});
    j["strides"] = per;
    j["t_end_s"] = w.run.t_end;
    j["body"] = model.body() ? model.body()->to_json() : nlohmann::json("default (models/healthy.yaml, MODEL.md 'Body parameters')");
    j["total_mass_kg"] = model.total_mass();
    j["eta"] = std::vector<double>(eta.begin(), eta.end());
    j["eta_source"] = eta_source;
    j["eta_at_end"] = [&] {
      const Eq18Vector e = eq18_of_state(model, w.run.y_end);
      return std::vector<double>(e.begin(), e.end());
    }();
    j["cpg_initial_phase"] = state_file.empty() ? nlohmann::json(settings.cpg_phase) : nlohmann::json();  // a full state carries its CPG
    j["cpg_file"] = cpg_file;
    j["cpg_period_s"] = start.cpg_period;
    j["completion_residual_m"] = completion_residual;
    j["cvode"] = {{"steps", w.run.stats.steps}, {"rhs_evals", w.run.stats.rhs_evals}, {"jac_evals", w.run.stats.jac_evals},
                  {"newton_iters", w.run.stats.newton_iters}, {"error_test_fails", w.run.stats.error_test_fails},
                  {"newton_convergence_fails", w.run.stats.newton_conv_fails}, {"root_evals", w.run.stats.root_evals}};
    j["wall_time_s"] = w.wall_seconds;
    std::string cmd;
    for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
    j["command"] = cmd;
    // JSON has no NaN: nlohmann writes null.
    write_file_atomic(out + "/summary.json", j.dump(2) + "\n");

    // The gait-quality report: the last complete cycle against the measured one.
    const GaitQuality quality = report_gait_quality(model, w, reference.reference, out);

    if (gnuplot_available()) {
      write_snapshots(model, w, out + "/snapshots.png", label);
      write_joint_angles(model, w, out + "/joint_angles.png");
    } else {
      std::fprintf(stderr, "walk: gnuplot not found (install gnuplot-nox): no PNG figures\n");
    }

    std::printf("walk: %s; %d of %d strides in %.3f s simulated (%.2f s wall)\n", outcome.c_str(), walked, strides,
                w.run.t_end, w.wall_seconds);
    if (walked)
      std::printf("walk: walking speed %.4f m/s, mean stride time %.4f s, mean stride length %.4f m\n", w.gait.mean_speed,
                  w.gait.mean_stride_time, w.gait.mean_speed * w.gait.mean_stride_time);
    if (quality.ok)
      std::printf("walk: last cycle vs measured: thigh %.1f, knee %.1f, ankle %.1f deg RMS; healthy knee min %.1f deg, "
                  "prosthetic knee peak %.1f deg; GRF peaks %.2f / %.2f BW (healthy vs plate %.2f BW RMS); contact phases "
                  "%d / %d; speed %.3f m/s; %s\n",
                  quality.thigh_rms, quality.knee_rms, quality.ankle_rms, quality.healthy_knee_min,
                  quality.prosthetic_knee_peak, quality.force_peak_healthy, quality.force_peak_prosthetic, quality.force_rms,
                  quality.contact_phases_healthy, quality.contact_phases_prosthetic, quality.speed,
                  quality.all_targets_met() ? "all targets met" : "targets missed (gait_quality.json)");
    if (quality.ok && quality.amputee.present) {
      const GaitQuality::Amputee& a = quality.amputee;
      std::printf("walk: against the record pair: sound side thigh %.1f, knee %.1f, ankle %.1f deg RMS; prosthetic side "
                  "thigh %.1f, knee %.1f, ankle %.1f deg RMS; prosthetic knee stance max %.1f (measured %.1f) deg, swing peak "
                  "%.1f deg at %.0f %% (measured %.1f at %.0f %%); sound thigh most extended %.1f (measured %.1f) deg; "
                  "step-time asymmetry %.1f (measured %.1f) %%\n",
                  quality.thigh_rms, quality.knee_rms, quality.ankle_rms, a.prosthetic_thigh_rms, quality.prosthetic_knee_rms,
                  a.prosthetic_ankle_rms, a.knee_stance_max_model, a.knee_stance_max_measured, a.knee_swing_peak_model,
                  a.knee_swing_peak_phase_model, a.knee_swing_peak_measured, a.knee_swing_peak_phase_measured,
                  quality.thigh_min, a.sound_thigh_min_measured, quality.step_time_symmetry, a.step_time_asymmetry_measured);
    }
    if (!quality.ok)
      std::printf("walk: no gait-quality report: %s\n", quality.message.c_str());
    if (!w.message.empty()) std::fprintf(stderr, "walk: %s\n", w.message.c_str());
    if (done) return static_cast<int>(exit_ok);
    if (w.outcome == Outcome::fall || w.outcome == Outcome::stalled) return static_cast<int>(exit_fall);
    if (w.outcome == Outcome::singular_constraint) return static_cast<int>(exit_singular);
    if (w.outcome == Outcome::non_finite) return static_cast<int>(exit_non_finite);
    return static_cast<int>(exit_solver_failure);
  });
}
