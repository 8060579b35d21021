// What the search for a periodic gait writes (apps/find_gait, runtime/walker/gait_finder.hpp):
//   convergence.csv/png  the swarm's best cost per iteration (with a swarm)
//   settle.csv/png       the iterates of the full-state map from a start (when they were iterated)
//   eigenvalues.png      the multipliers at the fixed point (when the Jacobian was computed)
//   gait_quality.json and its figures: the long run's last cycle against the measured one
//   fixed_point_state.json  the full state at the fixed point (for walk --state-file)
//   report.json          swarm, candidates, refinement, stability, long run, body
// and the summary line it prints.
#pragma once
#include <string>

#include "runtime/walker/gait_finder.hpp"
#include "runtime/walker/gait_quality.hpp"

namespace gait {

// convergence.* and settle.*: written before the candidates are judged, so that a search whose
// starts all fail (Outcome::invalid_start) still shows how it went.
void write_gait_finder_histories(const GaitFinderOptions& options, const GaitFinderResult& found, const std::string& out);

// The rest of the files above, for a search that found a fixed point candidate (not interrupted,
// not invalid_start); the long run judged against the record of `reference`.
void write_gait_finder_report(const GaitFinderOptions& options, const GaitFinderResult& found,
                              const MeasuredGaitSources& reference, const std::string& out);

// The summary line on stdout: the swarm's best, the refinement, the largest multiplier and the
// strides of the long run, each against the paper's.
void print_gait_finder_summary(const GaitFinderResult& found);

}  // namespace gait
