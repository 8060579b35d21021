#include "runtime/interface/exit_status.hpp"

#include <exception>
#include <iostream>

#include "runtime/support/distributed.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

int exit_code(Outcome o) {
  switch (o) {
    case Outcome::completed:
    case Outcome::terminal_event: return exit_ok;
    case Outcome::fall: return exit_fall;
    case Outcome::solver_failure: return exit_solver_failure;
    case Outcome::singular_constraint: return exit_singular;
    case Outcome::non_finite: return exit_non_finite;
    case Outcome::interrupted: return exit_interrupted;
    case Outcome::error:
    case Outcome::invalid_start:
    case Outcome::stalled:
    case Outcome::time_limit: return exit_error;
  }
  return exit_error;
}

int run_app(const std::function<int()>& body) {
  DistributedProcesses mpi;
  try {
    return body();
  } catch (const DataError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const ParameterError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_error;
  }
}

}  // namespace gait
