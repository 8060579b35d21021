// What every app shares: the experiment options on the command line, the error-to-exit-status
// mapping, the knee-angle comparison output (CSV + figure; runtime/presentation/knee_comparison.hpp)
// and the files of a simulated motion (animation page, OpenSim files).
#pragma once
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>

#include "apps/command_line.hpp"
#include "runtime/mechanics/model_loading.hpp"
#include "runtime/presentation/animation_page.hpp"
#include "runtime/presentation/knee_comparison.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/presentation/opensim_files.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

namespace gait {

// Exit statuses shared by the apps (README "Exit status").
enum ExitStatus { exit_ok = 0, exit_error = 1, exit_bad_input = kCommandLineError, exit_fall = 3, exit_solver_failure = 4,
                  exit_singular = 5, exit_non_finite = 6, exit_interrupted = 130 };

inline int exit_code(Outcome o) {
  switch (o) {
    case Outcome::completed:
    case Outcome::terminal_event: return exit_ok;
    case Outcome::fall: return exit_fall;
    case Outcome::solver_failure: return exit_solver_failure;
    case Outcome::singular_constraint: return exit_singular;
    case Outcome::non_finite: return exit_non_finite;
    case Outcome::interrupted: return exit_interrupted;
    case Outcome::error:
    case Outcome::invalid_start:
    case Outcome::stalled:
    case Outcome::time_limit: return exit_error;
  }
  return exit_error;
}

// --model: a built-in prosthesis (models/<NAME>.yaml built in: prosthesis, the four-bar knee, or
// prosthesis_single_axis) or a description file of one's own, PATH.yaml, generated and compiled at
// its first use and cached (runtime/mechanics/model_loading.hpp); its constants are
// <params>/<NAME or stem>.yaml. --cache: where such files are compiled to.
inline void add_prosthesis_model_options(CLI::App& app, std::string& model, const std::string& more = "") {
  app.add_option("--model", model,
                 "prosthesis: a built-in name (prosthesis: the four-bar knee; prosthesis_single_axis) or a description "
                 "file PATH.yaml, compiled at its first use; constants <params>/<name or stem>.yaml" + more);
  app.add_option_function<std::string>(
      "--cache", [](const std::string& dir) { set_model_cache_dir(dir); },
      "folder of the compiled --model PATH.yaml (default: $GAIT_MODEL_CACHE, else $XDG_CACHE_HOME/gaitgen, else "
      "~/.cache/gaitgen)");
}

inline void add_experiment_options(CLI::App& app, ProsthesisExperimentOptions& o) {
  app.add_option("--data", o.gait_csv, "gait CSV (columns t, hip_x, hip_y, thigh_angle, knee_angle; default: bundled)");
  app.add_option("--events", o.events_csv, "gait events CSV (event,t,method; default: bundled)");
  app.add_option("--subject", o.subject_file,
                 "subject file (segment lengths, stance penetration; belt_speed for a treadmill record without hip_x_ground)");
  app.add_option("--params", o.params_dir, "parameter folder (default: the project's params/)");
  add_prosthesis_model_options(app, o.model);
  app.add_option("--cycle", o.cycle, "which measured cycle drives the model (heel strike n to n+1)");
  app.add_option("--events-method", o.events_method,
                 "which heel strikes of the events file count: grf_20N (force plate, default) or kinematic");
  app.add_option("--harmonics", o.harmonics, "Fourier harmonics of the drive");
  app.add_option("--hip-y-scale", o.drive.hip_y_scale, "factor on the vertical hip excursion (paper FIGURE 6: 1.06)");
  app.add_option("--thigh-scale", o.drive.thigh_scale, "factor on the thigh motion excursion");
  app.add_option("--hip-y-offset", o.drive.hip_y_offset, "hip height offset [m] (default: from the data)");
  app.add_option("--leg-length-scale", o.leg_length_scale, "socket and pylon length factor (default: from the data)");
}

inline void add_opensim_option(CLI::App& app, bool& opensim) {
  app.add_flag("--opensim", opensim,
               "also write the motion for OpenSim: coordinates.mot (coordinates, angles in degrees) and "
               "ground_reactions.sto (ground reaction force, centre of pressure and moment per foot)");
}

// The files of a simulated motion beside trajectory.csv: <out>/animation.html (the stick figure
// over time, in a browser) and, with --opensim, <out>/coordinates.mot and ground_reactions.sto.
inline void write_motion_files(const MultibodySystem& system, const Trajectory& trajectory, const std::string& out,
                               const std::string& title, const std::string& note, bool opensim) {
  const AnimationPage page = trajectory_animation(system, trajectory, title, note);
  if (page.t.empty()) return;  // the run ended before its first finite output
  write_animation_page(page, out + "/animation.html");
  if (opensim) write_opensim_files(system, trajectory, out);
}

// Runs the app body, turning the documented failure classes into messages and exit statuses.
// Under mpirun/srun the body runs on every rank (runtime/support/distributed.hpp; rank 0 reports).
inline int run_app(const std::function<int()>& body) {
  DistributedProcesses mpi;
  try {
    return body();
  } catch (const DataError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const ParameterError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_error;
  }
}

}  // namespace gait
