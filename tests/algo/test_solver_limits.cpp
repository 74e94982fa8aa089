// The solvers of solver.h on synthetic problems: limits, cancel, memory, determinism, progress and the LP file.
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
  // ... and on any number of threads (their scratch is counted per batch entry, not per thread).
  o.threads = 3;
  EXPECT_EQ(solve(p, never, o, SolverMethod::BranchAndBound).nodes, res.nodes);
  o.threads = 1;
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

TEST(Solver, BatchesAskTheOracleOneMatchingAtATime) {
  // Every matching is invalid and refuted only by a no-good of its own, so most entries of a batch would need the
  // oracle: only the first of them is asked, the others wait for the next batch, whatever the threads.
  auto p = completeGraph(10);
  std::atomic<int> inFlight{0}, most{0};
  auto noGood = [&](const Selection& s) {
    const int now = ++inFlight;
    int seen = most.load();
    while (now > seen && !most.compare_exchange_weak(seen, now)) {
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    --inFlight;
    SelectionCheck c{false, {}};
    c.cuts.push_back(SelectionCut{s, {}});
    return c;
  };
  SolverOptions o;
  o.nodeLimit = 400;
  o.improveEvery = 0;
  o.batchNodes = 8;
  o.threads = 4;
  auto res = solve(p, noGood, o, SolverMethod::BranchAndBound);
  EXPECT_EQ(res.status, SolverStatus::LimitReached) << res.failure;
  EXPECT_GT(res.validityChecks, 20);
  EXPECT_EQ(most.load(), 1) << "the oracle was asked about two matchings of one batch at once";
  EXPECT_LE(res.validityChecks, res.nodes);
}
