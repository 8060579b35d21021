#include "runtime/presentation/walk_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "runtime/control/cpg_drive.hpp"
#include "runtime/mechanics/assembly.hpp"
#include "runtime/presentation/motion_files.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/presentation/stick_figure.hpp"
#include "runtime/presentation/walker_figures.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"

namespace gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;

// The gait cycle shown: the last complete stride, else the whole run (at most 1.5 s).
std::pair<double, double> shown_cycle(const WalkResult& w) {
  if (!w.gait.strides.empty()) return {w.gait.strides.back().t_start, w.gait.strides.back().t_end};
  const auto& rows = w.run.trajectory.rows;
  return {0.0, std::min(rows.empty() ? 0.0 : rows.back()[0], 1.5)};
}

// The film strip of snapshots.png: one stick figure per phase of the stride, left to right, each
// drawn about its own hip and spaced kSnapshotSpacing apart on a common scale (equal aspect), so
// the stride reads like a film strip; the hip path of the stride is drawn relative to the first
// figure. [xmin, xmax] spans the feet and hips drawn.
constexpr int kSnapshots = 10;
constexpr double kSnapshotSpacing = 0.9;  // m between the figures' hips
struct FilmStrip {
  Series healthy, prosthesis, trunk, ground, hip, mass;
  double xmin = 1e9, xmax = -1e9;
};

FilmStrip film_strip(const MultibodySystem& sys, const Trajectory& tr, double t0, double t1) {
  FilmStrip f{{"healthy leg", {}, {}, "lines"},
              {std::string("prosthesis (") + (assembly_coordinates(sys).empty() ? "socket, knee, pylon, foot)" : "socket, four-bar, pylon, foot)"), {}, {}, "lines"},
              {"trunk (vertical, point mass at H)", {}, {}, "lines"},
              {"ground", {}, {}, "lines"},
              {"hip path over the stride (from the first figure's hip)", {}, {}, "lines"},
              {"", {}, {}, "points"}};
  const int n = sys.n_coords();
  Kinematics k = sys.make_workspace();
  const StickFigure figure(sys);
  std::map<std::string, Series*> limb_series = {{"healthy", &f.healthy}, {"prosthesis", &f.prosthesis}, {"trunk", &f.trunk}};
  const int H = sys.point("H");
  std::size_t next = 0;
  for (int s = 0; s < kSnapshots; ++s) {
    const double ts = t0 + (t1 - t0) * s / (kSnapshots - 1);
    while (next + 1 < tr.rows.size() && tr.rows[next][0] < ts - 1e-12) ++next;
    const auto& row = tr.rows[next];
    sys.evaluate(&row[1], &row[1 + n], k);
    const double hx = k.r[2 * H], hy = k.r[2 * H + 1];
    const double dx = s * kSnapshotSpacing - hx;
    const std::vector<double> xy = figure.positions(k);
    for (const StickLimb& limb : figure.limbs()) {
      Series& series = *limb_series.at(limb.name);
      for (const auto& [a, b] : limb.segments) {
        series.x.insert(series.x.end(), {xy[2 * a] + dx, xy[2 * b] + dx, kNaN});
        series.y.insert(series.y.end(), {xy[2 * a + 1], xy[2 * b + 1], kNaN});
      }
      for (const std::string& p : limb.foot) {
        const int i = figure.point(p);
        f.xmin = std::min(f.xmin, xy[2 * i] + dx), f.xmax = std::max(f.xmax, xy[2 * i] + dx);
      }
    }
    f.mass.x.push_back(hx + dx), f.mass.y.push_back(hy);
    f.xmin = std::min(f.xmin, hx + dx), f.xmax = std::max(f.xmax, hx + dx);
    f.ground.x.insert(f.ground.x.end(), {s * kSnapshotSpacing - 0.4, s * kSnapshotSpacing + 0.4, kNaN});
    f.ground.y.insert(f.ground.y.end(), {0.0, 0.0, kNaN});
  }
  double hip_x0 = kNaN;
  for (const auto& row : tr.rows)
    if (row[0] >= t0 && row[0] <= t1) {
      sys.evaluate(&row[1], &row[1 + n], k);
      if (!std::isfinite(hip_x0)) hip_x0 = k.r[2 * H];
      f.hip.x.push_back(k.r[2 * H] - hip_x0), f.hip.y.push_back(k.r[2 * H + 1]);
    }
  return f;
}

void write_snapshots(const CoupledGaitModel& model, const WalkResult& w, const std::string& path, const std::string& note) {
  if (w.run.trajectory.rows.empty()) return;
  const auto [t0, t1] = shown_cycle(w);
  const FilmStrip strip = film_strip(model.system(), w.run.trajectory, t0, t1);
  Figure f;
  char title[512];
  std::snprintf(title, sizeof title,
                "Coupled model over one stride, t = %.3f-%.3f s, %d figures at equal steps of the stride left to right, "
                "%.1f m apart (%s)", t0, t1, kSnapshots, kSnapshotSpacing, note.c_str());
  f.title = title;
  f.xlabel = "x [m]";
  f.ylabel = "y [m]";
  // gnuplot's default colours in this order: purple, green, blue, orange, yellow
  f.series = {strip.healthy, strip.prosthesis, strip.trunk, strip.ground, strip.hip, strip.mass};
  f.equal_aspect = true;
  f.width = 1800;
  f.height = 600;
  f.xrange = std::make_pair(strip.xmin - 0.3, strip.xmax + 0.3);
  f.key = "below";
  f.yrange = std::make_pair(-0.1, 1.45);
  write_png(f, path);
}

// The healthy gait cycles of the walk (healthy step to healthy step) and the x axis's label;
// without a complete one, the first stride time (or 1.2 s) of the run from t = 0.
std::vector<std::pair<double, double>> healthy_cycles(const WalkResult& w, std::string* xlabel) {
  std::vector<std::pair<double, double>> cycles;
  double last = kNaN;
  for (const auto& s : w.gait.steps)
    if (s.foot == 0) {
      if (std::isfinite(last)) cycles.push_back({last, s.t});
      last = s.t;
    }
  *xlabel = "healthy gait cycle [% from healthy-foot strike]";
  if (cycles.empty()) {
    const double T = w.gait.mean_stride_time > 0 ? w.gait.mean_stride_time : 1.2;
    cycles.push_back({0.0, std::min(w.run.trajectory.rows.back()[0], T)});
    *xlabel = "no complete healthy cycle: time from t = 0 as % of " + std::to_string(T) + " s";
  }
  return cycles;
}

void write_joint_angles(const WalkResult& w, const std::string& path) {
  const Trajectory& tr = w.run.trajectory;
  if (tr.rows.empty()) return;
  const int ct = 0, ck = tr.column("knee1"), ch = tr.column("hip1"), ck2 = tr.column("knee2"), ch2 = tr.column("hip2");
  std::string xlabel;
  const std::vector<std::pair<double, double>> cycles = healthy_cycles(w, &xlabel);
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

// trajectory.csv with the CPG's internal states named, its note the start and the outcome.
void write_walk_trajectory(const WalkStart& start, WalkResult& w, const WalkDescription& d, const std::string& path) {
  Trajectory& tr = w.run.trajectory;
  const std::vector<std::string> cpg_names = cpg_state_names();
  const int first_internal = static_cast<int>(tr.names.size()) - static_cast<int>(cpg_names.size());
  for (std::size_t i = 0; i < cpg_names.size(); ++i) tr.names[first_internal + i] = cpg_names[i];
  const std::string outcome = outcome_name(w.outcome);
  std::ostringstream note;
  note << "coupled gait from eta = (";
  for (int i = 0; i < 10; ++i) note << (i ? " " : "") << start.eta[i];
  note << ") [" << d.start_source << "], CPG " << d.cpg_file << " phase " << start.settings.cpg_phase << "; outcome " << outcome;
  tr.write_csv(path, note.str(), w.outcome == Outcome::completed ? "" : w.message.empty() ? outcome : w.message);
}

// animation.html (and the OpenSim files): titled with the gait and the strides walked, noted with
// the knee's constants, the start and the CPG.
void write_walk_motion(const CoupledGaitModel& model, const WalkResult& w, const WalkDescription& d, const std::string& label,
                       const std::string& out) {
  const auto [knee_k, knee_c] = model.knee_constants();
  char knee[200];
  std::snprintf(knee, sizeof knee, "%s = %.6g %s, %s = %.6g %s", knee_k.name.c_str(), knee_k.value, knee_k.unit.c_str(),
                knee_c.name.c_str(), knee_c.value, knee_c.unit.c_str());
  const std::string page_title = "Coupled model walking" + (d.gait.empty() ? std::string() : ", the " + d.gait + " gait") +
                                 ": " + label;
  const std::string page_note = "side 1: the healthy leg (CPG-driven), side 2: the prosthesis (" + d.prosthesis_model + "; " +
                                knee + "); start " + d.start_source + "; CPG " + d.cpg_file;
  write_motion_files(model.system(), w.run.trajectory, out, page_title, page_note, d.opensim);
}

nlohmann::json walk_summary_json(const CoupledGaitModel& model, const WalkStart& start, const WalkResult& w,
                                 const WalkDescription& d) {
  const int walked = static_cast<int>(w.gait.strides.size());
  nlohmann::json j;
  j["outcome"] = outcome_name(w.outcome);
  j["message"] = w.message;
  j["strides_requested"] = d.strides_requested;
  j["strides_walked"] = walked;
  j["steps"] = static_cast<int>(w.gait.steps.size());
  j["walking_speed_m_per_s"] = walked ? w.gait.mean_speed : kNaN;
  j["stride_time_s"] = walked ? w.gait.mean_stride_time : kNaN;
  nlohmann::json per = nlohmann::json::array();
  for (const auto& s : w.gait.strides)
    per.push_back({{"t_start", s.t_start}, {"t_end", s.t_end}, {"duration", s.duration}, {"length", s.length}, {"speed", s.speed}});
  j["strides"] = per;
  j["t_end_s"] = w.run.t_end;
  j["body"] = body_json(model.body());
  j["total_mass_kg"] = model.total_mass();
  j["eta"] = std::vector<double>(start.eta.begin(), start.eta.end());
  j["eta_source"] = d.start_source;
  const Eq18Vector eta_end = eq18_of_state(model, w.run.y_end);
  j["eta_at_end"] = std::vector<double>(eta_end.begin(), eta_end.end());
  // A full state given carries its CPG.
  j["cpg_initial_phase"] = d.state_file_given ? nlohmann::json() : nlohmann::json(start.settings.cpg_phase);
  j["cpg_file"] = d.cpg_file;
  j["cpg_period_s"] = start.cpg_period;
  j["completion_residual_m"] = start.completion_residual;
  j["cvode"] = {{"steps", w.run.stats.steps}, {"rhs_evals", w.run.stats.rhs_evals}, {"jac_evals", w.run.stats.jac_evals},
                {"newton_iters", w.run.stats.newton_iters}, {"error_test_fails", w.run.stats.error_test_fails},
                {"newton_convergence_fails", w.run.stats.newton_conv_fails}, {"root_evals", w.run.stats.root_evals}};
  j["wall_time_s"] = w.wall_seconds;
  j["command"] = d.command;
  return j;
}

}  // namespace

GaitQuality write_walk_outputs(const CoupledGaitModel& model, const WalkStart& start, WalkResult& walk,
                               const WalkDescription& description, const MeasuredGaitSources& reference,
                               const std::string& out) {
  write_walk_trajectory(start, walk, description, out + "/trajectory.csv");
  write_steps_csv(walk, out + "/steps.csv");
  char label[128];
  std::snprintf(label, sizeof label, "%d of %d strides, %s", static_cast<int>(walk.gait.strides.size()),
                description.strides_requested, outcome_name(walk.outcome));
  write_walk_motion(model, walk, description, label, out);
  // JSON has no NaN: nlohmann writes null.
  write_file_atomic(out + "/summary.json", walk_summary_json(model, start, walk, description).dump(2) + "\n");
  // The gait-quality report: the last complete cycle against the measured one.
  const GaitQuality quality = report_gait_quality(model, walk, reference, out);
  if (gnuplot_available()) {
    write_snapshots(model, walk, out + "/snapshots.png", label);
    write_joint_angles(walk, out + "/joint_angles.png");
  } else {
    std::fprintf(stderr, "walk: gnuplot not found (install gnuplot-nox): no PNG figures\n");
  }
  return quality;
}

void print_walk_summary(const WalkResult& w, int strides_requested, const GaitQuality& quality) {
  const int walked = static_cast<int>(w.gait.strides.size());
  std::printf("walk: %s; %d of %d strides in %.3f s simulated (%.2f s wall)\n", outcome_name(w.outcome), walked,
              strides_requested, w.run.t_end, w.wall_seconds);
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
  if (!quality.ok) std::printf("walk: no gait-quality report: %s\n", quality.message.c_str());
}

}  // namespace gait
