// The neighbourhood search (neighbourhood_search.h): what it frees, that what it returns is valid and cheaper,
// that it finds exchanges the cycle search cannot, and the branch-and-bound with it against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "algo/solve/cycle_search.h"
#include "algo/solve/neighbourhood_search.h"
#include "algo/solve/search_slices.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"
#include "random_problems.h"

namespace {

using ql::LayoutProblem;
using ql::SelectionCheck;
using ql::SolverOptions;
using ql::SolverStatus;
using ql::detail::NeighbourhoodOptions;
using ql::detail::NeighbourhoodSearch;
using namespace ql::testing;

// Ports 0..2k-1 on a ring: the start pairs (0,1), (2,3), ... (weight 10 each); the alternative pairs (1,2), (3,4),
// ..., (2k-1,0) (weight 5 each). The two differ by one alternating cycle of k candidates out and k in.
LayoutProblem ring(int k) {
  LayoutProblem p;
  p.numPorts = 2 * k;
  for (int i = 0; i < k; ++i) p.candidates.push_back({2 * i, 2 * i + 1, 10});
  for (int i = 0; i < k; ++i) p.candidates.push_back({2 * i + 1, (2 * i + 2) % (2 * k), 5});
  return p;
}

TEST(NeighbourhoodSearch, FreesTheNearestPortsAndTheirPartners) {
  // Ring of 8 pairs; from port 0 the 3 nearest by energy are 0, 15 (weight 5) and 1 (weight 10); their partners in
  // the start selection are 1, 14 and 0.
  auto p = ring(8);
  SolverOptions o;
  NeighbourhoodSearch lns(p, o);
  Selection start;
  for (int i = 0; i < 8; ++i) start.push_back(i);
  EXPECT_EQ(lns.neighbourhood(0, 3, start), (std::vector<int>{0, 1, 14, 15}));
  EXPECT_EQ(lns.neighbourhood(0, 1, start), (std::vector<int>{0, 1}));
  EXPECT_EQ(lns.neighbourhood(6, 100, start).size(), 16u) << "a size beyond the ports frees them all";
}

TEST(NeighbourhoodSearch, FindsALongExchangeThatTheCycleSearchCannot) {
  // Only the start and the alternative are valid: the alternative differs by one cycle of 7 candidates out, beyond
  // the cycle search's 5; a neighbourhood that frees every port finds it.
  auto p = ring(7);
  Selection start, alternative;
  for (int i = 0; i < 7; ++i) start.push_back(i), alternative.push_back(7 + i);
  auto oracle = [&](const Selection& s) { return SelectionCheck{s == start || s == alternative, {}}; };
  SolverOptions o;
  ql::detail::CutPool pool(int(p.candidates.size()));
  ql::detail::CycleExchangeSearch cycles(p, o, start);
  int64_t checks = 0;
  while (!cycles.exhausted() && cycles.run(oracle, pool, 100, checks)) {
  }
  EXPECT_EQ(cycles.selection(), start) << "the cycle search has no exchange of 7";

  NeighbourhoodOptions no;
  no.firstSize = 4;
  no.maxSize = 16;
  NeighbourhoodSearch lns(p, o, no);
  const ql::detail::CutPool noCuts(int(p.candidates.size()));
  bool found = false;
  while (!lns.exhausted() && !found) {
    auto r = lns.run(start, oracle, noCuts, -1);
    if (r.improved) {
      EXPECT_EQ(r.selection, alternative);
      EXPECT_EQ(r.energy, 35);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(NeighbourhoodSearch, TheSubproblemGetsTheCutsThatAFullScanOfThePoolGives) {
  // Random pools and random states (kept, free, out); cutsOfSubproblem looks only at the free candidates' cuts and
  // at those the kept candidates violate. It must give every cut that the sub-problem can violate, in pool order.
  std::mt19937 rng(97);
  int nonEmpty = 0, withoutFreeMember = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = int(1 + rng() % 12);
    ql::detail::CutPool pool(n);
    const int cuts = int(rng() % 40);
    for (int k = 0; k < cuts; ++k) {
      ql::SelectionCut cut;
      for (int i = int(rng() % 4); i > 0; --i) cut.S.push_back(int(rng() % n));
      for (int i = int(rng() % 3); i > 0; --i) cut.C.push_back(int(rng() % n));
      pool.add(cut);
    }
    std::vector<char> state(static_cast<size_t>(n));
    for (char& s : state) s = char(rng() % 3);
    std::vector<int> expected;
    for (int k = 0; k < int(pool.cuts().size()); ++k) {
      const ql::SelectionCut& cut = pool.cuts()[size_t(k)];
      bool possible = true, hasFree = false;
      for (int id : cut.S) {
        possible = possible && state[id] != 0;
        hasFree = hasFree || state[id] == 2;
      }
      for (int id : cut.C) {
        possible = possible && state[id] != 1;
        hasFree = hasFree || state[id] == 2;
      }
      if (!possible) continue;
      expected.push_back(k);
      withoutFreeMember += !hasFree;
    }
    nonEmpty += !expected.empty();
    EXPECT_EQ(ql::detail::cutsOfSubproblem(pool, state), expected) << "trial " << trial;
  }
  EXPECT_GT(nonEmpty, 200);
  EXPECT_GT(withoutFreeMember, 20); // cuts that only the kept candidates' violation finds
}

// A random problem with a validity rule and the heaviest valid selection as the start (empty when none is valid).
struct StartedProblem {
  LayoutProblem p;
  std::vector<Selection> matchings;
  ForbiddenSubsets rule;
  Selection start;
};
StartedProblem startedProblem(std::mt19937& rng) {
  StartedProblem s;
  s.p = randomProblem(rng, 2 * int(3 + rng() % 4), int(6 + rng() % 12), true, 9);
  s.matchings = allPerfectMatchings(s.p);
  s.rule = randomForbidden(rng, s.matchings, int(1 + rng() % 6));
  s.start = heaviestValid(s.p, s.matchings, s.rule);
  return s;
}

TEST(NeighbourhoodSearch, EscalationsRaiseTheNodeLimitUntilTheSearchFindsWhatALowOneCannot) {
  const HiddenExchange h = hiddenExchange(8);
  auto oracle = [&](const Selection& s) { return SelectionCheck{s == h.start || s == h.better, {}}; };
  const ql::detail::CutPool noCuts(int(h.p.candidates.size()));
  NeighbourhoodOptions no;
  no.firstSize = 8; // every port: the neighbourhood is the whole problem
  no.maxSize = 8;
  no.nodeLimit = 4;
  // Runs until exhausted; returns the improvement (empty: none) and the node limits seen.
  auto runAll = [&](int escalations, std::vector<int64_t>& limits) {
    SolverOptions o;
    o.searchEscalations = escalations;
    NeighbourhoodSearch lns(h.p, o, no);
    for (int run = 0; run < 100 && !lns.exhausted(); ++run) {
      limits.push_back(lns.nodeLimit());
      auto r = lns.run(h.start, oracle, noCuts, -1);
      if (r.improved) {
        EXPECT_EQ(r.energy, 20);
        return r.selection;
      }
    }
    EXPECT_TRUE(lns.exhausted());
    return Selection();
  };
  std::vector<int64_t> plain, escalated;
  EXPECT_TRUE(runAll(0, plain).empty()) << "4 nodes do not reach past the cheaper invalid matchings";
  EXPECT_EQ(plain, (std::vector<int64_t>{4}));
  EXPECT_EQ(runAll(4, escalated), h.better);
  ASSERT_GE(escalated.size(), 2u);
  for (size_t i = 0; i < escalated.size(); ++i) EXPECT_EQ(escalated[i], int64_t(4) << (2 * i)) << "round " << i;
  std::vector<int64_t> few;
  EXPECT_TRUE(runAll(1, few).empty()) << "16 nodes are not enough either";
  EXPECT_EQ(few, (std::vector<int64_t>{4, 16}));
}

TEST(NeighbourhoodSearch, ReturnsOnlyCheaperValidSelectionsThatKeepTheFixings) {
  std::mt19937 rng(4321);
  int improvements = 0, optimaReached = 0, problems = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const StartedProblem sp = startedProblem(rng);
    const LayoutProblem& p = sp.p;
    const auto& matchings = sp.matchings;
    const ForbiddenSubsets& rule = sp.rule;
    const Selection& start = sp.start;
    if (start.empty()) continue;
    SolverOptions o;
    if (trial % 3 == 0) o.forceIn = {start[rng() % start.size()]};
    int64_t best = energyOf(p, start);
    for (const auto& m : matchings)
      if (rule.valid(m) && std::all_of(o.forceIn.begin(), o.forceIn.end(), [&](int id) { return contains(m, id); }))
        best = std::min(best, energyOf(p, m));
    ++problems;
    auto oracle = [&](const Selection& s) { return rule.check(s); };
    NeighbourhoodOptions no;
    no.firstSize = 2;
    no.maxSize = 16; // up to every port: the last round solves the whole problem
    no.nodeLimit = 100000;
    NeighbourhoodSearch lns(p, o, no);
    Selection current = start;
    ql::detail::CutPool pool(int(p.candidates.size()));
    while (!lns.exhausted()) {
      auto r = lns.run(current, oracle, pool, -1);
      for (const ql::SelectionCut& cut : r.cuts) pool.add(cut);
      if (!r.improved) continue;
      ++improvements;
      ASSERT_TRUE(rule.valid(r.selection)) << "trial " << trial;
      ASSERT_LT(r.energy, energyOf(p, current)) << "trial " << trial;
      EXPECT_EQ(r.energy, energyOf(p, r.selection));
      for (int id : o.forceIn) EXPECT_TRUE(contains(r.selection, id)) << "trial " << trial;
      EXPECT_TRUE(std::find(matchings.begin(), matchings.end(), r.selection) != matchings.end());
      current = r.selection;
    }
    // The last round frees every port with an unlimited sub-solve: what is left is the optimum.
    EXPECT_EQ(energyOf(p, current), best) << "trial " << trial;
    optimaReached += energyOf(p, current) == best;
  }
  EXPECT_GT(problems, 120);
  EXPECT_GT(improvements, 40);
  EXPECT_EQ(optimaReached, problems);
}

TEST(NeighbourhoodSearch, SlicesOnTheHelperThreadAreDeterministicAndKeepValidity) {
  // The searches run slice by slice on a helper thread (search_slices.h): two instances given the same slices
  // report the same improvements and cuts; every improvement is valid, cheaper than the last and keeps the
  // fixings; no valid selection violates a reported cut; slices run until both searches are exhausted.
  std::mt19937 rng(5150);
  int problems = 0, improvements = 0, cuts = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const StartedProblem sp = startedProblem(rng);
    const LayoutProblem& p = sp.p;
    const auto& matchings = sp.matchings;
    const ForbiddenSubsets& rule = sp.rule;
    const Selection& start = sp.start;
    if (start.empty()) continue;
    ++problems;
    SolverOptions o;
    if (trial % 3 == 0) o.forceIn = {start[rng() % start.size()]};
    const ql::SelectionOracle oracle = [&](const Selection& s) { return rule.check(s); };
    ql::detail::SolveControl control(o);
    ql::detail::IncumbentSearches a(p, o, oracle, control, start), b(p, o, oracle, control, start);
    int64_t energy = energyOf(p, start);
    for (int slice = 0; slice < 200; ++slice) {
      a.start({}, 50, 20);
      b.start({}, 50, 20);
      ql::detail::SliceReport ra = a.take(), rb = b.take();
      ASSERT_EQ(ra.improvements.size(), rb.improvements.size()) << "trial " << trial;
      for (size_t i = 0; i < ra.improvements.size(); ++i) {
        const Selection& s = ra.improvements[i].selection;
        EXPECT_EQ(s, rb.improvements[i].selection) << "trial " << trial;
        ASSERT_TRUE(rule.valid(s)) << "trial " << trial;
        EXPECT_LT(ra.improvements[i].energy, energy) << "trial " << trial;
        EXPECT_EQ(ra.improvements[i].energy, energyOf(p, s));
        for (int id : o.forceIn) EXPECT_TRUE(contains(s, id)) << "trial " << trial;
        energy = ra.improvements[i].energy;
        ++improvements;
      }
      ASSERT_EQ(ra.cuts, rb.cuts) << "trial " << trial;
      for (const ql::SelectionCut& cut : ra.cuts) {
        ++cuts;
        for (const auto& m : matchings) {
          if (!rule.valid(m)) continue;
          std::vector<char> member(p.candidates.size(), 0);
          for (int id : m) member[id] = 1;
          EXPECT_FALSE(ql::detail::violates(cut, member)) << "trial " << trial << ": a cut excludes a valid layout";
        }
      }
      EXPECT_EQ(ra.exhausted, rb.exhausted);
      if (ra.exhausted) break;
    }
  }
  EXPECT_GT(problems, 60);
  EXPECT_GT(improvements, 20);
  EXPECT_GT(cuts, 20);
}

TEST(NeighbourhoodSearch, BranchAndBoundWithBothSearchesMatchesBruteForce) {
  // Searches after every node: the optimum and every tie as by brute force.
  std::mt19937 rng(2718);
  int checked = 0, improved = 0, fromNeighbourhood = 0;
  for (int trial = 0; trial < 250; ++trial) {
    auto p = randomProblem(rng, 2 * int(3 + rng() % 4), int(6 + rng() % 14), true, 4);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, int(1 + rng() % 8));
    Selection start = heaviestValid(p, matchings, rule);
    if (start.empty()) continue;
    int64_t best = -1;
    std::vector<Selection> ties;
    for (const auto& m : matchings) {
      if (!rule.valid(m)) continue;
      const int64_t e = energyOf(p, m);
      if (best < 0 || e < best) best = e, ties.clear();
      if (e == best) ties.push_back(m);
    }
    std::sort(ties.begin(), ties.end());
    SolverOptions o;
    o.incumbent = start;
    o.improveEvery = 1;
    o.improveFirstAt = 1;
    o.maxTies = 1000;
    o.recordSteps = true;
    auto res = ql::solveLayout(p, [&](const Selection& s) { return rule.check(s); }, o);
    ASSERT_EQ(res.status, SolverStatus::Optimal) << "trial " << trial;
    EXPECT_EQ(res.energy, best) << "trial " << trial;
    auto got = res.ties;
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, ties) << "trial " << trial;
    ++checked;
    improved += res.improvements > 0;
    fromNeighbourhood += std::count_if(res.steps.begin(), res.steps.end(),
                                       [](const ql::SolverStep& st) { return st.fromNeighbourhood; });
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(improved, 10);
  EXPECT_GT(fromNeighbourhood, 3) << "the neighbourhood search improved some incumbents";
}

} // namespace
