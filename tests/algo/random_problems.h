// Small synthetic instances of the integer program for the solver tests: random port graphs, brute-force
// enumeration of their perfect matchings, and validity rules made of forbidden subsets.
#pragma once
#include <algorithm>
#include <atomic>
#include <functional>
#include <chrono>
#include <thread>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "algo/solve/solver.h"

namespace ql {
namespace testing {

using Selection = std::vector<int>;

// Every perfect matching of the problem (candidate ids ascending), by recursion on the lowest free port.
inline std::vector<Selection> allPerfectMatchings(const ql::LayoutProblem& p) {
  std::vector<Selection> out;
  std::vector<char> used(p.numPorts, 0);
  Selection cur;
  struct Rec {
    const ql::LayoutProblem& p;
    std::vector<char>& used;
    Selection& cur;
    std::vector<Selection>& out;
    void go() {
      int v = 0;
      while (v < p.numPorts && used[v]) ++v;
      if (v == p.numPorts) {
        Selection s = cur;
        std::sort(s.begin(), s.end());
        out.push_back(s);
        return;
      }
      for (int id = 0; id < int(p.candidates.size()); ++id) {
        const auto& c = p.candidates[id];
        int u = c.a == v ? c.b : c.b == v ? c.a : -1;
        if (u < 0 || used[u]) continue;
        used[v] = used[u] = 1;
        cur.push_back(id);
        go();
        cur.pop_back();
        used[v] = used[u] = 0;
      }
    }
  } rec{p, used, cur, out};
  rec.go();
  return out;
}

inline int64_t energyOf(const ql::LayoutProblem& p, const Selection& s) {
  int64_t e = 0;
  for (int id : s) e += p.candidates[id].weight;
  return e;
}

inline bool contains(const Selection& sel, int id) { return std::binary_search(sel.begin(), sel.end(), id); }

// A random problem: a planted perfect matching (sometimes) plus random candidates, small weights (many ties).
inline ql::LayoutProblem randomProblem(std::mt19937& rng, int ports, int extra, bool planted, int maxWeight) {
  ql::LayoutProblem p;
  p.numPorts = ports;
  std::uniform_int_distribution<int64_t> w(1, maxWeight);
  if (planted) {
    std::vector<int> perm(ports);
    for (int i = 0; i < ports; ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int i = 0; i + 1 < ports; i += 2) p.candidates.push_back({perm[i], perm[i + 1], w(rng)});
  }
  std::uniform_int_distribution<int> port(0, ports - 1);
  while (int(p.candidates.size()) < (planted ? ports / 2 : 0) + extra) {
    int a = port(rng), b = port(rng);
    if (a != b) p.candidates.push_back({a, b, w(rng)});
  }
  // Shuffle the candidate order so that the planted matching is not candidates 0..k-1.
  std::shuffle(p.candidates.begin(), p.candidates.end(), rng);
  return p;
}

// A validity rule: a selection is invalid when it holds a forbidden subset; the oracle reports the subsets it
// holds as cuts (cutMode 0), only the first (1), or none at all (2: the solver must fall back to a no-good).
struct ForbiddenSubsets {
  std::vector<Selection> forbidden;
  int cutMode = 0;
  bool valid(const Selection& sel) const {
    for (const auto& f : forbidden)
      if (std::all_of(f.begin(), f.end(), [&](int id) { return contains(sel, id); })) return false;
    return true;
  }
  ql::SelectionCheck check(const Selection& sel) const {
    ql::SelectionCheck c;
    c.valid = true;
    for (const auto& f : forbidden)
      if (std::all_of(f.begin(), f.end(), [&](int id) { return contains(sel, id); })) {
        c.valid = false;
        if (cutMode == 0 || (cutMode == 1 && c.cuts.empty())) c.cuts.push_back({f, {}});
      }
    return c;
  }
};

// Forbidden subsets drawn from the problem's perfect matchings (so that they do hit), 1 to 3 members each.
inline ForbiddenSubsets randomForbidden(std::mt19937& rng, const std::vector<Selection>& matchings, int count) {
  ForbiddenSubsets f;
  if (matchings.empty()) return f;
  for (int k = 0; k < count; ++k) {
    Selection m = matchings[rng() % matchings.size()];
    std::shuffle(m.begin(), m.end(), rng);
    int size = 1 + int(rng() % std::min<size_t>(3, m.size()));
    Selection s(m.begin(), m.begin() + size);
    std::sort(s.begin(), s.end());
    f.forbidden.push_back(s);
  }
  return f;
}

// The valid selection of greatest energy (the first such), empty when none is valid.
inline Selection heaviestValid(const ql::LayoutProblem& p, const std::vector<Selection>& matchings,
                               const ForbiddenSubsets& rule) {
  Selection best;
  for (const auto& m : matchings)
    if (rule.valid(m) && (best.empty() || energyOf(p, m) > energyOf(p, best))) best = m;
  return best;
}

// Solves on a thread, sets `cancel` after `afterMs` milliseconds, and returns how long the solve took to end after
// the cancel (it is waited for 5 s at most, then joined); `endedEarly` says whether it ended before the cancel.
inline double cancelLatencyMs(const ql::LayoutProblem& p, const ql::SelectionOracle& oracle, ql::SolverOptions o,
                              std::atomic<bool>& cancel, int afterMs, ql::SolverResult& res, bool& endedEarly,
                              const std::function<bool()>& ready = {}) {
  o.cancel = &cancel;
  std::atomic<bool> done{false};
  std::thread worker([&] {
    res = ql::solveLayout(p, oracle, o);
    done = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(afterMs));
  // On a loaded machine the solve may not have reached the state the test cancels in yet: wait for it.
  for (int i = 0; ready && !ready() && !done.load() && i < 5000; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  endedEarly = done.load();
  auto t0 = std::chrono::steady_clock::now();
  cancel = true;
  while (!done.load() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  worker.join();
  return ms;
}

// Solves with the given method.
inline ql::SolverResult solve(const ql::LayoutProblem& p, const ql::SelectionOracle& oracle, ql::SolverOptions o,
                              ql::SolverMethod m) {
  o.method = m;
  return ql::solveLayout(p, oracle, o);
}

// A square of four ports with the two perfect matchings {0, 2} and {1, 3}, plus a diagonal pair {4, 5}.
inline ql::LayoutProblem square() {
  ql::LayoutProblem p;
  p.numPorts = 4;
  p.candidates = {{0, 1, 10}, {1, 2, 20}, {2, 3, 10}, {3, 0, 20}, {0, 2, 5}, {1, 3, 5}};
  return p;
}

// Brute-force reference: the optimal energy and all valid optimal selections (ascending), given a validity rule
// and fixings.
struct Reference {
  bool feasible = false;
  int64_t energy = 0;
  std::set<Selection> optima;
};
template <class Valid>
Reference reference(const ql::LayoutProblem& p, const std::vector<Selection>& matchings, const Valid& valid,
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

// An oracle that accepts every selection.
inline ql::SelectionCheck alwaysValid(const Selection&) { return {true, {}}; }

// Ports 0..n-1 (n even) with every pair a candidate: the start pairs (0,1), (2,3), ... (weight 10 each), the
// ring's other pairs (1,2), ..., (n-1,0) (weight 5 each) and every other pair (weight 1). Only the start and the
// ring's other matching (`better`) are meant to be valid; many invalid matchings are cheaper than both, so a
// search needs many nodes to get past them to the better one.
struct HiddenExchange {
  LayoutProblem p;
  Selection start, better; // ascending
};
inline HiddenExchange hiddenExchange(int ports) {
  HiddenExchange h;
  h.p.numPorts = ports;
  for (int a = 0; a < ports; ++a)
    for (int b = a + 1; b < ports; ++b) {
      const bool startPair = a % 2 == 0 && b == a + 1;
      const bool ringPair = (a % 2 == 1 && b == a + 1) || (a == 0 && b == ports - 1);
      if (startPair) h.start.push_back(int(h.p.candidates.size()));
      if (ringPair) h.better.push_back(int(h.p.candidates.size()));
      h.p.candidates.push_back({a, b, startPair ? 10 : ringPair ? 5 : 1});
    }
  return h;
}

} // namespace testing
} // namespace ql
