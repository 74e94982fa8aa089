// A second primal heuristic for the branch-and-bound: large-neighbourhood search.
//
// The cycle-exchange search (cycle_search.h) only takes exchanges that are valid in one step. On meshes
// whose base complex is made of long spiralling separatrices, replacing one of them needs many candidates changed
// at once, through selections that are not quad layouts. This search frees the ports near a seed port (the
// nearest by candidate energy, plus the ports the incumbent pairs them with), keeps the rest of the incumbent
// fixed, and solves that smaller problem exactly with a node-limited branch-and-bound under the pooled cuts. Seeds
// go round the ports in order; after a round without improvement the neighbourhoods double, up to a cap; after a
// round at the cap the search is exhausted, or, while SolverOptions::searchEscalations allows, starts again at the
// cap with four times the node limit per neighbourhood. Deterministic (no clock in any decision).
#pragma once
#include <cstdint>
#include <vector>

#include "algo/solve/solver.h"

namespace ql {
namespace detail {

struct NeighbourhoodOptions {
  // Defaults chosen on the real meshes (docs/benchmarks.md, "Measurements behind choices in the code").
  int firstSize = 32;       // ports around the seed in the first round (before the incumbent's partners)
  int maxSize = 64;         // the largest neighbourhood
  int64_t nodeLimit = 100;  // nodes of one neighbourhood's branch-and-bound
};

// What one neighbourhood gave.
struct NeighbourhoodResult {
  bool improved = false;            // `selection` is valid, respects the fixings and is cheaper than the incumbent
  std::vector<int> selection;       // when improved (ascending)
  int64_t energy = 0;               // when improved
  std::vector<SelectionCut> cuts;   // the cuts the sub-solve found (not the ones it was given)
  int64_t validityChecks = 0, nodes = 0, relaxations = 0;
};

class CutPool;

// The pooled cuts that a sub-problem can still violate, as indices into pool.cuts(), ascending: those with every S
// member kept or free and no C member kept. `state` holds per candidate 1 (kept: fixed in), 2 (free) or 0 (out).
// Such a cut has a free member, or the kept candidates alone violate it; so only the cuts of the free candidates
// and those that the kept ones violate are looked at, not the whole pool.
std::vector<int> cutsOfSubproblem(const CutPool& pool, const std::vector<char>& state);

class NeighbourhoodSearch {
public:
  NeighbourhoodSearch(const LayoutProblem& problem, const SolverOptions& options,
                      const NeighbourhoodOptions& searchOptions = {});

  // Solves the next neighbourhood of `incumbent` (a valid selection that respects the fixings) with the cuts of
  // `pool`, within `timeLimitSeconds` (< 0: none) and the options' cancel flag.
  NeighbourhoodResult run(const std::vector<int>& incumbent, const SelectionOracle& oracle, const CutPool& pool,
                          double timeLimitSeconds);

  bool exhausted() const { return exhausted_; }
  int size() const { return size_; } // the current neighbourhood size (ports around the seed)
  // The current node limit of one neighbourhood's sub-solve: four times the first one per escalation.
  int64_t nodeLimit() const { return searchOptions_.nodeLimit << (2 * escalations_); }

  // The ports freed around `seed` for `incumbent`: the `size` nearest by candidate energy, then their partners in
  // the incumbent (ascending).
  std::vector<int> neighbourhood(int seed, int size, const std::vector<int>& incumbent) const;

private:
  // Moves to the next seed after a neighbourhood (`coveredAll`: it freed every port) and ends rounds.
  void advance(bool improved, bool coveredAll);

  const LayoutProblem& problem_;
  const SolverOptions& options_;
  NeighbourhoodOptions searchOptions_;
  std::vector<std::vector<int>> ofPort_; // port -> candidate ids
  int size_;
  int nextSeed_ = 0;
  bool improvedThisRound_ = false;
  bool exhausted_ = false;
  int escalations_ = 0; // rounds started again with a higher node limit
};

} // namespace detail
} // namespace ql
