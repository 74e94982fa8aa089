// Minimum-weight perfect matching through LEMON's weighted perfect matching on a compacted graph.
#include "algo/solve/matching.h"

#include <algorithm>
#include <limits>
#include <string>

#include <lemon/matching.h>
#include <lemon/smart_graph.h>

#include "algo/core/error.h"

namespace ql {

Incidence incidenceOf(int numNodes, const std::vector<MatchingEdge>& edges) {
  Incidence inc;
  inc.start.assign(numNodes + 1, 0);
  for (const MatchingEdge& e : edges) ++inc.start[e.a + 1], ++inc.start[e.b + 1];
  for (int v = 0; v < numNodes; ++v) inc.start[v + 1] += inc.start[v];
  inc.adj.resize(2 * edges.size());
  std::vector<int> fill(inc.start.begin(), inc.start.end() - 1);
  for (size_t i = 0; i < edges.size(); ++i) {
    inc.adj[fill[edges[i].a]++] = int(i);
    inc.adj[fill[edges[i].b]++] = int(i);
  }
  return inc;
}

namespace {

using Graph = lemon::SmartGraph;
using WeightMap = Graph::EdgeMap<int64_t>;

// Throws InputError for an edge whose ends are out of range or equal.
void checkEdges(int numNodes, const std::vector<MatchingEdge>& edges) {
  for (size_t i = 0; i < edges.size(); ++i) {
    const MatchingEdge& e = edges[i];
    if (e.a < 0 || e.a >= numNodes || e.b < 0 || e.b >= numNodes)
      throw InputError("matching edge " + std::to_string(i) + ": end node out of range [0, " +
                       std::to_string(numNodes) + ")");
    if (e.a == e.b) throw InputError("matching edge " + std::to_string(i) + ": both ends are node " + std::to_string(e.a));
  }
}

} // namespace

MatchingResult minWeightPerfectMatching(int numNodes, const std::vector<MatchingEdge>& edges,
                                        const std::vector<char>* allowed, const std::vector<int>* forced) {
  return minWeightPerfectMatchingWithDuals(numNodes, edges, allowed, forced, nullptr);
}

MatchingResult minWeightPerfectMatchingWithDuals(int numNodes, const std::vector<MatchingEdge>& edges,
                                                 const std::vector<char>* allowed, const std::vector<int>* forced,
                                                 std::vector<int64_t>* reducedCost4) {
  if (numNodes < 0) throw InputError("matching: negative node count " + std::to_string(numNodes));
  checkEdges(numNodes, edges);
  const int m = int(edges.size());
  if (allowed && int(allowed->size()) != m)
    throw InputError("matching: allowed has " + std::to_string(allowed->size()) + " flags for " + std::to_string(m) +
                     " edges");
  MatchingResult result;

  // Forced edges take their end nodes out of the graph.
  std::vector<char> covered(numNodes, 0);
  std::vector<int> chosen;
  if (forced) {
    for (int id : *forced) {
      if (id < 0 || id >= m) throw InputError("matching: forced edge " + std::to_string(id) + " out of range");
      if (allowed && !(*allowed)[id]) return result; // forced and forbidden: infeasible
      const MatchingEdge& e = edges[id];
      if (covered[e.a] || covered[e.b]) {
        // The same edge listed twice is harmless; two edges sharing a node are infeasible.
        if (std::find(chosen.begin(), chosen.end(), id) != chosen.end()) continue;
        return result;
      }
      covered[e.a] = covered[e.b] = 1;
      chosen.push_back(id);
    }
  }

  // Compact the remaining nodes (in index order) and keep, of parallel edges, the lightest (lowest id on ties).
  std::vector<int> local(numNodes, -1);
  int n = 0;
  for (int v = 0; v < numNodes; ++v)
    if (!covered[v]) local[v] = n++;
  if (n % 2 != 0) return result;

  // Bucket the usable edges by their lower local end (counting sort, stable in id), then order each bucket by
  // (higher end, weight, id): the first edge of each run of parallel edges is the representative.
  std::vector<int> lo(m, -1), hi(m, -1);
  std::vector<int> bucketStart(n + 1, 0);
  for (int id = 0; id < m; ++id) {
    if (allowed && !(*allowed)[id]) continue;
    const MatchingEdge& e = edges[id];
    if (covered[e.a] || covered[e.b]) continue;
    lo[id] = std::min(local[e.a], local[e.b]);
    hi[id] = std::max(local[e.a], local[e.b]);
    ++bucketStart[lo[id] + 1];
  }
  for (int v = 0; v < n; ++v) bucketStart[v + 1] += bucketStart[v];
  std::vector<int> kept(bucketStart[n]);
  {
    std::vector<int> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (int id = 0; id < m; ++id)
      if (lo[id] >= 0) kept[fill[lo[id]]++] = id;
  }
  std::vector<int> unique; // representative edge ids, ordered by (lower end, higher end)
  unique.reserve(kept.size());
  std::vector<int> degree(n, 0);
  for (int v = 0; v < n; ++v) {
    auto first = kept.begin() + bucketStart[v], last = kept.begin() + bucketStart[v + 1];
    std::sort(first, last, [&](int x, int y) {
      if (hi[x] != hi[y]) return hi[x] < hi[y];
      if (edges[x].weight != edges[y].weight) return edges[x].weight < edges[y].weight;
      return x < y;
    });
    for (auto it = first; it != last; ++it) {
      if (it != first && hi[*it] == hi[*(it - 1)]) continue;
      unique.push_back(*it);
      ++degree[v];
      ++degree[hi[*it]];
    }
  }
  for (int v = 0; v < n; ++v)
    if (degree[v] == 0) return result;

  int64_t weight = 0;
  for (int id : chosen) weight += edges[id].weight;

  if (n > 0) {
    Graph g;
    g.reserveNode(n);
    g.reserveEdge(int(unique.size()));
    std::vector<Graph::Node> nodes(n);
    for (int v = 0; v < n; ++v) nodes[v] = g.addNode();
    std::vector<Graph::Edge> gedges(unique.size());
    for (size_t i = 0; i < unique.size(); ++i) gedges[i] = g.addEdge(nodes[lo[unique[i]]], nodes[hi[unique[i]]]);
    WeightMap w(g);
    for (size_t i = 0; i < unique.size(); ++i) w[gedges[i]] = -edges[unique[i]].weight;
    // run() starts from a fractional matching (LEMON's jump start), not from the plain init().
    using Algorithm = lemon::MaxWeightedPerfectMatching<Graph, WeightMap>;
    Algorithm mwpm(g, w);
    if (!mwpm.run()) return result;
    for (size_t i = 0; i < unique.size(); ++i)
      if (mwpm.matching(gedges[i])) {
        chosen.push_back(unique[i]);
        weight += edges[unique[i]].weight;
      }
    if (reducedCost4) {
      // rc(e) = y_u + y_v + sum of z_B over the blossoms holding both ends - 4 w'(e), with w' = -weight.
      static_assert(Algorithm::dualScale == 4, "integer duals are scaled by 4");
      std::vector<int64_t> slack(unique.size());
      for (size_t i = 0; i < unique.size(); ++i)
        slack[i] = mwpm.nodeValue(nodes[lo[unique[i]]]) + mwpm.nodeValue(nodes[hi[unique[i]]]) +
                   4 * edges[unique[i]].weight;
      // Residual adjacency (representative edges only) to find the edges inside each blossom.
      std::vector<int> adjStart(n + 1, 0), adj(2 * unique.size());
      for (size_t i = 0; i < unique.size(); ++i) {
        ++adjStart[lo[unique[i]] + 1];
        ++adjStart[hi[unique[i]] + 1];
      }
      for (int v = 0; v < n; ++v) adjStart[v + 1] += adjStart[v];
      {
        std::vector<int> fill(adjStart.begin(), adjStart.end() - 1);
        for (size_t i = 0; i < unique.size(); ++i) {
          adj[fill[lo[unique[i]]]++] = int(i);
          adj[fill[hi[unique[i]]]++] = int(i);
        }
      }
      std::vector<int> stamp(n, -1);
      int64_t dual = 0;
      for (int v = 0; v < n; ++v) dual += mwpm.nodeValue(nodes[v]);
      for (int k = 0; k < mwpm.blossomNum(); ++k) {
        const int64_t z = mwpm.blossomValue(k);
        dual += z * (mwpm.blossomSize(k) / 2);
        if (z == 0) continue;
        std::vector<int> members;
        for (Algorithm::BlossomIt it(mwpm, k); it != lemon::INVALID; ++it) {
          int v = g.id(Graph::Node(it));
          stamp[v] = k;
          members.push_back(v);
        }
        for (int v : members)
          for (int a = adjStart[v]; a < adjStart[v + 1]; ++a) {
            int i = adj[a];
            // Count each inner edge once: from its lower end.
            if (lo[unique[i]] == v && stamp[hi[unique[i]]] == k) slack[i] += z;
          }
      }
      int64_t residualWeight = 0;
      for (size_t i = 0; i < unique.size(); ++i)
        if (mwpm.matching(gedges[i])) residualWeight += edges[unique[i]].weight;
      QL_ASSERT(dual == -4 * residualWeight, "matching duals do not certify the matching");
      reducedCost4->assign(m, -1);
      for (int id : chosen) (*reducedCost4)[id] = 0;
      for (size_t i = 0; i < unique.size(); ++i) {
        QL_ASSERT(slack[i] >= 0, "negative reduced cost");
        QL_ASSERT(!mwpm.matching(gedges[i]) || slack[i] == 0, "matched edge with positive reduced cost");
        (*reducedCost4)[unique[i]] = slack[i];
      }
      // A heavier parallel edge costs its weight difference more than its representative.
      for (int v = 0; v < n; ++v) {
        int rep = -1;
        for (int a = bucketStart[v]; a < bucketStart[v + 1]; ++a) {
          int id = kept[a];
          if (a == bucketStart[v] || hi[id] != hi[kept[a - 1]]) rep = id;
          else (*reducedCost4)[id] = (*reducedCost4)[rep] + 4 * (edges[id].weight - edges[rep].weight);
        }
      }
    }
  } else if (reducedCost4) {
    reducedCost4->assign(m, -1);
    for (int id : chosen) (*reducedCost4)[id] = 0;
  }
  QL_ASSERT(2 * chosen.size() == size_t(numNodes), "matching does not cover every node");
  std::sort(chosen.begin(), chosen.end());
  result.feasible = true;
  result.weight = weight;
  result.edges = std::move(chosen);
  return result;
}

} // namespace ql
