// MatchingRelaxation: the warm fractional matching first, then (when asked for the integral optimum) LEMON's weighted
// perfect matching on one fixed graph, fixings applied as weights.
#include "algo/solve/relaxation.h"

#include <algorithm>
#include <string>

#include <lemon/matching.h>
#include <lemon/smart_graph.h>

#include "algo/core/error.h"
#include "algo/solve/matching_warm.h"

namespace ql {

namespace {
using Graph = lemon::SmartGraph;
using WeightMap = Graph::EdgeMap<int64_t>;
using Algorithm = lemon::MaxWeightedPerfectMatching<Graph, WeightMap>;
static_assert(Algorithm::dualScale == 4, "integer duals are scaled by 4");

// Throws InputError for an edge whose ends are out of range or equal; returns numNodes.
int checkedNodeCount(int numNodes, const std::vector<MatchingEdge>& edges) {
  if (numNodes < 0) throw InputError("matching: negative node count " + std::to_string(numNodes));
  for (size_t i = 0; i < edges.size(); ++i) {
    const MatchingEdge& e = edges[i];
    if (e.a < 0 || e.a >= numNodes || e.b < 0 || e.b >= numNodes || e.a == e.b)
      throw InputError("matching edge " + std::to_string(i) + ": bad end nodes " + std::to_string(e.a) + ", " +
                       std::to_string(e.b));
  }
  return numNodes;
}
} // namespace

struct MatchingRelaxation::Impl {
  int numNodes;
  const std::vector<MatchingEdge>& edges;
  Graph graph;
  std::vector<Graph::Node> nodes;
  std::vector<Graph::Edge> gedges;
  WeightMap weight{graph};
  std::unique_ptr<Algorithm> algorithm;
  int64_t big = 0;                   // larger than twice the total |weight|
  bool usable = true;                // big fits comfortably in int64 (else solve() falls back to rebuilding)
  Incidence incidence;               // node -> incident edge ids
  std::vector<int> stamp;            // scratch for blossom membership
  WarmFractionalMatching warm;       // tried first; LEMON runs only when its optimum has an odd cycle
  std::vector<char> usableEdge;      // scratch: the edges the fixings leave usable
  Stats stats;
  // Kept states: a ring of snapshots, and the slot of each key.

  Impl(int n, const std::vector<MatchingEdge>& e) : numNodes(n), edges(e), warm(n, e) {
    int64_t total = 0;
    for (const MatchingEdge& x : e) {
      const int64_t a = x.weight < 0 ? -x.weight : x.weight;
      if (a > (int64_t(1) << 40) || total > (int64_t(1) << 42)) usable = false;
      total += a;
    }
    big = 2 * total + 1;
    if (!usable) return;
    graph.reserveNode(n);
    graph.reserveEdge(int(e.size()));
    nodes.resize(n);
    for (int v = 0; v < n; ++v) nodes[v] = graph.addNode();
    gedges.resize(e.size());
    for (size_t i = 0; i < e.size(); ++i) gedges[i] = graph.addEdge(nodes[e[i].a], nodes[e[i].b]);
    incidence = incidenceOf(n, e);
    stamp.assign(n, -1);
    algorithm = std::make_unique<Algorithm>(graph, weight);
  }
};

MatchingRelaxation::MatchingRelaxation(int numNodes, const std::vector<MatchingEdge>& edges)
    : impl_(std::make_unique<Impl>(checkedNodeCount(numNodes, edges), edges)) {}

MatchingRelaxation::~MatchingRelaxation() = default;

std::shared_ptr<const WarmState> MatchingRelaxation::state() const {
  auto out = std::make_shared<WarmState>();
  impl_->warm.save(*out);
  return out;
}

void MatchingRelaxation::startFrom(const WarmState& state) { impl_->warm.load(state); }

WarmStateRing::WarmStateRing(int numNodes) {
  const size_t perState = 20 * size_t(std::max(1, numNodes));
  capacity_ = std::max<size_t>(16, std::min<size_t>(65536, (size_t(64) << 20) / perState));
}

namespace {
int64_t stateBytes(const WarmState* s) {
  if (!s) return 0;
  return int64_t(sizeof(WarmState) + s->matchLeft.capacity() * sizeof(int) +
                 (s->potLeft.capacity() + s->potRight.capacity()) * sizeof(int64_t));
}
} // namespace

void WarmStateRing::keep(int64_t key, std::shared_ptr<const WarmState> state) {
  size_t slot;
  if (ring_.size() < capacity_) {
    slot = ring_.size();
    ring_.emplace_back();
    ringKey_.push_back(-1);
  } else {
    slot = next_;
    next_ = (next_ + 1) % capacity_;
    slotOf_.erase(ringKey_[slot]);
  }
  bytes_ += stateBytes(state.get()) - stateBytes(ring_[slot].get());
  ring_[slot] = std::move(state);
  ringKey_[slot] = key;
  slotOf_[key] = int(slot);
}

const WarmState* WarmStateRing::find(int64_t key) const {
  auto it = slotOf_.find(key);
  return it == slotOf_.end() ? nullptr : ring_[it->second].get();
}

MatchingRelaxation::Stats MatchingRelaxation::stats() const {
  Stats s = impl_->stats;
  s.augmentations = impl_->warm.augmentations();
  return s;
}

MatchingResult MatchingRelaxation::solve(const std::vector<char>& fixState, std::vector<int64_t>* reducedCost4,
                                         Mode mode) {
  Impl& d = *impl_;
  const int m = int(d.edges.size());
  QL_ASSERT(int(fixState.size()) == m, "fixState size");
  if (!d.usable) {
    std::vector<char> allowed(m, 1);
    std::vector<int> forced;
    for (int i = 0; i < m; ++i) {
      if (fixState[i] == 2) allowed[i] = 0;
      if (fixState[i] == 1) forced.push_back(i);
    }
    return minWeightPerfectMatchingWithDuals(d.numNodes, d.edges, &allowed, &forced, reducedCost4);
  }
  MatchingResult result;
  // Forced edges that share a node can never be honoured (the weights would pick one of them).
  std::vector<char> covered(d.numNodes, 0);
  for (int i = 0; i < m; ++i)
    if (fixState[i] == 1) {
      const MatchingEdge& e = d.edges[i];
      if (covered[e.a] || covered[e.b]) return result;
      covered[e.a] = covered[e.b] = 1;
    }
  if (d.numNodes == 0) {
    result.feasible = true;
    if (reducedCost4) reducedCost4->assign(m, -1);
    return result;
  }
  // The warm fractional matching first; LEMON's integral one when its optimum has an odd cycle.
  d.usableEdge.resize(m);
  for (int i = 0; i < m; ++i) {
    const MatchingEdge& e = d.edges[i];
    d.usableEdge[i] = fixState[i] == 1 || (fixState[i] == 0 && !covered[e.a] && !covered[e.b]);
  }
  if (mode != Mode::Integral) {
    switch (d.warm.solve(d.usableEdge, result, reducedCost4)) {
    case WarmFractionalMatching::Outcome::Integral:
      ++d.stats.warm;
      return result;
    case WarmFractionalMatching::Outcome::Infeasible:
      ++d.stats.warm;
      return MatchingResult();
    case WarmFractionalMatching::Outcome::OddCycle:
      if (mode == Mode::AllowFractional) {
        ++d.stats.fractional;
        return result;
      }
      break;
    }
  }
  ++d.stats.integral;
  result = MatchingResult();
  for (int i = 0; i < m; ++i) {
    const int64_t w = d.edges[i].weight;
    d.weight[d.gedges[i]] = fixState[i] == 2 ? -d.big : fixState[i] == 1 ? d.big - w : -w;
  }
  Algorithm& alg = *d.algorithm;
  if (!alg.run()) return result;
  std::vector<int> chosen;
  int64_t total = 0;
  for (int i = 0; i < m; ++i)
    if (alg.matching(d.gedges[i])) {
      if (fixState[i] == 2) return result; // no matching avoids the forbidden edges
      chosen.push_back(i);
      total += d.edges[i].weight;
    } else if (fixState[i] == 1) {
      return result; // no matching holds every forced edge
    }
  QL_ASSERT(2 * chosen.size() == size_t(d.numNodes), "matching does not cover every node");

  if (reducedCost4) {
    // rc'(e) = y_u + y_v + sum of z_B over the blossoms holding both ends - 4 w'(e) >= 0 certifies the matching
    // for the weights w'; on matchings that honour the fixings, w' = (forced count) big - weight, so rc' bounds
    // their weights as documented.
    std::vector<int64_t>& rc = *reducedCost4;
    rc.assign(m, 0);
    for (int i = 0; i < m; ++i)
      rc[i] = alg.nodeValue(d.nodes[d.edges[i].a]) + alg.nodeValue(d.nodes[d.edges[i].b]) - 4 * d.weight[d.gedges[i]];
    int64_t dual = 0;
    for (int v = 0; v < d.numNodes; ++v) dual += alg.nodeValue(d.nodes[v]);
    std::vector<int> members;
    for (int k = 0; k < alg.blossomNum(); ++k) {
      const int64_t z = alg.blossomValue(k);
      dual += z * (alg.blossomSize(k) / 2);
      if (z == 0) continue;
      members.clear();
      for (Algorithm::BlossomIt it(alg, k); it != lemon::INVALID; ++it) {
        const int v = d.graph.id(Graph::Node(it));
        d.stamp[v] = k;
        members.push_back(v);
      }
      for (int v : members)
        for (int a = d.incidence.start[v]; a < d.incidence.start[v + 1]; ++a) {
          const int i = d.incidence.adj[a];
          const MatchingEdge& e = d.edges[i];
          const int other = e.a == v ? e.b : e.a;
          // Count each inner edge once: from its lower end.
          if (v < other && d.stamp[other] == k) rc[i] += z;
        }
      for (int v : members) d.stamp[v] = -1;
    }
    int64_t primal = 0;
    for (int i : chosen) primal += d.weight[d.gedges[i]];
    QL_ASSERT(dual == 4 * primal, "matching duals do not certify the matching");
    for (int i = 0; i < m; ++i) {
      QL_ASSERT(rc[i] >= 0, "negative reduced cost");
      const MatchingEdge& e = d.edges[i];
      if (fixState[i] == 2 || (fixState[i] != 1 && (covered[e.a] || covered[e.b]))) rc[i] = -1;
    }
    for (int i : chosen) {
      QL_ASSERT(rc[i] == 0, "matched edge with positive reduced cost");
    }
  }
  result.feasible = true;
  result.weight = total;
  result.edges = std::move(chosen); // ascending: collected in id order
  return result;
}

} // namespace ql
