// Parallel evaluation of independent work items (parameter-sweep points, swarm particles,
// finite-difference columns), and a progress line for long runs.
//
// Determinism is the caller's side of the contract: each item i must write only to its own
// output slot i (and read shared data only), so the results do not depend on the thread count
// or on the order in which items happen to finish. Threads are started per call and the calling
// thread works too; the start-up cost (tens of microseconds) is negligible against the items this
// is meant for (stride simulations of milliseconds to seconds).
#pragma once
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace gait {

// 0 -> std::thread::hardware_concurrency() (1 if that is unknown); otherwise n_threads.
unsigned resolve_thread_count(unsigned n_threads);

// Calls fn(i) for the items i in [0, n_items) on up to n_threads threads (0 = all cores; never more
// threads than items; 1 runs everything on the calling thread). Items are handed out one at a time
// in increasing index order (dynamic distribution, so uneven item costs balance out).
//
// Stopping: `stop` (optional, called from all worker threads, so it must be thread safe, e.g.
// gait::interrupted) is polled before each item is handed out; once it returns true no
// further items start, the ones in flight finish, and parallel_for returns false. It returns true
// when every item ran.
//
// Exceptions: an exception thrown by fn(i) stops the hand-out of further items (all of which have
// indices > i); items in flight finish, and the exception of the lowest failing index is rethrown
// on the calling thread. Because items are handed out in index order, that is the same exception
// whatever the thread count.
bool parallel_for(std::size_t n_items, unsigned n_threads,
                  const std::function<void(std::size_t)>& fn,
                  const std::function<bool()>& stop = {});

// Convenience: out[i] = fn(i) for all i (T default-constructible). Throws as parallel_for; there is
// no stop predicate because a partially filled vector would be ambiguous.
template <class T, class Fn>
std::vector<T> parallel_map(std::size_t n_items, unsigned n_threads, Fn&& fn) {
  std::vector<T> out(n_items);
  parallel_for(n_items, n_threads, [&](std::size_t i) { out[i] = fn(i); });
  return out;
}

// "label: done/total (xx%), elapsed 1m05s, ETA 2m10s" on stderr (or a given stream), thread safe;
// with a detail, "label: done/total (xx%), best cost 0.74, elapsed ...". For an iteration budget
// that may end early (a refinement's maximum iterations) the ETA is that of the whole budget.
// Quiet unless it is useful: nothing is printed before `quiet_seconds` have passed (short runs
// stay silent), at most one line per `interval_seconds`, and only when stderr is a terminal
// (then the line is redrawn in place with '\r'), unless `force` is set (then one line per report,
// newline-terminated, suitable for logs).
class ProgressReporter {
 public:
  struct Options {
    bool force = false;             // print even when stderr is not a terminal
    double quiet_seconds = 2.0;     // print nothing during the first quiet_seconds
    double interval_seconds = 0.5;  // minimum time between two lines
    std::ostream* out = nullptr;    // nullptr = std::cerr; a custom stream prints only with force
  };
  ProgressReporter(std::string label, std::size_t total);
  ProgressReporter(std::string label, std::size_t total, Options options);
  ~ProgressReporter();  // calls finish()
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // Marks k more items done (from any thread) and prints if a line is due.
  void advance(std::size_t k = 1);
  // The same with a state to show after the count ("best cost 0.74"), kept for later lines.
  void advance(std::size_t k, const std::string& detail);
  // Prints the final state once, if anything was printed before (so a silent run stays silent).
  void finish();
  std::size_t done() const { return done_.load(); }
  bool enabled() const { return enabled_; }

  // The line text for a given state (no '\r' or newline); exposed for tests.
  static std::string format_line(const std::string& label, std::size_t done, std::size_t total,
                                 double elapsed_seconds, const std::string& detail = "");

 private:
  void print_locked(std::size_t done, double elapsed, bool final_line);
  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::size_t total_;
  Options options_;
  std::ostream* out_;
  bool enabled_ = false;
  bool in_place_ = false;  // redraw with '\r' (terminal) instead of one line per report
  Clock::time_point start_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  double last_print_ = -1e300;  // seconds since start_, guarded by mutex_
  bool printed_ = false, finished_ = false;
  std::string detail_;  // guarded by mutex_
};

}  // namespace gait
