// The motorcycle-graph T-layout: a reference layout that accepts T-junctions (docs/motorcycle.md).
// Every port starts a motorcycle at step 0; all of them advance one mesh edge per step along straight(h). A
// motorcycle stops on reaching an irregular vertex, a boundary vertex, or a vertex that a trail reached at an
// earlier step; several arriving at one vertex at the same step all stop there; two that would run through one edge
// from both ends at the same step both take that edge and stop (the edge belongs to both trails). The patches are
// the face regions that the trail edges (and the mesh boundary) separate. Topology only: integers throughout.
#pragma once
#include <vector>

#include "algo/mesh/quad_topology.h"

namespace ql {

enum class MotorcycleStop {
  Irregular, // reached an irregular vertex
  Boundary,  // reached a regular boundary vertex
  Reached,   // reached a vertex that a trail reached at an earlier step
  SameStep,  // reached a fresh vertex together with another motorcycle
  HeadOn     // met another motorcycle on one edge (the trail's last halfedge is shared)
};
constexpr int kMotorcycleStops = 5; // the number of MotorcycleStop values

const char* toString(MotorcycleStop s);

struct MotorcycleTrail {
  int port = -1;              // the port it started from
  std::vector<int> halfedges; // halfedges[0] is the port's halfedge; halfedges[k] is taken at step k + 1
  MotorcycleStop stop = MotorcycleStop::Irregular;
};

// One face region of the T-layout.
struct MotorcyclePatch {
  std::vector<std::vector<int>> loops;  // boundary loops: halfedges with the patch on their left, in next order
                                        // (loop 0 holds the patch's smallest boundary halfedge)
  std::vector<std::vector<int>> wedges; // per loop, per halfedge: the patch's faces at from(halfedge) between the
                                        // previous boundary halfedge and this one (1: corner, 2: straight)
  int faces = 0;
  int euler = 0;     // V - E + F of the closed region (1 for a disk)
  bool quad = false; // a disk with one loop, every wedge 1 or 2, exactly four wedges 1
  // Quad patches only: the loop index (into loops[0]) of the halfedge that leaves corner k, k = 0..3, starting at
  // the first corner of loop 0.
  std::vector<int> cornerAt;
};

struct MotorcycleLayout {
  std::vector<MotorcycleTrail> trails; // one per port, in port order
  std::vector<int> trailsOnEdge;       // per mesh edge: how many trails run through it (0, 1, or 2 on a head-on edge)
  std::vector<int> patchOfFace;        // per face: patch id, numbered by lowest face
  std::vector<MotorcyclePatch> patches;
  int steps = 0; // the step at which the last motorcycle stopped
  int numPatches() const { return int(patches.size()); }
  int numQuadPatches() const;
  // A halfedge that separates patches: on a trail or on the mesh boundary.
  bool separating(const QuadTopology& topo, int h) const {
    return trailsOnEdge[h / 2] > 0 || topo.face[h] < 0 || topo.face[h ^ 1] < 0;
  }
};

// Runs the motorcycles and labels the patches.
MotorcycleLayout traceMotorcycles(const QuadTopology& topo);

// The nodes of the T-layout: every vertex where separating edges meet other than as one straight line (irregular
// vertices, trail ends, boundary vertices where a trail ends, and one vertex of each boundary loop that has none
// of these). Ascending vertex indices; nodeOfVertex maps back (-1 elsewhere).
struct MotorcycleNodes {
  std::vector<int> vertices;
  std::vector<int> nodeOfVertex;
};
MotorcycleNodes motorcycleNodes(const QuadTopology& topo, const MotorcycleLayout& layout);

} // namespace ql
