// solveWarmStarted (algo/pipeline/warm_start.h): the phases without the held candidates, the last with all of
// them, each from the layout of the one before, and the limits and counts shared between the phases.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

#include "algo/core/error.h"
#include "algo/pipeline/warm_start.h"
#include "algo/solve/problem.h"
#include "random_problems.h"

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

// Phases of one alternative each, one per held list.
std::vector<WarmPhase> phases(const std::vector<std::vector<int>>& held) {
  std::vector<WarmPhase> out;
  for (const std::vector<int>& h : held) out.push_back(WarmPhase{{h}, {}});
  return out;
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

// The square without candidate 1, renumbered: its ids 0..4 are the square's 0, 2, 3, 4, 5.
const std::vector<int> kWithout1 = {0, 2, 3, 4, 5};
LayoutProblem squareWithout1() {
  LayoutProblem p = square();
  p.candidates.erase(p.candidates.begin() + 1);
  return p;
}
SelectionCheck noChordsWithout1(const std::vector<int>& s) {
  std::vector<int> whole;
  for (int id : s) whole.push_back(kWithout1[size_t(id)]);
  return noChords(whole);
}

TEST(WarmStart, APhaseSolvesTheSmallerProblem) {
  SolverOptions o;
  o.incumbent = {0, 2};
  o.nodeLimit = kWarmStartNodes;
  o.maxTies = 1;
  SolverOptions small = o;
  small.incumbent = {0, 1};
  const SolverResult direct = solveLayout(squareWithout1(), noChordsWithout1, small);
  const SolverResult phase = solveWithoutHeld(square(), noChords, o, {1});
  ASSERT_EQ(direct.status, SolverStatus::Optimal);
  EXPECT_EQ(phase.status, direct.status);
  EXPECT_EQ(phase.energy, direct.energy);
  std::vector<int> best;
  for (int id : direct.best) best.push_back(kWithout1[size_t(id)]);
  EXPECT_EQ(phase.best, best);
  EXPECT_EQ(phase.nodes, direct.nodes);
  EXPECT_EQ(phase.relaxations, direct.relaxations);
  // A held candidate in the incumbent: the phase solves without one. One forced in stays in the problem.
  SolverOptions heldIncumbent = o;
  heldIncumbent.incumbent = {1, 3};
  EXPECT_EQ(solveWithoutHeld(square(), noChords, heldIncumbent, {1}).energy, 10000);
  SolverOptions forced = o;
  forced.forceIn = {1};
  EXPECT_EQ(solveWithoutHeld(square(), noChords, forced, {1}).best, (std::vector<int>{1, 3}));
}

TEST(WarmStart, TheSecondPhaseStartsFromTheFirstAndAddsItsCounts) {
  SolverOptions o;
  o.incumbent = {0, 2};
  // Held out: candidate 1. The first phase can only choose {0, 2} (10000); the whole problem has {1, 3} (8000).
  SolverOptions first = o;
  first.incumbent = {0, 1};
  first.nodeLimit = kWarmStartNodes;
  first.maxTies = 1;
  const SolverResult a = solveLayout(squareWithout1(), noChordsWithout1, first);
  ASSERT_EQ(a.status, SolverStatus::Optimal);
  EXPECT_EQ(a.energy, 10000);
  const SolverResult warm = solveWarmStarted(square(), noChords, o, phases({{1}}));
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
  const SolverResult warm = solveWarmStarted(square(), noChords, o, phases({{1}}));
  ASSERT_EQ(warm.status, SolverStatus::Optimal);
  EXPECT_EQ(warm.best, (std::vector<int>{1, 3}));
}

TEST(WarmStart, TheNodeLimitIsShared) {
  SolverOptions o;
  o.nodeLimit = 1;
  o.incumbent = {0, 2};
  // Half of one node is none: the first phase stops at once, and the second gets the one node.
  const SolverResult warm = solveWarmStarted(square(), noChords, o, phases({{1}}));
  EXPECT_LE(warm.nodes, 1);
}

TEST(WarmStart, ThreePhasesEndWithTheWholeOptimum) {
  SolverOptions o;
  o.incumbent = {0, 2};
  o.nodeLimit = 3000;
  const SolverResult warm = solveWarmStarted(square(), noChords, o, phases({{1, 3, 4}, {1}}));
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
    const SolverResult warm = solveWarmStarted(square(), noChords, o, phases({{1}}));
    EXPECT_FALSE(warm.best.empty());
    if (warm.status == SolverStatus::Optimal) {
      EXPECT_EQ(warm.energy, 8000);
    }
  }
}

// Whichever phase ends the solve (the first one, cancelled or out of time, or the last), the cut pool of the
// result starts with the given cuts, in the whole problem's ids.
TEST(WarmStart, TheCutPoolStartsWithTheGivenCutsWhicheverPhaseEnds) {
  const SelectionCut given{{4, 5}, {}}; // {4, 5} is the one selection that is no layout
  std::atomic<bool> cancel{true};
  for (int run = 0; run < 3; ++run) {
    SCOPED_TRACE(run);
    SolverOptions o;
    o.incumbent = {0, 2};
    o.initialCuts = {given};
    if (run == 0) o.cancel = &cancel; // the first phase is cancelled
    if (run == 1) o.timeLimitSeconds = 1e-9; // the first phase leaves nothing of the limit
    if (run == 2) o.nodeLimit = 3000;        // both phases run
    const SolverResult warm = solveWarmStarted(square(), noChords, o, phases({{1}}));
    if (run == 0) {
      EXPECT_EQ(warm.status, SolverStatus::Cancelled);
    } else if (run == 1) {
      EXPECT_NE(warm.status, SolverStatus::Optimal);
    } else {
      EXPECT_EQ(warm.status, SolverStatus::Optimal);
    }
    ASSERT_FALSE(warm.cutPool.empty());
    EXPECT_EQ(warm.cutPool.front(), given);
  }
}

// Two alternatives in one phase: the phase keeps the cheaper layout and adds both counts; side by side (two
// threads) and one after the other (one thread) give the same node-limited result.
TEST(WarmStart, AlternativesKeepTheCheaperLayoutOnAnyThreads) {
  SolverOptions o;
  o.incumbent = {0, 2};
  o.nodeLimit = 4000;
  // Without 1 only {0, 2} (10000) is a layout; without 0 only {1, 3} (8000).
  const std::vector<WarmPhase> early = {WarmPhase{{{1}, {0}}, {}}};
  SolverOptions phaseOptions = o;
  phaseOptions.nodeLimit = int64_t(4000 * kEarlyShare) / 2;
  phaseOptions.maxTies = 1;
  const SolverResult without1 = solveWithoutHeld(square(), noChords, phaseOptions, {1});
  const SolverResult without0 = solveWithoutHeld(square(), noChords, phaseOptions, {0});
  ASSERT_EQ(without1.energy, 10000);
  ASSERT_EQ(without0.energy, 8000);
  SolverResult byThreads[2];
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    o.threads = threads;
    SolverResult& warm = byThreads[threads - 1];
    warm = solveWarmStarted(square(), noChords, o, early);
    ASSERT_EQ(warm.status, SolverStatus::Optimal);
    EXPECT_EQ(warm.best, (std::vector<int>{1, 3}));
    // The last phase starts from {1, 3}: the counts are the two alternatives' and that phase's.
    SolverOptions last = o;
    last.incumbent = {1, 3};
    last.nodeLimit = 4000 - without1.nodes - without0.nodes;
    const SolverResult tail = solveLayout(square(), noChords, last);
    EXPECT_EQ(warm.nodes, without1.nodes + without0.nodes + tail.nodes);
    EXPECT_EQ(warm.relaxations, without1.relaxations + without0.relaxations + tail.relaxations);
  }
  EXPECT_EQ(byThreads[0].nodes, byThreads[1].nodes);
  EXPECT_EQ(byThreads[0].validityChecks, byThreads[1].validityChecks);
}

// Ids outside the problem are one InputError naming the list, never a read out of bounds while renumbering.
TEST(WarmStart, IdsOutsideTheProblemAreInputErrors) {
  SolverOptions o;
  o.incumbent = {0, 2};
  EXPECT_THROW(solveWithoutHeld(square(), noChords, o, {6}), InputError);
  SolverOptions in = o;
  in.forceIn = {9};
  EXPECT_THROW(solveWithoutHeld(square(), noChords, in, {1}), InputError);
  SolverOptions out = o;
  out.forceOut = {-1};
  EXPECT_THROW(solveWithoutHeld(square(), noChords, out, {1}), InputError);
  SolverOptions cut = o;
  cut.initialCuts = {SelectionCut{{0, 7}, {}}};
  EXPECT_THROW(solveWithoutHeld(square(), noChords, cut, {1}), InputError);
  SolverOptions incumbent;
  incumbent.incumbent = {0, 12};
  EXPECT_THROW(solveWarmStarted(square(), noChords, incumbent, phases({{1}})), InputError);
}

// The progress callback hears from both alternatives of a phase, one call at a time, and counts the nodes of every
// phase: its last call gives the solve's nodes and the optimum.
TEST(WarmStart, ProgressCountsEveryPhaseAndBothAlternatives) {
  SolverOptions phaseOptions;
  phaseOptions.incumbent = {0, 2};
  phaseOptions.nodeLimit = int64_t(4000 * kEarlyShare) / 2;
  phaseOptions.maxTies = 1;
  const int64_t firstPhaseNodes = solveWithoutHeld(square(), noChords, phaseOptions, {1}).nodes +
                                  solveWithoutHeld(square(), noChords, phaseOptions, {0}).nodes;
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    SolverOptions o;
    o.incumbent = {0, 2};
    o.nodeLimit = 4000;
    o.threads = threads;
    std::mutex lock;
    std::vector<SolverProgress> calls;
    std::atomic<int> inside{0}, overlapping{0};
    o.progress = [&](const SolverProgress& p) {
      if (++inside > 1) ++overlapping;
      {
        const std::lock_guard<std::mutex> hold(lock);
        calls.push_back(p);
      }
      --inside;
    };
    const SolverResult r = solveWarmStarted(square(), noChords, o, {WarmPhase{{{1}, {0}}, {}}});
    ASSERT_EQ(r.status, SolverStatus::Optimal);
    ASSERT_FALSE(calls.empty());
    EXPECT_EQ(overlapping.load(), 0) << "two calls at once";
    EXPECT_EQ(calls.back().nodes, r.nodes);
    EXPECT_TRUE(calls.back().hasIncumbent);
    EXPECT_EQ(calls.back().incumbent, 8000);
    // 8000 is first found by the second alternative (without candidate 0): heard once from the first phase and
    // once when the last phase starts from it, both within the first phase's nodes.
    int early8000 = 0;
    for (const SolverProgress& p : calls)
      if (p.hasIncumbent && p.incumbent == 8000 && p.nodes <= firstPhaseNodes) ++early8000;
    EXPECT_GE(early8000, 2);
  }
}

TEST(WarmStart, EachAlternativeGetsItsOwnSearchEscalations) {
  const ql::testing::HiddenExchange h = ql::testing::hiddenExchange(10);
  const SelectionOracle oracle = [&](const std::vector<int>& s) {
    return SelectionCheck{s == h.start || s == h.better, {}};
  };
  SolverOptions o;
  o.incumbent = h.start;
  o.nodeLimit = 1000;
  o.maxTies = 1;
  o.improveFirstAt = 1;
  o.improveEvery = 1;
  struct Counts {
    int64_t relaxations, checks, nodes;
    bool operator==(const Counts& x) const {
      return relaxations == x.relaxations && checks == x.checks && nodes == x.nodes;
    }
  };
  auto counts = [&](std::vector<int> each, int callers) {
    SolverOptions c = o;
    c.searchEscalations = callers;
    const SolverResult r = solveWarmStarted(h.p, oracle, c, {WarmPhase{{{}, {}}, each}});
    return Counts{r.relaxations, r.validityChecks, r.nodes};
  };
  // Both alternatives are the whole problem: what each does depends only on its own escalations, and the counts
  // of the phase add theirs.
  const Counts none = counts({0, 0}, 0), first = counts({2, 0}, 0), second = counts({0, 2}, 0);
  const Counts both = counts({2, 2}, 0);
  EXPECT_EQ(counts({}, 0), none) << "no list: the caller's value (0)";
  EXPECT_GT(second.checks, none.checks) << "the escalated search checks more selections";
  EXPECT_EQ(first, second);
  EXPECT_EQ(both.checks - none.checks, 2 * (second.checks - none.checks));
  // The caller's value goes to the alternatives without one of their own, and to the last phase.
  EXPECT_EQ(counts({2, 2}, 2), counts({}, 2));
  EXPECT_GT(counts({}, 2).checks, both.checks);
}
