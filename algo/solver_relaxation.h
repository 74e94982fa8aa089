// The matching relaxation with its dual certificate, for the branch-and-bound's cheap child bounds.
#pragma once
#include <cstdint>
#include <vector>

#include "algo/matching.h"

namespace ql {

// minWeightPerfectMatching, and (when `reducedCost4` is given and a matching exists) every edge's reduced cost
// under the optimal dual solution, times 4: 0 on matched and forced edges, >= 0 on the usable ones, -1 on edges
// that the fixings make unusable. For every perfect matching M' that holds the forced edges and only allowed
// edges, weight(M') >= result.weight + ceil(sum_{e in M'} reducedCost4[e] / 4).
MatchingResult minWeightPerfectMatchingWithDuals(int numNodes, const std::vector<MatchingEdge>& edges,
                                                 const std::vector<char>* allowed, const std::vector<int>* forced,
                                                 std::vector<int64_t>* reducedCost4);

} // namespace ql
