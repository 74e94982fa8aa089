// Minimum-weight perfect matching of ports by candidates (the integer program without the quad constraint).
#pragma once
#include <cstdint>
#include <vector>

namespace ql {

struct MatchingEdge {
  int a = -1, b = -1;  // end nodes, a != b
  int64_t weight = 0;  // exact integer weight (energy in thousandths)
};

struct MatchingResult {
  bool feasible = false;   // a perfect matching exists
  int64_t weight = 0;      // its total weight
  std::vector<int> edges;  // ids of the matched edges, ascending
  // Only from relaxations that may stop at the fractional optimum (MatchingRelaxation, Mode::AllowFractional): that
  // optimum is half-integral with an odd cycle; `edges` is its support (the edges at 1 and at 1/2, ascending, not
  // a matching), `weight4` 4 x a lower bound on every perfect matching (the optimum's value raised by its odd
  // cycles, matching_warm.h) and `weight` = ceil(weight4 / 4).
  bool fractional = false;
  int64_t weight4 = 0;
};

// The edges at each node as CSR arrays: the ids of the edges at node v are adj[start[v]..start[v+1]), ascending.
struct Incidence {
  std::vector<int> start, adj;
};
Incidence incidenceOf(int numNodes, const std::vector<MatchingEdge>& edges);

// Minimum-weight perfect matching on numNodes nodes. `allowed` (optional, one flag per edge) removes
// edges with flag 0; `forced` (optional) lists edges that must be matched. Deterministic.
MatchingResult minWeightPerfectMatching(int numNodes, const std::vector<MatchingEdge>& edges,
                                        const std::vector<char>* allowed = nullptr,
                                        const std::vector<int>* forced = nullptr);

// minWeightPerfectMatching, and (when `reducedCost4` is given and a matching exists) every edge's reduced cost
// under the optimal dual solution, times 4: 0 on matched and forced edges, >= 0 on the usable ones, -1 on edges
// that the fixings make unusable. For every perfect matching M' that holds the forced edges and only allowed
// edges, weight(M') >= result.weight + ceil(sum_{e in M'} reducedCost4[e] / 4).
MatchingResult minWeightPerfectMatchingWithDuals(int numNodes, const std::vector<MatchingEdge>& edges,
                                                 const std::vector<char>* allowed, const std::vector<int>* forced,
                                                 std::vector<int64_t>* reducedCost4);

} // namespace ql
