// Open meshes for tests made from closed ones: a mesh with one face taken out.
#pragma once
#include <vector>

#include "algo/mesh/mesh.h"

namespace qltest {

// The mesh without face `drop` (same vertices, faces in order).
inline ql::Mesh withoutFace(const ql::Mesh& in, int drop) {
  ql::Mesh mesh;
  for (auto vh : in.vertices())
    mesh.add_vertex(in.point(vh));
  for (auto fh : in.faces()) {
    if (fh.idx() == drop) continue;
    std::vector<ql::Mesh::VertexHandle> f;
    for (auto vh : in.fv_range(fh))
      f.push_back(ql::Mesh::VertexHandle(vh.idx()));
    mesh.add_face(f);
  }
  return mesh;
}

} // namespace qltest
