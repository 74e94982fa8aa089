// solveWarmStarted (algo/pipeline/warm_start.h): the phases without the held candidates, the last with all of
// them, each from the layout of the one before, and the limits and counts shared between the phases.
#include <gtest/gtest.h>

#include "algo/pipeline/warm_start.h"
#include "algo/solve/problem.h"

using namespace ql;

namespace {

// Four ports on a cycle 0-1-2-3-0 with the two chords: the perfect matchings are {0, 2}, {1, 3} and {4, 5}.
LayoutProblem square() {
  LayoutProblem p;
  p.numPorts = 4;
  p.candidates = {{0, 1, 5000}, {1, 2, 4000}, {2, 3, 5000}, {3, 0, 4000}, {0, 2, 1000}, {1, 3, 1000}};
  return p;
}

// Every selection is valid except {4, 5}, the cheapest.
SelectionCheck noChords(const std::vector<int>& s) {
  SelectionCheck c;
  c.valid = !(s.size() == 2 && s[0] == 4 && s[1] == 5);
  return c;
}

} // namespace

TEST(WarmStart, WithoutHeldCandidatesItIsOnePlainSolve) {
  SolverOptions o;
  o.incumbent = {0, 2};
  const SolverResult plain = solveLayout(square(), noChords, o);
  const SolverResult warm = solveWarmStarted(square(), noChords, o, {});
  EXPECT_EQ(warm.best, plain.best);
  EXPECT_EQ(warm.nodes, plain.nodes);
  EXPECT_EQ(warm.relaxations, plain.relaxations);
}

TEST(WarmStart, TheSecondPhaseStartsFromTheFirstAndAddsItsCounts) {
  SolverOptions o;
  o.incumbent = {0, 2};
  // Held out: candidate 1. The first phase can only choose {0, 2} (10000); the whole problem has {1, 3} (8000).
  SolverOptions first = o;
  first.forceOut = {1};
  first.nodeLimit = kWarmStartNodes;
  first.maxTies = 1;
  const SolverResult a = solveLayout(square(), noChords, first);
  ASSERT_EQ(a.status, SolverStatus::Optimal);
  EXPECT_EQ(a.energy, 10000);
  const SolverResult warm = solveWarmStarted(square(), noChords, o, {{1}});
  ASSERT_EQ(warm.status, SolverStatus::Optimal);
  EXPECT_EQ(warm.energy, 8000);
  EXPECT_EQ(warm.best, (std::vector<int>{1, 3}));
  SolverOptions second = o;
  const SolverResult b = solveLayout(square(), noChords, second);
  EXPECT_EQ(warm.nodes, a.nodes + b.nodes);
  EXPECT_EQ(warm.relaxations, a.relaxations + b.relaxations);
}

TEST(WarmStart, AHeldCandidateForcedInStaysAllowed) {
  SolverOptions o;
  o.forceIn = {1};
  const SolverResult warm = solveWarmStarted(square(), noChords, o, {{1}});
  ASSERT_EQ(warm.status, SolverStatus::Optimal);
  EXPECT_EQ(warm.best, (std::vector<int>{1, 3}));
}

TEST(WarmStart, TheNodeLimitIsShared) {
  SolverOptions o;
  o.nodeLimit = 1;
  o.incumbent = {0, 2};
  // Half of one node is none: the first phase stops at once, and the second gets the one node.
  const SolverResult warm = solveWarmStarted(square(), noChords, o, {{1}});
  EXPECT_LE(warm.nodes, 1);
}

TEST(WarmStart, ThreePhasesEndWithTheWholeOptimum) {
  SolverOptions o;
  o.incumbent = {0, 2};
  o.nodeLimit = 3000;
  const SolverResult warm = solveWarmStarted(square(), noChords, o, {{1, 3, 4}, {1}});
  ASSERT_EQ(warm.status, SolverStatus::Optimal);
  EXPECT_EQ(warm.best, (std::vector<int>{1, 3}));
  EXPECT_LE(warm.nodes, 3000);
  // Each phase solves at least its root: the counts add three phases.
  const SolverResult plain = solveLayout(square(), noChords, o);
  EXPECT_GT(warm.relaxations, plain.relaxations);
}

// A time limit too short for the phases: the first phase still runs from the incumbent, and a restricted optimum
// found before the limits ran out is never reported as the whole problem's.
TEST(WarmStart, LimitsSpentBeforeTheLastPhaseProveNothing) {
  for (double seconds : {1e-9, 1e-6}) {
    SCOPED_TRACE(seconds);
    SolverOptions o;
    o.incumbent = {0, 2};
    o.timeLimitSeconds = seconds;
    const SolverResult warm = solveWarmStarted(square(), noChords, o, {{1}});
    EXPECT_FALSE(warm.best.empty());
    if (warm.status == SolverStatus::Optimal) {
      EXPECT_EQ(warm.energy, 8000);
    }
  }
}
