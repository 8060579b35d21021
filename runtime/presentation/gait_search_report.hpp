// What the human-like gait search writes (apps/search_gait) besides its journal:
//   convergence.csv/png  best cost per generation of each run
//   cpg_human.yaml       the base CPG file with the best constants
//   contact_walk.yaml    the contact constants, when they are free (--space)
//   best_start.json      the best decision vector's Eq. (18) start and CPG phase
//   gait_quality.json and its figures: the walk of the best decision vector judged
//   report.json          the search's settings, the decision vector, costs, evaluations, wall time
// and the summary line it prints.
#pragma once
#include <string>

#include "runtime/numerics/cmaes_search.hpp"
#include "runtime/walker/gait_search.hpp"

namespace gait {

// convergence.csv and (with gnuplot) convergence.png, `population` evaluations per generation.
void write_gait_search_convergence(const CmaesResult& result, int population, const std::string& stem);

// cpg_human.yaml, contact_walk.yaml, best_start.json and the gait-quality report of the decision
// vector `x` into `out`; returns its evaluation.
GaitEvaluation write_gait_search_best(const GaitSearchProblem& problem, const std::vector<double>& x, const std::string& out);

// What the search was and what it found, for report.json and the summary line.
struct GaitSearchRun {
  CmaesOptions cmaes;
  CmaesResult result;
  GaitEvaluation best;        // of result.best_x
  std::string model;          // --model
  double wall_seconds = 0;
  std::string command;        // the command line
};

// report.json; returns the cost of the problem's start (evaluated here), which the summary gives.
double write_gait_search_report(const GaitSearchProblem& problem, const GaitSearchRun& run, const std::string& out);

// The summary line on stdout: best and start cost, evaluations, wall time, the best walk's quality.
void print_gait_search_summary(const GaitSearchRun& run, double start_cost);

}  // namespace gait
