// The search for a human-like gait of the coupled model (the walker's CPG tuned to walk like the
// measured person, MODEL.md "what walks like a person means"): a decision vector of named CPG
// constants (params/cpg_*.yaml), the Eq. (18) start state and the CPG's initial phase; one
// evaluation builds the model with those constants, walks a few strides from that start and
// scores the last complete cycle with the gait-quality report (runtime/walker/gait_quality.hpp):
//
//   cost = thigh_rms / 5 deg + knee_rms / 8 deg + ankle_rms / 6 deg            (tracking)
//        + w_force * force_rms / 0.2 BW                                      (vs the force plate)
//        + w_peak * sum_feet max(0, peak - 1.5 BW) / 0.1 BW                   (impacts)
//        + w_phase * (extra contact phases of both feet)                     (bouncing)
//        + w_hyper * max(0, -2 deg - healthy knee min) / 1 deg               (hyperextension)
//        + w_swing * max(0, 45 deg - prosthetic knee peak) / 5 deg           (toe clearance)
//        + w_speed * ((speed - 0.97 m/s) / 0.1 m/s)^2                         (speed)
//        + w_periodic * |S (s_last - s_previous)|                            (period 1)
//        + w_stance * sum_feet |stance share - measured| / 5 %                (no dragging foot)
//
// Against an amputee's record pair (MeasuredGait::amputee_pair) the tracking is of both legs,
// each from its own heel strike, with the bounds of params/gait_quality_amputee.yaml and the
// weights of params/gait_search_amputee.yaml:
//
//   cost = sound thigh_rms / 5 deg + sound knee_rms / 8 deg + sound ankle_rms / 6 deg
//        + w_prosthetic_thigh * prosthetic thigh_rms / 6 deg
//        + w_prosthetic_knee * prosthetic knee_rms / 6 deg
//        + w_knee_stance * max(0, prosthetic knee stance maximum - 5 deg) / 1 deg   (a straight stance knee)
//        + the penalties above (impacts with the amputee file's peak bound, bouncing, hyperextension,
//          swing), the speed term about the record's belt speed with half-width target_speed_tolerance,
//          periodicity (the stance-share term needs a force plate, which a pair has not).
//
// with the bounds of params/gait_quality.yaml and the weights of params/gait_search.yaml; a walk
// that falls, stalls or fails costs fall_cost + fall_cost_per_stride x the strides it missed.
// s are the Eq. (18) numbers at the last two prosthetic strikes, scaled like the Poincare map's
// cost (1 on angles, 0.1 s on rates). Evaluations are independent and deterministic (no shared
// mutable state), so they may run on any number of threads with the same results.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/walker/gait_quality.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

// One free entry of the decision vector: a CPG constant by its name in the CPG file, a contact
// constant of contact.yaml ("contact:contact_damping"), an Eq. (18) entry ("eta:a1", ...,
// "eta:db1") or the CPG's initial phase ("cpg_phase").
struct SearchParameter {
  std::string name;
  std::string unit;  // as in the CPG file (rad for eta angles, rad/s for eta rates, 1 for the phase)
  double lower = 0, upper = 0;
};

struct GaitSearchSettings {
  std::string params_dir;                 // empty: default_params_dir()
  // The CPG constants not searched over, and the start: a file of the parameter folder, or a path
  // (with a '/'), e.g. an earlier search's cpg_human.yaml.
  std::string cpg_file = "cpg_walk.yaml";
  Eq18Vector start_eta = kPaperOptimalEta;
  double start_phase = 0.463667;
  std::vector<SearchParameter> free;      // the decision vector
  int strides = 6;                        // strides walked per evaluation
  double max_time_per_stride = 2.5;       // s of simulated time per requested stride (stall guard)
  // Weights of the cost (see the header comment).
  double w_force = 0.5, w_peak = 1, w_phase = 1, w_hyper = 1, w_swing = 1, w_speed = 1, w_periodic = 1, w_stance = 0;
  double fall_cost = 50, fall_cost_per_stride = 10;
  // Against a record pair (params/gait_search_amputee.yaml, read by GaitSearchProblem then).
  double w_prosthetic_thigh = 1, w_prosthetic_knee = 1, w_knee_stance = 1;
  // The prosthesis description (models/<name>.yaml) and the person's body (null: the default body).
  std::string prosthesis_model = "prosthesis";
  std::shared_ptr<const SubjectBody> body;
  // <params_dir>/gait_search.yaml (weights, evaluation settings) and gait_search_space.yaml (the
  // free parameters: a list `free` of {name, unit, lower, upper}); the start is the caller's.
  static GaitSearchSettings from_files(const std::string& params_dir, const std::string& space_file = "gait_search_space.yaml");
};

struct GaitEvaluation {
  double cost = 0;
  Outcome outcome = Outcome::invalid_start;  // the walk's, or invalid_start (no Eq. 18 start, a CPG that does not oscillate)
  std::string message;                       // why, when not completed
  int strides = 0;
  double periodicity = 0;  // |S (s_last - s_previous)|
  GaitQuality quality;
};

class GaitSearchProblem {
 public:
  GaitSearchProblem(GaitSearchSettings settings, MeasuredGait measured);
  int dimension() const { return static_cast<int>(settings_.free.size()); }
  std::vector<double> lower() const, upper() const;
  // The start's decision vector: the values of the free entries in the base CPG file, the start
  // eta and phase (clamped into the bounds).
  std::vector<double> start() const;
  // Thread safe.
  GaitEvaluation evaluate(const std::vector<double>& x) const;
  // The model options, start eta and phase of a decision vector.
  CoupledGaitOptions model_options(const std::vector<double>& x) const;
  Eq18Vector eta(const std::vector<double>& x) const;
  double phase(const std::vector<double>& x) const;
  // The base CPG file with the free constants replaced by x (comments and order kept).
  std::string cpg_file_text(const std::vector<double>& x, const std::string& header) const;
  // The same for contact.yaml when contact constants are free (empty when none is).
  std::string contact_file_text(const std::vector<double>& x, const std::string& header) const;
  const GaitSearchSettings& settings() const { return settings_; }
  std::string cpg_path() const;  // the base CPG file
  const MeasuredGait& measured() const { return measured_; }
  // The cost of an assessed walk (public for the tests).
  double cost(const GaitQuality& q, const WalkResult& walk, double periodicity) const;

 private:
  GaitSearchSettings settings_;
  MeasuredGait measured_;
  std::string params_dir_;
  ParameterSet base_cpg_, base_contact_;
  WalkSettings walk_;  // params/walk.yaml, read once (each evaluation sets its CPG phase)
  std::string rewritten(const std::string& path, const std::string& prefix, const ParameterSet& base,
                        const std::vector<double>& x, const std::string& header) const;
  GaitQualitySettings quality_;
};

}  // namespace gait
