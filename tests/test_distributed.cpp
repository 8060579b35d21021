// The work distribution of runtime/support/distributed.hpp in one process (the MPI side is checked under
// mpirun by tests/mpi/): every item delivered once, on the calling process, the stop and exception
// contracts of parallel_for, and the byte packing that carries results between ranks.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <set>

#include "runtime/support/distributed.hpp"
#include "runtime/signals/gait_data.hpp"
#include "runtime/support/parameters.hpp"

namespace {

TEST(Distributed, OneProcessIsRankZeroOfOne) {
  EXPECT_EQ(gait::process_rank(), 0);
  EXPECT_EQ(gait::process_count(), 1);
  EXPECT_TRUE(gait::is_output_process());
  EXPECT_EQ(gait::workers_description(2), "2 threads");
  EXPECT_EQ(gait::workers_description(1), "1 thread");
  EXPECT_TRUE(gait::agreed_by_root(true));
  EXPECT_FALSE(gait::agreed_by_root(false));
}

TEST(Distributed, EveryItemIsDeliveredOnceWithItsOwnResult) {
  for (unsigned threads : {1u, 2u, 4u}) {
    std::vector<long> items;
    for (long i = 0; i < 200; ++i) items.push_back(3 * i + 7);  // items are values, not positions
    std::multiset<long> delivered;
    bool all_correct = true;
    const bool complete = gait::distributed_for(
        items, threads, [](long item) { return std::optional(std::to_string(item * item)); },
        [&](long item, std::string&& result) {
          delivered.insert(item);  // unguarded: deliver is called one at a time
          all_correct = all_correct && result == std::to_string(item * item);
        });
    EXPECT_TRUE(complete);
    EXPECT_TRUE(all_correct);
    EXPECT_EQ(delivered, std::multiset<long>(items.begin(), items.end())) << threads << " threads";
  }
}

TEST(Distributed, AbandonedItemsAreNotDelivered) {
  std::vector<long> items{0, 1, 2, 3, 4, 5};
  std::set<long> delivered;
  const bool complete = gait::distributed_for(
      items, 2,
      [](long item) -> std::optional<std::string> {
        if (item % 2) return std::nullopt;
        return std::string("even");
      },
      [&](long item, std::string&&) { delivered.insert(item); });
  EXPECT_TRUE(complete);  // every item ran; the odd ones gave nothing
  EXPECT_EQ(delivered, (std::set<long>{0, 2, 4}));
}

TEST(Distributed, StopEndsTheHandOutAndReturnsFalse) {
  std::vector<long> items(100);
  for (long i = 0; i < 100; ++i) items[i] = i;
  std::atomic<int> started{0};
  std::set<long> delivered;
  const bool complete = gait::distributed_for(
      items, 1,
      [&](long item) {
        ++started;
        return std::optional(std::to_string(item));
      },
      [&](long item, std::string&&) { delivered.insert(item); }, [&] { return started.load() >= 5; });
  EXPECT_FALSE(complete);
  EXPECT_EQ(delivered, (std::set<long>{0, 1, 2, 3, 4}));
}

TEST(Distributed, TheLowestFailingItemsExceptionIsRethrownWithItsClass) {
  std::vector<long> items(40);
  for (long i = 0; i < 40; ++i) items[i] = i;
  for (unsigned threads : {1u, 3u}) {
    auto compute = [](long item) -> std::optional<std::string> {
      if (item == 11) throw gait::ParameterError("item 11 is out of range");
      if (item == 23) throw std::runtime_error("item 23 failed");
      return std::string("ok");
    };
    try {
      gait::distributed_for(items, threads, compute, [](long, std::string&&) {});
      ADD_FAILURE() << "no exception";
    } catch (const gait::ParameterError& e) {
      EXPECT_STREQ(e.what(), "item 11 is out of range");
    }
  }
}

TEST(Distributed, BytesReadBackAsWritten) {
  gait::BytePacker p;
  p.put(3.25);
  p.put(std::int64_t{-42});
  p.put(std::vector<double>{1.0, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e-300});
  p.put(std::string("with, a comma\nand a newline"));
  p.put(std::vector<double>{});
  gait::ByteReader r(p.bytes());
  EXPECT_EQ(r.get_double(), 3.25);
  EXPECT_EQ(r.get_int(), -42);
  const std::vector<double> v = r.get_doubles();
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], 1.0);
  EXPECT_TRUE(std::signbit(v[1]));
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_EQ(v[3], 1e-300);
  EXPECT_EQ(r.get_string(), "with, a comma\nand a newline");
  EXPECT_TRUE(r.get_doubles().empty());
  EXPECT_TRUE(r.at_end());
  EXPECT_THROW(r.get_double(), std::runtime_error);  // past the end: an error, not garbage
}

TEST(Distributed, ATruncatedMessageIsAnError) {
  gait::BytePacker p;
  p.put(std::vector<double>{1, 2, 3});
  std::string cut = p.bytes().substr(0, p.bytes().size() - 4);
  gait::ByteReader r(cut);
  EXPECT_THROW(r.get_doubles(), std::runtime_error);
}

}  // namespace
