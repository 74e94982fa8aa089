// Minimum-weight perfect matching: cross-checked against brute-force enumeration on small random graphs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "algo/core/error.h"
#include "algo/solve/matching.h"
#include "algo/solve/matching_warm.h"
#include "algo/solve/relaxation.h"

namespace {

using ql::MatchingEdge;
using ql::MatchingResult;

constexpr int64_t kNone = std::numeric_limits<int64_t>::max();

// Least weight of a perfect matching using only allowed edges and all forced ones (kNone: none exists).
int64_t bruteForce(int n, const std::vector<MatchingEdge>& edges, const std::vector<char>& allowed,
                   const std::vector<int>& forced) {
  std::vector<char> isForced(edges.size(), 0);
  for (int id : forced) isForced[id] = 1;
  std::vector<char> used(n, 0);
  int64_t best = kNone;
  // Matches the lowest unused node with each allowed edge, recursively.
  struct Rec {
    const std::vector<MatchingEdge>& edges;
    const std::vector<char>& allowed;
    std::vector<char>& used;
    int n;
    int64_t& best;
    void go(int64_t w) {
      int v = 0;
      while (v < n && used[v]) ++v;
      if (v == n) {
        best = std::min(best, w);
        return;
      }
      for (size_t id = 0; id < edges.size(); ++id) {
        if (!allowed[id]) continue;
        const MatchingEdge& e = edges[id];
        int u = e.a == v ? e.b : e.b == v ? e.a : -1;
        if (u < 0 || used[u]) continue;
        used[v] = used[u] = 1;
        go(w + e.weight);
        used[v] = used[u] = 0;
      }
    }
  };
  int64_t base = 0;
  for (size_t id = 0; id < edges.size(); ++id) {
    if (!isForced[id]) continue;
    const MatchingEdge& e = edges[id];
    if (!allowed[id] || used[e.a] || used[e.b]) return kNone;
    used[e.a] = used[e.b] = 1;
    base += e.weight;
  }
  Rec rec{edges, allowed, used, n, best};
  rec.go(base);
  return best;
}

// Checks that a reported matching is perfect, uses only allowed edges, holds the forced ones, and has its weight.
void expectConsistent(int n, const std::vector<MatchingEdge>& edges, const std::vector<char>& allowed,
                      const std::vector<int>& forced, const MatchingResult& r) {
  ASSERT_TRUE(r.feasible);
  ASSERT_TRUE(std::is_sorted(r.edges.begin(), r.edges.end()));
  std::vector<int> cover(n, 0);
  int64_t w = 0;
  for (int id : r.edges) {
    ASSERT_GE(id, 0);
    ASSERT_LT(id, int(edges.size()));
    EXPECT_TRUE(allowed[id]) << "edge " << id << " is not allowed";
    ++cover[edges[id].a];
    ++cover[edges[id].b];
    w += edges[id].weight;
  }
  for (int v = 0; v < n; ++v) EXPECT_EQ(cover[v], 1) << "node " << v;
  for (int id : forced) EXPECT_TRUE(std::binary_search(r.edges.begin(), r.edges.end(), id)) << "forced " << id;
  EXPECT_EQ(w, r.weight);
}

// A random graph on n nodes with m edges (parallel edges likely), weights from a small range to create ties.
std::vector<MatchingEdge> randomEdges(std::mt19937& rng, int n, int m, int64_t maxWeight) {
  std::uniform_int_distribution<int> node(0, n - 1);
  std::uniform_int_distribution<int64_t> weight(-maxWeight / 4, maxWeight);
  std::vector<MatchingEdge> edges;
  while (int(edges.size()) < m) {
    int a = node(rng), b = node(rng);
    if (a == b) continue;
    edges.push_back({a, b, weight(rng)});
  }
  return edges;
}

TEST(Matching, WeightEqualsBruteForceOnRandomSmallGraphs) {
  std::mt19937 rng(12345);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    int n = std::uniform_int_distribution<int>(0, 10)(rng);
    if (n < 2 && trial % 2) n = 2 * std::uniform_int_distribution<int>(1, 5)(rng);
    int m = n < 2 ? 0 : std::uniform_int_distribution<int>(0, 3 * n)(rng);
    int64_t maxWeight = trial % 3 == 0 ? 3 : 1000;
    auto edges = randomEdges(rng, n, m, maxWeight);
    std::vector<char> allowed(edges.size(), 1);
    auto r = ql::minWeightPerfectMatching(n, edges);
    int64_t expected = bruteForce(n, edges, allowed, {});
    if (expected == kNone) {
      EXPECT_FALSE(r.feasible) << "trial " << trial;
      ++infeasible;
    } else {
      ASSERT_TRUE(r.feasible) << "trial " << trial;
      EXPECT_EQ(r.weight, expected) << "trial " << trial;
      expectConsistent(n, edges, allowed, {}, r);
      ++feasible;
    }
  }
  // The generator must exercise both outcomes.
  EXPECT_GT(feasible, 1000);
  EXPECT_GT(infeasible, 500);
}

TEST(Matching, AllowedAndForcedEqualBruteForce) {
  std::mt19937 rng(777);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    int n = 2 * std::uniform_int_distribution<int>(1, 5)(rng);
    int m = std::uniform_int_distribution<int>(n, 4 * n)(rng);
    auto edges = randomEdges(rng, n, m, trial % 2 ? 5 : 100);
    std::vector<char> allowed(edges.size());
    for (auto& a : allowed) a = std::uniform_int_distribution<int>(0, 4)(rng) != 0;
    std::vector<int> forced;
    int numForced = std::uniform_int_distribution<int>(0, 2)(rng);
    for (int k = 0; k < numForced; ++k) {
      int id = std::uniform_int_distribution<int>(0, m - 1)(rng);
      forced.push_back(id);
      allowed[id] = 1;
    }
    auto r = ql::minWeightPerfectMatching(n, edges, &allowed, &forced);
    int64_t expected = bruteForce(n, edges, allowed, forced);
    if (expected == kNone) {
      EXPECT_FALSE(r.feasible) << "trial " << trial;
      ++infeasible;
    } else {
      ASSERT_TRUE(r.feasible) << "trial " << trial;
      EXPECT_EQ(r.weight, expected) << "trial " << trial;
      expectConsistent(n, edges, allowed, forced, r);
      ++feasible;
    }
  }
  EXPECT_GT(feasible, 500);
  EXPECT_GT(infeasible, 300);
}

// Every perfect matching using allowed edges and all forced ones (edge ids), by recursion on the lowest free node.
void allMatchings(int n, const std::vector<MatchingEdge>& edges, const std::vector<char>& allowed,
                  std::vector<char>& used, std::vector<int>& cur, std::vector<std::vector<int>>& out) {
  int v = 0;
  while (v < n && used[v]) ++v;
  if (v == n) {
    out.push_back(cur);
    return;
  }
  for (size_t id = 0; id < edges.size(); ++id) {
    if (!allowed[id]) continue;
    int u = edges[id].a == v ? edges[id].b : edges[id].b == v ? edges[id].a : -1;
    if (u < 0 || used[u]) continue;
    used[v] = used[u] = 1;
    cur.push_back(int(id));
    allMatchings(n, edges, allowed, used, cur, out);
    cur.pop_back();
    used[v] = used[u] = 0;
  }
}

// Every perfect matching of allowed edges that holds the forced ones.
std::vector<std::vector<int>> matchingsWith(int n, const std::vector<MatchingEdge>& edges,
                                            const std::vector<char>& allowed, const std::vector<int>& forced) {
  std::vector<char> used(n, 0);
  std::vector<int> cur;
  for (int id : forced) used[edges[id].a] = used[edges[id].b] = 1, cur.push_back(id);
  std::vector<std::vector<int>> all;
  allMatchings(n, edges, allowed, used, cur, all);
  return all;
}

// Every perfect matching of the allowed edges.
std::vector<std::vector<int>> allMatchings(int n, const std::vector<MatchingEdge>& edges,
                                           const std::vector<char>& allowed) {
  std::vector<char> used(n, 0);
  std::vector<int> cur;
  std::vector<std::vector<int>> all;
  allMatchings(n, edges, allowed, used, cur, all);
  return all;
}

TEST(Matching, ReducedCostsBoundEveryOtherMatching) {
  // weight(M') >= weight(M) + ceil(sum of M' reduced costs / 4) for every perfect matching M' under the fixings,
  // with equality reachable (M itself has reduced cost 0).
  std::mt19937 rng(2468);
  int checked = 0, tight = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    int n = 2 * std::uniform_int_distribution<int>(1, 5)(rng);
    int m = std::uniform_int_distribution<int>(n, 4 * n)(rng);
    auto edges = randomEdges(rng, n, m, trial % 2 ? 4 : 60);
    std::vector<char> allowed(edges.size(), 1);
    for (auto& a : allowed) a = std::uniform_int_distribution<int>(0, 5)(rng) != 0;
    std::vector<int> forced;
    if (trial % 3 == 0) {
      int id = std::uniform_int_distribution<int>(0, m - 1)(rng);
      forced.push_back(id);
      allowed[id] = 1;
    }
    std::vector<int64_t> rc;
    auto r = ql::minWeightPerfectMatchingWithDuals(n, edges, &allowed, &forced, &rc);
    if (!r.feasible) continue;
    ASSERT_EQ(rc.size(), edges.size());
    for (int id : r.edges) EXPECT_EQ(rc[id], 0);
    for (size_t id = 0; id < edges.size(); ++id)
      if (!allowed[id]) {
        EXPECT_EQ(rc[id], -1);
      }
    const std::vector<std::vector<int>> all = matchingsWith(n, edges, allowed, forced);
    for (const auto& mm : all) {
      int64_t w = 0, sum = 0;
      for (int id : mm) {
        w += edges[id].weight;
        ASSERT_GE(rc[id], 0) << "trial " << trial << ": edge " << id << " of a matching is marked unusable";
        sum += rc[id];
      }
      EXPECT_GE(w, r.weight + (sum + 3) / 4) << "trial " << trial;
      tight += w == r.weight + (sum + 3) / 4;
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000);
  EXPECT_GT(tight, 1000);
}

TEST(Matching, ReusedRelaxationAgreesWithTheStatelessMatching) {
  // One MatchingRelaxation per graph, solved under many random fixings: same feasibility and weight as
  // minWeightPerfectMatching, the fixings honoured, and its reduced costs bound every matching (brute force).
  std::mt19937 rng(1357);
  int solves = 0, feasible = 0, fractional = 0;
  for (int graph = 0; graph < 200; ++graph) {
    int n = 2 * std::uniform_int_distribution<int>(1, 5)(rng);
    int m = std::uniform_int_distribution<int>(n, 4 * n)(rng);
    auto edges = randomEdges(rng, n, m, graph % 2 ? 4 : 80);
    ql::MatchingRelaxation relaxation(n, edges);
    for (int round = 0; round < 15; ++round) {
      std::vector<char> fix(m, 0);
      for (auto& f : fix) {
        int r = std::uniform_int_distribution<int>(0, 9)(rng);
        f = r == 0 ? 1 : r <= 2 ? 2 : 0;
      }
      std::vector<char> allowed(m, 1);
      std::vector<int> forced;
      for (int i = 0; i < m; ++i) {
        if (fix[i] == 2) allowed[i] = 0;
        if (fix[i] == 1) forced.push_back(i);
      }
      std::vector<int64_t> rc;
      auto r = relaxation.solve(fix, &rc);
      auto expected = ql::minWeightPerfectMatching(n, edges, &allowed, &forced);
      ++solves;
      // The other two modes: LEMON alone agrees; the fractional answer, when it comes, bounds the optimum.
      std::vector<int64_t> rcIntegral, rcFractional;
      auto integral = relaxation.solve(fix, &rcIntegral, ql::MatchingRelaxation::Mode::Integral);
      ASSERT_EQ(integral.feasible, expected.feasible);
      EXPECT_FALSE(integral.fractional);
      if (expected.feasible) { EXPECT_EQ(integral.weight, expected.weight); }
      auto relaxed = relaxation.solve(fix, &rcFractional, ql::MatchingRelaxation::Mode::AllowFractional);
      if (relaxed.fractional) {
        ++fractional;
        if (expected.feasible) { EXPECT_LE(relaxed.weight, expected.weight); }
      } else {
        ASSERT_EQ(relaxed.feasible, expected.feasible);
        if (expected.feasible) { EXPECT_EQ(relaxed.weight, expected.weight); }
      }
      ASSERT_EQ(r.feasible, expected.feasible) << "graph " << graph << " round " << round;
      if (!r.feasible) continue;
      ++feasible;
      EXPECT_EQ(r.weight, expected.weight);
      expectConsistent(n, edges, allowed, forced, r);
      const std::vector<std::vector<int>> all = matchingsWith(n, edges, allowed, forced);
      for (const auto& mm : all) {
        int64_t w = 0, sum = 0;
        for (int id : mm) {
          w += edges[id].weight;
          ASSERT_GE(rc[id], 0) << "an edge of a matching under the fixings is marked unusable";
          sum += rc[id];
        }
        EXPECT_GE(w, r.weight + (sum + 3) / 4);
      }
    }
  }
  EXPECT_GT(feasible, 300);
  EXPECT_GT(solves - feasible, 300);
  EXPECT_GT(fractional, 0); // rare on graphs this small; WarmFractionalMatchingIsExactWhenItAnswers checks many
}

TEST(Matching, WarmFractionalMatchingIsExactWhenItAnswers) {
  // One warm matching per graph, solved under a sequence of random usable sets (and now and then from a saved
  // state): when it answers Integral the matching is optimal (brute force) and its reduced costs bound every
  // matching; Infeasible only when no perfect matching exists. All three outcomes must occur.
  std::mt19937 rng(8642);
  int integral = 0, infeasible = 0, odd = 0;
  for (int graph = 0; graph < 250; ++graph) {
    const int n = 2 * std::uniform_int_distribution<int>(1, 5)(rng);
    const int m = std::uniform_int_distribution<int>(n, 4 * n)(rng);
    auto edges = randomEdges(rng, n, m, graph % 2 ? 5 : 90);
    ql::WarmFractionalMatching warm(n, edges);
    ql::WarmFractionalMatching::Snapshot saved;
    bool haveSaved = false;
    for (int round = 0; round < 12; ++round) {
      std::vector<char> usable(m, 1);
      for (auto& u : usable) u = std::uniform_int_distribution<int>(0, 4)(rng) != 0;
      if (haveSaved && round % 3 == 0) warm.load(saved);
      MatchingResult r;
      std::vector<int64_t> rc;
      const auto outcome = warm.solve(usable, r, &rc);
      if (round % 4 == 1) warm.save(saved), haveSaved = true;
      const int64_t best = bruteForce(n, edges, usable, {});
      if (outcome == ql::WarmFractionalMatching::Outcome::Infeasible) {
        ++infeasible;
        EXPECT_EQ(best, kNone) << "graph " << graph << " round " << round;
        continue;
      }
      if (outcome == ql::WarmFractionalMatching::Outcome::OddCycle) {
        ++odd;
        // The fractional optimum: a support covering every node once (an edge at 1) or twice (edges at 1/2),
        // whose raised value bounds every perfect matching, as do its reduced costs: 4 w(M) >= weight4 + sum rc.
        ASSERT_TRUE(r.fractional && r.feasible);
        EXPECT_EQ(r.weight, (r.weight4 + 3) / 4);
        std::vector<int> degree(n, 0);
        for (int id : r.edges) {
          ASSERT_TRUE(usable[id]);
          EXPECT_EQ(rc[id], 0) << "a support edge with positive reduced cost";
          ++degree[edges[id].a], ++degree[edges[id].b];
        }
        for (int v = 0; v < n; ++v) EXPECT_TRUE(degree[v] == 1 || degree[v] == 2) << "node " << v;
        if (best != kNone) { EXPECT_LE(r.weight, best); }
        for (const auto& mm : allMatchings(n, edges, usable)) {
          int64_t w = 0, sum = 0;
          for (int id : mm) w += edges[id].weight, sum += rc[id];
          EXPECT_GE(4 * w, r.weight4 + sum) << "graph " << graph << " round " << round;
        }
        continue;
      }
      ++integral;
      ASSERT_NE(best, kNone);
      EXPECT_EQ(r.weight, best) << "graph " << graph << " round " << round;
      expectConsistent(n, edges, usable, {}, r);
      for (const auto& mm : allMatchings(n, edges, usable)) {
        int64_t w = 0, sum = 0;
        for (int id : mm) {
          w += edges[id].weight;
          ASSERT_GE(rc[id], 0);
          sum += rc[id];
        }
        EXPECT_GE(w, r.weight + (sum + 3) / 4);
      }
      for (int id = 0; id < m; ++id)
        if (!usable[id]) {
          EXPECT_EQ(rc[id], -1);
        }
    }
  }
  EXPECT_GT(integral, 1000);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(odd, 20);
}

TEST(Matching, RelaxationStartedFromKeptStatesAgreesWithTheStatelessMatching) {
  // The branch-and-bound's use: remember a solve under a key, start later solves from it. Same weights and
  // feasibility as the stateless matching, on graphs large enough for both the warm answer and LEMON's.
  std::mt19937 rng(97531);
  int64_t solves = 0;
  ql::MatchingRelaxation::Stats total;
  for (int graph = 0; graph < 40; ++graph) {
    const int n = 2 * std::uniform_int_distribution<int>(6, 30)(rng);
    const int m = std::uniform_int_distribution<int>(2 * n, 5 * n)(rng);
    auto edges = randomEdges(rng, n, m, 1000);
    ql::MatchingRelaxation relaxation(n, edges);
    std::vector<std::shared_ptr<const ql::WarmState>> states;
    for (int round = 0; round < 30; ++round) {
      std::vector<char> fix(m, 0);
      for (auto& f : fix) {
        const int r = std::uniform_int_distribution<int>(0, 19)(rng);
        f = r == 0 ? 1 : r <= 3 ? 2 : 0;
      }
      std::vector<char> allowed(m, 1);
      std::vector<int> forced;
      for (int i = 0; i < m; ++i) {
        if (fix[i] == 2) allowed[i] = 0;
        if (fix[i] == 1) forced.push_back(i);
      }
      if (round > 0) relaxation.startFrom(*states[std::uniform_int_distribution<int>(0, round - 1)(rng)]);
      auto r = relaxation.solve(fix, nullptr);
      states.push_back(relaxation.state());
      auto expected = ql::minWeightPerfectMatching(n, edges, &allowed, &forced);
      ++solves;
      ASSERT_EQ(r.feasible, expected.feasible) << "graph " << graph << " round " << round;
      if (!r.feasible) continue;
      EXPECT_EQ(r.weight, expected.weight) << "graph " << graph << " round " << round;
      expectConsistent(n, edges, allowed, forced, r);
    }
    const auto st = relaxation.stats();
    total.warm += st.warm;
    total.integral += st.integral;
  }
  EXPECT_LE(total.warm + total.integral, solves); // forced edges sharing a node are refused before either
  EXPECT_GT(total.warm, 100) << "the warm matching answers most solves";
  EXPECT_GT(total.integral, 5) << "odd cycles send some solves to LEMON";
}

TEST(Matching, ParallelEdgesPickTheLighter) {
  // Nodes 0-1 joined twice; 2-3 joined twice with equal weights: the lower id wins the tie.
  std::vector<MatchingEdge> edges = {{0, 1, 50}, {1, 0, 20}, {2, 3, 7}, {3, 2, 7}, {0, 2, 1}, {1, 3, 1000}};
  auto r = ql::minWeightPerfectMatching(4, edges);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.weight, 27);
  EXPECT_EQ(r.edges, (std::vector<int>{1, 2}));
  // Forbidding the lighter parallel edge makes the heavier one usable.
  std::vector<char> allowed = {1, 0, 1, 1, 1, 1};
  r = ql::minWeightPerfectMatching(4, edges, &allowed);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.weight, 57);
  EXPECT_EQ(r.edges, (std::vector<int>{0, 2}));
  // Forcing the heavier parallel edge is honoured even though its twin is lighter.
  std::vector<int> forced = {0};
  r = ql::minWeightPerfectMatching(4, edges, nullptr, &forced);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.edges, (std::vector<int>{0, 2}));
}

TEST(Matching, ForcedEdgesSharingANodeAreInfeasible) {
  std::vector<MatchingEdge> edges = {{0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {0, 3, 1}};
  std::vector<int> forced = {0, 1};
  EXPECT_FALSE(ql::minWeightPerfectMatching(4, edges, nullptr, &forced).feasible);
  // The same edge forced twice is not a conflict.
  forced = {2, 2};
  auto r = ql::minWeightPerfectMatching(4, edges, nullptr, &forced);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.edges, (std::vector<int>{0, 2}));
  // A forced edge that is also disallowed is infeasible.
  std::vector<char> allowed = {1, 1, 0, 1};
  forced = {2};
  EXPECT_FALSE(ql::minWeightPerfectMatching(4, edges, &allowed, &forced).feasible);
}

TEST(Matching, EmptyAndOddGraphs) {
  auto r = ql::minWeightPerfectMatching(0, {});
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.weight, 0);
  EXPECT_TRUE(r.edges.empty());
  EXPECT_FALSE(ql::minWeightPerfectMatching(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}).feasible);
  EXPECT_FALSE(ql::minWeightPerfectMatching(2, {}).feasible);
}

TEST(Matching, BadEdgesThrowInputError) {
  EXPECT_THROW(ql::minWeightPerfectMatching(2, {{0, 2, 1}}), ql::InputError);
  EXPECT_THROW(ql::minWeightPerfectMatching(2, {{1, 1, 1}}), ql::InputError);
  std::vector<int> forced = {3};
  EXPECT_THROW(ql::minWeightPerfectMatching(2, {{0, 1, 1}}, nullptr, &forced), ql::InputError);
}

TEST(Matching, SameInputGivesSameMatching) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    auto edges = randomEdges(rng, 40, 200, 3); // many ties
    auto r1 = ql::minWeightPerfectMatching(40, edges);
    auto r2 = ql::minWeightPerfectMatching(40, edges);
    EXPECT_EQ(r1.feasible, r2.feasible);
    EXPECT_EQ(r1.edges, r2.edges);
  }
}

TEST(Matching, LargerGraphIsPerfectAndNoWorseThanAPlantedMatching) {
  // 400 nodes: a planted perfect matching of weight 10 per edge plus random heavier and lighter edges.
  std::mt19937 rng(5);
  const int n = 400;
  std::vector<MatchingEdge> edges;
  for (int v = 0; v < n; v += 2) edges.push_back({v, v + 1, 10});
  auto extra = randomEdges(rng, n, 2000, 40);
  edges.insert(edges.end(), extra.begin(), extra.end());
  auto r = ql::minWeightPerfectMatching(n, edges);
  std::vector<char> allowed(edges.size(), 1);
  expectConsistent(n, edges, allowed, {}, r);
  EXPECT_LE(r.weight, 10 * n / 2);
}

} // namespace
