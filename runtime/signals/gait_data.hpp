// Measured gait data: reading the treadmill recording (format of shared/data/gait_primary.csv,
// documented in shared/data/README.md), its gait events, and cutting out one heel-strike-to-
// heel-strike cycle that the isolated-prosthesis analysis repeats periodically (MODEL.md,
// "Analyses in the paper", item 1: prescribe x(t), y(t), a2(t) from the measured hip/thigh).
//
// Every problem with an input file is a DataError whose message names the file, the 1-based line
// of the file (the header is line 1) and the column, so a bad value can be found with an editor.
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/support/parameters.hpp"

namespace gait {

// A measured recording: one column per header name, all columns numeric and finite, rows in
// strictly increasing time. Units are those of the file (README: s, m, rad).
struct GaitRecord {
  std::string source;                                  // path the record was read from
  std::vector<std::string> columns;                    // header names in file order
  std::map<std::string, std::vector<double>> values;   // column name -> one value per row
  std::vector<int> lines;                              // 1-based file line of each row

  std::size_t rows() const { return lines.size(); }
  bool has(const std::string& column) const { return values.count(column) != 0; }
  // The named column (rows() values); DataError naming the file and the column if absent.
  const std::vector<double>& column(const std::string& name) const;
  const std::vector<double>& t() const { return column("t"); }  // s
};

// Columns load_gait_csv insists on: t [s], hip_x, hip_y [m] (greater trochanter marker,
// treadmill frame), thigh_angle, knee_angle [rad] (README "Columns"). All other columns
// (hip_x_ground, shank_angle, foot_angle, ankle_angle, marker coordinates, ...) are kept by name.
extern const std::vector<std::string> kRequiredGaitColumns;

// Reads a gait CSV: header line of unique column names, then one comma-separated row of numbers
// per sample. Throws DataError for: unreadable or empty file, no data rows, duplicate or missing
// required column, wrong number of fields, non-numeric field, NaN/inf, non-increasing t.
GaitRecord load_gait_csv(const std::string& path);
// The same reader for any record with a t column and the `required` ones (for example the force
// plate file gait_primary_extra.csv: t, grf_x, grf_y [N], grf_mz [N m]).
GaitRecord load_record_csv(const std::string& path, const std::vector<std::string>& required);

// Heel strikes and toe-offs [s, record time] of one detection method, each sorted ascending.
struct GaitEvents {
  std::string source;
  std::string method;
  std::vector<double> heel_strikes;
  std::vector<double> toe_offs;
};

// The events method every app uses unless told otherwise: the force plate crossing 20 N.
inline const std::string kDefaultEventMethod = "grf_20N";

// Reads an events CSV with columns event,t,method (event is heel_strike or toe_off) and keeps
// the rows of `method`. README: "grf_20N" (force plate crossing 20 N) is the reference;
// "kinematic" lies about 40 ms earlier. A file that holds a single method and not the default
// one is read by its own method when the default is asked for (GaitEvents::method says which;
// the importer of time-normalised strides writes "record"). DataError if the method has no
// heel strikes.
GaitEvents load_gait_events(const std::string& path, const std::string& method = kDefaultEventMethod);

// Paths of the bundled copies under <repo>/data (compiled-in source path).
std::string default_gait_csv_path();
std::string default_gait_events_path();
std::string default_gait_forces_path();  // data/gait_primary_extra.csv (force plate FP2, right foot)

// Limits on how far one cycle may be from periodic, and the frame conversion of x.
struct CycleOptions {
  double hip_y_closure_tolerance = 0.01;               // m, |hip_y(t1) - hip_y(t0)|
  double angle_closure_tolerance = 3.0 * 3.14159265358979323846 / 180.0;  // rad, thigh and knee
  // m/s, used only when the file has no hip_x_ground column: x_ground = hip_x + belt_speed * t.
  // README "Walking speed": 0.970 m/s, estimated from the stance foot markers (about +-0.03).
  double belt_speed = 0.970;
};

// One gait cycle [t_start, t_end] (heel strike to heel strike) of a record. The cycle's time
// axis starts at its heel strike: t[i] = record time - t_start, so t is in [0, period()].
struct GaitCycle {
  std::string source;           // file of the record
  std::string event_method;     // events method that chose the cycle, empty if given by times
  double t_start = 0;           // s, record time of the opening heel strike
  double t_end = 0;             // s, record time of the closing heel strike
  double toe_off = -1;          // s since t_start; -1 when not known (cycle given by times)
  std::vector<double> t;        // s since t_start, the record's samples with t_start <= t <= t_end
  std::vector<int> lines;       // 1-based file line of each sample
  std::map<std::string, std::vector<double>> values;  // every record column, same samples
  // Hip x in a frame fixed to the ground [m], so forward progression is included (MODEL.md item
  // 1: "ground stationary, x includes forward progression"). From the hip_x_ground column when
  // present, else hip_x + belt_speed * (record time).
  std::vector<double> hip_x_ground;
  std::string hip_x_ground_origin;  // "column hip_x_ground" or "hip_x + 0.97 m/s * t"
  // End-minus-start value of each column, both ends linearly interpolated at the heel strikes.
  std::map<std::string, double> closure;

  double period() const { return t_end - t_start; }  // s
  std::size_t samples() const { return t.size(); }
  const std::vector<double>& column(const std::string& name) const;  // DataError if absent
  // "<file> cycle [t0, t1] s", used in messages about this cycle.
  std::string describe() const;
};

class ParameterSet;
// The frame conversion a subject file gives for a record: an overground record, or one with a
// hip_x_ground column, needs no belt speed; a treadmill record without one takes belt_speed
// [m/s] (>= 0; 0: hip_x already progresses) from the subject file, a missing one a DataError
// naming both files.
CycleOptions cycle_options_for(const GaitRecord& record, const ParameterSet& subject);
// Mean forward speed over the cycle [m/s], from hip_x_ground (first to last sample).
double walking_speed(const GaitCycle& cycle);

// Cuts [t_start, t_end] (record time, both inside the record, t_start < t_end) out of `record`
// and checks that it is periodic enough to be repeated: |closure| of hip_y, thigh_angle and
// knee_angle within the tolerances, else DataError naming the column and the closure value.
// Negative or non-finite options are a ParameterError.
GaitCycle extract_cycle(const GaitRecord& record, double t_start, double t_end,
                        const CycleOptions& options = {});

// Cycle number `cycle` (1-based) of the events: from heel strike `cycle` to heel strike
// `cycle + 1`. The default, cycle 2 of the grf_20N events, is README's more periodic cycle,
// 1.4036 to 2.5917 s (T = 1.188 s).
GaitCycle extract_cycle(const GaitRecord& record, const GaitEvents& events, int cycle = 2,
                        const CycleOptions& options = {});

}  // namespace gait
