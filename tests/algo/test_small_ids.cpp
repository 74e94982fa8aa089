// SmallIds (algo/core/small_ids.h), the members of a cut: random operations on it and on a std::vector<int> side
// by side, across the step from its two inline ids to the heap and back by copies and moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "algo/core/small_ids.h"

using ql::SmallIds;

namespace {

void expectSame(const SmallIds& ids, const std::vector<int>& ref, int step) {
  ASSERT_EQ(ids.size(), ref.size()) << "step " << step;
  EXPECT_EQ(ids.empty(), ref.empty()) << "step " << step;
  EXPECT_TRUE(std::equal(ids.begin(), ids.end(), ref.begin())) << "step " << step;
  EXPECT_EQ(ids.toVector(), ref) << "step " << step;
  EXPECT_TRUE(ids == ref) << "step " << step;
  if (!ref.empty()) {
    EXPECT_EQ(ids.front(), ref.front()) << "step " << step;
    EXPECT_EQ(ids.back(), ref.back()) << "step " << step;
  }
}

} // namespace

TEST(SmallIds, BehavesLikeAVectorOfInts) {
  std::mt19937 rng(2026);
  SmallIds ids;
  std::vector<int> ref;
  int onHeap = 0, backInline = 0;
  for (int step = 0; step < 20000; ++step) {
    switch (rng() % 8) {
    case 0:
    case 1:
    case 2: {
      const int id = int(rng() % 50) - 5;
      ids.push_back(id);
      ref.push_back(id);
      break;
    }
    case 3: { // erase a range
      if (ref.empty()) break;
      const size_t a = rng() % ref.size(), b = a + rng() % (ref.size() - a + 1);
      ids.erase(ids.begin() + a, ids.begin() + b);
      ref.erase(ref.begin() + long(a), ref.begin() + long(b));
      break;
    }
    case 4: { // copy through another list, small or not
      SmallIds other = ids;
      expectSame(other, ref, step);
      SmallIds third{7, 8, 9};
      third = other;
      ids = third;
      break;
    }
    case 5: { // moves in both directions
      SmallIds moved(std::move(ids));
      EXPECT_TRUE(ids.empty());
      ids = SmallIds{1};
      ids = std::move(moved);
      break;
    }
    case 6: { // sort and unique, as a cut is normalized
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      std::sort(ref.begin(), ref.end());
      ref.erase(std::unique(ref.begin(), ref.end()), ref.end());
      break;
    }
    case 7: // start again, sometimes from a vector
      if (rng() % 4 == 0) {
        ref.assign(rng() % 5, int(rng() % 9));
        ids = SmallIds(ref);
        backInline += ref.size() <= 2;
      }
      break;
    }
    onHeap += ref.size() > 2;
    expectSame(ids, ref, step);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(onHeap, 1000);
  EXPECT_GT(backInline, 100);
}

TEST(SmallIds, OrdersAndComparesAsVectorsDo) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<int> a(rng() % 5), b(rng() % 5);
    for (int& x : a) x = int(rng() % 3);
    for (int& x : b) x = int(rng() % 3);
    const SmallIds sa(a), sb(b);
    EXPECT_EQ(sa == sb, a == b) << "trial " << trial;
    EXPECT_EQ(sa != sb, a != b) << "trial " << trial;
    EXPECT_EQ(sa < sb, a < b) << "trial " << trial;
  }
}
