// WarmFractionalMatching: shortest augmenting paths on the bipartite double cover, repaired between solves.
#include "algo/solve/matching_warm.h"

#include <algorithm>
#include <climits>
#include <functional>
#include <utility>

#include "algo/core/error.h"

namespace ql {

WarmFractionalMatching::WarmFractionalMatching(int numNodes, const std::vector<MatchingEdge>& edges)
    : n_(numNodes), edges_(edges) {
  Incidence inc = incidenceOf(n_, edges);
  adjStart_ = std::move(inc.start);
  adj_ = std::move(inc.adj);
  adjOther_.resize(adj_.size());
  adjWeight_.resize(adj_.size());
  for (int v = 0; v < n_; ++v)
    for (int k = adjStart_[v]; k < adjStart_[v + 1]; ++k) {
      adjOther_[k] = other(adj_[k], v);
      adjWeight_[k] = edges_[adj_[k]].weight;
    }
  matchLeft_.assign(n_, -1);
  matchRight_.assign(n_, -1);
  potLeft_.assign(n_, 0);
  potRight_.assign(n_, 0);
  distLeft_.assign(n_, 0);
  distRight_.assign(n_, 0);
  predRight_.assign(n_, -1);
  stampRight_.assign(n_, 0);
  doneRight_.assign(n_, 0);
}

void WarmFractionalMatching::unmatchLeft(int left) {
  const int e = matchLeft_[left];
  if (e < 0) return;
  matchRight_[other(e, left)] = -1;
  matchLeft_[left] = -1;
}

bool WarmFractionalMatching::augment(int source, const std::vector<char>& usable) {
  ++augmentations_;
  if (++stamp_ == INT_MAX) {
    std::fill(stampRight_.begin(), stampRight_.end(), 0);
    std::fill(doneRight_.begin(), doneRight_.end(), 0);
    stamp_ = 1;
  }
  seenLeft_.clear();
  seenRight_.clear();
  // Right nodes by tentative distance; a popped entry is final when its distance is still current.
  using Entry = std::pair<int64_t, int>;
  std::vector<Entry>& heap = heap_;
  heap.clear();
  const auto later = std::greater<Entry>();
  auto scan = [&](int left, int64_t d) {
    distLeft_[left] = d;
    seenLeft_.push_back(left);
    const int matched = matchLeft_[left];
    const int64_t base = d - potLeft_[left];
    for (int k = adjStart_[left], end = adjStart_[left + 1]; k < end; ++k) {
      const int e = adj_[k];
      if (!usable[e] || e == matched) continue;
      const int right = adjOther_[k];
      const int64_t nd = base + adjWeight_[k] - potRight_[right]; // d + the arc's reduced cost
      QL_ASSERT(nd >= d, "warm matching: negative reduced cost on edge " + std::to_string(e));
      if (stampRight_[right] != stamp_) {
        stampRight_[right] = stamp_;
        seenRight_.push_back(right);
      } else if (distRight_[right] <= nd) {
        continue;
      }
      distRight_[right] = nd;
      predRight_[right] = e;
      heap.emplace_back(nd, right);
      std::push_heap(heap.begin(), heap.end(), later);
    }
  };
  auto done = [&](int right) { return doneRight_[right] == stamp_; };
  scan(source, 0);
  int target = -1;
  int64_t reach = 0;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [d, right] = heap.back();
    heap.pop_back();
    if (done(right) || d != distRight_[right]) continue;
    doneRight_[right] = stamp_; // final: later entries for it are stale
    if (matchRight_[right] < 0) {
      target = right;
      reach = d;
      break;
    }
    scan(other(matchRight_[right], right), d);
  }
  if (target < 0) return false;
  // Potentials: every node reached closer than the target moves by (reach - its distance); reduced costs stay
  // >= 0 and the path becomes tight.
  for (int left : seenLeft_)
    if (distLeft_[left] < reach) potLeft_[left] += reach - distLeft_[left];
  for (int right : seenRight_)
    if (done(right) && distRight_[right] < reach) potRight_[right] -= reach - distRight_[right];
  // Flip the path from the target back to the source.
  for (int right = target;;) {
    const int e = predRight_[right];
    const int left = other(e, right);
    const int before = matchLeft_[left];
    matchLeft_[left] = e;
    matchRight_[right] = e;
    if (left == source) break;
    right = other(before, left);
  }
  return true;
}

void WarmFractionalMatching::save(Snapshot& out) const {
  out.matchLeft = matchLeft_;
  out.potLeft = potLeft_;
  out.potRight = potRight_;
}

void WarmFractionalMatching::load(const Snapshot& in) {
  QL_ASSERT(int(in.matchLeft.size()) == n_, "warm matching: snapshot of another graph");
  matchLeft_ = in.matchLeft;
  potLeft_ = in.potLeft;
  potRight_ = in.potRight;
  std::fill(matchRight_.begin(), matchRight_.end(), -1);
  for (int left = 0; left < n_; ++left)
    if (matchLeft_[left] >= 0) matchRight_[other(matchLeft_[left], left)] = matchLeft_[left];
}

void WarmFractionalMatching::reducedCosts(const std::vector<char>& usable, std::vector<int64_t>& rc) const {
  rc.assign(edges_.size(), -1);
  // With y_v = (left + right potential) / 2: rc(uv) = w - y_u - y_v = (arc u->v + arc v->u) / 2.
  for (size_t e = 0; e < edges_.size(); ++e)
    if (usable[e]) rc[e] = 2 * (reduced(int(e), edges_[e].a) + reduced(int(e), edges_[e].b));
}

WarmFractionalMatching::Outcome WarmFractionalMatching::fractionalOptimum(const std::vector<char>& usable,
                                                                          MatchingResult& result,
                                                                          std::vector<int64_t>* reducedCost4,
                                                                          int64_t dual) {
  result = MatchingResult();
  result.feasible = true;
  result.fractional = true;
  // The support: every matched arc's edge (both arcs of a 2-cycle: one edge at 1; a longer cycle: edges at 1/2).
  for (int v = 0; v < n_; ++v) result.edges.push_back(matchLeft_[v]);
  std::sort(result.edges.begin(), result.edges.end());
  result.edges.erase(std::unique(result.edges.begin(), result.edges.end()), result.edges.end());
  std::vector<int64_t> own;
  std::vector<int64_t>& rc = reducedCost4 ? *reducedCost4 : own;
  reducedCosts(usable, rc);
  // The double cover's optimum (the potentials' sum) is twice the fractional one. Each odd cycle's node set C
  // needs an edge out of it in every perfect matching: its dual z_C (4x) is raised, in order of the cycles' least
  // nodes, to the least reduced cost left on an edge out of it, and those edges' reduced costs drop by it; every
  // perfect matching M then has 4 w(M) >= 2 dual + sum z_C + sum_{e in M} rc(e). No usable edge out: no perfect
  // matching.
  int64_t raised = 0;
  std::vector<int>& cycleOf = cycleOf_;
  cycleOf.assign(n_, -1);
  std::vector<int> members;
  for (int start = 0; start < n_; ++start) {
    if (cycleOf[start] != -1) continue;
    members.clear();
    for (int v = start; cycleOf[v] == -1; v = other(matchLeft_[v], v)) {
      cycleOf[v] = start;
      members.push_back(v);
    }
    if (members.size() % 2 == 0) {
      for (int v : members) cycleOf[v] = -2; // even: not an odd set
      continue;
    }
    int64_t least = -1;
    for (int v : members)
      for (int k = adjStart_[v]; k < adjStart_[v + 1]; ++k) {
        const int e = adj_[k];
        if (rc[e] < 0 || cycleOf[other(e, v)] == start) continue;
        if (least < 0 || rc[e] < least) least = rc[e];
      }
    if (least < 0) return Outcome::Infeasible;
    raised += least;
    for (int v : members)
      for (int k = adjStart_[v]; k < adjStart_[v + 1]; ++k) {
        const int e = adj_[k];
        if (rc[e] >= 0 && cycleOf[other(e, v)] != start) rc[e] -= least;
      }
  }
  result.weight4 = 2 * dual + raised;
  result.weight = result.weight4 >= 0 ? (result.weight4 + 3) / 4 : -(-result.weight4 / 4); // ceil(weight4 / 4)
  return Outcome::OddCycle;
}

WarmFractionalMatching::Outcome WarmFractionalMatching::solve(const std::vector<char>& usable, MatchingResult& result,
                                                             std::vector<int64_t>* reducedCost4) {
  const int m = int(edges_.size());
  QL_ASSERT(int(usable.size()) == m, "warm matching: usable flags size");
  result = MatchingResult();
  // Repairs: drop matched arcs that `usable` rules out (or not tight: never after a solve of this graph); a left
  // node with a usable arc below zero reduced cost lowers its potential to the least one and gives up its (then
  // loose) matched arc.
  for (int left = 0; left < n_; ++left) {
    if (matchLeft_[left] >= 0 && (!usable[matchLeft_[left]] || reduced(matchLeft_[left], left) != 0))
      unmatchLeft(left);
    int64_t least = 0;
    for (int k = adjStart_[left]; k < adjStart_[left + 1]; ++k)
      if (usable[adj_[k]]) least = std::min(least, reduced(adj_[k], left));
    if (least < 0) {
      potLeft_[left] += least;
      unmatchLeft(left);
    }
  }
  for (int left = 0; left < n_; ++left)
    if (matchLeft_[left] < 0 && !augment(left, usable)) return Outcome::Infeasible;

  int64_t dual = 0;
  for (int v = 0; v < n_; ++v) dual += potLeft_[v] + potRight_[v];

  // Cycles of the double cover's matching, read as a permutation of the nodes.
  std::vector<char>& onCycle = onCycle_;
  std::vector<int>& cycle = cycle_;
  onCycle.assign(n_, 0);
  for (int start = 0; start < n_; ++start) {
    if (onCycle[start]) continue;
    cycle.clear();
    for (int v = start; !onCycle[v]; v = other(matchLeft_[v], v)) {
      onCycle[v] = 1;
      cycle.push_back(v);
    }
    if (cycle.size() % 2 == 1) return fractionalOptimum(usable, result, reducedCost4, dual);
    // Even: the arcs at positions 0, 2, 4, ... (from the least node) are a matching of the cycle's nodes, as
    // light as the other half (both halves are perfect, so optimality makes them equal); a 2-cycle over two
    // parallel edges keeps the arc of `start`.
    for (size_t i = 0; i < cycle.size(); i += 2) result.edges.push_back(matchLeft_[cycle[i]]);
  }
  std::sort(result.edges.begin(), result.edges.end());
  for (int e : result.edges) result.weight += edges_[e].weight;
  // The double cover's optimum is twice the fractional one; the half taken must reach it.
  QL_ASSERT(2 * result.weight == dual, "warm matching: the rounded matching does not reach the fractional optimum");
  result.feasible = true;
  if (reducedCost4) {
    reducedCosts(usable, *reducedCost4);
    for (int e : result.edges) QL_ASSERT((*reducedCost4)[e] == 0, "warm matching: matched edge with positive reduced cost");
  }
  return Outcome::Integral;
}

} // namespace ql
