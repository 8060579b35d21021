#include "runtime/presentation/knee_comparison.hpp"

#include <cstdio>

#include "runtime/presentation/plot.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"

namespace gait {

void write_knee_comparison(const std::string& out, const std::string& stem, const ProsthesisRun& run,
                           const ProsthesisExperiment& experiment, const std::string& label, double rms_deg) {
  write_csv_metadata(out + "/" + stem + ".csv", {{"note", experiment.describe() + "; " + label}});
  AtomicFile csv(out + "/" + stem + ".csv");
  csv.stream() << "phase_percent,knee_model_deg,knee_measured_deg\n";
  Series model{"model (" + label + ")", {}, {}, "lines"}, measured{"measured (" + legend_text(experiment.cycle().describe()) + ")", {}, {}, "points"};
  for (std::size_t i = 0; i < run.cycle_phase.size(); ++i) {
    const double ph = 100 * run.cycle_phase[i], km = run.knee_model[i] * 180 / M_PI, kx = run.knee_measured[i] * 180 / M_PI;
    csv.stream() << ph << "," << km << "," << kx << "\n";
    model.x.push_back(ph), model.y.push_back(km);
    measured.x.push_back(ph), measured.y.push_back(kx);
  }
  csv.commit();
  Figure fig;
  char title[256];
  std::snprintf(title, sizeof title, "Prosthetic knee angle over the gait cycle (RMS difference %.2f deg)",
                std::isfinite(rms_deg) ? rms_deg : run.rms_deg);
  fig.title = title;
  fig.xlabel = "gait cycle [% from heel strike]";
  fig.ylabel = "knee angle [deg], flexion positive";
  fig.series = {measured, model};
  fig.key = "below";  // under the axes: the swing peak fills the top right, the stance flexion the top left
  write_png(fig, out + "/" + stem + ".png");
}

}  // namespace gait
