// What a prosthesis design study (runtime/design/design_study.hpp, apps/tune_prosthesis) writes:
//
//   designs.csv     one row per design: its parameters, how its gait was found (path, start
//                   design), the outcome, converged, residual, largest_modulus, speed, the
//                   objectives, and whether it is in the feasible Pareto set / recommended;
//                   byte-identical for any number of threads or MPI ranks
//   grid.csv        the same for the brute-force grid (--grid)
//   pareto.png      the Pareto set in every pair of objectives, with the current setting and the
//                   recommended design marked (and the grid's Pareto set, with --grid)
//   design_map.png  every design in the plane of the first two free parameters by outcome: where
//                   gaits are found and where they are lost
//   report.json     the study, the rule, `recommended` (parameters, objectives, largest_modulus,
//                   its gait-quality report and its change against the current setting), the
//                   outcome counts, the brute-force comparison
//   current/, recommended/  each one's gait-quality report (gait_quality.json and figures)
//   animation.html  the recommended gait beside the current one
#pragma once
#include <string>

#include "runtime/design/design_study.hpp"

namespace gait {

// `command`: the command line, for the report. Files are written atomically; the figures only
// when gnuplot is available.
void write_design_study_report(const DesignStudyResult& result, const std::string& out, const std::string& command);

// designs.csv's text for `records` (the study's or the grid's), Pareto set and recommended design.
std::string designs_csv(const DesignStudyResult& result, const std::vector<DesignRecord>& records,
                        const std::vector<std::size_t>& pareto, long recommended);

}  // namespace gait
