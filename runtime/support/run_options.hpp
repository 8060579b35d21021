// How a long run is carried out, as opposed to what it computes: the threads it may use, whether
// it reports progress on stderr, and when it stops scheduling new work. One struct, carried as
// `run` by the options of every long run (sweeps, knee fits, swarms, fixed-point refinements,
// stability analyses, CMA-ES searches, resumable point sets), so the apps and the Python module
// set them the same way. None of them changes a result: the results do not depend on the thread
// count (parallel_map.hpp), and a stopped run ends with Outcome::interrupted.
#pragma once
#include <functional>

#include "runtime/support/interrupt.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

// Threads of one process (0: all cores): every --threads, Python's threads.
constexpr InputRange kThreadsRange{0, 1e6};

struct RunOptions {
  unsigned threads = 0;                      // work items in parallel; 0 = all cores
  bool progress = false;                     // progress lines on stderr
  std::function<bool()> stop = interrupted;  // polled before each work item: once true, no new work starts
  // stop(), or false when no predicate is set.
  bool stopped() const { return stop && stop(); }
};

}  // namespace gait
