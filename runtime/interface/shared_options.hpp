// Command-line options several apps share: the prosthesis model, the driven-prosthesis experiment
// (runtime/prosthesis/prosthesis_experiment.hpp) and the OpenSim output.
#pragma once
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/walker/coupled_gait.hpp"

namespace gait {

// --model: a built-in prosthesis (models/<NAME>.yaml built in: prosthesis, the four-bar knee, or
// prosthesis_single_axis) or a description file of one's own, PATH.yaml, generated and compiled at
// its first use and cached (runtime/mechanics/model_loading.hpp); its constants are
// <params>/<NAME or stem>.yaml. --cache: where such files are compiled to. `more` ends --model's help.
void add_prosthesis_model_options(CLI::App& app, std::string& model, const std::string& more = "");

// --data, --events, --subject, --params, --model, --cache, --cycle, --events-method, --harmonics
// and the drive's scales and offsets.
void add_experiment_options(CLI::App& app, ProsthesisExperimentOptions& o);

// The walker's knee constants from --k and --c (the four-bar's hydraulic k [N/m], c [N s/m]; the
// single-axis knee's k [N m/rad], c [N m s/rad]); not given: the constants file's.
struct KneeConstantOptions {
  std::optional<double> stiffness, damping;
  void add_to(CLI::App& app);
  // The given ones, checked (checked_knee_stiffness, checked_knee_damping), onto the model's options.
  void apply(CoupledGaitOptions& model) const;
};

// --opensim: also write coordinates.mot and ground_reactions.sto (runtime/presentation/motion_files.hpp).
void add_opensim_option(CLI::App& app, bool& opensim);

}  // namespace gait
