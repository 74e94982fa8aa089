// The thread team of the branch-and-bound's batches, and the ring of kept relaxation states.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "algo/solve/relaxation.h"
#include "algo/core/work_team.h"

namespace {

TEST(WorkTeam, RunsEveryItemOnceOnItsThreads) {
  for (int threads : {1, 2, 3, 5}) {
    ql::WorkTeam team(threads);
    ASSERT_EQ(team.size(), threads);
    for (int round = 0; round < 200; ++round) {
      const int count = 1 + round % 17;
      std::vector<std::atomic<int>> runs(count);
      std::vector<int> thread(count, -1);
      team.run(count, [&](int item, int t) {
        ++runs[item];
        thread[item] = t;
      });
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(runs[i].load(), 1) << threads << " threads, round " << round << ", item " << i;
        ASSERT_GE(thread[i], 0);
        ASSERT_LT(thread[i], threads);
      }
    }
  }
}

TEST(WorkTeam, HelpersTakeItemsOfLongBatches) {
  ql::WorkTeam team(2);
  std::atomic<int> onHelper{0};
  team.run(16, [&](int, int thread) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (thread == 1) ++onHelper;
  });
  EXPECT_GT(onHelper.load(), 0) << "16 items of 2 ms each all ran on the calling thread";
}

TEST(WorkTeam, RethrowsTheLowestItemsException) {
  ql::WorkTeam team(3);
  for (int round = 0; round < 20; ++round) {
    std::atomic<int> ran{0};
    try {
      team.run(12, [&](int item, int) {
        ++ran;
        if (item == 4 || item == 9) throw std::runtime_error("item " + std::to_string(item));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 4");
    }
    EXPECT_EQ(ran.load(), 12) << "the other items still run";
  }
  std::atomic<int> after{0};
  team.run(5, [&](int, int) { ++after; }); // the team is usable again
  EXPECT_EQ(after.load(), 5);
}

TEST(WorkTeam, ZeroItemsReturnAtOnce) {
  ql::WorkTeam team(2);
  bool called = false;
  team.run(0, [&](int, int) { called = true; });
  EXPECT_FALSE(called);
}

TEST(WarmStateRing, DropsTheOldestBeyondItsCapacity) {
  // One state of 1 << 20 nodes is 20 MB: the ring keeps at least 16 whatever their size.
  const int nodes = 1 << 20;
  ql::WarmStateRing ring(nodes);
  int64_t one = 0;
  for (int64_t key = 0; key < 20; ++key) {
    auto state = std::make_shared<ql::WarmState>();
    state->matchLeft.assign(1, int(key));
    state->potLeft.assign(3, 0);
    ring.keep(key * 7, std::move(state));
    if (key == 0) one = ring.bytes();
    EXPECT_EQ(ring.bytes(), one * std::min<int64_t>(key + 1, 16)) << "the bytes of the kept states, key " << key;
  }
  EXPECT_GT(one, int64_t(sizeof(int) + 3 * sizeof(int64_t)));
  for (int64_t key = 0; key < 4; ++key) EXPECT_EQ(ring.find(key * 7), nullptr) << "key " << key * 7;
  for (int64_t key = 4; key < 20; ++key) {
    const ql::WarmState* s = ring.find(key * 7);
    ASSERT_NE(s, nullptr) << "key " << key * 7;
    EXPECT_EQ(s->matchLeft[0], key);
  }
  EXPECT_EQ(ring.find(3), nullptr);
}

} // namespace
