// The cycle-exchange search (cycle_search.h) on random problems checked by brute force, and the
// branch-and-bound with the search running after every node.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "algo/solve/cycle_search.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"
#include "random_problems.h"

namespace {

using ql::LayoutProblem;
using ql::SelectionCheck;
using ql::SolverOptions;
using ql::SolverStatus;
using ql::detail::CutPool;
using ql::detail::CycleExchangeSearch;
using namespace ql::testing;

// The members of `from` that `to` drops, per alternating cycle of their symmetric difference (both perfect).
std::vector<int> droppedPerCycle(const LayoutProblem& p, const Selection& from, const Selection& to) {
  std::vector<int> mateFrom(p.numPorts), mateTo(p.numPorts);
  for (int id : from) mateFrom[p.candidates[id].a] = mateFrom[p.candidates[id].b] = id;
  for (int id : to) mateTo[p.candidates[id].a] = mateTo[p.candidates[id].b] = id;
  std::vector<char> seen(p.numPorts, 0);
  std::vector<int> sizes;
  for (int s = 0; s < p.numPorts; ++s) {
    if (seen[s] || mateFrom[s] == mateTo[s]) continue;
    int dropped = 0, v = s;
    while (!seen[v]) {
      const auto& f = p.candidates[mateFrom[v]];
      const int w = f.a == v ? f.b : f.a;
      seen[v] = seen[w] = 1;
      ++dropped;
      const auto& t = p.candidates[mateTo[w]];
      v = t.a == w ? t.b : t.a;
    }
    sizes.push_back(dropped);
  }
  return sizes;
}

// Runs a search to the end; returns the oracle calls made.
int runToTheEnd(CycleExchangeSearch& search, const ForbiddenSubsets& rule, CutPool& pool, int64_t& checks,
                std::vector<Selection>* asked = nullptr) {
  int calls = 0;
  auto oracle = [&](const Selection& s) {
    ++calls;
    if (asked) asked->push_back(s);
    return rule.check(s);
  };
  int64_t last = search.energy();
  while (!search.exhausted()) {
    search.run(oracle, pool, 3, checks);
    EXPECT_LE(search.energy(), last) << "the energy never rises";
    last = search.energy();
  }
  return calls;
}

TEST(CycleSearch, EndsInALocalOptimumOfValidSelections) {
  std::mt19937 rng(7);
  int improved = 0, trials = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int ports = 2 * int(3 + rng() % 4);
    auto p = randomProblem(rng, ports, int(ports + rng() % (2 * ports)), true, trial % 2 ? 4 : 30);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, int(rng() % 5));
    const Selection start = heaviestValid(p, matchings, rule);
    if (start.empty()) continue;
    ++trials;
    ql::detail::CycleSearchOptions so;
    so.maxOut = 1 + int(rng() % 3);
    CycleExchangeSearch search(p, SolverOptions(), start, so);
    CutPool pool(int(p.candidates.size()));
    int64_t checks = 0;
    const int calls = runToTheEnd(search, rule, pool, checks);
    EXPECT_EQ(checks, calls);
    const Selection& end = search.selection();
    ASSERT_TRUE(rule.valid(end)) << "trial " << trial;
    EXPECT_EQ(search.energy(), energyOf(p, end));
    improved += search.energy() < energyOf(p, start);
    // No valid selection one short exchange away is cheaper.
    for (const auto& m : matchings) {
      if (!rule.valid(m) || energyOf(p, m) >= search.energy()) continue;
      auto cycles = droppedPerCycle(p, end, m);
      const bool oneShortCycle = cycles.size() == 1 && cycles[0] <= so.maxOut;
      EXPECT_FALSE(oneShortCycle) << "trial " << trial << ": a cheaper valid selection one exchange away";
    }
  }
  EXPECT_GT(trials, 100);
  EXPECT_GT(improved, trials / 3) << "the search should improve a heaviest start often";
}

TEST(CycleSearch, KeepsTheFixingsAndSkipsPooledCuts) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    auto p = randomProblem(rng, 10, 20, true, 30);
    auto matchings = allPerfectMatchings(p);
    Selection start = *std::max_element(matchings.begin(), matchings.end(), [&](const Selection& a, const Selection& b) {
      return energyOf(p, a) < energyOf(p, b);
    });
    SolverOptions o;
    o.forceIn = {start[0]};
    for (int id = 0; id < int(p.candidates.size()); ++id)
      if (!contains(start, id) && o.forceOut.size() < 3) o.forceOut.push_back(id);
    // A pooled cut forbids a random pair that the start does not hold (the start is valid); the oracle accepts
    // everything.
    CutPool pool(int(p.candidates.size()));
    const int x = int(rng() % p.candidates.size()), y = int(rng() % p.candidates.size());
    const bool cut = x != y && !(contains(start, x) && contains(start, y));
    if (cut) pool.add({{x, y}, {}});
    CycleExchangeSearch search(p, o, start);
    std::vector<Selection> asked;
    int64_t checks = 0;
    runToTheEnd(search, ForbiddenSubsets(), pool, checks, &asked);
    for (const auto& s : asked) {
      EXPECT_TRUE(contains(s, o.forceIn[0])) << "trial " << trial;
      for (int id : o.forceOut) EXPECT_FALSE(contains(s, id)) << "trial " << trial;
      if (cut) {
        EXPECT_FALSE(contains(s, x) && contains(s, y)) << "trial " << trial << ": a pooled cut was asked";
      }
    }
  }
}

TEST(CycleSearch, FindsTheOneExchangeToTheOptimum) {
  // Ports 0..5 on a hexagon: the start {0-1, 2-3, 4-5} costs 30; {1-2, 3-4, 5-0} costs 3 and is one cycle of
  // three members away; the chords {0-3} and {1-4}, {2-5} cost more. Maxout 2 cannot see it, 3 can.
  LayoutProblem p;
  p.numPorts = 6;
  p.candidates = {{0, 1, 10}, {2, 3, 10}, {4, 5, 10}, {1, 2, 1}, {3, 4, 1}, {5, 0, 1}, {0, 3, 40}, {1, 4, 40}, {2, 5, 40}};
  for (int maxOut : {2, 3}) {
    ql::detail::CycleSearchOptions so;
    so.maxOut = maxOut;
    CycleExchangeSearch search(p, SolverOptions(), {0, 1, 2}, so);
    CutPool pool(9);
    int64_t checks = 0;
    runToTheEnd(search, ForbiddenSubsets(), pool, checks);
    EXPECT_EQ(search.energy(), maxOut == 3 ? 3 : 30) << "maxOut " << maxOut;
    if (maxOut == 3) {
      EXPECT_EQ(search.selection(), (Selection{3, 4, 5}));
    }
  }
}

TEST(CycleSearch, CappedListingStillEndsWithValidSelections) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    auto p = randomProblem(rng, 12, 30, true, 30);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, 4);
    const Selection start = heaviestValid(p, matchings, rule);
    if (start.empty()) continue;
    ql::detail::CycleSearchOptions so;
    so.maxVisits = 1 + int(rng() % 20); // a few candidates looked at per round
    CycleExchangeSearch search(p, SolverOptions(), start, so);
    CutPool pool(int(p.candidates.size()));
    int64_t checks = 0;
    runToTheEnd(search, rule, pool, checks);
    EXPECT_TRUE(search.exhausted());
    EXPECT_TRUE(rule.valid(search.selection())) << "trial " << trial;
    EXPECT_EQ(search.energy(), energyOf(p, search.selection()));
  }
}

TEST(CycleSearch, BranchAndBoundWithTheSearchAfterEveryNodeMatchesBruteForce) {
  std::mt19937 rng(5150);
  for (int trial = 0; trial < 150; ++trial) {
    const int ports = 2 * int(3 + rng() % 3);
    auto p = randomProblem(rng, ports, int(ports + rng() % (2 * ports)), true, trial % 2 ? 3 : 25);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, int(rng() % 6));
    const Selection start = heaviestValid(p, matchings, rule);
    if (start.empty()) continue;
    std::set<Selection> optima;
    int64_t best = energyOf(p, start);
    for (const auto& m : matchings)
      if (rule.valid(m)) best = std::min(best, energyOf(p, m));
    for (const auto& m : matchings)
      if (rule.valid(m) && energyOf(p, m) == best) optima.insert(m);
    SolverOptions o;
    o.maxTies = 1000;
    o.incumbent = start;
    o.improveEvery = 1;
    o.improveFirstAt = 1;
    auto res = ql::solveLayout(p, [&](const Selection& s) { return rule.check(s); }, o);
    ASSERT_EQ(res.status, SolverStatus::Optimal) << "trial " << trial << ": " << res.failure;
    EXPECT_EQ(res.energy, best) << "trial " << trial;
    std::set<Selection> ties(res.ties.begin(), res.ties.end());
    EXPECT_EQ(ties, optima) << "trial " << trial << ": every tie, each once";
    EXPECT_EQ(ties.size(), res.ties.size());
  }
}

TEST(CycleSearch, ImprovesTheIncumbentWhenTheSearchStopsAtANodeLimit) {
  // A complete graph on 12 ports with an oracle that accepts the selections holding one candidate of the
  // heaviest matching and gives no cuts: the tree meets many invalid cheap matchings first, while the search
  // walks down from the heaviest matching. Stopped after a few nodes, the solver returns the search's better
  // incumbent.
  LayoutProblem p;
  p.numPorts = 12;
  std::mt19937 rng(3);
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b) p.candidates.push_back({a, b, int64_t(1 + rng() % 50)});
  auto matchings = allPerfectMatchings(p);
  Selection start = *std::max_element(matchings.begin(), matchings.end(), [&](const Selection& a, const Selection& b) {
    return energyOf(p, a) < energyOf(p, b);
  });
  const int keep = start[2];
  auto oracle = [&](const Selection& s) {
    SelectionCheck c;
    c.valid = contains(s, keep);
    return c;
  };
  SolverOptions o;
  o.incumbent = start;
  o.nodeLimit = 4;
  o.improveEvery = 1;
  o.improveFirstAt = 1;
  o.recordSteps = true;
  auto res = ql::solveLayout(p, oracle, o);
  ASSERT_EQ(res.status, SolverStatus::LimitReached) << res.failure;
  EXPECT_LT(res.energy, energyOf(p, start)) << "the search improved the incumbent";
  EXPECT_TRUE(contains(res.best, keep)) << "and it is valid";
  EXPECT_EQ(res.energy, energyOf(p, res.best));
  // The improvement is recorded as a step for the viewer.
  auto found = std::find_if(res.steps.begin(), res.steps.end(), [&](const ql::SolverStep& st) {
    return st.fromSearch && st.valid && st.selection == res.best && st.bound == res.energy;
  });
  EXPECT_TRUE(found != res.steps.end());
  EXPECT_GE(res.improvements, 1);
  EXPECT_EQ(res.improvements, std::count_if(res.steps.begin(), res.steps.end(),
                                            [](const ql::SolverStep& st) { return st.fromSearch; }));
  // The failure text gives the bound in energy units (weights are thousandths).
  const double bound = std::stod(res.failure.substr(res.failure.find("least open bound ") + 17));
  EXPECT_EQ(res.gap, res.energy - std::llround(bound * 1000));
  o.improveEvery = 0;
  auto plain = ql::solveLayout(p, oracle, o);
  ASSERT_EQ(plain.status, SolverStatus::LimitReached);
  EXPECT_EQ(plain.energy, energyOf(p, start)) << "without the search the incumbent stays";
  // The first slice waits for improveFirstAt nodes, whatever improveEvery says: beyond the node limit, none runs.
  o.improveEvery = 1;
  o.improveFirstAt = 5;
  auto late = ql::solveLayout(p, oracle, o);
  ASSERT_EQ(late.status, SolverStatus::LimitReached);
  EXPECT_EQ(late.improvements, 0);
  EXPECT_EQ(late.energy, energyOf(p, start)) << "no slice before the node limit";
}

TEST(CycleSearch, CancelStopsWithin50MillisecondsDuringASlice) {
  // Slow oracle calls (5 ms) and a slice after every node: a slice of 32 calls would take 160 ms, but the cancel
  // is honoured between two calls.
  LayoutProblem p;
  p.numPorts = 12;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b) p.candidates.push_back({a, b, int64_t(1 + (a * 7 + b * 13) % 40)});
  auto matchings = allPerfectMatchings(p);
  Selection start = *std::max_element(matchings.begin(), matchings.end(), [&](const Selection& a, const Selection& b) {
    return energyOf(p, a) < energyOf(p, b);
  });
  std::atomic<int> calls{0};
  auto slow = [&](const Selection& s) {
    ++calls;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    (void)s;
    return SelectionCheck{false, {}}; // nothing better is ever valid: the search keeps asking
  };
  std::atomic<bool> cancel{false};
  SolverOptions o;
  o.incumbent = start;
  o.improveEvery = 1;
  o.improveFirstAt = 1;
  ql::SolverResult res;
  bool endedEarly = false;
  // Cancel once the search is running (its calls follow the root's one), not after a fixed time only.
  const double ms = cancelLatencyMs(p, slow, o, cancel, 60, res, endedEarly, [&] { return calls.load() >= 3; });
  EXPECT_FALSE(endedEarly) << "the solve ended before the cancel";
  EXPECT_LT(ms, 50.0);
  EXPECT_EQ(res.status, SolverStatus::Cancelled);
  EXPECT_EQ(res.energy, energyOf(p, start)) << "the incumbent is kept";
  EXPECT_GT(res.validityChecks, res.nodes) << "the search was running (the tree asks once per node at most)";
  EXPECT_EQ(res.validityChecks, calls.load());
}

} // namespace
