// What a walk of the coupled model writes (apps/walk): into its output folder
//   trajectory.csv   coordinates, rates, joint angles, torques, contact forces, cylinder, CPG
//                    outputs and states (named), marked partial when the walk ended early
//   steps.csv        steps and strides
//   animation.html   the walk in a browser (and, with opensim, coordinates.mot, ground_reactions.sto)
//   summary.json     strides walked, speed, stride time, outcome, start, solver statistics
//   gait_quality.json and its figures: the last complete cycle against the measured one
//   snapshots.png    stick figures over one stride (with gnuplot)
//   joint_angles.png healthy and prosthetic knee and hip over the gait cycles against the
//                    measured ones (with gnuplot)
// and the summary it prints.
#pragma once
#include <string>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/gait_quality.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/walker/walk_start.hpp"

namespace gait {

// What the walk was asked to do, for its files' notes, titles and summary.
struct WalkDescription {
  std::string start_source;      // where the start came from, as the shared folder names it
  std::string cpg_file;          // the CPG parameter file
  std::string prosthesis_model;  // --model
  std::string gait;              // the named gait the page title names; empty: none
  int strides_requested = 0;
  bool state_file_given = false; // a full state given: summary.json gives no initial CPG phase
  bool opensim = false;          // also the OpenSim files
  std::string command;           // the command line, for summary.json
};

// Writes the files above into `out` (an existing folder), the gait judged against the record of
// `reference`, and returns that judgement. Names the CPG states in the trajectory of `walk`.
GaitQuality write_walk_outputs(const CoupledGaitModel& model, const WalkStart& start, WalkResult& walk,
                               const WalkDescription& description, const MeasuredGaitSources& reference,
                               const std::string& out);

// The walk's summary on stdout: outcome, strides and speed, and the gait-quality figures.
void print_walk_summary(const WalkResult& walk, int strides_requested, const GaitQuality& quality);

}  // namespace gait
