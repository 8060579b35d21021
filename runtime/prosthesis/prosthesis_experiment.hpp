// The isolated prosthesis driven by measured hip motion (paper section 3.2, FIGURE 4; MODEL.md
// "Analyses in the paper", item 1).
//
// x(t), y(t), a2(t) of the prosthesis are prescribed from one measured gait cycle (Fourier
// series, periodic, x with its mean forward progression, the ground stationary); a22, thA, thB,
// b2 are integrated with the four-bar closure, the hydraulic cylinder (k, c), the knee extension
// stop, the ankle spring-damper and foot-ground contact at heel2 and toe2. The model is matched
// to the subject in two steps, both reported with every result:
//  (a) leg length: socket (l_t2, c_t2) and pylon (l_s2, c_s2) are scaled by one factor so the
//      straight prosthetic leg's hip-to-ankle length equals the subject's thigh + shank;
//  (b) hip height offset: prescribed y = measured hip height - offset, with the offset chosen so
//      the sole of a straight leg (knee at its stop, the foot at the ankle spring's neutral angle,
//      the lower of heel and toe) penetrates by the target (millimetres) on average between its
//      extremes over the stance phase (heel strike to toe-off of the record): offset = target +
//      (min + max clearance) / 2. A straight leg's clearance varies by ~7 cm over the measured
//      stance (the hip drops ~3 cm towards pre-swing, the thigh swings from +20 to -9 deg) which
//      the able-bodied knee absorbs by flexing; setting the offset by the deepest point instead
//      leaves early stance 5 cm in the air, by mid-stance drives late stance into the ground.
//      With the foot at neutral, the toe of the backward-leaning pylon in late stance reaches
//      ~3 cm below the ankle, which a flat-foot criterion would miss. The result (68 mm on the
//      bundled data) agrees with MODEL.md's 7-8 cm ankle height above the sole.
#pragma once
#include <memory>
#include <string>
#include <optional>
#include <utility>
#include <vector>

#include "runtime/signals/gait_data.hpp"
#include "runtime/signals/periodic_signal.hpp"
#include "runtime/integration/simulator.hpp"

namespace gait {

struct ProsthesisExperimentOptions {
  std::string gait_csv, events_csv, subject_file, params_dir;  // empty: bundled defaults
  // The generated prosthesis description (models/<model>.yaml, a knee_fit section) and its
  // parameter file <params_dir>/<model>.yaml: prosthesis (the four-bar) or prosthesis_single_axis.
  std::string model = "prosthesis";
  int cycle = 2;                  // heel strike to heel strike, by the events of events_method
  std::string events_method = "grf_20N";  // the events file's method: grf_20N (force plate) or kinematic
  int harmonics = 8;              // Fourier harmonics of the drive
  DriveChanges drive;             // hip and thigh excursion factors; hip offset NaN: from the data (step b)
  double leg_length_scale = NAN;  // 1; NaN: from the data (step a)
};

// A value given to one named parameter for one simulation: a constant of the parameter folder's
// prosthesis.yaml (hydraulic_stiffness, hydraulic_rest_length, ankle_stiffness, ...; k and c
// stand for the first two) or a parameter of the prosthesis description models/prosthesis.yaml
// (cylinder_lower_offset, l_AD, ...). The description's kinematics change with it; the model
// matching (leg length, hip offset) stays that of the experiment's own geometry.
struct ParameterValue {
  std::string name;
  double value = 0;
};
using ParameterValues = std::vector<ParameterValue>;

// What a fit needs to know of a parameter it may free.
struct TunableParameter {
  std::string name;   // the files' name (k, c resolved to hydraulic_stiffness, hydraulic_damping)
  std::string unit;
  double value = 0;   // what a simulation uses unless it is given another value
  std::optional<std::pair<double, double>> fit_range;  // prosthesis.yaml's fit_range, if any
  std::string where;  // where the value and range come from (file:line or the description)
};

// Knee angle and section data of one simulated run.
struct ProsthesisRun {
  SimulationResult sim;
  double period = 0;                 // s, driving cycle
  std::vector<double> cycle_phase;   // (samples) t / T of the measured samples of the cycle
  std::vector<double> knee_model;    // rad, last simulated cycle at the measured sample times
  std::vector<double> knee_measured; // rad
  double rms_deg = 0;                // RMS(knee_model - knee_measured) in degrees
  // Stroboscopic section (once per driving cycle, at heel strike of the drive, t = j T):
  std::vector<std::vector<double>> section;  // (cycles+1) x (knee, knee rate, foot angle b2)
  bool ok() const { return sim.ok(); }
};

// Driving cycles of one simulation: prosthesis_sim --cycles, fit_knee --cycles, period_sweep
// --cycles, Python's cycles.
constexpr InputRange kDrivenCyclesRange{1, 1e5};
// The drive's factors on the measured hip height excursion and thigh motion (--hip-y-scale,
// --thigh-scale) and its hip height offset [m] (--hip-y-offset): the experiment's options and the
// period sweep's axes.
constexpr InputRange kDriveScaleRange{0, 3}, kHipHeightOffsetRange{-0.5, 0.5};

class ProsthesisExperiment {
 public:
  explicit ProsthesisExperiment(const ProsthesisExperimentOptions& options);
  ~ProsthesisExperiment();
  ProsthesisExperiment(ProsthesisExperiment&&) noexcept;
  ProsthesisExperiment& operator=(ProsthesisExperiment&&) noexcept;

  // The cylinder's k [N/m] and c [N s/m] of the parameter folder (prosthesis.yaml
  // hydraulic_stiffness, hydraulic_damping), the defaults of every app; given values win, with
  // the same range checks as the file's.
  std::pair<double, double> hydraulic(std::optional<double> k = std::nullopt,
                                      std::optional<double> c = std::nullopt) const;

  // Simulates `cycles` driving cycles at hydraulic stiffness k [N/m] and damping c [N s/m].
  // `output_per_cycle` trajectory rows per cycle (the comparison interpolates between them).
  ProsthesisRun simulate(double k, double c, int cycles, int output_per_cycle = 400) const;
  // Simulates with the given parameter values (the others: the parameter folder's and the
  // description's). An unknown name or a value outside its file's fit_range is a ParameterError.
  ProsthesisRun simulate(const ParameterValues& values, int cycles, int output_per_cycle = 400) const;
  // The same, with the knee curve's derivatives with respect to the parameters of `steps` (each
  // a name and the step h of its value for the difference quotients of the sensitivity
  // right-hand side): knee_derivatives[i][j] = d knee_model[j] / d value_i, by CVODES forward
  // sensitivities (SensitivitySpec; the models at value_i + h_i, the initial state's derivative
  // by its difference quotient).
  ProsthesisRun simulate_with_derivatives(const ParameterValues& values, const ParameterValues& steps, int cycles,
                                          int output_per_cycle,
                                          std::vector<std::vector<double>>& knee_derivatives) const;
  // The parameter `name` (k, c or a name of prosthesis.yaml or of the prosthesis description);
  // ParameterError naming the files when neither knows it.
  TunableParameter tunable(const std::string& name) const;

  double period() const { return drive_->period(); }
  double hip_y_offset() const { return hip_y_offset_; }
  double leg_length_scale() const { return leg_scale_; }
  const GaitCycle& cycle() const { return cycle_; }
  const HipDrive& drive() const { return *drive_; }
  const ProsthesisExperimentOptions& options() const { return options_; }
  // One-line description of the matching (scale, offset, data, drive) for reports.
  std::string describe() const;
  // What a resumable run's results depend on: describe(), the solver settings as the simulator
  // resolves them (file values and code defaults alike, e.g. the Jacobian kind, so a changed
  // default does not silently resume an older results file) and a hash of the input files'
  // contents (data, events, subject, prosthesis, contact and solver parameters), not only names.
  std::string fingerprint() const;
  // The prosthesis with the matched geometry (for callers that evaluate kinematics).
  const MultibodySystem& system() const { return *system_; }
  // Model knee angle and foot angle at the start of the cycle, used for the initial state.
  std::vector<double> initial_state(const ConstrainedDynamics& dyn) const;

 private:
  struct Model;  // one parameter configuration's system, forces and dynamics (the .cpp)
  std::unique_ptr<Model> build(const ParameterValues& values) const;
  ProsthesisRun run(const ParameterValues& values, const ParameterValues& steps, int cycles, int output_per_cycle,
                    std::vector<std::vector<double>>* knee_derivatives) const;
  ProsthesisExperimentOptions options_;
  GaitCycle cycle_;
  std::unique_ptr<HipDrive> drive_;
  std::unique_ptr<MultibodySystem> system_;
  ParameterSet prosthesis_params_, contact_params_, solver_params_;
  double hip_y_offset_ = 0, leg_scale_ = 1;
  std::pair<double, double> stance_clearance_{0, 0};  // m, min and max over stance (auto offset only)
};

}  // namespace gait
