// The human-like gait search's run (apps/search_gait): CMA-ES (runtime/numerics/cmaes_search.hpp)
// over the decision vector of a GaitSearchProblem, every evaluation journaled with its walk's
// judgement, so that an interrupted search resumes from the journal.
#pragma once
#include <string>
#include <vector>

#include "runtime/numerics/cmaes_search.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/walker/gait_search.hpp"

namespace gait {

// The journal's columns after the decision vector and the cost: strides, periodicity and the
// gait-quality figures of the evaluation's walk (NaN when the walk has no assessment).
const std::vector<std::string>& gait_search_journal_extra();

// Minimises the problem's cost from its start; progress (one line per generation of each run) on
// stderr. Outcome::interrupted when stopped (the journal then holds what was evaluated).
CmaesResult run_gait_search(const GaitSearchProblem& problem, const CmaesOptions& cmaes, ResumableResults& journal);

}  // namespace gait
