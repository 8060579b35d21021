#include "runtime/presentation/walker_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "runtime/presentation/plot.hpp"
#include "runtime/support/atomic_file.hpp"

namespace gait {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}  // namespace

void write_gait_quality_figures(const GaitQuality& q, const MeasuredGait& m, const std::string& stem) {
  if (!q.ok) return;
  auto series = [](const std::string& label, const std::vector<double>& x, const std::vector<double>& y, double scale,
                   const std::string& style) {
    Series s{label, x, {}, style};
    for (double v : y) s.y.push_back(v * scale);
    return s;
  };
  auto panel = [&](const std::string& title, const std::string& ylabel, const std::vector<double>& model,
                   const std::vector<double>& measured, double rms, const std::string& model_label,
                   const ModelCycle& cycle, const std::string& measured_label) {
    Figure f;
    char t[256];
    std::snprintf(t, sizeof t, "%s: RMS difference %.1f deg", title.c_str(), rms);
    f.title = t;
    f.xlabel = "gait cycle [% from heel strike]";
    f.ylabel = ylabel;
    f.series = {series("measured (" + legend_text(measured_label.substr(0, measured_label.find(';'))) + ")", m.phase,
                       measured, kDeg, "points"),
                series(model_label, cycle.phase, model, kDeg, "lines")};
    f.xrange = std::make_pair(0.0, 100.0);
    f.key = "below";  // under the axes: the curves fill every corner of a gait cycle
    f.width = 1100;
    f.height = 400;
    return f;
  };
  const std::string side = m.amputee_pair ? " vs the sound side" : "";
  std::vector<Figure> panels = {
      panel("Healthy thigh angle" + side, "thigh from vertical [deg]", q.healthy_cycle.thigh, m.thigh, q.thigh_rms,
            "model healthy thigh a1", q.healthy_cycle, m.description),
      panel("Healthy knee angle" + side, "knee flexion [deg]", q.healthy_cycle.knee, m.knee, q.knee_rms,
            "model healthy knee a1 - a11", q.healthy_cycle, m.description),
      panel("Healthy ankle angle" + side, "ankle dorsiflexion [deg]", q.healthy_cycle.ankle, m.ankle, q.ankle_rms,
            "model healthy ankle b1 - a11", q.healthy_cycle, m.description)};
  if (m.amputee_pair) {
    // Each leg from its own heel strike against its own side of the pair.
    char knee[200];
    std::snprintf(knee, sizeof knee,
                  "Prosthetic knee vs the prosthetic side (stance max %.1f vs %.1f deg, swing peak %.1f deg at %.0f %% vs %.1f deg at %.0f %%)",
                  q.amputee.knee_stance_max_model, q.amputee.knee_stance_max_measured, q.amputee.knee_swing_peak_model,
                  q.amputee.knee_swing_peak_phase_model, q.amputee.knee_swing_peak_measured,
                  q.amputee.knee_swing_peak_phase_measured);
    panels.push_back(panel("Prosthetic thigh vs the prosthetic side", "thigh from vertical [deg]",
                           q.prosthetic_cycle.thigh_prosthetic, m.prosthetic_thigh, q.amputee.prosthetic_thigh_rms,
                           "model stump thigh a2", q.prosthetic_cycle, m.prosthetic_description));
    panels.push_back(panel(knee, "knee flexion [deg]", q.prosthetic_cycle.knee_prosthetic, m.prosthetic_knee,
                           q.prosthetic_knee_rms, "model prosthetic knee a2 - a22", q.prosthetic_cycle, m.prosthetic_description));
    panels.push_back(panel("Prosthetic ankle vs the prosthetic side", "ankle dorsiflexion [deg]",
                           q.prosthetic_cycle.ankle_prosthetic, m.prosthetic_ankle, q.amputee.prosthetic_ankle_rms,
                           "model prosthetic ankle b2 - a22", q.prosthetic_cycle, m.prosthetic_description));
  } else {
    panels.push_back(panel("Prosthetic knee (from prosthetic heel strike) vs measured knee", "knee flexion [deg]",
                           q.prosthetic_cycle.knee_prosthetic, m.knee, q.prosthetic_knee_rms, "model prosthetic knee a2 - a22",
                           q.prosthetic_cycle, m.description));
  }
  write_png(panels,
            stem + "_angles.png");
  Figure f;
  char t[256];
  if (std::isfinite(q.force_rms))
    std::snprintf(t, sizeof t, "Vertical ground reaction force: peaks %.2f (healthy) and %.2f (prosthetic) body weights; "
                  "healthy vs plate RMS %.2f BW", q.force_peak_healthy, q.force_peak_prosthetic, q.force_rms);
  else
    std::snprintf(t, sizeof t, "Vertical ground reaction force: peaks %.2f (healthy) and %.2f (prosthetic) body weights "
                  "(no force plate in the reference)", q.force_peak_healthy, q.force_peak_prosthetic);
  f.title = t;
  f.xlabel = "gait cycle of each foot [% from its heel strike]";
  f.ylabel = "vertical force [body weights]";
  f.series = {series("model healthy foot (heel + toe)", q.healthy_cycle.phase, q.healthy_cycle.force_healthy, 1.0, "lines"),
              series("model prosthetic foot (heel + toe)", q.prosthetic_cycle.phase, q.prosthetic_cycle.force_prosthetic, 1.0,
                     "lines")};
  // The plate's force when the reference has one (a record pair has none).
  if (std::any_of(m.vertical_force.begin(), m.vertical_force.end(), [](double v) { return std::isfinite(v); }))
    f.series.insert(f.series.begin(), series("force plate, measured right foot", m.phase, m.vertical_force, 1.0, "points"));
  f.xrange = std::make_pair(0.0, 100.0);
  f.width = 1100;
  f.height = 500;
  write_png(f, stem + "_grf.png");
}

GaitQuality report_gait_quality(const CoupledGaitModel& model, const WalkResult& walk, MeasuredGaitSources sources,
                                const std::string& out_dir) {
  GaitQualitySettings settings = gait_quality_settings(model.params_dir(), !sources.pair.empty());
  settings.body_weight = model.total_mass() * model.gravity();  // the model's body (a person's with --subject)
  sources.phases = settings.phases;
  const MeasuredGait measured = load_measured_gait(sources);
  const GaitQuality q = assess_gait(walk.run.trajectory, walk.gait, measured, settings);
  write_file_atomic(out_dir + "/gait_quality.json", gait_quality_json(q, measured).dump(2) + "\n");
  if (gnuplot_available()) write_gait_quality_figures(q, measured, out_dir + "/gait_quality");
  return q;
}

void write_eigenvalue_figure(const EigenAnalysis& eigen, const std::string& title, const std::string& png_path) {
  Series circle{"unit circle", {}, {}, "lines"}, multipliers{"eigenvalues of dF/ds", {}, {}, "points"};
  for (int i = 0; i <= 200; ++i) {
    circle.x.push_back(std::cos(2 * M_PI * i / 200));
    circle.y.push_back(std::sin(2 * M_PI * i / 200));
  }
  for (int i = 0; i < eigen.eigenvalues.size(); ++i) {
    multipliers.x.push_back(eigen.eigenvalues[i].real());
    multipliers.y.push_back(eigen.eigenvalues[i].imag());
  }
  Figure fig;
  fig.title = title;
  fig.xlabel = "real part";
  fig.ylabel = "imaginary part";
  fig.series = {circle, multipliers};
  fig.equal_aspect = true;
  const double r = std::max(1.1, eigen.largest_modulus * 1.1);
  fig.xrange = std::make_pair(-r, r);
  fig.yrange = std::make_pair(-r, r);
  fig.width = fig.height = 800;
  write_png(fig, png_path);
}

}  // namespace gait
