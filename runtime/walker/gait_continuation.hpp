// The periodic gait of the coupled model followed through a range of the prosthesis' knee
// stiffness k (the knee parameter a prosthetist sets; paper section 3.2 studies it for the driven
// prosthesis, this asks the same of the walker). At each k, from the previous k's fixed point:
//
//   settle:  a few iterates of the full-state stride map F (none once the orbit has lost
//            stability: iterating F pushes away from an unstable orbit);
//   refine and judge:  the Ceres refinement of F(s) = s and the eigenvalues of its Jacobian
//            (runtime/walker/gait_stability.hpp);
//   walk:    a short continuous walk from the fixed point, and the orbit's own stride.
//
// gait_at_design is that stage list at one design from a given start; run_continuation is the
// loop over k, one row per k in a journal (<out>/continuation.csv of apps/gait_continuation) that
// a rerun resumes after the last finished k.
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "runtime/support/evaluation_journal.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/walker/poincare_map.hpp"
#include "runtime/walker/walk_driver.hpp"

namespace gait {

// How the gait at one design is found and judged.
struct DesignGaitOptions {
  int settle_iterates = 3;           // iterates of F before the refinement (>= 0)
  int walk_strides = 20;             // strides of the continuous walk from the fixed point (>= 1)
  bool difference_jacobian = false;  // the stability Jacobian by differences of F (47 strides) instead of
                                     // the monodromy of one stride with forward sensitivities
  unsigned threads = 0;              // of the refinement and the Jacobian (0: all cores)
  bool keep_walk = false;            // keep the continuous walk (its trajectory) in DesignGait::walk
  int refine_iterations = 30;        // of the refinement (Levenberg-Marquardt)
  bool chord_jacobian = false;       // the refinement's Jacobian once, at its start (GaitStabilityOptions)
  bool progress = true;              // the settle's and the refinement's progress lines on stderr
};

// The periodic gait at one design (one row of continuation.csv after k and c). The stability
// fields are NaN (the flags false, the counts 0) when there is no Jacobian; everything but
// `fixed_point` is NaN when the gait is lost.
struct DesignGait {
  enum class Status { found, lost, interrupted };
  Status status = Status::found;
  std::string message;                  // lost: why the settle stopped
  bool converged = false;               // the refinement reached its residual tolerance
  double scaled_residual = NAN;         // |S (F(s) - s)| at the refined point
  double largest_modulus = NAN;         // of the multipliers (eigenvalues of dF/ds)
  bool stable = false;                  // all multipliers inside the unit circle
  double stride_time = NAN, stride_length = NAN;  // of the orbit's own stride [s, m]
  std::size_t strides_walked = 0;       // of the continuous walk
  double walk_speed = NAN;              // its mean speed [m/s]
  // The leading multiplier: through -1 (a flip: period doubling), +1, or a complex pair (a torus)
  // is how stability is lost.
  double leading_re = NAN, leading_im = NAN;
  std::size_t backward_columns = 0;     // Jacobian columns by backward differences
  double walk_stride_spread = NAN;      // max - min of the walk's last six stride durations [s]
  Eigen::VectorXd fixed_point;          // section coordinates (size F.size(); NaN when lost)
  GaitStability stability;              // the refinement and the Jacobian in full (computed points only)
  WalkResult walk;                      // the continuous walk, when DesignGaitOptions::keep_walk
};

// The gait at `design` (the model options at one knee setting) from the section point `start`
// (e.g. a neighbouring design's fixed point): `settle_iterates` iterates of F on the fixed-point
// tolerances (fixed_point_map_options), the refinement and its multipliers, then the orbit's stride
// and a walk of `walk_strides` strides from the fixed point. `lost` if the settle reaches no point
// of G, `interrupted` on Ctrl-C during the settle or the refinement.
DesignGait gait_at_design(const PoincareOptions& design, const Eigen::VectorXd& start, const DesignGaitOptions& options);

// A continuous walk of `strides` strides in `model` (its walking tolerances: F's own model may be
// on the fixed-point ones) from the state of F's section point `s`; the empty walk, with `why`
// set when given, when `s` has no state (F.state refuses it).
WalkResult walk_from_section_point(const StrideStateMap& F, const CoupledGaitModel& model, const Eigen::VectorXd& s,
                                   int strides, std::string* why = nullptr);

// max - min of the last six stride durations of a walk [s]: 0 on a period-1 gait, the size of the
// alternation on a period-2 one (NaN with fewer than six strides).
double stride_spread(const WalkResult& walk);

struct ContinuationOptions {
  PoincareOptions base;      // the model at every k (params folder, prosthesis, c when fixed)
  std::vector<double> ks;    // knee stiffness values (four-bar: hydraulic k [N/m]) in continuation order
  double c_over_k = -1;      // -1: c as in `base` (the constants file's or fixed); else c = c_over_k k [s]
  DesignGaitOptions design;
};

// One finished k: its knee constants and its gait (replayed points carry no `stability`).
struct ContinuationPoint {
  double k = NAN, c = NAN;
  DesignGait gait;
};

// Where the continuation stands before the next k.
struct ContinuationState {
  Eigen::VectorXd start;           // the next k's start: the last converged fixed point
  bool previous_unstable = false;  // the last finished k's orbit had a multiplier outside the unit circle
};

struct ContinuationResult {
  std::vector<ContinuationPoint> points;  // the k reached, in order (replayed and computed)
  bool interrupted = false;
  CoupledGaitModel::KneeConstant knee_k, knee_c;  // names and units of the knee's constants
};

// The journal's columns for section coordinates `state_names`: k, c, the DesignGait fields, s_<name>.
std::vector<std::string> continuation_columns(const std::vector<std::string>& state_names);
// The journal's fingerprint: every option, `k_list` as given, the start file and the contents of the
// inputs (start file, parameter folder), so a changed input refuses a resume.
std::string continuation_fingerprint(const ContinuationOptions& options, const std::string& k_list,
                                     const std::string& start_state_file);

// The resume: whether k number `index` is in the journal (read by column name; a row there of
// another k than `k` is a ResultsFileError); if so `point` is its row and `state` is as the run
// that recorded it left it. `lost_before`: that run lost the gait there (no stride time) and
// stopped.
enum class JournalReplay { absent, replayed, lost_before };
JournalReplay resume_from_journal(const EvaluationJournal& journal, long index, double k,
                                  const std::vector<std::string>& state_names, ContinuationState& state,
                                  ContinuationPoint& point);

// The continuation over options.ks from the full state `start_state`, one journal row per k in
// `journal_path` (a rerun with the same fingerprint resumes after its last k). Stops at the first k
// whose gait is lost, or on Ctrl-C (interrupted; the finished k stay in the journal). Progress on stderr.
ContinuationResult run_continuation(const ContinuationOptions& options, const std::vector<double>& start_state,
                                    const std::string& journal_path, const std::string& fingerprint);

}  // namespace gait
