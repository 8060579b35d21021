// The knee fit's report (the fit_knee app): <out>/fit.json (per free parameter its value, standard
// error, 95 % profile interval, at_bound and verdict; the correlation matrix; the RMS per fitted
// cycle and on the held-out cycle; simulations, wall time, the model matching), fit.csv and
// fit.png (the fitted curve over the measured one; fit_cycle<N> for the further fitted cycles),
// validation.csv/png (the held-out cycle), fit_landscape.csv/png (the RMS over the two most
// correlated free parameters, with the fit's path), and the summary for the terminal.
//
// Each function takes a study whose fit ran to its end: study.result not interrupted, its runs at
// the fitted values completed (KneeFitResult::best).
#pragma once
#include <nlohmann/json.hpp>

#include <string>

#include "runtime/prosthesis/knee_fit_study.hpp"

namespace gait {

// fit.json's content.
nlohmann::json knee_fit_json(const KneeFitStudy& study);

// <out>/fit_landscape.csv and .png (the result has a landscape).
void write_knee_fit_landscape(const std::string& out, const KneeFitResult& r);

// Every file of the report into the folder `out` (it exists).
void write_knee_fit_report(const std::string& out, const KneeFitStudy& study);

// The terminal summary, one line per free parameter ("name = value +- se unit: verdict"), the
// restart command of a lower minimum a profile found, and the RMS over the fitted and the
// held-out cycles with the simulations, iterations and wall time.
std::string knee_fit_summary(const KneeFitStudy& study);

}  // namespace gait
