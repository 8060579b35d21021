// How a run ended: one family for every kind of run (a simulation, a walk, a Poincare-map
// evaluation, a swarm, a fixed-point refinement, a search, a sweep point). Each run uses the
// members that can happen to it (whether a refinement converged is its result, not its outcome);
// outcome_name() is the word the outputs (CSV, JSON, the console) write, and parse_outcome() reads
// it back (resumed sweeps).
#pragma once
#include <optional>
#include <string>

namespace gait {

enum class Outcome {
  completed,            // ran to its end: a simulation to t_end, a walk its strides, a map to the section, a loop its budget
  terminal_event,       // a simulation stopped at a terminal event other than a fall
  fall,                 // the hip fell below the fall height
  stalled,              // a walk made no complete stride for max_stride_time
  time_limit,           // a walk reached its time limit first
  invalid_start,        // no start state (Eq. 18 completion or a section state failed)
  solver_failure,       // CVODE failed (step size, convergence)
  singular_constraint,  // the linkage locked (the closure's Schur complement is singular)
  non_finite,           // a state or a derivative became NaN or infinite
  interrupted,          // SIGINT/SIGTERM or gait::interrupted() (interrupt.hpp)
  error,                // a point of a sweep threw (bad input); its message says why
};

const char* outcome_name(Outcome outcome);
// The outcome of `name` (as outcome_name writes it), or nothing for an unknown word.
std::optional<Outcome> parse_outcome(const std::string& name);

}  // namespace gait
