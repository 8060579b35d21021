#include "runtime/support/interrupt.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace gait {
namespace {

// Only lock-free atomics may be touched from a signal handler.
std::atomic<bool> g_flag{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free, "the interrupt flag must be lock-free");
static_assert(std::atomic<int>::is_always_lock_free, "the signal number must be lock-free");

std::mutex g_guard_mutex;
int g_guard_depth = 0;
struct sigaction g_previous_int, g_previous_term;

extern "C" void on_interrupt_signal(int sig) {
  g_signal.store(sig);
  g_flag.store(true);
  // write(2) is async-signal-safe; stdio is not.
  static const char msg[] =
      "\ninterrupt: finishing the current work item and saving results "
      "(press Ctrl-C again to abort immediately)\n";
  ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof(msg) - 1);
  (void)ignored;
}

void install(int sig, struct sigaction* previous) {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sa.sa_handler = on_interrupt_signal;
  sigemptyset(&sa.sa_mask);
  // SA_RESETHAND: the disposition reverts to SIG_DFL on delivery, so the second signal kills.
  // SA_RESTART: blocking reads/writes in other threads are resumed, not failed with EINTR.
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  if (::sigaction(sig, &sa, previous) != 0)
    throw std::runtime_error(std::string("InterruptGuard: sigaction failed: ") +
                             std::strerror(errno));
}

}  // namespace


InterruptGuard::InterruptGuard() {
  std::lock_guard<std::mutex> lock(g_guard_mutex);
  if (g_guard_depth == 0) {
    clear_interrupt();
    install(SIGINT, &g_previous_int);
    try {
      install(SIGTERM, &g_previous_term);
    } catch (...) {
      ::sigaction(SIGINT, &g_previous_int, nullptr);
      throw;
    }
  }
  ++g_guard_depth;
}

InterruptGuard::~InterruptGuard() {
  std::lock_guard<std::mutex> lock(g_guard_mutex);
  if (--g_guard_depth == 0) {
    ::sigaction(SIGINT, &g_previous_int, nullptr);
    ::sigaction(SIGTERM, &g_previous_term, nullptr);
  }
}

bool interrupted() { return g_flag.load(std::memory_order_relaxed); }

void request_interrupt() { g_flag.store(true); }

void clear_interrupt() {
  g_flag.store(false);
  g_signal.store(0);
}

int interrupted_exit_code() {
  int sig = g_signal.load();
  return 128 + (sig != 0 ? sig : SIGINT);
}

}  // namespace gait
