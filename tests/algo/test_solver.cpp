// The solvers of solver.h on synthetic problems: random port graphs with random validity rules as the oracle,
// checked against brute-force enumeration of all perfect matchings.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "algo/error.h"
#include "algo/matching.h"
#include "algo/solver.h"
#include "random_problems.h"

namespace {

using ql::LayoutProblem;
using ql::SelectionCheck;
using ql::SelectionCut;
using ql::SolverMethod;
using ql::SolverOptions;
using ql::SolverResult;
using ql::SolverStatus;
using Selection = std::vector<int>;
using namespace ql::testing;

// Brute-force reference: the optimal energy and all valid optimal selections (ascending), given a validity rule
// and fixings.
struct Reference {
  bool feasible = false;
  int64_t energy = 0;
  std::set<Selection> optima;
};
template <class Valid>
Reference reference(const LayoutProblem& p, const std::vector<Selection>& matchings, const Valid& valid,
                    const Selection& forceIn = {}, const Selection& forceOut = {}) {
  Reference r;
  for (const auto& m : matchings) {
    if (!std::all_of(forceIn.begin(), forceIn.end(), [&](int id) { return contains(m, id); })) continue;
    if (std::any_of(forceOut.begin(), forceOut.end(), [&](int id) { return contains(m, id); })) continue;
    if (!valid(m)) continue;
    int64_t e = energyOf(p, m);
    if (!r.feasible || e < r.energy) {
      r.feasible = true;
      r.energy = e;
      r.optima.clear();
    }
    if (e == r.energy) r.optima.insert(m);
  }
  return r;
}

// Checks a result against the reference: status, energy, and the ties (all of them when fewer than maxTies).
void expectMatchesReference(const SolverResult& res, const Reference& ref, int maxTies, const std::string& what) {
  if (!ref.feasible) {
    EXPECT_EQ(res.status, SolverStatus::Infeasible) << what;
    EXPECT_FALSE(res.failure.empty()) << what;
    return;
  }
  ASSERT_EQ(res.status, SolverStatus::Optimal) << what << ": " << res.failure;
  EXPECT_EQ(res.energy, ref.energy) << what;
  ASSERT_FALSE(res.ties.empty()) << what;
  EXPECT_EQ(res.ties.front(), res.best) << what;
  EXPECT_TRUE(ref.optima.count(res.best)) << what;
  std::set<Selection> ties(res.ties.begin(), res.ties.end());
  EXPECT_EQ(ties.size(), res.ties.size()) << what << ": a tie is reported twice";
  for (const auto& t : res.ties) EXPECT_TRUE(ref.optima.count(t)) << what << ": a tie that is not a valid optimum";
  EXPECT_EQ(int(res.ties.size()), std::min<int>(maxTies, int(ref.optima.size()))) << what;
  EXPECT_TRUE(std::is_sorted(res.ties.begin(), res.ties.end())) << what << ": ties not in ascending order";
  if (res.ties.size() == ref.optima.size()) {
    EXPECT_EQ(res.best, *ref.optima.begin()) << what << ": with every tie found, the best is the least one";
  }
  EXPECT_EQ(res.gap, 0) << what;
  EXPECT_GE(res.validityChecks, res.M) << what;
  EXPECT_GE(res.M, 1) << what;
}

SolverResult solve(const LayoutProblem& p, const ql::SelectionOracle& oracle, SolverOptions o, SolverMethod m) {
  o.method = m;
  return ql::solveLayout(p, oracle, o);
}

TEST(Solver, BranchAndBoundFindsTheBruteForceOptimumAndAllTies) {
  std::mt19937 rng(2024);
  int optimal = 0, infeasible = 0, withTies = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int ports = 2 * int(1 + rng() % 5);
    auto p = randomProblem(rng, ports, int(rng() % (2 * ports + 1)), trial % 5 != 0, trial % 2 ? 3 : 20);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, int(rng() % 6));
    rule.cutMode = trial % 3;
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); });
    SolverOptions o;
    o.maxTies = 1000;
    auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, SolverMethod::BranchAndBound);
    expectMatchesReference(res, ref, o.maxTies, "trial " + std::to_string(trial));
    if (ref.feasible) ++optimal, withTies += ref.optima.size() > 1;
    else ++infeasible;
  }
  EXPECT_GT(optimal, 100);
  EXPECT_GT(infeasible, 20);
  EXPECT_GT(withTies, 30);
}

TEST(Solver, FractionalRelaxationsKeepTheOptimumAndAllTies) {
  // Larger random problems, where relaxations often stop at a fractional optimum (an odd cycle) that a pooled cut
  // rejects: the branch-and-bound branches on the cut without the integral matching. Same optimum and ties as
  // brute force, and such steps must occur.
  std::mt19937 rng(4711);
  int optimal = 0, fractionalSteps = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int ports = 2 * int(5 + rng() % 3);
    auto p = randomProblem(rng, ports, 2 * ports + int(rng() % ports), true, trial % 2 ? 4 : 30);
    auto matchings = allPerfectMatchings(p);
    // Forbidden subsets from the lightest matchings, where the search spends its time.
    std::vector<Selection> lightest = matchings;
    std::stable_sort(lightest.begin(), lightest.end(),
                     [&](const Selection& x, const Selection& y) { return energyOf(p, x) < energyOf(p, y); });
    lightest.resize(std::min<size_t>(lightest.size(), 24));
    auto rule = randomForbidden(rng, lightest, 4 + int(rng() % 12));
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); });
    SolverOptions o;
    o.maxTies = 1000;
    o.recordSteps = true;
    o.maxRecordedSteps = 1 << 20;
    if (trial % 2 == 0) // the cuts known up front, as the overlap pairs are on real meshes
      for (const Selection& f : rule.forbidden) o.initialCuts.push_back({f, {}});
    auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, SolverMethod::BranchAndBound);
    expectMatchesReference(res, ref, o.maxTies, "trial " + std::to_string(trial));
    optimal += ref.feasible;
    for (const auto& st : res.steps)
      if (st.fractional) {
        ++fractionalSteps;
        EXPECT_TRUE(st.fromPool) << "trial " << trial << ": only pooled cuts reject a fractional relaxation";
        EXPECT_GT(st.selection.size(), size_t(ports / 2)) << "trial " << trial << ": a support, not a matching";
      }
  }
  EXPECT_GT(optimal, 250);
  EXPECT_GT(fractionalSteps, 30);
}

TEST(Solver, MaxTiesCapsTheTiesAndKeepsTheOptimum) {
  std::mt19937 rng(77);
  int capped = 0;
  for (int trial = 0; trial < 100; ++trial) {
    auto p = randomProblem(rng, 8, 14, true, 2);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, 2);
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); });
    for (int maxTies : {1, 2, 3}) {
      SolverOptions o;
      o.maxTies = maxTies;
      for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
        auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, m);
        expectMatchesReference(res, ref, maxTies, "trial " + std::to_string(trial) + " " + ql::toString(m));
      }
      capped += int(ref.optima.size()) > maxTies;
    }
  }
  EXPECT_GT(capped, 30);
}

TEST(Solver, GlpkNoGoodMatchesBruteForceWithAndWithoutDefectCuts) {
  std::mt19937 rng(31337);
  int optimal = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int ports = 2 * int(1 + rng() % 5);
    auto p = randomProblem(rng, ports, int(rng() % (2 * ports + 1)), trial % 6 != 0, trial % 2 ? 3 : 50);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, int(rng() % 5));
    rule.cutMode = trial % 3;
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); });
    for (bool defect : {true, false}) {
      SolverOptions o;
      o.maxTies = 1000;
      o.useDefectCuts = defect;
      auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, SolverMethod::GlpkNoGood);
      expectMatchesReference(res, ref, o.maxTies, "trial " + std::to_string(trial) + (defect ? " cuts" : " plain"));
      auto bnb = solve(p, [&](const Selection& s) { return rule.check(s); }, o, SolverMethod::BranchAndBound);
      EXPECT_EQ(bnb.status, res.status);
      EXPECT_EQ(bnb.energy, res.energy);
    }
    optimal += ref.feasible;
  }
  EXPECT_GT(optimal, 50);
}

// A validity rule with no structure (a selection is valid when a hash of it is divisible by 3) and an oracle
// that returns cut-3 forms (S, C): S a few members of the selection, C one candidate outside the selection from
// every valid matching holding all of S. Each cut is checked valid by brute force before it is returned.
struct HashRuleWithCCuts {
  const std::vector<Selection>* matchings = nullptr;
  unsigned salt = 0;
  mutable int cutsWithC = 0;
  bool valid(const Selection& sel) const {
    unsigned h = salt;
    for (int id : sel) h = h * 2654435761u + unsigned(id) + 1;
    return (h >> 7) % 3 == 0;
  }
  SelectionCheck check(const Selection& sel) const {
    SelectionCheck c;
    c.valid = valid(sel);
    if (c.valid) return c;
    // S: the first one or two members of the selection (by a salted order).
    Selection S(sel.begin(), sel.begin() + std::min<size_t>(sel.size(), 1 + salt % 2));
    Selection C;
    for (const auto& m : *matchings) {
      if (!valid(m)) continue;
      if (!std::all_of(S.begin(), S.end(), [&](int id) { return contains(m, id); })) continue;
      for (int id : m)
        if (!contains(sel, id)) {
          C.push_back(id);
          break;
        }
    }
    std::sort(C.begin(), C.end());
    C.erase(std::unique(C.begin(), C.end()), C.end());
    // The cut must hold for every valid selection: none holds all of S and none of C.
    for (const auto& m : *matchings) {
      bool allS = std::all_of(S.begin(), S.end(), [&](int id) { return contains(m, id); });
      bool noC = std::none_of(C.begin(), C.end(), [&](int id) { return contains(m, id); });
      EXPECT_FALSE(valid(m) && allS && noC) << "the test built an invalid cut";
    }
    cutsWithC += !C.empty();
    c.cuts.push_back({S, C});
    return c;
  }
};

TEST(Solver, CutsWithCTermsKeepEveryValidSelection) {
  std::mt19937 rng(8080);
  int withC = 0, optimal = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int ports = 2 * int(2 + rng() % 4);
    auto p = randomProblem(rng, ports, int(ports + rng() % (2 * ports)), true, trial % 2 ? 2 : 30);
    auto matchings = allPerfectMatchings(p);
    HashRuleWithCCuts rule;
    rule.matchings = &matchings;
    rule.salt = unsigned(trial);
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); });
    for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
      SolverOptions o;
      o.maxTies = 1000;
      auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, m);
      expectMatchesReference(res, ref, o.maxTies, "trial " + std::to_string(trial) + " " + ql::toString(m));
    }
    withC += rule.cutsWithC;
    optimal += ref.feasible;
  }
  EXPECT_GT(withC, 100);
  EXPECT_GT(optimal, 50);
}

TEST(Solver, FixingsRestrictTheSearch) {
  std::mt19937 rng(4711);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 150; ++trial) {
    auto p = randomProblem(rng, 8, 12, true, 10);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, 2);
    SolverOptions o;
    o.maxTies = 1000;
    const int n = int(p.candidates.size());
    for (int k = 0, c = int(rng() % 3); k < c; ++k) o.forceIn.push_back(int(rng() % n));
    for (int k = 0, c = int(rng() % 4); k < c; ++k) o.forceOut.push_back(int(rng() % n));
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); }, o.forceIn, o.forceOut);
    for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
      auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, m);
      expectMatchesReference(res, ref, o.maxTies, "trial " + std::to_string(trial) + " " + ql::toString(m));
      for (const auto& t : res.ties) {
        for (int id : o.forceIn) EXPECT_TRUE(contains(t, id));
        for (int id : o.forceOut) EXPECT_FALSE(contains(t, id));
      }
    }
    ref.feasible ? ++feasible : ++infeasible;
  }
  EXPECT_GT(feasible, 30);
  EXPECT_GT(infeasible, 30);
}

// A square of four ports with the two perfect matchings {0, 2} and {1, 3}, plus a diagonal pair {4, 5}.
LayoutProblem square() {
  LayoutProblem p;
  p.numPorts = 4;
  p.candidates = {{0, 1, 10}, {1, 2, 20}, {2, 3, 10}, {3, 0, 20}, {0, 2, 5}, {1, 3, 5}};
  return p;
}

SelectionCheck alwaysValid(const Selection&) { return {true, {}}; }

TEST(Solver, InfeasibleFixingsNameTheFixings) {
  auto p = square();
  for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    SolverOptions o;
    o.forceIn = {0, 1}; // share port 1
    auto res = solve(p, alwaysValid, o, m);
    EXPECT_EQ(res.status, SolverStatus::Infeasible) << ql::toString(m);
    EXPECT_NE(res.failure.find("forceIn {0, 1}"), std::string::npos) << res.failure;
    o.forceIn = {2};
    o.forceOut = {2};
    res = solve(p, alwaysValid, o, m);
    EXPECT_EQ(res.status, SolverStatus::Infeasible);
    EXPECT_NE(res.failure.find("candidate 2"), std::string::npos) << res.failure;
    // Forbidding every candidate at port 0 leaves no perfect matching.
    o.forceIn.clear();
    o.forceOut = {0, 3, 4};
    res = solve(p, alwaysValid, o, m);
    EXPECT_EQ(res.status, SolverStatus::Infeasible);
    EXPECT_NE(res.failure.find("forceOut {0, 3, 4}"), std::string::npos) << res.failure;
  }
}

TEST(Solver, UnknownCandidatesInOptionsThrowInputError) {
  auto p = square();
  SolverOptions o;
  o.forceIn = {6};
  EXPECT_THROW(ql::solveLayout(p, alwaysValid, o), ql::InputError);
  o.forceIn.clear();
  o.forceOut = {-1};
  EXPECT_THROW(ql::solveLayout(p, alwaysValid, o), ql::InputError);
  o.forceOut.clear();
  o.initialCuts = {{{1, 9}, {}}};
  EXPECT_THROW(ql::solveLayout(p, alwaysValid, o), ql::InputError);
  o.initialCuts.clear();
  o.maxTies = 0;
  EXPECT_THROW(ql::solveLayout(p, alwaysValid, o), ql::InputError);
  LayoutProblem bad = p;
  bad.candidates.push_back({2, 7, 1});
  EXPECT_THROW(ql::solveLayout(bad, alwaysValid, {}), ql::InputError);
}

// The complete graph on `ports` ports with weights depending on the pair (many matchings).
LayoutProblem completeGraph(int ports) {
  LayoutProblem p;
  p.numPorts = ports;
  for (int a = 0; a < ports; ++a)
    for (int b = a + 1; b < ports; ++b) p.candidates.push_back({a, b, 1 + (a * 7 + b * 3) % 5});
  return p;
}

TEST(Solver, NodeLimitReturnsTheIncumbentAndTheGap) {
  auto p = completeGraph(6);
  auto matchings = allPerfectMatchings(p);
  int64_t least = energyOf(p, matchings[0]), most = least;
  Selection heaviest = matchings[0];
  for (const auto& m : matchings) {
    least = std::min(least, energyOf(p, m));
    if (energyOf(p, m) > most) most = energyOf(p, m), heaviest = m;
  }
  ASSERT_LT(least, most);
  // Only the heaviest matching is valid; it is also the incumbent.
  auto oracle = [&](const Selection& s) { return SelectionCheck{s == heaviest, {}}; };
  SolverOptions o;
  o.incumbent = heaviest;
  o.nodeLimit = 1;
  auto res = solve(p, oracle, o, SolverMethod::BranchAndBound);
  EXPECT_EQ(res.status, SolverStatus::LimitReached);
  EXPECT_EQ(res.best, heaviest);
  EXPECT_EQ(res.energy, most);
  EXPECT_EQ(res.nodes, 1);
  // After the root, the least open bound lies between the least matching weight and the least weight of the
  // other matchings (every one of them is still open).
  const Selection root = ql::minWeightPerfectMatching(p.numPorts, p.candidates).edges;
  int64_t second = most;
  for (const auto& m : matchings)
    if (m != root) second = std::min(second, energyOf(p, m));
  EXPECT_LE(res.gap, most - least);
  EXPECT_GE(res.gap, most - second);
  EXPECT_FALSE(res.failure.empty());
  // The same limit in the GLPK loop: one BIP solve whose optimum is the least matching weight.
  res = solve(p, oracle, o, SolverMethod::GlpkNoGood);
  EXPECT_EQ(res.status, SolverStatus::LimitReached);
  EXPECT_EQ(res.best, heaviest);
  EXPECT_EQ(res.gap, most - least);
  // Without a node limit, the incumbent is proven optimal.
  o.nodeLimit = -1;
  for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    res = solve(p, oracle, o, m);
    EXPECT_EQ(res.status, SolverStatus::Optimal) << ql::toString(m);
    EXPECT_EQ(res.best, heaviest);
    EXPECT_EQ(res.energy, most);
  }
  // Without an incumbent a node limit gives no selection.
  o.incumbent.clear();
  o.nodeLimit = 3;
  res = solve(p, oracle, o, SolverMethod::BranchAndBound);
  EXPECT_EQ(res.status, SolverStatus::LimitReached);
  EXPECT_TRUE(res.best.empty());
  EXPECT_EQ(res.nodes, 3);
}

TEST(Solver, IncumbentPrunesButTheOptimumIsStillFound) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 60; ++trial) {
    auto p = randomProblem(rng, 8, 14, true, 20);
    auto matchings = allPerfectMatchings(p);
    auto rule = randomForbidden(rng, matchings, 3);
    auto ref = reference(p, matchings, [&](const Selection& s) { return rule.valid(s); });
    if (!ref.feasible) continue;
    // The heaviest valid selection as the incumbent.
    const Selection inc = heaviestValid(p, matchings, rule);
    SolverOptions o;
    o.maxTies = 1000;
    o.incumbent = inc;
    for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
      auto res = solve(p, [&](const Selection& s) { return rule.check(s); }, o, m);
      ASSERT_EQ(res.status, SolverStatus::Optimal);
      EXPECT_EQ(res.energy, ref.energy) << "trial " << trial;
      EXPECT_TRUE(ref.optima.count(res.best));
    }
  }
}

TEST(Solver, PooledCutsRejectSelectionsWithoutTheOracle) {
  // An initial cut forbids the two diagonals together: the cheapest matching {4, 5} is rejected by the pool and
  // never shown to the oracle.
  auto p = square();
  SolverOptions o;
  o.initialCuts = {{{4, 5}, {}}};
  o.recordSteps = true;
  for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    std::vector<Selection> asked;
    auto oracle = [&](const Selection& s) {
      asked.push_back(s);
      return SelectionCheck{true, {}};
    };
    auto res = solve(p, oracle, o, m);
    ASSERT_EQ(res.status, SolverStatus::Optimal);
    EXPECT_EQ(res.energy, 20); // {0, 2}
    EXPECT_EQ(res.best, (Selection{0, 2}));
    for (const auto& s : asked) EXPECT_NE(s, (Selection{4, 5})) << ql::toString(m);
    EXPECT_EQ(res.cutPool.size(), 1u);
    if (m == SolverMethod::BranchAndBound) {
      ASSERT_FALSE(res.steps.empty());
      EXPECT_TRUE(res.steps[0].fromPool);
      EXPECT_EQ(res.steps[0].selection, (Selection{4, 5}));
      EXPECT_EQ(res.steps[0].bound, 10);
    }
  }
}

TEST(Solver, PropagationSettlesForcedChainsBeforeAnyRelaxation) {
  // Ports 0..5. Forcing e0 = (0,1) in and the cut "not e0 and e1 together" leave port 2 only e3 = (2,4); then
  // port 4 loses e2 = (4,5) and port 5 keeps only e4 = (3,5). Propagation settles all of it, so the first and
  // only relaxation after the check of the user's fixings is the optimum {e0, e3, e4}; without it the cheapest
  // matching with e0, {e0, e1, e2}, would come first and be rejected by the pool.
  LayoutProblem p;
  p.numPorts = 6;
  p.candidates = {{0, 1, 1}, {2, 3, 1}, {4, 5, 1}, {2, 4, 5}, {3, 5, 5}, {0, 2, 1}};
  SolverOptions o;
  o.forceIn = {0};
  o.initialCuts = {{{0, 1}, {}}};
  o.recordSteps = true;
  o.improveEvery = 0;
  auto valid = [](const Selection&) { return SelectionCheck{true, {}}; };
  auto res = ql::solveLayout(p, valid, o);
  ASSERT_EQ(res.status, SolverStatus::Optimal);
  EXPECT_EQ(res.best, (Selection{0, 3, 4}));
  EXPECT_EQ(res.energy, 11);
  EXPECT_EQ(res.relaxations, 2); // the fixings' own check (a perfect matching exists), then the root
  ASSERT_EQ(res.steps.size(), 1u);
  EXPECT_FALSE(res.steps[0].fromPool);

  // One more cut, "not e3 and e4 together", leaves nothing: found by propagation alone, with no root relaxation.
  o.initialCuts.push_back({{3, 4}, {}});
  auto none = ql::solveLayout(p, valid, o);
  EXPECT_EQ(none.status, SolverStatus::Infeasible) << none.failure;
  EXPECT_EQ(none.relaxations, 1); // the fixings' own check only
  EXPECT_TRUE(none.steps.empty());
}

TEST(Solver, OracleCutsAreReusedFromThePool) {
  // Forbidding candidate x alone: once the oracle reported {x}, every later matching with x is rejected by the pool.
  auto p = completeGraph(8);
  const int x = ql::minWeightPerfectMatching(p.numPorts, p.candidates).edges.front(); // in the root matching
  int withX = 0;
  auto oracle = [&](const Selection& s) {
    if (contains(s, x)) {
      ++withX;
      return SelectionCheck{false, {{{x}, {}}}};
    }
    return SelectionCheck{true, {}};
  };
  SolverOptions o;
  o.maxTies = 1000;
  auto res = solve(p, oracle, o, SolverMethod::BranchAndBound);
  ASSERT_EQ(res.status, SolverStatus::Optimal);
  EXPECT_LE(withX, 1);
  EXPECT_FALSE(contains(res.best, x));
  ASSERT_EQ(res.cutPool.size(), 1u);
  EXPECT_EQ(res.cutPool[0], (SelectionCut{{x}, {}}));
}

TEST(Solver, CancelStopsWithin50Milliseconds) {
  auto p = completeGraph(12); // 10395 perfect matchings
  auto never = [](const Selection&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return SelectionCheck{false, {}};
  };
  for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    std::atomic<bool> cancel{false};
    SolverOptions o;
    o.method = m;
    SolverResult res;
    bool endedEarly = false;
    const double ms = cancelLatencyMs(p, never, o, cancel, 40, res, endedEarly);
    EXPECT_FALSE(endedEarly) << "the solve ended before the cancel";
    EXPECT_LT(ms, 50.0) << ql::toString(m);
    EXPECT_EQ(res.status, SolverStatus::Cancelled) << ql::toString(m);
    EXPECT_GT(res.validityChecks, 0);
  }
}

TEST(Solver, MemoryLimitStopsTheTreeAtTheSameNodeEveryTime) {
  // 135135 perfect matchings, none valid and no cuts: the open nodes pile up until the limit of 1 MB.
  auto p = completeGraph(14);
  auto never = [](const Selection&) { return SelectionCheck{false, {}}; };
  SolverOptions o;
  o.memoryLimitMB = 1;
  std::vector<ql::MatchingEdge> negated = p.candidates;
  for (auto& e : negated) e.weight = -e.weight;
  const Selection heaviest = ql::minWeightPerfectMatching(p.numPorts, negated).edges;
  o.incumbent = heaviest; // valid by fiat and prunes nothing: the limit returns it with its gap
  auto res = solve(p, never, o, SolverMethod::BranchAndBound);
  EXPECT_EQ(res.status, SolverStatus::LimitReached);
  EXPECT_NE(res.failure.find("memory limit of 1 MB"), std::string::npos) << res.failure;
  EXPECT_GT(res.nodes, 100);
  EXPECT_LT(res.nodes, 135135);
  EXPECT_EQ(res.best, heaviest);
  EXPECT_GT(res.gap, 0);
  // Counted from sizes, not measured: the same node every time.
  auto again = solve(p, never, o, SolverMethod::BranchAndBound);
  EXPECT_EQ(again.nodes, res.nodes);
  // Twice the memory holds more nodes.
  o.memoryLimitMB = 2;
  EXPECT_GT(solve(p, never, o, SolverMethod::BranchAndBound).nodes, res.nodes);
  o.memoryLimitMB = -2;
  EXPECT_THROW(solve(p, never, o, SolverMethod::BranchAndBound), ql::InputError);
}

TEST(Solver, TimeLimitStopsTheSearch) {
  auto p = completeGraph(12);
  auto never = [](const Selection&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return SelectionCheck{false, {}};
  };
  for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    SolverOptions o;
    o.timeLimitSeconds = 0.05;
    auto t0 = std::chrono::steady_clock::now();
    auto res = solve(p, never, o, m);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(res.status, SolverStatus::LimitReached) << ql::toString(m);
    EXPECT_LT(ms, 100.0);
    EXPECT_NE(res.failure.find("time limit"), std::string::npos) << res.failure;
  }
}

TEST(Solver, SameInputGivesSameResult) {
  std::mt19937 rng(5150);
  auto p = randomProblem(rng, 10, 25, true, 3);
  auto matchings = allPerfectMatchings(p);
  auto rule = randomForbidden(rng, matchings, 8);
  for (auto m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    SolverOptions o;
    o.recordSteps = true;
    o.maxTies = 5;
    auto r1 = solve(p, [&](const Selection& s) { return rule.check(s); }, o, m);
    auto r2 = solve(p, [&](const Selection& s) { return rule.check(s); }, o, m);
    EXPECT_EQ(r1.status, r2.status);
    EXPECT_EQ(r1.best, r2.best);
    EXPECT_EQ(r1.ties, r2.ties);
    EXPECT_EQ(r1.nodes, r2.nodes);
    EXPECT_EQ(r1.relaxations, r2.relaxations);
    EXPECT_EQ(r1.validityChecks, r2.validityChecks);
    EXPECT_EQ(r1.M, r2.M);
    EXPECT_EQ(r1.cutPool, r2.cutPool);
    ASSERT_EQ(r1.steps.size(), r2.steps.size());
    for (size_t i = 0; i < r1.steps.size(); ++i) EXPECT_EQ(r1.steps[i].selection, r2.steps[i].selection);
    EXPECT_GT(r1.steps.size(), 1u);
  }
}

TEST(Solver, SolvesInParallelThreadsGiveTheSameResults) {
  // GLPK keeps a per-thread environment that each GLPK solve frees at its end: concurrent solves must not disturb
  // each other.
  std::mt19937 rng(626);
  std::vector<LayoutProblem> problems;
  std::vector<ForbiddenSubsets> rules;
  for (int k = 0; k < 16; ++k) {
    problems.push_back(randomProblem(rng, 10, 20, true, 5));
    rules.push_back(randomForbidden(rng, allPerfectMatchings(problems.back()), 4));
  }
  auto runAll = [&](SolverMethod m, std::vector<SolverResult>& out) {
    for (size_t k = 0; k < problems.size(); ++k) {
      SolverOptions o;
      o.method = m;
      out.push_back(ql::solveLayout(problems[k], [&](const Selection& s) { return rules[k].check(s); }, o));
    }
  };
  std::vector<SolverResult> serialBnb, serialGlpk, parallelBnb, parallelGlpk, parallelGlpk2;
  runAll(SolverMethod::BranchAndBound, serialBnb);
  runAll(SolverMethod::GlpkNoGood, serialGlpk);
  std::thread a([&] { runAll(SolverMethod::GlpkNoGood, parallelGlpk); });
  std::thread b([&] { runAll(SolverMethod::GlpkNoGood, parallelGlpk2); });
  std::thread c([&] { runAll(SolverMethod::BranchAndBound, parallelBnb); });
  a.join();
  b.join();
  c.join();
  for (size_t k = 0; k < problems.size(); ++k) {
    EXPECT_EQ(parallelBnb[k].best, serialBnb[k].best);
    EXPECT_EQ(parallelGlpk[k].status, serialGlpk[k].status);
    EXPECT_EQ(parallelGlpk[k].energy, serialGlpk[k].energy);
    EXPECT_EQ(parallelGlpk2[k].energy, serialGlpk[k].energy);
    EXPECT_EQ(serialGlpk[k].energy, serialBnb[k].energy);
  }
}

TEST(Solver, ProgressIsReportedAndStepsAreCapped) {
  auto p = completeGraph(10);
  auto matchings = allPerfectMatchings(p);
  int64_t most = 0;
  for (const auto& m : matchings) most = std::max(most, energyOf(p, m));
  std::set<Selection> validSet;
  for (const auto& m : matchings)
    if (energyOf(p, m) == most) validSet.insert(m);
  auto oracle = [&](const Selection& s) { return SelectionCheck{validSet.count(s) > 0, {}}; };
  SolverOptions o;
  int calls = 0;
  ql::SolverProgress last;
  o.progress = [&](const ql::SolverProgress& pr) {
    ++calls;
    last = pr;
  };
  o.recordSteps = true;
  o.maxRecordedSteps = 7;
  auto res = solve(p, oracle, o, SolverMethod::BranchAndBound);
  ASSERT_EQ(res.status, SolverStatus::Optimal);
  EXPECT_GE(calls, 1);
  EXPECT_TRUE(last.hasIncumbent);
  EXPECT_EQ(last.incumbent, res.energy);
  EXPECT_EQ(res.steps.size(), 7u);
  EXPECT_GT(res.validityChecks, 7);
}

TEST(Solver, MethodAndStatusNames) {
  EXPECT_STREQ(ql::toString(SolverMethod::BranchAndBound), "bnb");
  EXPECT_STREQ(ql::toString(SolverMethod::GlpkNoGood), "glpk-nogood");
  EXPECT_STREQ(ql::toString(SolverStatus::Optimal), "optimal");
  EXPECT_STREQ(ql::toString(SolverStatus::LimitReached), "limit");
  EXPECT_STREQ(ql::toString(SolverStatus::Cancelled), "cancelled");
  EXPECT_STREQ(ql::toString(SolverStatus::Infeasible), "infeasible");
}

// Runs glpsol on an LP file and returns the optimal objective it reports ("Objective:  obj = N (MINimum)" after
// "Status: INTEGER OPTIMAL"), or "" when it finds no optimum.
std::string glpsolObjective(const std::string& lpPath) {
  std::string outPath = lpPath + ".sol";
  std::remove(outPath.c_str());
  std::string cmd = "glpsol --lp '" + lpPath + "' -o '" + outPath + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return "";
  std::ifstream in(outPath);
  std::string line;
  bool optimal = false;
  while (std::getline(in, line)) {
    if (line.rfind("Status:", 0) == 0) optimal = line.find("INTEGER OPTIMAL") != std::string::npos;
    auto k = line.find("obj = ");
    if (optimal && line.rfind("Objective:", 0) == 0 && k != std::string::npos) {
      std::string v = line.substr(k + 6);
      return v.substr(0, v.find(' '));
    }
  }
  return "";
}

TEST(Solver, WriteLpIsReadByGlpsolWithTheKnownOptimum) {
  if (std::system("glpsol --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "glpsol (glpk-utils) is not installed";
  auto p = square();
  const std::string dir = testing::TempDir();
  auto write = [&](const std::string& name, const std::vector<SelectionCut>& cuts, const Selection& in,
                   const Selection& out) {
    std::string path = dir + "/ql_solver_" + name + ".lp";
    std::ofstream f(path);
    ql::writeLp(f, p, cuts, in, out);
    return path;
  };
  // Unconstrained: {4, 5} with energy 10.
  EXPECT_EQ(glpsolObjective(write("plain", {}, {}, {})), "10");
  // A cut forbids {4, 5}: {0, 2} with 20.
  EXPECT_EQ(glpsolObjective(write("cut", {{{4, 5}, {}}}, {}, {})), "20");
  // A C-cut "4 needs 1": x4 - x1 <= 0 excludes {4, 5}, so {0, 2}.
  EXPECT_EQ(glpsolObjective(write("ccut", {{{4}, {1}}}, {}, {})), "20");
  // Fixing candidate 1 in: {1, 3} with 40.
  EXPECT_EQ(glpsolObjective(write("fixed", {}, {1}, {})), "40");
  // Contradicting fixings: no solution.
  EXPECT_EQ(glpsolObjective(write("contradiction", {}, {1}, {1})), "");
  // The file's structure.
  std::ostringstream text;
  ql::writeLp(text, p, {{{4, 5}, {}}}, {1}, {2});
  const std::string lp = text.str();
  EXPECT_NE(lp.find("Minimize"), std::string::npos);
  EXPECT_NE(lp.find("p0: x0 + x3 + x4 = 1"), std::string::npos) << lp;
  EXPECT_NE(lp.find("c0: x4 + x5 <= 1"), std::string::npos) << lp;
  EXPECT_NE(lp.find(" x1 = 1\n"), std::string::npos) << lp;
  EXPECT_NE(lp.find(" x2 = 0\n"), std::string::npos) << lp;
  EXPECT_NE(lp.find("End"), std::string::npos);
}

TEST(Solver, WriteLpOfARandomProblemHasTheMatchingOptimum) {
  if (std::system("glpsol --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "glpsol (glpk-utils) is not installed";
  std::mt19937 rng(3);
  auto p = randomProblem(rng, 30, 120, true, 1000);
  auto res = solve(p, alwaysValid, {}, SolverMethod::BranchAndBound);
  ASSERT_EQ(res.status, SolverStatus::Optimal);
  std::string path = testing::TempDir() + "/ql_solver_random.lp";
  {
    std::ofstream f(path);
    ql::writeLp(f, p, {}, {}, {});
  }
  EXPECT_EQ(glpsolObjective(path), std::to_string(res.energy));
}

} // namespace
