#include "runtime/interface/shared_options.hpp"

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/mechanics/model_loading.hpp"

namespace gait {

void add_prosthesis_model_options(CLI::App& app, std::string& model, const std::string& more) {
  app.add_option("--model", model,
                 "prosthesis: a built-in name (prosthesis: the four-bar knee; prosthesis_single_axis) or a description "
                 "file PATH.yaml, compiled at its first use; constants <params>/<name or stem>.yaml" + more);
  app.add_option_function<std::string>(
      "--cache", [](const std::string& dir) { set_model_cache_dir(dir); },
      "folder of the compiled --model PATH.yaml (default: $GAIT_MODEL_CACHE, else $XDG_CACHE_HOME/gaitgen, else "
      "~/.cache/gaitgen)");
}

void KneeConstantOptions::add_to(CLI::App& app) {
  app.add_option("--k", stiffness, "knee stiffness (four-bar: hydraulic k [N/m]; default: the constants file's)");
  app.add_option("--c", damping, "knee damping (four-bar: hydraulic c [N s/m]; default: the constants file's)");
}

void KneeConstantOptions::apply(CoupledGaitOptions& model) const {
  if (stiffness) model.hydraulic_stiffness = checked_knee_stiffness("--k", *stiffness);
  if (damping) model.hydraulic_damping = checked_knee_damping("--c", *damping);
}

void add_experiment_options(CLI::App& app, ProsthesisExperimentOptions& o) {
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

void add_opensim_option(CLI::App& app, bool& opensim) {
  app.add_flag("--opensim", opensim,
               "also write the motion for OpenSim: coordinates.mot (coordinates, angles in degrees) and "
               "ground_reactions.sto (ground reaction force, centre of pressure and moment per foot)");
}

}  // namespace gait
