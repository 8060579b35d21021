// Design by simulation: the prosthesis settings that make a person walk best (apps/tune_prosthesis).
//
// A subject walks a periodic gait with a prosthesis at its current setting (a named gait: the
// subject's body, CPG and fixed point). The study searches the knee's free settings (DesignSpace)
// for the Pareto set of the gait objectives (design_evaluation.hpp) under the constraints there:
//
//   0. design 0 is the current setting, from the gait's own fixed point;
//   1. pagmo's NSGA-II (runtime/numerics/multi_objective.hpp) proposes a population at a time, in
//      the unit cube of the design space; infeasible designs get objectives above every feasible
//      one, ranked by their violation (NSGA-II has no constraint handling of its own);
//   2. each design of a batch starts from the fixed point of the nearest design of the earlier
//      batches that has a periodic gait (nearest in the unit cube; ties: the lowest index), so
//      its gait does not depend on which designs of its own batch finished first: the designs of a
//      batch run in parallel (threads, or MPI ranks through distributed_for) with identical
//      results for any number of workers;
//   3. every design is a row of the journal (<out>/design_journal.csv, EvaluationJournal): a
//      rerun of an interrupted study replays the search and evaluates only what is missing;
//   4. the recommended design (recommended_design) is the compromise point of the Pareto designs
//      that dominate the current setting (no objective worse, one better), or of the whole
//      feasible Pareto set when none does: the one nearest the ideal point with each objective
//      normalised to [0, 1] over those designs.
//
// The brute-force check (`grid`): the same objectives on an n x n grid of two free parameters
// (the unit cube's grid, so log-spaced for k and c), its own Pareto set, and the two sets compared
// point by point against the grid's local resolution (DesignComparison).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "runtime/design/design_evaluation.hpp"

namespace gait {

struct DesignStudyOptions {
  CoupledGaitOptions base;            // the subject's model at its current setting
  std::vector<std::string> free;      // free parameters (empty: DesignSpace's default)
  // Ranges instead of the free parameters' fit_range: name -> [lower, upper].
  std::vector<std::pair<std::string, std::pair<double, double>>> ranges;
  std::vector<double> gait_state;     // the current gait's full state
  MeasuredGaitSources reference;      // the subject's record (pair: sound and prosthetic side)
  std::string settings_file;          // the study's settings (empty: the project's params/design_study.yaml)
  int designs = 200;                  // evaluated by the search, a multiple of the population
  unsigned seed = 1;
  unsigned threads = 0;               // 0: all cores
  int grid = 0;                       // the brute-force grid's points per parameter (0: none)
  std::string out;                    // folder of the journals
  bool overwrite = false;             // replace journals of another study instead of refusing them
  std::string fingerprint;            // what else the journals must have been written for (gait, inputs)
};

// The study of a named gait (params/gaits, runtime/walker/named_gait.hpp): its prosthesis model
// (or `model`), parameter folder, CPG, fixed point and reference record pair, the body of
// `subject` (empty: the reference's subject file; none for a gait without a pair), and a
// fingerprint of those inputs. ParameterError / DataError naming a file that does not read.
DesignStudyOptions named_gait_study(const std::string& gait, const std::string& subject, const std::string& model);

// The fingerprint a study's journal (`what`: "tune_prosthesis", or "tune_prosthesis grid") is
// written for: the options' gait and inputs, the model, the free parameters with their ranges, the
// seed, the design count and every setting of the study's file. A journal of another fingerprint
// is refused (or replaced with --overwrite), so that a resume never mixes designs of two studies.
std::string study_fingerprint(const DesignStudyOptions& options, const DesignSpace& space,
                              const DesignStudySettings& settings, const std::string& what);

// The study's Pareto set against the grid's, in objectives normalised to [0, 1] over the grid's
// feasible designs. The grid resolves an objective only as finely as it changes between
// neighbouring grid designs, so each point is judged against the resolution where it lies:
//   delta_j   of grid design j: the largest normalised objective change to its feasible
//             neighbours (none: the grid's median neighbour change);
//   the study covers the grid: every grid Pareto point g is weakly dominated by a study Pareto
//             point shifted by at most delta_g (e_g = min_s max_i (s_i - g_i) <= delta_g);
//   the grid covers the study: every study Pareto point s likewise by a grid Pareto point shifted
//             by at most the largest delta_j of the grid cell s lies in.
// The additive epsilon indicators (Zitzler et al. 2003) are the largest e of each direction.
struct DesignComparison {
  double epsilon_study_over_grid = NAN;  // max_g e_g: how far the study's set is from covering the grid's
  double epsilon_grid_over_study = NAN;  // max_s e_s
  double median_resolution = NAN;        // the grid's median neighbour change
  std::size_t grid_points_beyond = 0;    // grid Pareto points the study's set misses beyond their delta
  std::size_t study_points_beyond = 0;   // study Pareto points the grid's set misses beyond their cell's delta
  double worst_excess = NAN;             // the largest e - delta of any point (<= 0: all within)
  bool agree = false;                    // no point beyond its resolution
  std::vector<double> objective_lower, objective_upper;  // the normalisation
};

struct DesignStudyResult {
  std::vector<DesignRecord> designs;     // by index: 0 the current setting, then the search's
  std::vector<std::size_t> pareto;       // the feasible non-dominated designs (indices into designs)
  long recommended = -1;                 // recommended_design (-1: no feasible design)
  bool recommended_dominates_current = false;  // it is better than the current setting in every objective
  int generations = 0;                   // NSGA-II generations after the initial population
  long evaluated = 0, replayed = 0;      // designs simulated by this run / taken from the journal
  std::vector<DesignRecord> grid;        // the brute-force grid, row by row (first parameter fastest)
  std::vector<std::size_t> grid_pareto;
  DesignComparison comparison;
  bool interrupted = false;
  double wall_seconds = 0;
  double search_seconds = 0;             // of which the current setting and the search (the rest: the grid)
  std::vector<DesignParameter> parameters;
  double subject_speed = 0;              // m/s, the reference's
  std::vector<std::string> section_names;
  // The study's evaluator: its space, settings and reference (the report walks designs with it).
  std::shared_ptr<const DesignEvaluator> evaluator;
};

// The recommended design of the study's `designs` (0: the current setting) with Pareto set
// `pareto` (step 4 above); -1 when the set is empty. `dominates_current`: whether it was chosen
// among designs that dominate the current setting.
long recommended_design(const std::vector<DesignRecord>& designs, const std::vector<std::size_t>& pareto,
                        bool* dominates_current = nullptr);
// The feasible non-dominated designs of `records` (indices).
std::vector<std::size_t> feasible_pareto_set(const std::vector<DesignRecord>& records);
// The study's Pareto set against a grid's (DesignComparison): `study_unit` holds each study
// design's unit-cube coordinates (DesignSpace::to_unit), the grid has `grid_size` points per
// parameter over the unit square, row by row (first parameter fastest).
DesignComparison compare_with_grid(const std::vector<DesignRecord>& study, const std::vector<std::vector<double>>& study_unit,
                                   const std::vector<std::size_t>& study_pareto, const std::vector<DesignRecord>& grid,
                                   const std::vector<std::size_t>& grid_pareto, int grid_size);

// Runs (or resumes) the study; progress with an ETA on stderr. ParameterError for bad options.
DesignStudyResult run_design_study(const DesignStudyOptions& options);

}  // namespace gait
