// The integer program of an open mesh as a perfect matching (ALGORITHM.md 9). A candidate that ends on the
// boundary covers one port, so each port p with such candidates gets a private terminal node t_p and each of
// those candidates becomes an edge p - t_p. The terminals left free (their ports matched to ports) are absorbed at
// zero cost by a path of helper nodes a_1 b_1 a_2 b_2 ... a_K b_K, t_i joined to a_i and b_i. For every even set of
// free terminals the path has exactly one perfect matching (the first free terminal takes its a, the next its b,
// and so on; the rest of the path pairs off along it), so each selection of candidates is exactly one perfect
// matching of the extended graph: ties and Lawler-Murty children never repeat a selection. A terminal without a
// port is added when the parities of ports and terminals differ (it is always free).
#pragma once
#include <vector>

#include "algo/candidates/candidates.h"
#include "algo/solve/problem.h"

namespace ql {

struct BoundaryPorts {
  int numPorts = 0;                // mesh ports (nodes 0..numPorts-1)
  int numCandidates = 0;           // candidates (edges 0..numCandidates-1 keep their ids)
  int numTerminals = 0;            // K, the phantom terminal included
  std::vector<int> terminalOfPort; // per port: its terminal index (0..K-1), or -1
  // Node ids: terminal i is numPorts + i; a_i is numPorts + K + 2i, b_i the next one.
  // Edge ids after the candidates: per terminal i, t_i - a_i then t_i - b_i; then the path edges in path order.
  bool active() const { return numTerminals > 0; }
  int numNodes() const { return numPorts + 3 * numTerminals; }
  int firstAuxEdge() const { return numCandidates; }
  bool isAux(int edge) const { return edge >= numCandidates; }
};

// The terminals of a candidate set (inactive when no candidate ends on the boundary, e.g. on closed meshes).
BoundaryPorts boundaryPorts(const CandidateSet& set, int numPorts);

// The matching problem: nodes are ports (and the gadget's nodes), edges the candidates with weight En (thousandths
// for alphaMilli), then the gadget's zero-weight edges.
LayoutProblem layoutProblem(const CandidateSet& set, int numPorts, const BoundaryPorts& bp, int64_t alphaMilli);

// The perfect matching of the extended graph that holds exactly the candidates of `selection` (ascending result),
// or an empty vector when the selection does not cover every port exactly once.
std::vector<int> completeSelection(const BoundaryPorts& bp, const CandidateSet& set, const std::vector<int>& selection);

// The candidates of a matching of the extended graph (its gadget edges dropped), ascending.
std::vector<int> candidatesOf(const BoundaryPorts& bp, const std::vector<int>& matching);

} // namespace ql
