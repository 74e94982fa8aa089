// Exact local geometry for the arrangement (ALGORITHM.md 6): canonical surface points, integer ray directions in
// the local frame of a point (face, two faces around an edge, the 2x2 grid of a regular vertex) and their ccw order.
#pragma once
#include <cstdint>

#include "algo/arrangement/surface_location.h"
#include "algo/mesh/quad_topology.h"

namespace ql {

// An exact direction: a primitive integer vector in some local frame.
struct RayDir {
  int64_t x = 0, y = 0;
  bool operator==(const RayDir& o) const { return x == o.x && y == o.y; }
};

// The primitive integer vector with the direction of (x, y); (0, 0) is an internal error.
RayDir rayDir(const Rat& x, const Rat& y);
// d turned counter-clockwise by quarter * 90 degrees (any integer quarter).
RayDir turn(const RayDir& d, int quarter);
// Strict counter-clockwise angle order of directions, angles measured in [0, 2pi) from +x.
bool angleLess(const RayDir& a, const RayDir& b);
// True when x lies strictly inside the counter-clockwise sweep from a to b (all three distinct).
bool ccwBetween(const RayDir& a, const RayDir& x, const RayDir& b);

// Canonical order of surface locations: kind, id, then the exact coordinates (t, or u then v).
int compareLocation(const SurfaceLocation& a, const SurfaceLocation& b);
inline bool sameLocation(const SurfaceLocation& a, const SurfaceLocation& b) {
  return compareLocation(a, b) == 0;
}

// A point on the boundary of a face, located canonically; `side` is the corner index (vertex) or the side index
// (edge point: the face halfedge index 0..3) in the face's frame.
struct BoundaryPoint {
  SurfaceLocation loc;
  int side = -1;
};

// Locates a face-frame point of `face` that lies on the face's boundary. Throws InputError naming `what`
// (e.g. "candidate 3 piece 5") when the point is not on the boundary.
BoundaryPoint locateBoundaryPoint(const QuadTopology& topo, int face, const FacePoint& p, const char* what, int id,
                                  int piece);

// Index of outgoing halfedge h in the counter-clockwise fan of from(h), counted from vertexHalfedge[from(h)].
int fanSlot(const QuadTopology& topo, int h);

// A direction d given in face `face`'s frame, leaving boundary point bp of that face, in bp's local frame:
// at an edge point the frame has x along halfedge 2*edge (face(2e) above); at a regular vertex the 2x2 grid with x
// along the fan's first halfedge.
RayDir faceDirAtPoint(const QuadTopology& topo, int face, const BoundaryPoint& bp, const RayDir& d);
// The direction of outgoing halfedge h at its from-vertex (a regular vertex), in that vertex's frame.
RayDir halfedgeDirAtVertex(const QuadTopology& topo, int h);
// The direction of halfedge h (on edge e) in the frame of an edge point of e.
inline RayDir halfedgeDirAtEdge(int h) {
  return (h & 1) == 0 ? RayDir{1, 0} : RayDir{-1, 0};
}

// Point of side `side` (face halfedge index) of the unit square at parameter s along that halfedge.
FacePoint sidePoint(int side, const Rat& s);
// Perimeter parameter of a boundary point of the unit square: side + s, in [0, 4).
Rat perimeterParam(const FacePoint& p);

// 3D position of a surface location (bilinear in a face, linear on an edge).
OpenMesh::Vec3d locationPosition(const Mesh& mesh, const QuadTopology& topo, const SurfaceLocation& loc);

} // namespace ql
