// The contract of runtime/support/distributed.hpp across MPI ranks, run by ctest under
// `mpirun --oversubscribe -np 3` (tests/CMakeLists.txt): every item is computed once, by some rank,
// and delivered on rank 0; every rank serves; broadcasts reach every rank; the exception of the
// lowest failing item reaches every rank with its class; a stop seen by rank 0 ends the section on
// every rank. Each rank checks what it can see and exits non-zero on a failure (rank 0 prints it;
// mpirun's status is non-zero when any rank fails).
#include <chrono>
#include <cstdio>
#include <set>
#include <string>
#include <thread>

#include "runtime/support/distributed.hpp"
#include "runtime/support/parameters.hpp"

namespace {
int failures = 0;
void check(bool ok, const std::string& what) {
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "rank %d: FAILED: %s\n", gait::process_rank(), what.c_str());
}

std::vector<long> numbered(long n) {
  std::vector<long> v;
  for (long i = 0; i < n; ++i) v.push_back(100 + i);
  return v;
}
}  // namespace

int main() {
  gait::DistributedProcesses processes;
  const int ranks = gait::process_count(), rank = gait::process_rank();
  check(ranks == 3, "3 ranks (got " + std::to_string(ranks) + ")");
  check(gait::is_output_process() == (rank == 0), "rank 0 alone is the output process");

  // 1. Every item once, delivered on rank 0 only, computed by every rank.
  const std::vector<long> items = numbered(60);
  std::multiset<long> delivered;
  std::set<long> served_by;
  bool results_right = true;
  const bool complete = gait::distributed_for(
      items, 2,
      [&](long item) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));  // let every rank take some
        gait::BytePacker b;
        b.put(static_cast<std::int64_t>(gait::process_rank()));
        b.put(static_cast<double>(item) * 0.5);
        return std::optional(std::move(b.bytes()));
      },
      [&](long item, std::string&& bytes) {
        gait::ByteReader r(bytes);
        served_by.insert(static_cast<long>(r.get_int()));
        results_right = results_right && r.get_double() == static_cast<double>(item) * 0.5;
        delivered.insert(item);
      });
  check(complete, "the section completes on every rank");
  if (rank == 0) {
    check(delivered == std::multiset<long>(items.begin(), items.end()), "every item delivered exactly once");
    check(results_right, "each result belongs to its item");
    check(served_by.size() == 3, "all 3 ranks computed items (" + std::to_string(served_by.size()) + " did)");
  } else {
    check(delivered.empty(), "nothing is delivered on other ranks than 0");
  }

  // 2. Broadcast and agreement.
  std::string message = rank == 0 ? std::string("from rank 0, with\0a zero byte", 28) : "stale";
  gait::broadcast_from_root(message);
  check(message == std::string("from rank 0, with\0a zero byte", 28), "the broadcast reaches every rank");
  check(gait::agreed_by_root(rank == 0), "rank 0's decision is every rank's");

  // 3. The lowest failing item's exception, with its class, on every rank.
  try {
    gait::distributed_for(items, 1,
                          [](long item) -> std::optional<std::string> {
                            if (item == 107) throw gait::ParameterError("item 107 is out of range");
                            if (item >= 130) throw std::runtime_error("a later item failed");
                            return std::string("ok");
                          },
                          [](long, std::string&&) {});
    check(false, "the failure is rethrown");
  } catch (const gait::ParameterError& e) {
    check(std::string(e.what()) == "item 107 is out of range", std::string("the lowest item's message (got ") + e.what() + ")");
  } catch (const std::exception& e) {
    check(false, std::string("the lowest item's class (got: ") + e.what() + ")");
  }

  // 4. A stop seen by rank 0 ends the section everywhere; the sections after it still work.
  std::size_t delivered_before_stop = 0;
  const bool stopped_complete = gait::distributed_for(
      numbered(500), 1,
      [](long) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        return std::optional(std::string("x"));
      },
      [&](long, std::string&&) { ++delivered_before_stop; }, [&] { return delivered_before_stop >= 10; });
  check(!stopped_complete, "a stopped section is incomplete on every rank");
  if (rank == 0) check(delivered_before_stop < 500, "the stop ended the hand-out");
  std::size_t after = 0;
  check(gait::distributed_for(numbered(7), 1, [](long) { return std::optional(std::string("y")); },
                              [&](long, std::string&&) { ++after; }),
        "a section after a stopped one completes");
  if (rank == 0) check(after == 7, "and delivers all its items");

  if (rank == 0) std::printf("%s on %d ranks\n", failures ? "FAILED" : "passed", ranks);
  return failures ? 1 : 0;
}
