// The walker's figures and reports: the gait-quality panels against the measured gait, the
// stability multipliers, and what every app that produces a gait writes about it.
#pragma once
#include <string>

#include "runtime/walker/gait_quality.hpp"
#include "runtime/walker/gait_stability.hpp"

namespace gait {

// <stem>_angles.png (the four joint angles against the measured ones) and <stem>_grf.png
// (vertical forces against the plate).
void write_gait_quality_figures(const GaitQuality& q, const MeasuredGait& measured, const std::string& stem);

// What every app that produces a gait does with it: assess the walk of `model` against the
// reference of `sources` with <params>/gait_quality.yaml, write <out_dir>/gait_quality.json and
// (with gnuplot) its figures, and return the assessment.
GaitQuality report_gait_quality(const CoupledGaitModel& model, const WalkResult& walk, MeasuredGaitSources sources,
                                const std::string& out_dir);

// eigenvalues.png: the multipliers in the complex plane against the unit circle.
void write_eigenvalue_figure(const EigenAnalysis& eigen, const std::string& title, const std::string& png_path);

}  // namespace gait
