// The search for a periodic gait of the coupled walker (seed paper section 3.3), start to end:
//
//   1. particle swarm (Eq. 19) over the paper's box of Eq. (18) vectors, on the paper's map P at
//      the swarm's tolerances, every evaluation journaled (an interrupted search resumes);
//   2. candidates on the full-state stride map F (46 section coordinates, the CPG carried): the
//      swarm's best, an Eq. (18) start and a full start state, each iterated `settle` times;
//   3. Ceres refinement of F(s) = s from the best candidate, and 4. its stability (the Jacobian
//      of F and its eigenvalues, gait_stability.hpp);
//   5. the long run: the continuous model walking from the fixed point.
// runtime/presentation/gait_finder_report.hpp writes its figures and report (apps/find_gait); this
// is the computation.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/numerics/pso.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/walker/poincare_map.hpp"
#include "runtime/walker/walk_driver.hpp"

namespace gait {

struct GaitFinderOptions {
  PoincareOptions map;                 // the model (parameter folder, prosthesis, k, c, CPG, walk settings)
  // particles 0: no swarm (then a start is needed). Its run options (threads, stop) serve the
  // whole pipeline: the refinement's and the stability analysis' map evaluations too.
  PsoOptions swarm;
  std::string journal_path;            // the swarm's journal (swarm_journal.csv)
  std::string journal_fingerprint;     // what the journal must have been written for
  std::optional<Eq18Vector> start_eta; // an Eq. (18) start, iterated `settle` times
  std::string start_label;             // its source, for the report ("start <file>")
  std::vector<double> start_state;     // a full state y on the section, iterated `settle` times (empty: none)
  std::string start_state_label;
  int settle = 0;
  int refine_iterations = 30;
  bool central = false;                // central differences for the stability Jacobian
  bool monodromy = true;               // the stability Jacobian from one stride with sensitivities
  int max_strides = 200;               // cap of the long run
};

struct GaitCandidate {
  std::string source;
  SettleResult settled;
  double cost() const;  // the last iterate's |S (F(s) - s)|, +inf without one
};

struct GaitFinderResult {
  // completed; interrupted (in the swarm: message says how to resume from the journal);
  // invalid_start (no candidate reaches a second prosthetic heel strike, message says why).
  Outcome outcome = Outcome::completed;
  std::string message;
  PsoResult swarm;
  double swarm_seconds = 0;
  MapResult at_swarm_best;        // P at the swarm's best
  double unscaled_cost = NAN;     // the paper's |P(eta) - eta| there (f_min = 1.448)
  std::vector<GaitCandidate> candidates;
  int best = -1;                  // index into candidates
  GaitStability stability;        // the refinement, the Jacobian and its eigenvalues
  std::vector<std::string> section_names;  // F's 46 section coordinates (the fixed point's entries)
  std::vector<double> fixed_point_state;   // the full state y at the fixed point
  std::shared_ptr<const CoupledGaitModel> model;  // the model the long run walked (for its report)
  WalkResult long_run;
};

// Runs the search; progress lines on a terminal (ProgressReporter). Throws on bad input.
GaitFinderResult find_periodic_gait(const GaitFinderOptions& options);

}  // namespace gait
