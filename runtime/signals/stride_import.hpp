// Time-normalised strides (one stride per side in per cent of its gait cycle, as in the study
// tables of Hood et al. 2020, Sci. Data 7:150: ../shared/data/amputee/) turned into the project's
// own record format (gait_data.hpp), so that every app takes an amputee as it takes the bundled
// record. Such a table lacks what the model needs; this file fills it in by stated methods:
//
//  * segment lengths from the subject's height (Winter 2009, Table 4.1: params/stride_import.yaml);
//  * the contralateral heel strike (the two sides are different strides, not aligned in time):
//    each side stands from its heel strike to its toe-off (the kinematic rule of Zeni et al. 2008:
//    the toe most behind the hip), and in the double supports both feet are on the ground, so the
//    two legs' chains (hip, knee, ankle, the sole's heel or toe, whichever is lowest) reach equally
//    deep below the hip there: the phase offset that makes them so (contralateral_mismatch);
//  * the hip's vertical motion: the standing leg's chain depth (in double support the mean of
//    the two), smoothed by a Fourier series (periodic, smooth);
//  * the stride length: the supporting foot's lowest point does not slide, so the hip advances
//    over the ground by as much as that point retreats in the hip's frame; summed over a cycle
//    this is the stride length, and the stride time is the stride length over the belt speed.
//    The same sum, point by point, is the hip's forward position within the stride.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "runtime/support/parameters.hpp"

namespace gait {

// One side's stride of a time-normalised table, in the project's conventions (data/README.md):
// thigh from the downward vertical, forward positive (Plug-in Gait hip flexion minus pelvic tilt);
// knee flexion positive; ankle dorsiflexion positive.
struct NormalisedStride {
  std::string subject, trial, side;  // side: L or R
  std::string stride_id;
  std::vector<double> thigh, knee, ankle;  // rad, at 0, 1, ..., 100 % of the side's cycle (101 values)
  std::string source;                      // file and lines the stride was read from
};

// A subject of the study's subject table (columns Subject Code, Mass(kg), Height(m), Amputation
// side, Prescribed Prosthesis Knee, ...).
struct StrideSubject {
  std::string code, sex, amputated_side, knee, foot;  // amputated_side: Left or Right
  double body_mass = 0, height = 0;                   // kg, m
  std::string source;                                 // file and line
};

// The strides of subject `code` in a table of the format of hood2020_strides.csv (columns
// subject, TrialName, Side, VariableName, Dim, StrideID, GCpc_0 ... GCpc_100; degrees), one per
// side: thigh = HipAngles - PelvisAngles, knee = KneeAngles, ankle = AnkleAngles, all Dim 2
// (sagittal: checked on the knee's swing peak). A side with several strides takes its first and
// says so in `notes`; up to 5 successive missing samples (empty, NaN or NA) inside the cycle are
// interpolated linearly, also noted, more or at an end of the cycle are refused. DataError naming the file, line and column for anything malformed, and
// listing the subjects of the file when `code` is not among them.
std::vector<NormalisedStride> read_normalised_strides(const std::string& path, const std::string& code,
                                                      std::vector<std::string>* notes = nullptr);
// Row `code` of the subject table; DataError naming the file and line (or the codes present).
StrideSubject read_stride_subject(const std::string& path, const std::string& code);
// The belt speed a trial name gives: "0p8_05" or "tf01_0p8_03" -> 0.8 m/s (digits 'p' digits).
// DataError naming `where` when the name holds no speed.
double trial_speed(const std::string& trial, const std::string& where);

// The constants of the reconstruction: the segment lengths per height of the subject scaling
// (params/anthropometry.yaml, Winter 2009 Table 4.1) and the import's own (params/stride_import.yaml).
struct StrideImportSettings {
  double thigh_per_height = 0.245, shank_per_height = 0.246;  // segment length / height (Winter Table 4.1)
  double foot_per_height = 0.152, ankle_height_per_height = 0.039;
  double heel_share = 0.25;            // heel-to-ankle share of the foot length (the model's r_f)
  int hip_harmonics = 8;               // Fourier harmonics of the reconstructed hip motion
  double contralateral_min = 30, contralateral_max = 70;  // %, where the other heel strike is sought
  double stance_penetration = 0.003;   // m, written to the subject file (ProsthesisExperiment step b)
  static StrideImportSettings from(const ParameterSet& import, const ParameterSet& anthropometry);
  // <params_dir>/stride_import.yaml and anthropometry.yaml.
  static StrideImportSettings load(const std::string& params_dir);
};

struct StrideImportOptions {
  int cycles = 4;                     // the stride repeated this many times in the record
  double stride_time = NAN;           // s; NaN: estimated from the kinematic stride length
  double contralateral_phase = NAN;   // % of the prosthetic cycle; NaN: estimated
  double speed = NAN;                 // m/s; NaN: from the trial name
};

// One side's record over its own cycle (heel strike at 0), on the 100 periodic samples 0..99 %.
struct ImportedSide {
  std::string role;                          // prosthetic or sound
  NormalisedStride stride;                   // as read
  std::vector<double> thigh, knee, ankle;    // rad, closed (end-minus-start drift removed)
  std::vector<double> hip_y;                 // m, hip height above the ground, smoothed
  std::vector<double> hip_x;                 // m, the hip ahead of its mean progression, smoothed
  double toe_off = 0;                        // %, the toe most behind the hip (Zeni et al. 2008)
  double contralateral_heel_strike = 0;      // %, the other side's heel strike in this cycle
};

struct StrideImport {
  StrideSubject subject;
  double speed = 0;                 // m/s
  double stride_time = 0;           // s
  double stride_length = 0;         // m, kinematic (the sum of the supporting feet's retreat)
  bool stride_time_estimated = true, contralateral_estimated = true;
  double thigh_length = 0, shank_length = 0, foot_length = 0, ankle_height = 0;  // m
  // m, RMS over the two double supports of the difference of the two chains' depths (both feet
  // on the ground there): how consistent the two sides and the segment lengths are.
  double double_support_mismatch = 0;
  ImportedSide prosthetic, sound;
  // The reconstruction on its 0.1 % grid over the prosthetic cycle (for its figure): each chain's
  // depth below the hip, the hip height before smoothing (the larger) and the hip's progress.
  std::vector<double> grid_phase, depth_prosthetic, depth_sound, hip_height_raw;
  std::string describe() const;     // the estimates and their assumptions, one paragraph
};

// Reconstructs both sides of `subject` from its two strides (one with Side = the amputated side).
// ParameterError for non-physical inputs (height, mass, speed, stride time, phase out of range).
StrideImport import_strides(const std::vector<NormalisedStride>& strides, const StrideSubject& subject,
                            const StrideImportSettings& settings, const StrideImportOptions& options);

// Writes <stem>.csv (t, hip_x, hip_y, hip_x_ground, thigh_angle, knee_angle, shank_angle,
// ankle_angle, foot_angle: s, m, rad; the stride repeated `cycles` times from heel strike),
// <stem>_events.csv (heel strikes at every k T, toe-offs; method "record") and <stem>.subject.yaml
// (segment lengths, belt speed, body mass, height, stride time with its method, contralateral
// heel strike, amputated side and knee), each atomically.
void write_imported_side(const StrideImport& import, const ImportedSide& side, const std::string& stem, int cycles,
                         const StrideImportSettings& settings);

}  // namespace gait
