// Initial separatrices (straight walks from every port) and the base complex they cut (ALGORITHM.md 3).
#pragma once
#include <vector>

#include "algo/mesh/quad_topology.h"

namespace ql {

struct InitialSeparatrix {
  int port0 = -1, port1 = -1;  // the two ports it pairs (port0 < port1, or equal ends for a loop of one port: never)
  std::vector<int> halfedges;  // the walk from port0: halfedges[0] is port0's halfedge
  int length() const { return int(halfedges.size()); }
};

struct InitialLayout {
  std::vector<InitialSeparatrix> separatrices; // ordered by port0
  std::vector<int> separatrixOfPort;           // port -> index into separatrices
  std::vector<char> edgeOnSeparatrix;          // per mesh edge: 1 when some initial separatrix runs along it
  std::vector<int> patchOfFace;                // per face: base-complex patch id (0..N1-1, by lowest face)
  int numPatches = 0;                          // N1
  int64_t energy = 0;                          // sum of lengths (edge counts)
};

// Walks every port straight to its far irregular end and labels the patches of the base complex.
InitialLayout traceInitialSeparatrices(const QuadTopology& topo);

} // namespace ql
