// The exit statuses the apps share (README "Exit status") and the error reporting that maps the
// documented failure classes to them.
#pragma once
#include <functional>

#include "runtime/interface/command_line.hpp"
#include "runtime/support/outcome.hpp"

namespace gait {

enum ExitStatus { exit_ok = 0, exit_error = 1, exit_bad_input = kCommandLineError, exit_fall = 3, exit_solver_failure = 4,
                  exit_singular = 5, exit_non_finite = 6, exit_interrupted = 130 };

// The exit status of a simulation that ended with `o`.
int exit_code(Outcome o);

// Runs the app body, turning the documented failure classes into messages and exit statuses:
// DataError and ParameterError are "error: ..." on stderr and exit_bad_input, any other exception
// exit_error. Under mpirun/srun the body runs on every rank (runtime/support/distributed.hpp;
// rank 0 reports).
int run_app(const std::function<int()>& body);

}  // namespace gait
