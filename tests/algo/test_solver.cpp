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

#include "algo/core/error.h"
#include "algo/solve/matching.h"
#include "algo/solve/solver.h"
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
  o.maxTies = 1;
  for (int escalations : {-2, ql::kMaxSearchEscalations + 1}) {
    o.searchEscalations = escalations;
    try {
      ql::solveLayout(p, alwaysValid, o);
      ADD_FAILURE() << "searchEscalations " << escalations << " accepted";
    } catch (const ql::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("searchEscalations: " + std::to_string(escalations)), std::string::npos)
          << e.what();
    }
  }
  for (int escalations : {-1, 0, ql::kMaxSearchEscalations}) {
    o.searchEscalations = escalations;
    EXPECT_EQ(ql::solveLayout(p, alwaysValid, o).status, ql::SolverStatus::Optimal) << escalations;
  }
  o.searchEscalations = -1;
  LayoutProblem bad = p;
  bad.candidates.push_back({2, 7, 1});
  EXPECT_THROW(ql::solveLayout(bad, alwaysValid, {}), ql::InputError);
}

} // namespace
