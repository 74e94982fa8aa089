// Meshes of several connected components for tests: given meshes side by side as one mesh.
#pragma once
#include <vector>

#include "algo/mesh/mesh.h"

namespace qltest {

// The meshes side by side as one mesh (part k moved by 4k along x); faces and vertices keep their order.
inline ql::Mesh disjointUnion(const std::vector<ql::Mesh>& parts) {
  ql::Mesh out;
  for (size_t k = 0; k < parts.size(); ++k) {
    const ql::Mesh& m = parts[k];
    std::vector<ql::Mesh::VertexHandle> map;
    for (auto vh : m.vertices())
      map.push_back(out.add_vertex(m.point(vh) + ql::Mesh::Point(4.0 * double(k), 0, 0)));
    for (auto fh : m.faces()) {
      std::vector<ql::Mesh::VertexHandle> f;
      for (auto vh : m.fv_range(fh))
        f.push_back(map[size_t(vh.idx())]);
      out.add_face(f);
    }
  }
  return out;
}

} // namespace qltest
