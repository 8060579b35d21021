// How human-like a gait of the coupled model is (MODEL.md "Healthy-limb drive: CPG", the paragraph
// on what "walks like a person" means): one gait cycle of the model, time-normalised from the
// healthy heel strike, against a measured able-bodied cycle (the bundled record: kinematics of
// data/gait_primary.csv, vertical force of the right force plate in data/gait_primary_extra.csv).
//
//   * joint angles: healthy thigh (a1), knee (a1 - a11) and ankle (b1 - a11) over the healthy
//     cycle against the measured thigh, knee and ankle; the prosthetic knee (a2 - a22) over the
//     prosthetic cycle (prosthetic heel strike to the next) against the measured knee;
//   * vertical ground reaction force of each foot (heel + toe normal forces) in body weights, the
//     healthy foot against the force plate;
//   * contact phases per foot per cycle (intervals with the foot's force above a threshold,
//     counted around the cycle, so a foot that bounces has more than one), step lengths and times,
//     the symmetry index of each, speed, stride time and length;
//   * the healthy knee's minimum (hyperextension) and the prosthetic knee's swing peak.
//
// Against an amputee (a record pair, MeasuredGaitSources::pair): the healthy leg from its own heel
// strike against the sound side, the prosthetic leg from its own heel strike against the
// prosthetic side (thigh a2, knee a2 - a22, ankle b2 - a22), the prosthetic knee's stance maximum
// (its largest flexion in the first stance_window % of its cycle) and swing peak (value and phase),
// the most extended sound thigh and the step-time asymmetry, model and measured; judged by the
// amputee targets (params/gait_quality_amputee.yaml) instead of the able-bodied ones.
//
// The assessment works on a trajectory with named columns and the detected steps, not on the
// model, so that it can be checked on synthetic trajectories with known answers.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

// The measured reference cycle on a phase grid of `phases` points from 0 to 100 % (heel strike to
// heel strike), angles in rad, vertical force in body weights (NaN everywhere without a force file).
struct MeasuredGait {
  std::string description;        // file, cycle, events method
  double period = 0;              // s
  double speed = 0;               // m/s (the treadmill belt, or overground the hip's progression)
  double body_mass = 0;           // kg
  std::vector<double> phase;      // %
  std::vector<double> thigh, knee, ankle, vertical_force;
  double stance_share = 0;        // % of the cycle with the plate's force above 20 N (NaN without forces)
  // An amputee's record pair: the fields above are the sound side's, these the prosthetic side's
  // (from its own heel strike, same phase grid).
  bool amputee_pair = false;
  std::string prosthetic_description;
  double prosthetic_period = 0;   // s
  std::vector<double> prosthetic_thigh, prosthetic_knee, prosthetic_ankle;
  double belt_speed = 0;          // m/s, the prosthetic side's subject file
  // The sound side's heel strike in % of the prosthetic side's cycle (its subject file's
  // contralateral_heel_strike).
  double contralateral_heel_strike = 0;
  // The prosthetic side's stance share [%]: its events' toe-off over its cycle (the importer's
  // kinematic toe-off); stance_share above is then the sound side's, from its own events.
  double prosthetic_stance_share = NAN;
};
struct MeasuredGaitSources {
  std::string kinematics = default_gait_csv_path();
  std::string events = default_gait_events_path();
  std::string forces = default_gait_forces_path();  // empty: no force comparison
  std::string subject;            // subject file (body_mass, belt_speed); empty: <kinematics stem>.subject.yaml
  std::string event_method = "grf_20N";
  int cycle = 2;
  int phases = 101;
  // An amputee's record pair DIR/CODE (the importer's format): DIR/CODE.csv, CODE_events.csv and
  // CODE.subject.yaml (the prosthetic side), DIR/CODE_sound.* (the sound side); no force file.
  // When set, it replaces kinematics, events, forces and subject.
  std::string pair;
};
// The files of a record pair DIR/CODE: side "" (prosthetic) or "_sound".
MeasuredGaitSources record_pair_side(const MeasuredGaitSources& pair, const std::string& side);
// Reads and resamples the reference; DataError / ParameterError naming the file otherwise.
MeasuredGait load_measured_gait(const MeasuredGaitSources& sources = {});

// Settings of the assessment and the targets it is judged by (params/gait_quality.yaml).
struct GaitQualitySettings {
  int phases = 101;                    // points of the phase grid
  double contact_threshold = 20;       // N: a foot is in contact above this (the force plate's 20 N events)
  double body_weight = 0;              // N, of the model (total mass x g); set by the caller
  // Targets (MODEL.md and the gait-quality issue): upper bounds unless named min.
  double thigh_rms_max = 5, knee_rms_max = 8, ankle_rms_max = 6;   // deg
  double healthy_knee_min = -2;        // deg, the healthy knee never below this
  double prosthetic_knee_peak_min = 45;  // deg, the prosthetic knee's swing peak at least this
  double grf_peak_max = 1.5;           // body weights, each foot
  double grf_rms_max = 0.2;            // body weights, healthy foot vs the force plate
  int contact_phases = 1;              // per foot per cycle
  double stance_share_tolerance = 5;   // percentage points, each foot's stance share vs the measured one
  double speed_min = 0.87, speed_max = 1.07;  // m/s
  // The targets against an amputee's record pair (params/gait_quality_amputee.yaml), used instead
  // of the ones above when the reference is a pair.
  struct Amputee {
    double thigh_rms_max = 5, knee_rms_max = 8, ankle_rms_max = 6;      // deg, healthy vs sound side
    double prosthetic_thigh_rms_max = 6, prosthetic_knee_rms_max = 6;   // deg, prosthetic vs prosthetic side
    double prosthetic_knee_stance_max = 5;  // deg, largest prosthetic knee flexion in stance
    double stance_window = 40;              // %, of the prosthetic cycle from its heel strike: "stance" above
    double speed_tolerance = 0.05;          // m/s, around the record's belt speed
    double grf_peak_max = 1.5;              // body weights, each foot
    int contact_phases = 1;                 // per foot per cycle
    static Amputee from(const ParameterSet& set);
  } amputee;
  static GaitQualitySettings from(const ParameterSet& set);
};
// <params_dir>/gait_quality.yaml (empty: the project's params/), and gait_quality_amputee.yaml
// against a record pair.
GaitQualitySettings gait_quality_settings(const std::string& params_dir, bool amputee_pair);

// Model curves over a cycle on the phase grid (angles in rad, forces in body weights).
struct ModelCycle {
  double t_start = 0, t_end = 0;  // s
  std::vector<double> phase;
  std::vector<double> thigh, knee, ankle, knee_prosthetic, force_healthy, force_prosthetic;
  std::vector<double> thigh_prosthetic, ankle_prosthetic;  // a2, b2 - a22 (filled against a record pair)
};

struct GaitQuality {
  bool ok = false;                 // false: no complete healthy cycle with a prosthetic step inside
  std::string message;
  ModelCycle healthy_cycle;        // thigh, knee, ankle, force_healthy over healthy strike -> strike
  ModelCycle prosthetic_cycle;     // knee_prosthetic, force_prosthetic over prosthetic strike -> strike
  double thigh_rms = 0, knee_rms = 0, ankle_rms = 0, prosthetic_knee_rms = 0;  // deg
  double force_rms = 0;            // body weights, healthy foot vs force plate (NaN without forces)
  double thigh_min = 0, thigh_max = 0;                // deg
  double healthy_knee_min = 0, prosthetic_knee_peak = 0;  // deg
  double force_peak_healthy = 0, force_peak_prosthetic = 0;  // body weights
  int contact_phases_healthy = 0, contact_phases_prosthetic = 0;
  // % of each foot's cycle with its force above the contact threshold (measured: the force plate's)
  double stance_share_healthy = 0, stance_share_prosthetic = 0, stance_share_measured = 0;
  // The prosthetic foot's measured share when it has its own (a record pair), else stance_share_measured.
  double stance_share_measured_prosthetic = 0;
  double step_time_healthy = 0, step_time_prosthetic = 0;     // s (the step that ends with that foot's strike)
  double step_length_healthy = 0, step_length_prosthetic = 0; // m, hip progress over the step
  double step_time_symmetry = 0, step_length_symmetry = 0;    // %, 200 |a - b| / (a + b)
  double speed = 0, stride_time = 0, stride_length = 0;       // over the healthy cycle
  // Against an amputee's record pair (measured.amputee_pair); prosthetic_knee_rms is then against
  // the prosthetic side's knee.
  struct Amputee {
    bool present = false;
    double prosthetic_thigh_rms = 0, prosthetic_ankle_rms = 0;                 // deg, vs the prosthetic side
    double knee_stance_max_model = 0, knee_stance_max_measured = 0;           // deg, in the stance window
    double knee_swing_peak_model = 0, knee_swing_peak_measured = 0;           // deg, over the prosthetic cycle
    double knee_swing_peak_phase_model = 0, knee_swing_peak_phase_measured = 0;  // % of the prosthetic cycle
    double sound_thigh_min_measured = 0;                                      // deg (model: thigh_min)
    double step_time_asymmetry_measured = 0;                                  // %, symmetry index (model: step_time_symmetry)
    double step_time_healthy_measured = 0, step_time_prosthetic_measured = 0;  // s
    double belt_speed = 0;                                                    // m/s
  } amputee;
  // Each target of the settings: name -> {value, bound, met}.
  nlohmann::json targets() const;
  void stance_share_targets(nlohmann::json& t, bool cycle_ok, double tolerance) const;
  bool all_targets_met() const;
  GaitQualitySettings settings;
};

// The last complete healthy cycle of `trajectory` (columns t, x, hip1, knee1, ankle1, knee2 and
// heel1_normal, toe1_normal, heel2_normal, toe2_normal) with the steps `steps`, against `measured`.
GaitQuality assess_gait(const Trajectory& trajectory, const GaitSteps& steps, const MeasuredGait& measured,
                        const GaitQualitySettings& settings);

// gait_quality.json: every metric, the targets, the curves (its figures:
// presentation/walker_figures.hpp).
nlohmann::json gait_quality_json(const GaitQuality& q, const MeasuredGait& measured);

}  // namespace gait
