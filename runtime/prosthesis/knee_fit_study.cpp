#include "runtime/prosthesis/knee_fit_study.hpp"

#include <algorithm>
#include <cstdio>

#include "runtime/signals/gait_data.hpp"
#include "runtime/support/resumable_results.hpp"

namespace gait {

std::vector<const ProsthesisExperiment*> KneeFitStudy::fitted_experiments() const {
  std::vector<const ProsthesisExperiment*> e;
  for (const auto& x : fitted) e.push_back(x.get());
  return e;
}

int measured_cycles(const ProsthesisExperimentOptions& o) {
  const std::string events = o.events_csv.empty() ? default_gait_events_path() : o.events_csv;
  return static_cast<int>(load_gait_events(events, o.events_method).heel_strikes.size()) - 1;
}

KneeFitCycles fitted_knee_cycles(const ProsthesisExperimentOptions& experiment, std::vector<int> fit_cycles,
                                 const KneeFitInputNames& names) {
  KneeFitCycles cycles;
  cycles.fitted = std::move(fit_cycles);
  const std::string cycle_option = cycles.fitted.empty() ? names.cycle : names.fit_cycles;
  if (cycles.fitted.empty()) cycles.fitted.push_back(experiment.cycle);
  cycles.available = measured_cycles(experiment);
  for (int c : cycles.fitted)
    check_range(cycle_option + " (the record's events have " + std::to_string(cycles.available) + " cycles)", c, 1,
                cycles.available);
  return cycles;
}

void choose_validation_cycle(KneeFitCycles& cycles, int validation_cycle, const KneeFitInputNames& names) {
  cycles.validation = validation_cycle;
  if (validation_cycle < 0) {  // the first cycle of the record that is not fitted
    cycles.validation = 0;
    for (int c = 1; c <= cycles.available && !cycles.validation; ++c)
      if (std::find(cycles.fitted.begin(), cycles.fitted.end(), c) == cycles.fitted.end()) cycles.validation = c;
  } else if (validation_cycle > 0) {
    check_range(names.validation_cycle + " (the record's events have " + std::to_string(cycles.available) + " cycles)",
                validation_cycle, 1, cycles.available);
  }
}

KneeFitStudy knee_fit_study(const ProsthesisExperimentOptions& experiment, KneeFitCycles cycles, KneeFitOptions fit,
                            std::optional<double> k_start, std::optional<double> c_start, const KneeFitInputNames& names,
                            const std::function<void(const ProsthesisExperiment&, bool held_out)>& announce) {
  KneeFitStudy s;
  s.experiment = experiment, s.fit = std::move(fit), s.cycles = std::move(cycles);
  for (int c : s.cycles.fitted) {
    ProsthesisExperimentOptions o = experiment;
    o.cycle = c;
    s.fitted.push_back(std::make_unique<ProsthesisExperiment>(o));
    if (announce) announce(*s.fitted.back(), false);
  }
  if (s.cycles.validation > 0) {
    ProsthesisExperimentOptions o = experiment;
    o.cycle = s.cycles.validation;
    s.held_out = std::make_unique<ProsthesisExperiment>(o);
    if (announce) announce(*s.held_out, true);
  }
  const ProsthesisExperiment& e = *s.fitted.front();
  set_knee_start(e, k_start, c_start, s.fit);  // a start by the file's name wins
  for (const auto& [name, value] : s.fit.start) {
    if (name == "k" || name == "c") continue;  // the k and c starts always have a value
    bool used = false;
    for (const std::string& f : s.fit.free) used = used || e.tunable(f).name == e.tunable(name).name;
    if (used) continue;
    std::string free;
    for (const std::string& f : s.fit.free) free += (free.empty() ? "" : ",") + f;
    throw ParameterError(names.start + ": '" + name + "' is not a free parameter (" + names.free_list + free + ")");
  }
  return s;
}

void run_knee_fit(KneeFitStudy& study) {
  const std::vector<const ProsthesisExperiment*> fitted = study.fitted_experiments();
  try {
    study.result = fit_knee(fitted, study.fit, {}, study.held_out.get());
  } catch (const ResultsFileError& e) {
    std::fprintf(stderr, "fit_knee: %s\nfit_knee: starting afresh, replacing %s\n", e.what(), study.fit.journal_path.c_str());
    study.fit.journal_overwrite = true;
    study.result = fit_knee(fitted, study.fit, {}, study.held_out.get());
  }
}

}  // namespace gait
