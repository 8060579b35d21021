// fit_knee: fit the hydraulic knee's stiffness k and damping c to the measured knee angle
// (paper section 3.2: k = 20400 N/m, c/k = 0.05). Writes <out>/fit.json (k, c, c/k, standard
// errors, RMS, simulations, wall time, the model matching), fit.csv and fit.png (fitted curve
// over the measured one). Every simulation goes to <out>/fit_journal.csv: a fit stopped with
// Ctrl-C (exit status 130) resumes from it when the same command is run again (a journal of
// another configuration is replaced, with a message).
//
//   fit_knee --k-start 10200 --c-start 510 --out out/fit
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/app_common.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/knee_fit.hpp"
#include "runtime/resumable_results.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Fit the hydraulic k and c to the measured knee angle (Ceres)"};
  gait::ProsthesisExperimentOptions options;
  gait::KneeFitOptions fit;
  std::string out = "out/fit";
  gait::add_experiment_options(app, options);
  app.add_option("--k-start", fit.k_start, "start value of k [N/m]");
  app.add_option("--c-start", fit.c_start, "start value of c [N s/m]");
  app.add_option("--cycles", fit.cycles, "simulated cycles per evaluation; the last is compared");
  app.add_option("--max-iterations", fit.max_iterations, "Levenberg-Marquardt iterations");
  app.add_option("--threads", fit.threads, "threads for the finite-difference runs (0: all cores)");
  app.add_option("--out", out, "output folder");
  bool fresh = false;
  app.add_flag("--fresh", fresh, "start afresh: ignore and replace <out>/fit_journal.csv (a journal of another configuration is replaced anyway)");
  CLI11_PARSE(app, argc, argv);
  return gait::run_app([&] {
    gait::ensure_directory(out);
    gait::InterruptGuard guard;
    fit.journal_path = out + "/fit_journal.csv";
    fit.journal_overwrite = fresh;
    const gait::ProsthesisExperiment experiment(options);
    std::fprintf(stderr, "fit_knee: %s\n", experiment.describe().c_str());
    gait::KneeFitResult r;
    try {
      r = gait::fit_knee(experiment, fit);
    } catch (const gait::ResultsFileError& e) {
      // A journal of another configuration (changed data, parameters or options): a fit is
      // seconds, not hours, so start afresh rather than refuse, and say so.
      std::fprintf(stderr, "fit_knee: %s\nfit_knee: starting afresh, replacing %s\n", e.what(), fit.journal_path.c_str());
      fit.journal_overwrite = true;
      r = gait::fit_knee(experiment, fit);
    }
    if (r.interrupted) {
      std::fprintf(stderr, "fit_knee: interrupted after %d simulations (%d reused); rerun the same command to resume from %s\n",
                   r.simulations, r.reused_simulations, fit.journal_path.c_str());
      return static_cast<int>(gait::exit_interrupted);
    }
    if (!r.best.ok()) {
      std::cerr << "fit_knee: the simulation at the fitted k, c failed: " << r.best.sim.message << "\n";
      return gait::exit_code(r.best.sim.outcome);
    }
    nlohmann::json j;
    j["k_N_per_m"] = r.k;
    j["c_N_s_per_m"] = r.c;
    j["c_over_k_s"] = r.c_over_k;
    j["se_k_N_per_m"] = r.se_k;
    j["se_c_N_s_per_m"] = r.se_c;
    j["rms_deg"] = r.rms_deg;
    j["simulations"] = r.simulations;
    j["reused_simulations"] = r.reused_simulations;
    j["iterations"] = r.iterations;
    j["wall_seconds"] = r.wall_seconds;
    j["converged"] = r.converged;
    j["ceres"] = r.report;
    j["cost_history"] = r.cost_history;
    j["start"] = {{"k", fit.k_start}, {"c", fit.c_start}};
    j["matching"] = {{"description", experiment.describe()},
                     {"hip_y_offset_m", experiment.hip_y_offset()},
                     {"leg_length_scale", experiment.leg_length_scale()},
                     {"hip_y_scale", options.hip_y_scale},
                     {"cycles_per_evaluation", fit.cycles}};
    j["paper"] = {{"k_N_per_m", 20400}, {"c_over_k_s", 0.05}};
    gait::write_file_atomic(out + "/fit.json", j.dump(2) + "\n");
    char label[128];
    std::snprintf(label, sizeof label, "fit: k = %.0f N/m, c = %.0f N s/m", r.k, r.c);
    gait::write_knee_comparison(out, "fit", r.best, experiment, label);
    std::printf("fitted k = %.1f +- %.1f N/m, c = %.1f +- %.1f N s/m, c/k = %.4f s; RMS %.3f deg; %d simulations, "
                "%d iterations, %.2f s\n",
                r.k, r.se_k, r.c, r.se_c, r.c_over_k, r.rms_deg, r.simulations, r.iterations, r.wall_seconds);
    return 0;
  });
}
