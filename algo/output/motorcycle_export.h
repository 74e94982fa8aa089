// The motorcycle T-layout as files (`quadlayout solve --layout motorcycle --out DIR`, docs/motorcycle.md): its
// nodes (T-junctions included), arcs between them, patches, and the writers of layout.json, base_complex.obj,
// patches.txt and separatrices.obj (one polyline per trail). The same layout always gives the same bytes.
#pragma once
#include <iosfwd>
#include <vector>

#include "algo/candidates/motorcycle.h"
#include "algo/mesh/mesh.h"

namespace ql {

struct MotorcycleArc {
  int node0 = -1, node1 = -1; // end nodes (equal for a closed loop through one node)
  std::vector<int> halfedges; // the mesh halfedges from node0 to node1
  std::vector<int> trails;    // ports whose trails it runs along (ascending; empty: a piece of the mesh boundary)
  int left = -1, right = -1;  // the patch left and right of it, seen from outside (-1: outside the mesh)
};

// A patch's first boundary loop (the only one of a disk) as arcs, starting at corner 0 for a quad patch.
struct MotorcyclePatchSides {
  std::vector<int> nodes;    // the nodes along the loop (corners and T-junctions), counter-clockwise
  std::vector<int> arcs;     // arcs[k] joins nodes[k] and nodes[k + 1]
  std::vector<char> forward; // 1 when the loop runs along arcs[k] from node0 to node1
  std::vector<int> corners;  // quad patches: the positions in `nodes` of corners 0..3
};

struct MotorcycleGraph {
  MotorcycleNodes nodes;
  std::vector<MotorcycleArc> arcs;
  std::vector<MotorcyclePatchSides> patches; // per patch of the layout
  int tJunctions = 0;                        // interior regular nodes with three arcs
};

MotorcycleGraph buildMotorcycleGraph(const QuadTopology& topo, const MotorcycleLayout& layout);

// Nodes (position, valence, kind irregular / t_junction / crossing / corner / boundary, vertex), arcs (end nodes,
// trails, left and right patch, polyline), patches (quad flag, corners, nodes, sides with directions,
// neighbours, number of boundary loops, faces), one element per line.
void writeMotorcycleLayoutJson(std::ostream& out, const Mesh& mesh, const QuadTopology& topo,
                               const MotorcycleLayout& layout, const MotorcycleGraph& graph);
// Nodes as `v` lines, each patch as one `f` line of the nodes along its first loop (T-junctions included); a patch
// without nodes (a closed component without irregular vertex) gets a comment line instead.
void writeMotorcycleBaseComplexObj(std::ostream& out, const Mesh& mesh, const MotorcycleGraph& graph);
// One patch id per input face.
void writeMotorcyclePatchesTxt(std::ostream& out, const MotorcycleLayout& layout);
// One polyline per trail, in port order, from its irregular vertex to where it stopped.
void writeMotorcycleTrailsObj(std::ostream& out, const Mesh& mesh, const QuadTopology& topo,
                              const MotorcycleLayout& layout);

} // namespace ql
