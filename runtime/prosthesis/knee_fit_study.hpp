// The knee fit as a study over measured cycles of one record, as the fit_knee app and Python's
// fit_knee run it: which cycles are fitted together and which one is held out, the experiments
// they drive, the users' starts, and the fit itself (fit_knee, knee_fit.hpp). The report of a
// study is runtime/presentation/knee_fit_report.hpp.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

namespace gait {

// How the caller names its inputs in the error messages: the app's options by default (Python
// passes its parameters' names). free_list precedes the comma-separated free parameters.
struct KneeFitInputNames {
  std::string cycle = "--cycle", fit_cycles = "--fit-cycles", validation_cycle = "--validation-cycle", start = "--start",
              free_list = "--free ";
};

// The measured cycles of a fit (heel strike n to n + 1 of the record's events).
struct KneeFitCycles {
  int available = 0;        // the record's cycles
  std::vector<int> fitted;  // fitted together
  int validation = 0;       // the held-out cycle whose RMS is reported; 0: none
};

// A knee fit: its inputs, its experiments and, once run_knee_fit has run, its result.
struct KneeFitStudy {
  ProsthesisExperimentOptions experiment;  // the record, model and drive of every cycle (its cycle: unused)
  KneeFitOptions fit;                      // with the k, c starts set (set_knee_start)
  KneeFitCycles cycles;
  std::vector<std::unique_ptr<ProsthesisExperiment>> fitted;  // one per cycles.fitted
  std::unique_ptr<ProsthesisExperiment> held_out;             // null when cycles.validation is 0
  KneeFitResult result;
  std::vector<const ProsthesisExperiment*> fitted_experiments() const;
};

// The number of heel-strike-to-heel-strike cycles of the record's events.
int measured_cycles(const ProsthesisExperimentOptions& o);

// The fitted cycles (empty: the options' cycle), each checked against the record (a
// ParameterError when outside it); no held-out cycle yet.
KneeFitCycles fitted_knee_cycles(const ProsthesisExperimentOptions& experiment, std::vector<int> fit_cycles,
                                 const KneeFitInputNames& names = {});
// The held-out cycle: validation_cycle > 0 checked against the record, < 0 the first cycle of the
// record that is not fitted (0 if there is none), 0 none.
void choose_validation_cycle(KneeFitCycles& cycles, int validation_cycle, const KneeFitInputNames& names = {});

// Builds the experiments of `cycles` (announce, when given, is called after each one is built,
// held_out true for the validation cycle), sets the k, c starts (set_knee_start: the given value,
// else half the file's) and refuses a start value of a parameter that is not free (a
// ParameterError), since it would be ignored silently.
KneeFitStudy knee_fit_study(const ProsthesisExperimentOptions& experiment, KneeFitCycles cycles, KneeFitOptions fit,
                            std::optional<double> k_start, std::optional<double> c_start,
                            const KneeFitInputNames& names = {},
                            const std::function<void(const ProsthesisExperiment&, bool held_out)>& announce = {});

// Runs the fit into study.result. A journal of another configuration (changed data, parameters or
// options) is replaced, with a message on stderr, rather than refused: a fit is seconds, not hours.
void run_knee_fit(KneeFitStudy& study);

}  // namespace gait
