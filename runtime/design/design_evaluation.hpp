// One design of a prosthesis design study: the subject's periodic gait with the prosthesis at that
// setting, its objectives and whether it meets the study's constraints.
//
// The gait (runtime/walker/gait_continuation.hpp, gait_at_design): the CPG is the subject's and
// stays fixed (the person is the same, the knee changes), so a design's gait is continued from a
// neighbouring design's fixed point: a few iterates of the full-state stride map F, the Ceres
// refinement of F(s) = s, the Floquet multipliers from the monodromy, and a continuous walk from
// the fixed point. When that fails (no gait, or a refinement that does not converge) the fallback
// walks in from the current setting's own gait with more iterates, as a person takes the first
// strides on a new setting. The record says which path gave the gait.
//
// Objectives (all minimised), on the walk's last healthy cycle (runtime/walker/gait_quality.hpp):
//   step_time_asymmetry      %   symmetry index 200 |a - b| / (a + b) of the two step times
//   step_length_asymmetry    %   the same of the two step lengths
//   sound_peak_force         BW  the sound (healthy) foot's peak vertical force, body weights
//   effort_per_metre   (N m)^2 s/m  the integral over the cycle of the squared CPG torques (both
//                                hips, the healthy knee and ankle: the person's muscles), per
//                                metre walked in it
//   sound_side_distance      deg the RMS of the healthy thigh, knee and ankle RMS against the
//                                subject's own sound side (the reference record)
// Constraints (params/design_study.yaml): periodic (refined residual < residual_max), stable with
// a margin (largest multiplier modulus <= largest_modulus_max), the walk's speed within
// speed_tolerance of the subject's, all strides walked.
#pragma once
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "runtime/design/design_space.hpp"
#include "runtime/walker/gait_continuation.hpp"
#include "runtime/walker/gait_quality.hpp"

namespace gait {

struct DesignObjective {
  const char* name;
  const char* unit;
  const char* description;
};
// The study's objectives, in the order of DesignRecord::objectives.
const std::vector<DesignObjective>& design_objectives();

// params/design_study.yaml.
struct DesignStudySettings {
  int population = 20;
  double crossover_probability = 0.95, crossover_distribution = 10, mutation_distribution = 20;
  int settle_iterates = 3, walk_in_iterates = 12, walk_strides = 20, refine_iterations = 10;
  bool chord_refinement = true;
  double residual_max = 1e-8, largest_modulus_max = 0.8, speed_tolerance = 0.05;
  double infeasible_objective = 1e7;
  static DesignStudySettings from(const ParameterSet& file);
};

// How a design's gait was found.
enum class DesignPath { gait, continuation, walk_in, none };
const char* design_path_name(DesignPath path);

struct DesignRecord {
  long index = -1;
  std::vector<double> values;     // the free parameters, in DesignSpace order and units
  DesignPath path = DesignPath::none;
  long start_design = -1;         // the design whose fixed point it started from (-1: the gait's own state)
  // feasible, or the first constraint it misses: lost (no gait), fell, no_cycle, not_periodic,
  // unstable (a multiplier outside the unit circle), low_margin, speed.
  std::string outcome = "lost";
  bool converged = false;
  double scaled_residual = NAN, largest_modulus = NAN, walk_speed = NAN, stride_time = NAN;
  double violation = 0;           // the summed, scaled constraint violations (0: feasible)
  double seconds = NAN;           // wall time of its evaluation (journal only: not a result)
  std::vector<double> objectives; // design_objectives() order; NaN without a gait cycle
  Eigen::VectorXd fixed_point;    // section coordinates; NaN when lost
  bool feasible() const { return outcome == "feasible"; }
  bool has_gait() const { return converged && fixed_point.size() > 0 && fixed_point.allFinite(); }
};

// The squared CPG torques (trajectory columns tau_<joint>) integrated over [t0, t1] by the
// trapezoid rule [(N m)^2 s].
double squared_torque_integral(const Trajectory& trajectory, double t0, double t1);

// The objectives of a walk against the subject's record; NaN when the walk has no complete cycle.
std::vector<double> walk_objectives(const GaitQuality& quality, const Trajectory& trajectory);

// The outcome and the violation of a design whose gait was found (r's converged, scaled_residual,
// largest_modulus and walk_speed set): `walked` all strides of its walk, `has_cycle` a complete
// cycle to measure, against the constraints of `s` and the subject's speed [m/s].
void judge_constraints(DesignRecord& r, bool walked, bool has_cycle, double subject_speed, const DesignStudySettings& s);

// What NSGA-II minimises: the objectives of a feasible design, else infeasible_objective
// (1 + violation) for each, above every feasible value.
std::vector<double> search_objectives(const DesignRecord& record, const DesignStudySettings& s);

class DesignEvaluator {
 public:
  // `gait_state`: the full state of the subject's current gait (the named gait's fixed point).
  DesignEvaluator(const DesignSpace& space, const DesignStudySettings& settings, const std::vector<double>& gait_state,
                  const MeasuredGaitSources& reference);

  // The design `values` from the fixed point `start` of design `start_design` (-1: the gait's);
  // nullopt when interrupted (Ctrl-C).
  std::optional<DesignRecord> evaluate(const std::vector<double>& values, const Eigen::VectorXd& start, long start_design) const;
  // Its gait and quality again, for the report: the walk from a record's fixed point.
  struct Walked {
    WalkResult walk;
    GaitQuality quality;
  };
  Walked walk(const DesignRecord& record) const;

  // The journal of a study (EvaluationJournal): the values (the decision), then the record.
  std::vector<std::string> journal_columns() const;
  std::vector<std::string> journal_fields(const DesignRecord& record) const;
  DesignRecord from_journal_fields(long index, const std::vector<std::string>& fields) const;

  const Eigen::VectorXd& gait_point() const { return gait_point_; }
  const DesignSpace& space() const { return space_; }
  const DesignStudySettings& settings() const { return settings_; }
  const MeasuredGait& measured() const { return measured_; }
  double subject_speed() const { return subject_speed_; }
  const std::vector<std::string>& section_names() const { return section_names_; }

 private:
  DesignGait gait_from(const std::vector<double>& values, const Eigen::VectorXd& start, int settle) const;
  void judge(const DesignGait& gait, DesignRecord& record) const;

  DesignSpace space_;
  DesignStudySettings settings_;
  MeasuredGaitSources reference_;
  MeasuredGait measured_;
  GaitQualitySettings quality_;
  double subject_speed_ = 0;
  Eigen::VectorXd gait_point_;
  std::vector<std::string> section_names_;
};

}  // namespace gait
