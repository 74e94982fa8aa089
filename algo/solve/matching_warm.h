// The fractional relaxation of a perfect matching, kept warm between solves: the graph's bipartite double cover
// (each node once on the left, once on the right; an edge uv gives the arcs u->v and v->u) solved by shortest
// augmenting paths with node potentials (the Hungarian method). Between two solves only the repairs the new
// fixings need are made: an arc that became unusable is unmatched, a left node whose arcs went below zero reduced
// cost lowers its potential and is unmatched, and every free left node is augmented again.
//
// A perfect matching of the double cover is a half-integral perfect "2-matching" of the graph: its cycles of
// length 2 are matched edges, its longer cycles alternate. When every longer cycle is even, one half of each cycle
// is a perfect matching of the same weight, so it is a minimum-weight perfect matching of the graph, and the
// potentials are an optimal dual (without odd-set terms) that certifies it. An odd cycle means the fractional
// optimum is not integral: the caller must then solve the integral problem otherwise.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "algo/solve/matching.h"

namespace ql {

class WarmFractionalMatching {
public:
  enum class Outcome {
    Integral,    // `result` is a minimum-weight perfect matching and `reducedCost4` certifies it
    Infeasible,  // not even a fractional perfect matching exists: no perfect matching
    OddCycle     // the fractional optimum has an odd cycle: `result` holds it as a fractional MatchingResult
                 // (support, weight4) and `reducedCost4` reduced costs that bound every perfect matching M by
                 // 4 weight(M) >= weight4 + sum_{e in M} reducedCost4[e]; the integral optimum is undecided
  };

  // Keeps a reference to `edges` (they must outlive it). Edge ends must be valid and distinct.
  WarmFractionalMatching(int numNodes, const std::vector<MatchingEdge>& edges);

  // Solves with the edges of `usable` (one flag per edge). On Integral, `result` holds the matching (ascending
  // edge ids) and its weight, and `reducedCost4` (when given) each usable edge's reduced cost times 4 (0 on the
  // matching, >= 0 elsewhere) and -1 on the others.
  Outcome solve(const std::vector<char>& usable, MatchingResult& result, std::vector<int64_t>* reducedCost4);

  int64_t augmentations() const { return augmentations_; }

  // The state between solves (the double cover's matching and the potentials), to start a later solve from.
  struct Snapshot {
    std::vector<int> matchLeft;
    std::vector<int64_t> potLeft, potRight;
  };
  void save(Snapshot& out) const;
  void load(const Snapshot& in);

private:
  int n_;
  const std::vector<MatchingEdge>& edges_;
  std::vector<int> adjStart_, adj_;    // node -> incident edge ids (CSR)
  std::vector<int> adjOther_;          // ... and, in the same order, the other end of each
  std::vector<int64_t> adjWeight_;     // ... and its weight (the Dijkstra reads them together)
  std::vector<int> matchLeft_;         // left node -> edge of its matched arc, or -1
  std::vector<int> matchRight_;        // right node -> edge of its matched arc, or -1
  std::vector<int64_t> potLeft_, potRight_;
  int64_t augmentations_ = 0;
  // Dijkstra scratch
  std::vector<int64_t> distLeft_, distRight_;
  std::vector<int> predRight_;         // right node -> edge of the arc that reached it
  std::vector<int> seenLeft_, seenRight_;
  std::vector<int> stampRight_, doneRight_; // == stamp_: reached / final in this augmentation
  std::vector<std::pair<int64_t, int>> heap_; // right nodes by tentative distance (a min-heap)
  int stamp_ = 0;
  std::vector<char> onCycle_; // scratch of solve(): the cycles of the double cover's matching
  std::vector<int> cycle_;

  std::vector<int> cycleOf_; // scratch of fractionalOptimum()
  // The fractional optimum with an odd cycle as a fractional MatchingResult (or Infeasible: an odd cycle with no
  // usable edge out of it), its odd sets' duals raised (matching_warm.cpp).
  Outcome fractionalOptimum(const std::vector<char>& usable, MatchingResult& result, std::vector<int64_t>* reducedCost4,
                            int64_t dual);
  // Every edge's reduced cost times 4 under the potentials (-1 on unusable edges).
  void reducedCosts(const std::vector<char>& usable, std::vector<int64_t>& rc) const;

  int other(int e, int v) const { return edges_[e].a == v ? edges_[e].b : edges_[e].a; }
  int64_t reduced(int e, int left) const {
    return edges_[e].weight - potLeft_[left] - potRight_[other(e, left)];
  }
  void unmatchLeft(int left);
  // One shortest augmenting path from the free left node `source`; false when there is none.
  bool augment(int source, const std::vector<char>& usable);
};

} // namespace ql
