// Internal data of one arrangement build, shared by the reading of the polylines (arrangement_polylines.cpp), the
// graph part (arrangement.cpp), the patch regions (arrangement_regions.cpp) and the quad-layout test with its defects
// (layout_defects.cpp). Not part of the library's interface.
#pragma once
#include <vector>

#include "algo/arrangement/arrangement.h"
#include "algo/arrangement/arrangement_geometry.h"

namespace ql {
namespace arrangement_detail {

// A position along a polyline: piece index and exact parameter s in [0, 1) along that piece
// (the polyline's end is {numPieces, 0}).
struct PolyPos {
  int piece = 0;
  Rat s;
};
inline int comparePos(const PolyPos& a, const PolyPos& b) {
  if (a.piece != b.piece) return a.piece < b.piece ? -1 : 1;
  return cmp(a.s, b.s);
}

// A face piece of a selected polyline.
struct ChordRec {
  int face = -1, poly = -1, piece = -1;
  FacePoint a, b;
};

// An edge piece of a selected polyline.
struct RunRec {
  int edge = -1, poly = -1, piece = -1, halfedge = -1;
};

// A node met along a polyline.
struct NodeHit {
  PolyPos pos;
  int node = -1;
  int slot = -1;    // at a vertex node: fan slot of the halfedge the polyline leaves along (forward)
  int slotBack = -1; // at a vertex node: fan slot of the halfedge back along the polyline (the same at its ends)
  RayDir back, fwd; // at a crossing: directions back along and forward along the polyline
};

// A point where passes of polylines meet without any two of them interleaving: no node (ALGORITHM.md 6). Read as
// the polylines pulled apart, it joins the regions on either side of the gap (see arrangement_regions.h).
struct Touch {
  SurfaceLocation loc;
  std::vector<std::pair<RayDir, RayDir>> passes; // (back, fwd) of each pass, in the point's local frame
};

// Everything the regions need about one arrangement.
struct Built {
  const Mesh* mesh = nullptr;
  const QuadTopology* topo = nullptr;
  const CandidateSet* set = nullptr;
  std::vector<int> selection;                       // candidate ids, ascending; poly j = selection[j]
  int numSelected = 0;                              // selection.size(); polys from numSelected on are the mesh
                                                    // boundary loops (open meshes), one closed poly per loop
  std::vector<int> boundaryNodeVertex;              // ascending: regular boundary vertices that are nodes (where a
                                                    // selected candidate ends, or a loop's start when no other node
                                                    // lies on the loop); nodes numIrregular.. in this order
  std::vector<PolylinePiece> pieces;                // the selected polylines' pieces, poly after poly
  std::vector<int> pieceStart;                      // per poly j: its pieces start at pieces[pieceStart[j]] (P + 1)
  std::vector<ChordRec> chords;                     // sorted by (face, poly, piece)
  std::vector<RunRec> runs;                         // sorted by (edge, poly, piece)
  std::vector<int> runStart;                        // per mesh edge e: its runs are runs[runStart[e]..[e + 1])
  std::vector<std::vector<SurfaceLocation>> joints; // per poly: start of piece i (i < n) and the end (i = n)
  std::vector<std::vector<int>> pieceRec;           // per poly, per piece: index into chords or runs
  std::vector<std::vector<NodeHit>> hits;           // per poly: nodes along it, sorted by position (ends included)
  std::vector<int> firstArc;                        // per poly: its first arc; arcs of poly j end at firstArc[j+1]
  std::vector<int> arcPoly;                         // per arc: its poly
  std::vector<int> nodeVertex;                      // per node: mesh vertex (irregular node or crossing at a vertex)
  std::vector<int> nodeValence;                     // per node: number of darts
  int numIrregular = 0;                             // nodes 0..numIrregular-1 are topo.irregularVertices
  int numVertexNodes = 0;                           // numIrregular + boundaryNodeVertex.size(); crossings follow
  std::vector<int> cycleOfDart;                     // per dart (2 * arc + 1 for the reverse): traced face
  std::vector<int> cycleDarts;                      // the traced faces' darts, face after face, each in order;
  std::vector<int> cycleStart;                      // face c: cycleDarts[cycleStart[c] .. cycleStart[c + 1]); the
                                                    // patches first, then the outside of each boundary loop
  int numPatchCycles = 0;                           // traced faces that are patches (not a boundary's outside)
  std::vector<Touch> touches;                       // touching points (no node)

  // Piece i of poly j, and the number of pieces of poly j.
  const PolylinePiece& piece(int poly, int i) const { return pieces[size_t(pieceStart[poly] + i)]; }
  int numPieces(int poly) const { return pieceStart[poly + 1] - pieceStart[poly]; }
  int numPolys() const { return int(pieceStart.size()) - 1; }
  // The traced faces and the darts of face c, in order.
  struct DartRange {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
    size_t size() const { return size_t(last - first); }
  };
  int numCycles() const { return int(cycleStart.size()) - 1; }
  DartRange cycle(int c) const {
    return {cycleDarts.data() + cycleStart[size_t(c)], cycleDarts.data() + cycleStart[size_t(c) + 1]};
  }
  // The candidate of poly j, or -1 for a boundary loop.
  int polyCandidate(int j) const { return j < numSelected ? selection[size_t(j)] : -1; }
  // The arc of poly j holding position pos, which must lie strictly between two nodes.
  int arcAt(int poly, const PolyPos& pos) const;
  int numArcs() const { return int(arcPoly.size()); }
};

} // namespace arrangement_detail
} // namespace ql
