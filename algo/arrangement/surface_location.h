// A point of the surface, located exactly: at a vertex, on an edge or inside a face.
#pragma once
#include "algo/candidates/candidates.h"
#include "algo/core/rational.h"

namespace ql {

// Where a layout node sits on the surface.
struct SurfaceLocation {
  enum Kind { Vertex, Edge, Face } kind = Vertex;
  int id = -1;  // vertex index, edge index, or face index
  Rat t;        // Edge: parameter along halfedge 2*id, from its from-vertex (0) to its to-vertex (1)
  FacePoint p;  // Face: point in the face frame
};

} // namespace ql
