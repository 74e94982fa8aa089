// Which violated cut a node of the branch-and-bound branches on (bnb_nodes.h, branchesBetter).
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "algo/solve/bnb_nodes.h"

namespace {

using ql::detail::branchesBetter;
using ql::detail::ChildPlan;

// A plan with `members` free members of S, breaking costs `costs4` (one child each, ascending) and `flat` of them
// not rising above the node's bound.
ChildPlan planOf(int members, std::vector<int64_t> costs4, int flat) {
  ChildPlan p;
  for (int i = 0; i < members; ++i) p.freeS.push_back(10 + i);
  for (size_t i = 0; i < costs4.size(); ++i) p.queue.emplace_back(100 + costs4[i] / 4, int(i));
  p.costs4 = std::move(costs4);
  p.flat = flat;
  return p;
}

TEST(BranchChoice, FewerFlatChildrenComeFirst) {
  const ChildPlan manyRising = planOf(5, {40, 40, 40, 40, 40}, 0);
  const ChildPlan twoOneFlat = planOf(2, {0, 400}, 1);
  EXPECT_TRUE(branchesBetter(manyRising, twoOneFlat));
  EXPECT_FALSE(branchesBetter(twoOneFlat, manyRising));
}

TEST(BranchChoice, ThenFewerFreeMembers) {
  const ChildPlan two = planOf(2, {4, 8}, 0);
  const ChildPlan three = planOf(3, {400, 400, 400}, 0);
  EXPECT_TRUE(branchesBetter(two, three));
  EXPECT_FALSE(branchesBetter(three, two));
  // A member with no child (its ends cannot be covered otherwise) still counts as a member.
  const ChildPlan threeOneDead = planOf(3, {400, 400}, 0);
  EXPECT_TRUE(branchesBetter(two, threeOneDead));
}

TEST(BranchChoice, ThenTheDearerLeastBreakingCost) {
  const ChildPlan cheapFirst = planOf(2, {8, 1000}, 0);
  const ChildPlan dearFirst = planOf(2, {12, 13}, 0);
  EXPECT_TRUE(branchesBetter(dearFirst, cheapFirst));
  EXPECT_FALSE(branchesBetter(cheapFirst, dearFirst));
  // Equal least costs: the next one decides.
  const ChildPlan a = planOf(2, {12, 20}, 0), b = planOf(2, {12, 16}, 0);
  EXPECT_TRUE(branchesBetter(a, b));
  EXPECT_FALSE(branchesBetter(b, a));
}

TEST(BranchChoice, EqualPlansPreferNeither) {
  const ChildPlan x = planOf(3, {4, 8, 12}, 1);
  const ChildPlan y = planOf(3, {4, 8, 12}, 1);
  EXPECT_FALSE(branchesBetter(x, y));
  EXPECT_FALSE(branchesBetter(y, x));
}

} // namespace
