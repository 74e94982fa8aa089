// The matching relaxation with its dual certificate, for the branch-and-bound's cheap child bounds.
#pragma once
#include <cstdint>
#include <memory>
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

// The same relaxation solved again and again on one graph under changing fixings: the LEMON graph and algorithm
// are built once and a fixing is applied as a weight (forced: a bonus, forbidden: a penalty, both larger than
// twice the total weight, so that a matching honouring the fixings wins whenever one exists). Measured (CPU,
// without reduced costs) against rebuilding the compacted graph per call: 0.11 against 0.15 ms on 112 nodes /
// 381 edges, 5.3 against 6.0 ms on 2000 / 10000; a branch-and-bound node on fandisk_bommes_quad went from 0.14
// to 0.095 ms. Keeps a reference to `edges` (they must outlive it). Not thread-safe (one per solve).
class MatchingRelaxation {
public:
  MatchingRelaxation(int numNodes, const std::vector<MatchingEdge>& edges);
  ~MatchingRelaxation();
  MatchingRelaxation(const MatchingRelaxation&) = delete;
  MatchingRelaxation& operator=(const MatchingRelaxation&) = delete;

  // Solves under fixState (per edge: 0 free, 1 forced, 2 forbidden); reducedCost4 as in
  // minWeightPerfectMatchingWithDuals (optional).
  MatchingResult solve(const std::vector<char>& fixState, std::vector<int64_t>* reducedCost4);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace ql
