// Flat halfedge topology of a quad mesh and the grid moves of ALGORITHM.md section 2.
#pragma once
#include <cstdint>
#include <vector>

#include "algo/mesh/mesh.h"

namespace ql {

// Halfedge indices are OpenMesh's: opp(h) = h ^ 1, edge(h) = h / 2.
// A face's frame: corner k of face f is from(faceCorner(f, k)); corner 0 at (0,0), 1 at (1,0),
// 2 at (1,1), 3 at (0,1); halfedge k of the face runs from corner k to corner k+1.
struct QuadTopology {
  int numVertices = 0, numEdges = 0, numFaces = 0, numHalfedges = 0;
  std::vector<int> next, prev, to, face;   // per halfedge (face = -1 on a boundary halfedge)
  std::vector<int> vertexHalfedge;         // per vertex: its first outgoing halfedge (OpenMesh's)
  std::vector<int> faceHalfedge;           // per face: halfedge of corner 0
  std::vector<int> valence;                // per vertex
  std::vector<char> boundaryVertex;        // per vertex: 1 when on the boundary
  std::vector<char> irregularVertex;       // per vertex: 1 when irregular (interior: valence != 4)
  std::vector<char> blockingVertex;        // per vertex: 1 when irregular or on the boundary (walks stop there)
  std::vector<int> ports;                  // port index -> outgoing halfedge of an irregular vertex
  std::vector<int> portOfHalfedge;         // halfedge -> port index, or -1
  std::vector<int> irregularVertices;      // ascending vertex indices
  int euler = 0;                           // V - E + F
  int genus = 0;                           // summed over the components: (2 * components - euler - loops) / 2
  int boundaryLoops = 0;
  // Connected components (ALGORITHM.md 1: processed one by one), numbered by their smallest face.
  int components = 1;
  std::vector<int> faceComponent;          // per face
  std::vector<int> componentFirstFace;     // per component: its smallest face
  // The boundary halfedges (face -1, the outside on their left) loop by loop: loop k is
  // boundaryHalfedges[boundaryLoopStart[k] .. boundaryLoopStart[k + 1]), in next() order from its smallest halfedge;
  // loops ordered by that halfedge. Empty for closed meshes.
  std::vector<int> boundaryHalfedges;
  std::vector<int> boundaryLoopStart;

  static int opp(int h) { return h ^ 1; }
  int from(int h) const { return to[h ^ 1]; }
  bool irregular(int v) const { return irregularVertex[v] != 0; }
  // Continue straight through the regular vertex at the head of h.
  int straight(int h) const { return next[opp(next[h])]; }
  // Outgoing halfedge at from(h) turned +90 degrees (towards the face left of h).
  int left(int h) const { return opp(prev[h]); }
  // Outgoing halfedge at from(h) turned -90 degrees.
  int right(int h) const { return next[opp(h)]; }
  // x-direction at the vertex reached by left(h) / right(h), parallel to h.
  int upLeft(int h) const { return opp(next[next[h]]); }
  int upRight(int h) const { return next[next[opp(h)]]; }
  // Halfedge k (0..3) of face f.
  int faceCorner(int f, int k) const {
    int h = faceHalfedge[f];
    for (int i = 0; i < k; ++i) h = next[h];
    return h;
  }
  // The component of vertex v (every vertex lies on a face).
  int vertexComponent(int v) const {
    const int h = vertexHalfedge[v];
    return faceComponent[face[h] >= 0 ? face[h] : face[h ^ 1]];
  }
  // Outgoing halfedges of v in counter-clockwise order, starting at vertexHalfedge[v].
  std::vector<int> outgoing(int v) const;
};

// Builds the flat topology and the port list (ports by vertex index, then counter-clockwise).
QuadTopology buildQuadTopology(const Mesh& mesh);

// The connected regions of faces, adjacent across the edges e with isCut(e) false: regionOfFace[f] per face, the
// regions numbered in the order of their smallest face. Returns the number of regions.
template <class IsCut> int labelFaceRegions(const QuadTopology& topo, IsCut isCut, std::vector<int>& regionOfFace) {
  regionOfFace.assign(topo.numFaces, -1);
  std::vector<int> stack;
  int regions = 0;
  for (int f0 = 0; f0 < topo.numFaces; ++f0) {
    if (regionOfFace[f0] >= 0) continue;
    const int id = regions++;
    regionOfFace[f0] = id;
    stack.assign(1, f0);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      const int h0 = topo.faceHalfedge[f];
      int h = h0;
      do {
        const int g = topo.face[h ^ 1];
        if (g >= 0 && !isCut(h / 2) && regionOfFace[g] < 0) {
          regionOfFace[g] = id;
          stack.push_back(g);
        }
        h = topo.next[h];
      } while (h != h0);
    }
  }
  return regions;
}

} // namespace ql
