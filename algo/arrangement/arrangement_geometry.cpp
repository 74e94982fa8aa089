#include "algo/arrangement/arrangement_geometry.h"

#include <string>

#include "algo/core/error.h"

namespace ql {

namespace {

__int128 abs128(__int128 a) {
  return a < 0 ? -a : a;
}

int halfPlane(const RayDir& a) {
  return (a.y < 0 || (a.y == 0 && a.x < 0)) ? 1 : 0;
}

} // namespace

RayDir rayDir(const Rat& x, const Rat& y) {
  __int128 X = (__int128)x.n * y.d, Y = (__int128)y.n * x.d;
  QL_ASSERT(X != 0 || Y != 0, "zero direction");
  __int128 a = abs128(X), b = abs128(Y);
  while (b != 0) {
    __int128 t = a % b;
    a = b;
    b = t;
  }
  X /= a;
  Y /= a;
  QL_ASSERT(abs128(X) <= INT64_MAX && abs128(Y) <= INT64_MAX, "direction overflow");
  return RayDir{(int64_t)X, (int64_t)Y};
}

RayDir turn(const RayDir& d, int quarter) {
  switch (((quarter % 4) + 4) % 4) {
  case 0:
    return d;
  case 1:
    return RayDir{-d.y, d.x};
  case 2:
    return RayDir{-d.x, -d.y};
  default:
    return RayDir{d.y, -d.x};
  }
}

bool angleLess(const RayDir& a, const RayDir& b) {
  int ha = halfPlane(a), hb = halfPlane(b);
  if (ha != hb) return ha < hb;
  return (__int128)a.x * b.y - (__int128)a.y * b.x > 0;
}

bool ccwBetween(const RayDir& a, const RayDir& x, const RayDir& b) {
  if (angleLess(a, b)) return angleLess(a, x) && angleLess(x, b);
  return angleLess(a, x) || angleLess(x, b);
}

int compareLocation(const SurfaceLocation& a, const SurfaceLocation& b) {
  if (a.kind != b.kind) return a.kind < b.kind ? -1 : 1;
  if (a.id != b.id) return a.id < b.id ? -1 : 1;
  if (a.kind == SurfaceLocation::Edge) return cmp(a.t, b.t);
  if (a.kind == SurfaceLocation::Face) {
    int c = cmp(a.p.u, b.p.u);
    return c != 0 ? c : cmp(a.p.v, b.p.v);
  }
  return 0;
}

BoundaryPoint locateBoundaryPoint(const QuadTopology& topo, int face, const FacePoint& p, const char* what, int id,
                                  int piece) {
  const Rat zero(0), one(1);
  auto fail = [&](const std::string& why) {
    throw InputError(std::string(what) + " " + std::to_string(id) + " piece " + std::to_string(piece) + ": point (" +
                     p.u.str() + ", " + p.v.str() + ") of face " + std::to_string(face) + " " + why);
  };
  if (p.u < zero || p.u > one || p.v < zero || p.v > one) fail("is outside the face");
  const bool u0 = p.u == zero, u1 = p.u == one, v0 = p.v == zero, v1 = p.v == one;
  BoundaryPoint bp;
  if ((u0 || u1) && (v0 || v1)) {
    int k = v0 ? (u0 ? 0 : 1) : (u1 ? 2 : 3);
    bp.side = k;
    bp.loc.kind = SurfaceLocation::Vertex;
    bp.loc.id = topo.from(topo.faceCorner(face, k));
    return bp;
  }
  Rat s;
  if (v0) {
    bp.side = 0;
    s = p.u;
  } else if (u1) {
    bp.side = 1;
    s = p.v;
  } else if (v1) {
    bp.side = 2;
    s = one - p.u;
  } else if (u0) {
    bp.side = 3;
    s = one - p.v;
  } else
    fail("is not on the face boundary");
  int h = topo.faceCorner(face, bp.side);
  bp.loc.kind = SurfaceLocation::Edge;
  bp.loc.id = h / 2;
  bp.loc.t = (h & 1) == 0 ? s : one - s;
  return bp;
}

int fanSlot(const QuadTopology& topo, int h) {
  const int v = topo.from(h);
  int g = topo.vertexHalfedge[v], i = 0;
  while (g != h) {
    g = topo.left(g);
    ++i;
    QL_ASSERT(i <= topo.valence[v], "halfedge " + std::to_string(h) + " is not in the fan of its vertex");
  }
  return i;
}

RayDir faceDirAtPoint(const QuadTopology& topo, int face, const BoundaryPoint& bp, const RayDir& d) {
  const int hk = topo.faceCorner(face, bp.side);
  if (bp.loc.kind == SurfaceLocation::Vertex) return turn(d, fanSlot(topo, hk) - bp.side);
  QL_ASSERT(bp.loc.kind == SurfaceLocation::Edge, "direction at a point that is not on a face boundary");
  return (hk & 1) == 0 ? turn(d, -bp.side) : turn(d, 2 - bp.side);
}

RayDir halfedgeDirAtVertex(const QuadTopology& topo, int h) {
  return turn(RayDir{1, 0}, fanSlot(topo, h));
}

FacePoint sidePoint(int side, const Rat& s) {
  const Rat zero(0), one(1);
  switch (side) {
  case 0:
    return {s, zero};
  case 1:
    return {one, s};
  case 2:
    return {one - s, one};
  default:
    return {zero, one - s};
  }
}

Rat perimeterParam(const FacePoint& p) {
  const Rat zero(0), one(1);
  if (p.v == zero && p.u < one) return p.u;
  if (p.u == one && p.v < one) return Rat(1) + p.v;
  if (p.v == one && p.u > zero) return Rat(3) - p.u;
  QL_ASSERT(p.u == zero, "perimeter parameter of a point not on the boundary");
  return Rat(4) - p.v;
}

OpenMesh::Vec3d locationPosition(const Mesh& mesh, const QuadTopology& topo, const SurfaceLocation& loc) {
  auto P = [&](int v) { return mesh.point(Mesh::VertexHandle(v)); };
  if (loc.kind == SurfaceLocation::Vertex) return P(loc.id);
  if (loc.kind == SurfaceLocation::Edge) {
    const int h = 2 * loc.id;
    const double t = loc.t.toDouble();
    return P(topo.from(h)) * (1 - t) + P(topo.to[h]) * t;
  }
  OpenMesh::Vec3d c[4];
  int h = topo.faceHalfedge[loc.id];
  for (int k = 0; k < 4; ++k, h = topo.next[h])
    c[k] = P(topo.from(h));
  const double u = loc.p.u.toDouble(), v = loc.p.v.toDouble();
  return c[0] * ((1 - u) * (1 - v)) + c[1] * (u * (1 - v)) + c[2] * (u * v) + c[3] * ((1 - u) * v);
}

} // namespace ql
