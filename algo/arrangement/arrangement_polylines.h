// Reading a selection into an arrangement build (ALGORITHM.md 6): the selection checked, the selected polylines'
// pieces (joints, face chords, edge runs), and on an open mesh the boundary loops as fixed polys (9). Internal to the
// arrangement; not part of the library's interface.
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "algo/arrangement/arrangement_internal.h"

namespace ql {
namespace arrangement_detail {

// A joint between two pieces of a polyline, keyed by its point's kind and id (edge joints are refined by t later).
struct JointKey {
  uint64_t key = 0; // kind << 32 | id
  int poly = -1, piece = -1;
  bool operator<(const JointKey& o) const {
    if (key != o.key) return key < o.key;
    return poly != o.poly ? poly < o.poly : piece < o.piece;
  }
};

inline SurfaceLocation vertexLocation(int v) {
  SurfaceLocation l;
  l.kind = SurfaceLocation::Vertex;
  l.id = v;
  return l;
}

inline std::string candidateText(int id) {
  return "candidate " + std::to_string(id);
}

// True when vertex v is a vertex node: irregular, or one of b's boundary node vertices.
inline bool isVertexNode(const Built& b, int v) {
  return b.topo->irregular(v) || std::binary_search(b.boundaryNodeVertex.begin(), b.boundaryNodeVertex.end(), v);
}

// Starts b for `selection` on the mesh: the selection sorted and checked (each id exists, none twice).
void setSelection(Built& b, const Mesh& mesh, const QuadTopology& topo, const CandidateSet& candidates,
                  const std::vector<int>& selection);

// Reads the selected polylines and the boundary loops into b (pieces, joints, chords, runs, the boundary node
// vertices) and lists every interior joint of a selected polyline in jointKeys.
void readSelection(Built& b, std::vector<JointKey>& jointKeys);

} // namespace arrangement_detail
} // namespace ql
