// Graceful interruption of long runs (sweeps, swarms, fixed-point refinements).
//
// A run over hundreds of stride simulations (paper section 3.3: 30 particles x 30 iterations of
// a Poincare map, each a full stride) should not lose its finished work to Ctrl-C. While an
// InterruptGuard is alive, the first SIGINT or SIGTERM only sets a process-wide flag: loops stop
// scheduling new work, finish (or discard) the item in progress, write what is complete and return
// Outcome::interrupted. The handler is one-shot (SA_RESETHAND): a second Ctrl-C gets the default
// action and kills the process at once, for when the current item itself takes too long.
#pragma once
#include "runtime/support/outcome.hpp"

namespace gait {

// Loops that honour the flag end with Outcome::interrupted (outcome.hpp) instead of throwing, so
// the caller can report partial results and exit with interrupted_exit_code().

class InterruptGuard {
 public:
  // Installs the handler for SIGINT and SIGTERM. Guards nest (reference counted, thread safe):
  // the outermost one installs the handler and clears the flag, so each top-level run starts
  // un-interrupted; the innermost ones are no-ops. Throws std::runtime_error if sigaction fails.
  InterruptGuard();
  // The outermost guard restores the dispositions found at construction. The flag is kept, so
  // interrupted() can still be queried after the run.
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// True once SIGINT/SIGTERM arrived under a guard, or request_interrupt() was called.
// Lock-free; cheap enough to poll once per work item from any thread.
bool interrupted();

// Sets the flag as a signal would (programmatic stop, tests). Works without a guard.
void request_interrupt();

// Clears the flag (tests, or a driver running several independent jobs).
void clear_interrupt();

// The conventional shell exit status for the signal received: 128 + signal number
// (130 for SIGINT, 143 for SIGTERM); 130 when the flag was set by request_interrupt().
int interrupted_exit_code();

}  // namespace gait
