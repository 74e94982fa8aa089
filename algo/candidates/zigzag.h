// Zig-zag separatrices: paths from a port to an anti-parallel port that advance along the port's x-direction and
// shift sideways by face diagonals, any number of times to either side (beyond the paper:
// docs/extended_candidates.md, "Zig-zag separatrices").
#pragma once
#include <vector>

#include "algo/candidates/candidates.h"

namespace ql {

// One zig-zag path found from a port: its far port, its extents and its moves.
struct ZigzagPath {
  int port0 = -1, port1 = -1;
  int halfedge1 = -1;            // e1 = the far port's halfedge (v1 -> the path's last vertex before v1)
  int X = 0, Y = 0;              // advances (L_ext) and shifts (L_wid)
  int switches = 0;              // changes between advancing, shifting left and shifting right
  std::vector<PolylinePiece> pieces; // edges along x and face diagonals, from v0 to v1
};

// The up to `perPort` cheapest zig-zag paths from `port` to distinct far ports, cheapest first: least X + Y, then
// fewest switches, then far port. A path starts with the port's edge and ends with an edge into an irregular
// vertex; every vertex in between is a regular interior vertex. Paths with Y = 0 (the initial separatrix) are
// not returned. The search ends after `stateBudget` settled states; `budgetSpent` (optional) is set to whether it
// did.
std::vector<ZigzagPath> zigzagPathsFrom(const QuadTopology& topo, int port, int perPort, long stateBudget,
                                        bool* budgetSpent = nullptr);

// Frees this thread's search arrays (16 bytes per state, four states per halfedge), which zigzagPathsFrom
// keeps between calls.
void releaseZigzagScratch();

} // namespace ql
