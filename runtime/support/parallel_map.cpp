#include "runtime/support/parallel_map.hpp"

#include "runtime/support/run_options.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <thread>

namespace gait {

unsigned resolve_thread_count(unsigned n_threads) {
  kThreadsRange.check("threads (0: all cores)", n_threads);
  if (n_threads != 0) return n_threads;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1u : hw;
}

bool parallel_for(std::size_t n_items, unsigned n_threads,
                  const std::function<void(std::size_t)>& fn, const std::function<bool()>& stop) {
  if (n_items == 0) return true;
  std::size_t threads = resolve_thread_count(n_threads);
  if (threads > n_items) threads = n_items;

  std::atomic<std::size_t> next{0};
  std::atomic<bool> halt{false};  // set by a stop request or a failure: hand out nothing more
  std::atomic<bool> stopped{false};
  std::mutex error_mutex;
  std::size_t error_index = std::numeric_limits<std::size_t>::max();
  std::exception_ptr error;

  auto worker = [&]() {
    for (;;) {
      if (halt.load()) return;
      if (stop && stop()) {
        stopped.store(true);
        halt.store(true);
        return;
      }
      std::size_t i = next.fetch_add(1);
      if (i >= n_items) return;
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        halt.store(true);
      }
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  } catch (...) {
    // Could not start a thread: let the ones running finish, then report.
    halt.store(true);
    for (auto& th : pool) th.join();
    throw;
  }
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return !stopped.load() || next.load() >= n_items;
}

ProgressReporter::ProgressReporter(std::string label, std::size_t total)
    : ProgressReporter(std::move(label), total, Options{}) {}

ProgressReporter::ProgressReporter(std::string label, std::size_t total, Options options)
    : label_(std::move(label)), total_(total), options_(options), start_(Clock::now()) {
  out_ = options_.out ? options_.out : &std::cerr;
  bool terminal = options_.out == nullptr && ::isatty(STDERR_FILENO) == 1;
  enabled_ = options_.force || terminal;
  in_place_ = terminal;
}

ProgressReporter::~ProgressReporter() {
  try {
    finish();
  } catch (...) {
    // Progress output is best effort; never throw from a destructor.
  }
}

namespace {
std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  long s = static_cast<long>(std::lround(seconds));
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%lds", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buf;
}
}  // namespace

std::string ProgressReporter::format_line(const std::string& label, std::size_t done,
                                          std::size_t total, double elapsed, const std::string& detail) {
  double fraction = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  // Linear extrapolation of the rate so far: good enough for items of similar cost.
  std::string eta = done == 0 ? "?" : format_duration(elapsed * (1.0 - fraction) / fraction);
  char pct[16];
  std::snprintf(pct, sizeof pct, "%.0f%%", 100.0 * fraction);
  return label + ": " + std::to_string(done) + "/" + std::to_string(total) + " (" + pct + "), " +
         (detail.empty() ? "" : detail + ", ") + "elapsed " + format_duration(elapsed) + ", ETA " + eta;
}

void ProgressReporter::print_locked(std::size_t done, double elapsed, bool final_line) {
  std::string line = format_line(label_, done, total_, elapsed, detail_);
  if (in_place_)
    *out_ << '\r' << line << "\x1b[K" << (final_line ? "\n" : "");  // \x1b[K clears the rest
  else
    *out_ << line << '\n';
  out_->flush();
  printed_ = true;
  last_print_ = elapsed;
}

void ProgressReporter::advance(std::size_t k) {
  std::size_t done = done_.fetch_add(k) + k;
  if (!enabled_) return;
  double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (elapsed < options_.quiet_seconds) return;
  // try_lock: a worker never waits for another one's printing.
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  if (elapsed - last_print_ < options_.interval_seconds) return;
  print_locked(done, elapsed, false);
}

void ProgressReporter::advance(std::size_t k, const std::string& detail) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    detail_ = detail;
  }
  advance(k);
}

void ProgressReporter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!printed_) return;
  double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  print_locked(done_.load(), elapsed, true);
}

}  // namespace gait
