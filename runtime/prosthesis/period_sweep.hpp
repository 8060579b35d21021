// Parameter sweeps of the driven prosthesis and the period of its response (paper section 3.2,
// FIGURES 5-6; MODEL.md "Analyses in the paper", item 2).
//
// Each sweep point simulates the prosthesis driven by the measured hip motion (ProsthesisExperiment)
// for `cycles` driving cycles of period T, drops the first `transient` cycles and samples the
// stroboscopic section once per cycle, at t_j = (j + section_phase) T:
//
//   s_j = (knee angle a2 - a22, knee rate, prosthetic foot angle b2),  j = transient, ..., cycles
//
// (j = cycles only when section_phase = 0). The period is the smallest n in 1..max_period with
//
//   max_j max_i |s_j[i] - s_{j+n}[i]| / scale_i <= tolerance,   at least min_repetitions * n samples
//
// (detect_period, runtime/signals/period_detection.hpp), with scales 1 deg, 10 deg/s, 1 deg and tolerance
// 0.02 by default: two samples n cycles apart agree to 0.02 deg in knee and foot angle and 0.2 deg/s
// in knee rate. That is about 50 times the cycle-to-cycle scatter of a converged period-1 response
// at the default solver tolerances (rtol 1e-7: a few 1e-4 deg) and far below anything visible in a
// figure. Period 0 means "no period up to max_period": quasi-periodic, chaotic, or still converging
// after the transient (then the spread, the closest miss, is small: look at spread_n<i>).
// `bounded` is false when the simulation failed or a sample left the bound (360 scales: 360 deg,
// 3600 deg/s).
//
// Swept parameters: the hydraulic stiffness k [N/m], the damping c [N s/m], the ratio c/k [s]
// (then c = ratio * k), and the drive: hip_y_scale, thigh_scale (experiment options, FIGURE 6's
// 6 % is hip_y_scale = 1.06) and hip_y_offset [m]. Unless c or c/k is swept or c is fixed, the
// damping follows k at the fixed ratio c_over_k (paper: c = 0.05 k). Note that with hip_y_offset
// left to the data (NaN), a changed hip_y_scale or thigh_scale recomputes the offset so the straight
// leg's sole still reaches the stance penetration target (ProsthesisExperiment step b); fix
// hip_y_offset to keep the unscaled offset instead.
//
// Points run in parallel (parallel_for) and are recorded one by one in a ResumableResults CSV whose
// fingerprint holds every sweep setting, the experiment description, the resolved solver options
// and a hash of the input files,
// so an interrupted sweep resumes without recomputing finished points, and the file is
// byte-identical whatever the thread count or interruption history. Everything reported (figures,
// summary) is read back from that file, never from in-memory values of this run only.
#pragma once
#include <Eigen/Dense>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "runtime/prosthesis/period_sweep_settings.hpp"
#include "runtime/signals/period_detection.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

// The physical parameters of one point.
struct PointParameters {
  double k = 0, c = 0;
  DriveChanges drive;  // hip offset NaN = from the data (the actual value is in SweepPoint)
};

// One evaluated (or read back) sweep point.
struct SweepPoint {
  long index = 0;
  int i1 = 0, i2 = 0;            // grid indices
  double value1 = 0, value2 = NAN;  // swept parameter values (value2 NaN for a 1-D sweep)
  PointParameters parameters;
  double hip_y_offset = NAN;     // m, the offset actually used (from the data unless fixed)
  Outcome outcome = Outcome::completed;  // the simulation's, or error (the point threw: bad input)
  std::string message;           // empty when completed
  double t_end = 0;              // s, simulated time reached
  double rms_deg = NAN;          // knee angle vs measured over the last cycle (NaN if failed)
  int period = 0;                // 1..max_period, 0 = none found
  double spread = INFINITY;      // of the detected period, or the closest miss (detect_period)
  bool bounded = false;          // simulation completed and samples within the bound
  std::vector<double> spreads;   // n = 1..max_period: max scaled distance s_j vs s_{j+n}; inf = not testable
  std::vector<int> cycle;        // sample cycle numbers j
  std::vector<std::array<double, 3>> section;  // (knee deg, knee rate deg/s, foot angle deg) per sample
                                               // (NaN where the simulation did not reach t_j)
};

struct SweepRunOptions {
  // All cores; progress: a line on stderr (terminal: in place; else one line per ~10 s); stop:
  // no new points once true.
  RunOptions run;
  bool overwrite = false;      // replace a results file of another configuration
  // Called (from worker threads, serialised) after each newly computed point was recorded.
  std::function<void(const SweepPoint&)> on_point;
};

struct SweepRunResult {
  SweepOutcome outcome;            // completed / interrupted, computed, skipped
  std::vector<SweepPoint> points;  // every recorded point (read back from the file), by index
  double seconds = 0;              // wall time of this call
};

class PeriodSweep {
 public:
  // Validates the settings and builds the base experiment (throws DataError/ParameterError).
  PeriodSweep(const ProsthesisExperimentOptions& experiment, const PeriodSweepSettings& settings);
  ~PeriodSweep();

  const PeriodSweepSettings& settings() const { return settings_; }
  const ProsthesisExperiment& base_experiment() const;
  long size() const { return settings_.n_points(); }
  // Grid indices and swept values of point `index`.
  void grid(long index, int& i1, int& i2, double& value1, double& value2) const;
  // The physical parameters of point `index`, or of a base point with some parameters overridden
  // (time series of chosen points: "k=14000", "k=14000:hip_y_scale=1.06").
  PointParameters parameters(long index) const;
  PointParameters parameters(const std::vector<std::pair<SweepParameter, double>>& overrides) const;
  // The experiment for those drive parameters (cached per distinct hip_y_scale, thigh_scale,
  // hip_y_offset; thread safe; throws what the experiment constructor throws).
  std::shared_ptr<const ProsthesisExperiment> experiment(const PointParameters& p) const;

  // Simulates one point. Thread safe and deterministic in `index`. Never throws for a failed
  // simulation or experiment: the point then carries outcome and message.
  SweepPoint evaluate(long index) const;
  // The same for given parameters, also returning the run (trajectory) for time series.
  SweepPoint evaluate(const PointParameters& p, ProsthesisRun* run = nullptr) const;

  // The results file layout.
  std::vector<std::string> columns() const;
  std::vector<std::string> fields(const SweepPoint& point) const;
  SweepPoint parse(long index, const std::vector<std::string>& fields) const;
  // Fingerprint line: "period_sweep v2; <settings>; experiment: <describe>; solver: <resolved solver
  // options>; inputs <hash of the data, subject and parameter files>". The code version itself is
  // not in it: rerunning an unfinished sweep with a rebuilt, numerically different runtime mixes
  // results (use a new folder, or --overwrite, after such a change).
  std::string fingerprint() const;

  // Evaluates the points not yet in `path` (created or resumed), in parallel, recording each one.
  SweepRunResult run(const std::string& path, const SweepRunOptions& options = {}) const;

 private:
  SweepPoint make_point(const PointParameters& p, ProsthesisRun* keep) const;
  PeriodSweepSettings settings_;
  ProsthesisExperimentOptions experiment_options_;
  std::shared_ptr<const ProsthesisExperiment> base_;
  struct CacheEntry;
  mutable std::mutex cache_mutex_;
  mutable std::map<std::string, std::shared_ptr<CacheEntry>> cache_;
};

// Contiguous runs of equal period along the first axis (for each value of the second axis).
struct PeriodRange {
  double value2 = NAN;  // second-axis value (NaN for a 1-D sweep)
  int period = 0;       // -1 = failed / unbounded
  double from = 0, to = 0;  // first-axis values of the first and last point of the run
  int points = 0;
};
std::vector<PeriodRange> period_ranges(const std::vector<SweepPoint>& points);

}  // namespace gait
