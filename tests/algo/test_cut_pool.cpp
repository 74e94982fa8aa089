// The cut index (a hash table over a caller's list), the pool's bulk addition, the shared cut list of SolverOptions
// and the check of the cuts' candidate ids.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "algo/core/error.h"
#include "algo/solve/cut_index.h"
#include "algo/solve/cut_list.h"
#include "algo/solve/problem.h"
#include "algo/solve/solver_internal.h"

using namespace ql;

namespace {

SelectionCut randomCut(std::mt19937& rng) {
  SelectionCut cut;
  const int s = int(rng() % 4), c = int(rng() % 3);
  for (int i = 0; i < s; ++i) cut.S.push_back(int(rng() % 50));
  for (int i = 0; i < c; ++i) cut.C.push_back(int(rng() % 50));
  return cut;
}

} // namespace

TEST(CutIndex, FindsWhatAnOrderedSetFinds) {
  std::mt19937 rng(7);
  std::vector<SelectionCut> cuts;
  std::set<std::pair<std::vector<int>, std::vector<int>>> reference;
  CutIndex index;
  for (int step = 0; step < 40000; ++step) {
    const SelectionCut cut = randomCut(rng);
    const int k = index.find(cut, cuts);
    const bool known = reference.count({cut.S.toVector(), cut.C.toVector()}) > 0;
    ASSERT_EQ(k >= 0, known) << "step " << step;
    if (known) {
      EXPECT_EQ(cuts[size_t(k)], cut);
      continue;
    }
    reference.insert({cut.S.toVector(), cut.C.toVector()});
    cuts.push_back(cut);
    index.insert(int(cuts.size()) - 1, cuts);
  }
  EXPECT_EQ(index.size(), int(reference.size()));
  EXPECT_GT(index.size(), 10000); // the table grew many times
  for (size_t k = 0; k < cuts.size(); ++k) EXPECT_EQ(index.find(cuts[k], cuts), int(k));
}

TEST(CutIndex, TellsSFromCAndOrder) {
  std::vector<SelectionCut> cuts{{{1, 2}, {}}};
  CutIndex index;
  index.insert(0, cuts);
  EXPECT_EQ(index.find({{1, 2}, {}}, cuts), 0);
  EXPECT_EQ(index.find({{1}, {2}}, cuts), -1);
  EXPECT_EQ(index.find({{}, {1, 2}}, cuts), -1);
  EXPECT_EQ(index.find({{2, 1}, {}}, cuts), -1); // cuts are compared as given: normalizing is the pool's job
  EXPECT_EQ(index.find({{1, 2, 3}, {}}, cuts), -1);
}

TEST(CutList, CopiesShareUntilOneChanges) {
  CutList a{{{1, 2}, {}}, {{3}, {4}}};
  CutList b = a;
  EXPECT_EQ(&a.list(), &b.list()); // one list
  b.push_back({{5, 6}, {}});
  EXPECT_NE(&a.list(), &b.list());
  EXPECT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[2], (SelectionCut{{5, 6}, {}}));
  const std::vector<SelectionCut> asVector = a;
  EXPECT_EQ(asVector, (std::vector<SelectionCut>{{{1, 2}, {}}, {{3}, {4}}}));

  // take() moves the list out when no other copy holds it, and copies it otherwise.
  CutList c = a;
  const std::vector<SelectionCut>* shared = &a.list();
  std::vector<SelectionCut> fromC = c.take();
  EXPECT_TRUE(c.empty());
  EXPECT_EQ(fromC, asVector);
  EXPECT_EQ(&a.list(), shared); // a kept its list
  std::vector<SelectionCut> fromA = a.take();
  EXPECT_EQ(fromA, asVector);
  EXPECT_TRUE(a.empty());

  CutList d;
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(d.begin(), d.end());
  d.clear();
  EXPECT_EQ(d.size(), 0u);
}

TEST(CutIds, TheErrorNamesTheCutAtFault) {
  const std::vector<SelectionCut> cuts{{{0, 1}, {}}, {{2}, {3, 7}}, {{9}, {}}};
  EXPECT_NO_THROW(checkCutIds(cuts, 10, "initial cut"));
  try {
    checkCutIds(cuts, 5, "initial cut");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "initial cut 1: candidate 7 out of range [0, 5)");
  }
}

// addAll gives the pool that add gives one cut at a time: the same cuts in the same order (duplicates, unsorted
// members and never violated cuts among them), the same lists per candidate and the same violated cuts.
TEST(CutPool, AddAllIsAddOneAtATime) {
  std::mt19937 rng(31);
  const int n = 50;
  for (int trial = 0; trial < 20; ++trial) {
    detail::CutPool one(n), bulk(n);
    for (int batch = 0; batch < 3; ++batch) {
      std::vector<SelectionCut> cuts;
      for (int k = int(rng() % 3000); k > 0; --k) cuts.push_back(randomCut(rng));
      for (const SelectionCut& cut : cuts) one.add(cut);
      bulk.addAll(cuts);
      ASSERT_EQ(bulk.cuts(), one.cuts()) << "trial " << trial << " batch " << batch;
    }
    for (int id = 0; id < n; ++id) {
      EXPECT_EQ(bulk.withInS(id), one.withInS(id));
      EXPECT_EQ(bulk.withInC(id), one.withInC(id));
    }
    EXPECT_EQ(bulk.tiny(), one.tiny());
    std::vector<int> selection;
    std::vector<char> member(size_t(n), 0);
    for (int id = 0; id < n; ++id)
      if (rng() % 2) {
        selection.push_back(id);
        member[size_t(id)] = 1;
      }
    EXPECT_EQ(bulk.violated(selection, member), one.violated(selection, member));
  }
}
