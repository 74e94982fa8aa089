// The exact arrangement of a selection of candidates and the quad-layout test (ALGORITHM.md 6),
// with the defects that become cuts (7.1). Integers and rationals only.
#pragma once
#include <vector>

#include "algo/arrangement/selection_cut.h"
#include "algo/arrangement/surface_location.h"
#include "algo/candidates/candidates.h"

namespace ql {

struct LayoutNode {
  bool irregular = false;    // an irregular vertex (on an open mesh also a boundary corner of valence 2 or a
                             // boundary vertex of valence >= 4)
  bool boundary = false;     // a regular boundary vertex: a separatrix ends there, or it is the one node of a
                             // boundary loop that has no other (open meshes)
                             // (neither flag: a crossing)
  int vertex = -1;           // mesh vertex of an irregular or boundary node (or of a crossing exactly at a vertex)
  SurfaceLocation location;
  OpenMesh::Vec3d position;  // on the surface; an irregular node is exactly its vertex's position
  int valence = 0;           // arcs at the node
};

struct LayoutArc {
  int node0 = -1, node1 = -1; // end nodes
  int candidate = -1;         // the selected candidate it is a piece of (-1: a piece of the mesh boundary)
  std::vector<OpenMesh::Vec3d> points; // 3D polyline from node0 to node1
};

struct LayoutPatch {
  std::vector<int> nodes;     // corner nodes in traced order (counter-clockwise seen from outside)
  std::vector<int> arcs;      // boundary arcs in traced order: arcs[k] joins nodes[k] and nodes[k + 1]
  std::vector<char> forward;  // per side: 1 when it runs along its arc from node0 to node1 (the patch on the arc's
                              // left, seen from outside), 0 when from node1 to node0
  bool quad = false;          // 4 darts on 4 distinct arcs and 4 distinct nodes
};

struct LayoutDefect {
  enum Kind { Overlap, BadDiskPatch, BadPatch } kind = Overlap;
  int patch = -1;             // traced face (BadDiskPatch, BadPatch)
  SelectionCut cut;           // the cut of ALGORITHM.md 7.1 that this defect gives
};

// One piece of a mesh face cut by the selected polylines: a convex cell of the face's chords (ALGORITHM.md 6),
// exactly, in the face's frame (corner k of the face at (0,0), (1,0), (1,1), (0,1) for k = 0..3).
struct FacePiece {
  int face = -1;
  int patch = -1;                 // the patch (traced face) the piece lies in, -1 when it is in none
  std::vector<FacePoint> corners; // counter-clockwise
  std::vector<int> sideDart;      // per side corners[k] -> corners[k + 1]: the dart (2 * arc, or 2 * arc + 1 for the
                                  // arc run from node1 to node0) along that side with the piece on its left, or -1
                                  // when the side lies on the face's boundary
};

struct LayoutCheck {
  bool valid = false;         // a quad layout
  bool allDisks = false;      // V - E + F == chi
  int euler = 0;              // V_nodes - E_arcs + F_traced (F_traced counts the patches, not the outside of the
                              // boundary loops of an open mesh, whose arcs are in `arcs`)
  std::vector<LayoutNode> nodes;
  std::vector<LayoutArc> arcs;
  std::vector<LayoutPatch> patches; // N2 = patches.size() when valid
  std::vector<int> patchOfFace;     // per mesh face: the patch holding its centroid (when computed); a centroid on a
                                    // polyline goes to the side of (1/2 + eps, 1/2 + eps^2) in the face's frame
  std::vector<FacePiece> pieces;    // per face crossed by a selected polyline, its pieces (when computed; faces in
                                    // ascending order); every other face lies in one patch, patchOfFace's
  std::vector<LayoutDefect> defects;
  int numCrossings() const;
};

struct ArrangementOptions {
  bool computeGeometry = true; // node positions and arc polylines
  bool computeLabels = true;   // patchOfFace
  bool collectDefects = true;  // defects with their cuts
  bool computePieces = false;  // pieces (needs no overlap; computed with the labels' regions)
};

// Builds the arrangement of `selection` (candidate ids) and tests it. With an overlap the selection is invalid and
// only the Overlap defects are reported (arcs = whole polylines, no crossings, no patches). On an open mesh the
// boundary loops are fixed arcs (ALGORITHM.md 9).
LayoutCheck checkLayout(const Mesh& mesh, const QuadTopology& topo, const CandidateSet& candidates,
                        const std::vector<int>& selection, const ArrangementOptions& options = {});

} // namespace ql
