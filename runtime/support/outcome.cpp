#include "runtime/support/outcome.hpp"

namespace gait {

namespace {
constexpr Outcome kAll[] = {Outcome::completed,     Outcome::terminal_event, Outcome::fall,
                            Outcome::stalled,       Outcome::time_limit,     Outcome::invalid_start,
                            Outcome::solver_failure, Outcome::singular_constraint, Outcome::non_finite,
                            Outcome::interrupted,   Outcome::error};
}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::completed: return "completed";
    case Outcome::terminal_event: return "terminal_event";
    case Outcome::fall: return "fall";
    case Outcome::stalled: return "stalled";
    case Outcome::time_limit: return "time_limit";
    case Outcome::invalid_start: return "invalid_start";
    case Outcome::solver_failure: return "solver_failure";
    case Outcome::singular_constraint: return "singular_constraint";
    case Outcome::non_finite: return "non_finite";
    case Outcome::interrupted: return "interrupted";
    case Outcome::error: return "error";
  }
  return "?";
}

std::optional<Outcome> parse_outcome(const std::string& name) {
  for (Outcome o : kAll)
    if (name == outcome_name(o)) return o;
  return std::nullopt;
}

}  // namespace gait
