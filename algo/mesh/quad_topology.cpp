#include "algo/mesh/quad_topology.h"

#include "algo/core/error.h"

namespace ql {

std::vector<int> QuadTopology::outgoing(int v) const {
  std::vector<int> out;
  int h0 = vertexHalfedge[v];
  if (h0 < 0) return out;
  int h = h0;
  do {
    out.push_back(h);
    h = left(h); // counter-clockwise: opp(prev(h))
    QL_ASSERT(int(out.size()) <= numHalfedges, "vertex fan does not close");
  } while (h != h0);
  return out;
}

QuadTopology buildQuadTopology(const Mesh& mesh) {
  QuadTopology t;
  t.numVertices = int(mesh.n_vertices());
  t.numEdges = int(mesh.n_edges());
  t.numFaces = int(mesh.n_faces());
  t.numHalfedges = int(mesh.n_halfedges());
  t.next.resize(t.numHalfedges);
  t.prev.resize(t.numHalfedges);
  t.to.resize(t.numHalfedges);
  t.face.resize(t.numHalfedges);
  for (int h = 0; h < t.numHalfedges; ++h) {
    Mesh::HalfedgeHandle hh(h);
    t.next[h] = mesh.next_halfedge_handle(hh).idx();
    t.prev[h] = mesh.prev_halfedge_handle(hh).idx();
    t.to[h] = mesh.to_vertex_handle(hh).idx();
    t.face[h] = mesh.face_handle(hh).idx();
  }
  t.faceHalfedge.resize(t.numFaces);
  for (int f = 0; f < t.numFaces; ++f) {
    Mesh::FaceHandle fh(f);
    int h = mesh.halfedge_handle(fh).idx();
    int count = 0;
    for (int g = h;; g = t.next[g]) {
      ++count;
      if (t.next[g] == h) break;
      QL_ASSERT(count <= 4, "face " + std::to_string(f) + " is not a quad");
    }
    QL_ASSERT(count == 4, "face " + std::to_string(f) + " is not a quad");
    t.faceHalfedge[f] = h;
  }
  t.vertexHalfedge.resize(t.numVertices);
  t.valence.assign(t.numVertices, 0);
  t.boundaryVertex.assign(t.numVertices, 0);
  t.irregularVertex.assign(t.numVertices, 0);
  for (int v = 0; v < t.numVertices; ++v) {
    Mesh::VertexHandle vh(v);
    t.vertexHalfedge[v] = mesh.halfedge_handle(vh).idx();
  }
  for (int h = 0; h < t.numHalfedges; ++h) {
    if (t.face[h] < 0) t.boundaryVertex[t.to[h]] = 1;
    ++t.valence[t.to[h]];
  }
  for (int v = 0; v < t.numVertices; ++v) {
    bool irregular = t.boundaryVertex[v] ? (t.valence[v] != 3) : (t.valence[v] != 4);
    t.irregularVertex[v] = irregular ? 1 : 0;
    if (irregular) t.irregularVertices.push_back(v);
  }
  t.blockingVertex.resize(t.numVertices);
  for (int v = 0; v < t.numVertices; ++v) t.blockingVertex[v] = t.irregularVertex[v] | t.boundaryVertex[v];
  t.portOfHalfedge.assign(t.numHalfedges, -1);
  for (int v : t.irregularVertices) {
    if (t.boundaryVertex[v]) {
      // Open meshes (ALGORITHM.md 9): ports are the interior outgoing halfedges; start after the boundary.
      for (int h : t.outgoing(v)) {
        if (t.face[h] < 0 || t.face[h ^ 1] < 0) continue;
        t.portOfHalfedge[h] = int(t.ports.size());
        t.ports.push_back(h);
      }
      continue;
    }
    for (int h : t.outgoing(v)) {
      t.portOfHalfedge[h] = int(t.ports.size());
      t.ports.push_back(h);
    }
  }
  std::vector<char> seen(t.numHalfedges, 0);
  t.boundaryLoopStart.assign(1, 0);
  for (int h = 0; h < t.numHalfedges; ++h) {
    if (t.face[h] >= 0 || seen[h]) continue;
    ++t.boundaryLoops;
    for (int g = h; !seen[g]; g = t.next[g]) {
      QL_ASSERT(t.face[g] < 0, "boundary loop from halfedge " + std::to_string(h) + " leaves the boundary");
      seen[g] = 1;
      t.boundaryHalfedges.push_back(g);
    }
    t.boundaryLoopStart.push_back(int(t.boundaryHalfedges.size()));
  }
  if (t.boundaryLoops == 0) t.boundaryLoopStart.clear();
  // Components: faces joined across interior edges.
  t.faceComponent.assign(t.numFaces, -1);
  t.components = 0;
  std::vector<int> queue;
  for (int f0 = 0; f0 < t.numFaces; ++f0) {
    if (t.faceComponent[f0] >= 0) continue;
    t.componentFirstFace.push_back(f0);
    t.faceComponent[f0] = t.components;
    queue.assign(1, f0);
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int h0 = t.faceHalfedge[queue[qi]];
      int h = h0;
      do {
        const int g = t.face[h ^ 1];
        if (g >= 0 && t.faceComponent[g] < 0) {
          t.faceComponent[g] = t.components;
          queue.push_back(g);
        }
        h = t.next[h];
      } while (h != h0);
    }
    ++t.components;
  }
  t.euler = t.numVertices - t.numEdges + t.numFaces;
  t.genus = (2 * t.components - t.euler - t.boundaryLoops) / 2;
  return t;
}

} // namespace ql
