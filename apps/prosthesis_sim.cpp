// prosthesis_sim: the isolated prosthesis driven by the measured hip and thigh motion (paper
// section 3.2, FIGURE 4). Simulates N driving cycles at given hydraulic k and c, writes the
// trajectory (knee angle, foot angle, contact forces, hip motion) as CSV, the motion as a page
// (animation.html) and, with --opensim, as OpenSim files (coordinates.mot, ground_reactions.sto),
// the computed vs measured knee angle over the last cycle as CSV and PNG, and prints the RMS
// difference.
//
//   prosthesis_sim --k 20400 --c 1020 --cycles 10 --out out/prosthesis
//   prosthesis_sim --cycles 2 --opensim --out out/prosthesis   # open out/prosthesis/animation.html
//
// Exit status: 0 ok, 2 bad input, 4 solver failure (the partial trajectory is written, marked).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/knee_comparison.hpp"
#include "runtime/presentation/motion_files.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Simulate the prosthesis driven by measured hip motion and compare the knee angle"};
  gait::use_command_line_conventions(app);
  gait::ProsthesisExperimentOptions options;
  std::optional<double> k_flag, c_flag;  // default: the parameter folder's (params/<model>.yaml)
  int cycles = 10;
  bool opensim = false;
  std::string out = "out/prosthesis";
  gait::add_experiment_options(app, options);
  app.add_option("--k", k_flag,
                 "knee stiffness: the four-bar's hydraulic k [N/m] (paper: 20400), the single-axis knee's [N m/rad] "
                 "(default: the parameter folder's <model>.yaml)");
  app.add_option("--c", c_flag,
                 "knee damping: the four-bar's hydraulic c [N s/m] (paper: c/k = 0.05), the single-axis knee's [N m s/rad] "
                 "(default: the parameter folder's <model>.yaml)");
  app.add_option("--cycles", cycles, "driving cycles to simulate");
  app.add_option("--out", out, "output folder");
  gait::add_opensim_option(app, opensim);
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return gait::run_app([&] {
    // Every input is checked before the output folder is made: a refusal writes nothing.
    gait::kDrivenCyclesRange.check("--cycles", cycles);
    const gait::ProsthesisExperiment experiment(options);
    const auto [k, c] = experiment.hydraulic(k_flag, c_flag);
    gait::ensure_directory(out);
    std::fprintf(stderr, "prosthesis_sim: %s\n", experiment.describe().c_str());
    const std::string k_unit = experiment.tunable("k").unit, c_unit = experiment.tunable("c").unit;
    const gait::ProsthesisRun run = experiment.simulate(k, c, cycles);
    char label[160];
    std::snprintf(label, sizeof label, "k = %g %s, c = %g %s", k, k_unit.c_str(), c, c_unit.c_str());
    const std::string note = "prosthesis (" + options.model + ") driven by " + experiment.describe() + "; " + label;
    const std::string ended_early = run.ok() ? "" : run.sim.message;
    run.sim.trajectory.write_csv(out + "/trajectory.csv", note, ended_early);
    gait::write_motion_files(experiment.system(), run.sim.trajectory, out,
                             "Prosthesis driven by the measured hip motion: " + std::to_string(cycles) + " cycles" +
                                 (run.ok() ? "" : " (ended early)"),
                             run.ok() ? note : "ended early: " + ended_early + "; " + note, opensim);
    if (!run.ok()) {
      std::cerr << "prosthesis_sim: " << run.sim.message << "\n";
      return gait::exit_code(run.sim.outcome);
    }
    gait::write_knee_comparison(out, "knee", run, experiment, label);
    std::printf("knee angle RMS difference over the last cycle: %.3f deg (%s, %d cycles)\n", run.rms_deg, label, cycles);
    std::printf("CVODE: %ld steps, %ld RHS evaluations, %ld Jacobian evaluations over %d cycles\n",
                run.sim.stats.steps, run.sim.stats.rhs_evals, run.sim.stats.jac_evals, cycles);
    return 0;
  });
}
