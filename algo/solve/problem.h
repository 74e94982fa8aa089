// The integer program that the solvers see: ports are nodes, candidates are edges; a selection (a perfect matching)
// is judged by an oracle that returns cuts.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "algo/arrangement/selection_cut.h"
#include "algo/solve/matching.h"

namespace ql {

// Says whether a selection (a perfect matching: candidate ids ascending) is a quad layout, with the cuts it violates.
using SelectionOracle = std::function<SelectionCheck(const std::vector<int>& selection)>;

// The integer program: ports are nodes, candidates are edges with weight En in thousandths.
struct LayoutProblem {
  int numPorts = 0;
  std::vector<MatchingEdge> candidates; // index = candidate id
};

// Sum of the candidate weights of a selection.
int64_t selectionEnergy(const LayoutProblem& problem, const std::vector<int>& selection);

// True when every port lies in exactly one candidate of the selection.
bool isPerfect(const LayoutProblem& problem, const std::vector<int>& selection);

// Throws InputError, naming `what`, when `ids` names a candidate outside [0, n).
void checkCandidateIds(const std::vector<int>& ids, int n, const std::string& what);

// Throws InputError, naming "`what` k", when cut k of `cuts` names a candidate outside [0, n).
void checkCutIds(const std::vector<SelectionCut>& cuts, int n, const std::string& what);

} // namespace ql
