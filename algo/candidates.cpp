// Candidates from the STAs of every port: de-duplication, energies and the geodesic pieces (ALGORITHM.md 4-5).
#include <algorithm>
#include <tuple>

#include "algo/candidates.h"
#include "algo/error.h"

namespace ql {

namespace {

int cornerIndex(const QuadTopology& t, int f, int h) {
  int g = t.faceHalfedge[f];
  for (int k = 0; k < 4; ++k, g = t.next[g])
    if (g == h) return k;
  throw InternalError("halfedge " + std::to_string(h) + " is not on face " + std::to_string(f));
}

// Chart cell (i, j) of a candidate, given the x-direction hx at (i, j): the mesh face and a map of the cell's
// local coordinates (a, b) in [0,1]^2 into that face's frame. The map is a symmetry of the unit square, so each
// face coordinate is a, 1 - a, b or 1 - b.
struct CellMap {
  int face = -1;
  int ou = 0, ov = 0;         // image of local (0,0), a corner
  int au = 0, av = 0;         // image of local (1,0) minus that corner (a unit axis vector)
  int bu = 0, bv = 0;         // image of local (0,1) minus that corner
  static Rat coord(int o, int ca, int cb, const Rat& a, const Rat& b) {
    const Rat& r = ca != 0 ? a : b;
    const int sgn = ca != 0 ? ca : cb;
    Rat out = r;
    if (sgn < 0) out.n = -out.n;
    if (o != 0) out.n += out.d; // 1 + (+-r)
    return out;
  }
  FacePoint map(const Rat& a, const Rat& b) const { return {coord(ou, au, bu, a, b), coord(ov, av, bv, a, b)}; }
};

CellMap cellMap(const QuadTopology& t, int hx, bool left) {
  static const int cu[4] = {0, 1, 1, 0}, cv[4] = {0, 0, 1, 1};
  CellMap m;
  int o, x, y; // corner indices of local (0,0), (1,0), (0,1)
  if (left) {
    m.face = t.face[hx];
    QL_ASSERT(m.face >= 0, "chart cell outside the mesh");
    int k = cornerIndex(t, m.face, hx);
    o = k; x = (k + 1) % 4; y = (k + 3) % 4;
  } else {
    int g = hx ^ 1;
    m.face = t.face[g];
    QL_ASSERT(m.face >= 0, "chart cell outside the mesh");
    int k = cornerIndex(t, m.face, g);
    o = (k + 1) % 4; x = k; y = (k + 2) % 4;
  }
  m.ou = cu[o]; m.ov = cv[o];
  m.au = cu[x] - cu[o]; m.av = cv[x] - cv[o];
  m.bu = cu[y] - cu[o]; m.bv = cv[y] - cv[o];
  return m;
}

PolylinePiece edgePiece(int h) {
  PolylinePiece p;
  p.halfedge = h;
  return p;
}

// Builds the pieces of the geodesic representative (0,0)->(1,0)->(X-1,Y)->(X,Y).
std::vector<PolylinePiece> buildPieces(const QuadTopology& t, const Candidate& c) {
  std::vector<PolylinePiece> pieces;
  {
    // Exact count: edges for Y = 0 or X = 2; otherwise the two port edges plus one piece per cell the segment
    // crosses, (X-2) + Y - gcd(X-2, Y).
    int64_t n = c.Y == 0 ? c.X : (c.X == 2 ? c.Y + 2 : (c.X - 2) + c.Y - int64_t(Rat::gcd64(c.X - 2, c.Y)) + 2);
    pieces.reserve(size_t(n));
  }
  const int e0 = c.halfedge0;
  if (c.Y == 0) {
    int h = e0;
    for (int i = 0; i < c.X; ++i) {
      pieces.push_back(edgePiece(h));
      if (i + 1 < c.X) h = t.straight(h);
    }
    QL_ASSERT((h ^ 1) == c.halfedge1, "initial separatrix of candidate " + std::to_string(c.id) + " misses its end");
    return pieces;
  }
  const bool left = c.side == StaSide::Left;
  pieces.push_back(edgePiece(e0));
  int hx = t.straight(e0); // x-direction at (1, 0)
  if (c.X == 2) {
    for (int j = 0; j < c.Y; ++j) {
      pieces.push_back(edgePiece(left ? t.left(hx) : t.right(hx)));
      hx = left ? t.upLeft(hx) : t.upRight(hx);
    }
  } else {
    // Straight segment from (1,0) to (X-1,Y), with the integer parameter s in [0, dx*dy]:
    // x = 1 + s/dy, y = s/dx. Breakpoints (x or y an integer) are the multiples of dy and of dx, merged.
    const int64_t dx = c.X - 2, dy = c.Y, D = dx * dy;
    int ci = 1, cj = 0; // current cell, hx is its x-direction
    int64_t sa = 0;
    while (sa < D) {
      int64_t nextX = (sa / dy + 1) * dy, nextY = (sa / dx + 1) * dx;
      int64_t sb = std::min(nextX, nextY);
      // The cell holding the open piece (sa, sb): floors at its midpoint.
      int wantI = int(1 + (sa + sb) / (2 * dy)), wantJ = int((sa + sb) / (2 * dx));
      while (ci < wantI) { hx = t.straight(hx); ++ci; }
      while (cj < wantJ) { hx = left ? t.upLeft(hx) : t.upRight(hx); ++cj; }
      CellMap m = cellMap(t, hx, left);
      PolylinePiece p;
      p.face = m.face;
      p.a = m.map(Rat(sa + dy * (1 - ci), dy), Rat(sa - dx * cj, dx));
      p.b = m.map(Rat(sb + dy * (1 - ci), dy), Rat(sb - dx * cj, dx));
      pieces.push_back(p);
      sa = sb;
    }
    // Walk hx on to (X-1, Y).
    while (ci < c.X - 1) { hx = t.straight(hx); ++ci; }
    while (cj < c.Y) { hx = left ? t.upLeft(hx) : t.upRight(hx); ++cj; }
  }
  // hx is now the x-direction at (X-1, Y), the reverse of e1.
  QL_ASSERT(hx == (c.halfedge1 ^ 1), "candidate " + std::to_string(c.id) + " does not reach its far port");
  pieces.push_back(edgePiece(hx));
  return pieces;
}

} // namespace

CandidateSet findCandidates(const QuadTopology& topo, const CandidateOptions& options) {
  QL_ASSERT(options.alphaMilli >= 1000, "alpha below 1");
  struct Keyed {
    int a, b, side, X, Y, sweepPort, otherPort;
    StaSide sweepSide;
    auto key() const { return std::make_tuple(a, b, side, X, Y); }
  };
  std::vector<Keyed> all;
  all.reserve(topo.ports.size() * 8);
  CandidateSet set;
  const int P = int(topo.ports.size());
  for (int p = 0; p < P; ++p) {
    for (StaSide s : {StaSide::Left, StaSide::Right}) {
      for (const StaFind& f : sweepPort(topo, p, s, options.maxWid)) {
        if (f.port1 == f.port0) {
          ++set.stats.droppedSelfPort;
          continue;
        }
        Keyed k;
        k.a = std::min(f.port0, f.port1);
        k.b = std::max(f.port0, f.port1);
        k.side = f.Y == 0 ? 0 : int(f.side);
        k.X = f.X;
        k.Y = f.Y;
        k.sweepPort = f.port0;
        k.otherPort = f.port1;
        k.sweepSide = f.side;
        all.push_back(k);
      }
    }
  }
  std::sort(all.begin(), all.end(), [](const Keyed& l, const Keyed& r) {
    return std::make_tuple(l.a, l.b, l.side, l.X, l.Y, l.sweepPort, int(l.sweepSide)) <
           std::make_tuple(r.a, r.b, r.side, r.X, r.Y, r.sweepPort, int(r.sweepSide));
  });
  set.ofPort.assign(P, {});
  for (size_t i = 0; i < all.size(); ++i) {
    if (i > 0 && all[i].key() == all[i - 1].key()) continue;
    const Keyed& k = all[i];
    Candidate c;
    c.id = int(set.candidates.size());
    c.port0 = k.sweepPort;
    c.port1 = k.otherPort;
    c.halfedge0 = topo.ports[c.port0];
    c.halfedge1 = topo.ports[c.port1];
    c.vertex0 = topo.from(c.halfedge0);
    c.vertex1 = topo.from(c.halfedge1);
    c.side = k.Y == 0 ? StaSide::None : k.sweepSide;
    c.X = k.X;
    c.Y = k.Y;
    c.energy = candidateEnergy(c.X, c.Y, options.alphaMilli);
    c.pieces = buildPieces(topo, c);
    set.ofPort[c.port0].push_back(c.id);
    set.ofPort[c.port1].push_back(c.id);
    ++set.stats.count;
    if (c.Y == 0) {
      ++set.stats.wid0;
    } else {
      ++set.stats.widPositive;
      if (c.side == StaSide::Left) ++set.stats.staLeft;
      else ++set.stats.staRight;
    }
    set.candidates.push_back(std::move(c));
  }
  return set;
}

void setAlpha(CandidateSet& set, int64_t alphaMilli) {
  QL_ASSERT(alphaMilli >= 1000, "alpha below 1");
  for (Candidate& c : set.candidates) c.energy = candidateEnergy(c.X, c.Y, alphaMilli);
}

OpenMesh::Vec3d facePointPosition(const Mesh& mesh, const QuadTopology& topo, int face, const FacePoint& p) {
  OpenMesh::Vec3d c[4];
  int h = topo.faceHalfedge[face];
  for (int k = 0; k < 4; ++k, h = topo.next[h]) c[k] = mesh.point(Mesh::VertexHandle(topo.from(h)));
  const double u = p.u.toDouble(), v = p.v.toDouble();
  return c[0] * ((1 - u) * (1 - v)) + c[1] * (u * (1 - v)) + c[2] * (u * v) + c[3] * ((1 - u) * v);
}

std::vector<OpenMesh::Vec3d> candidatePolyline3d(const Mesh& mesh, const QuadTopology& topo, const Candidate& c,
                                                 int samplesPerPiece) {
  std::vector<OpenMesh::Vec3d> pts;
  pts.push_back(mesh.point(Mesh::VertexHandle(c.vertex0)));
  const int n = std::max(1, samplesPerPiece);
  for (const PolylinePiece& p : c.pieces) {
    if (p.isEdge()) {
      pts.push_back(mesh.point(Mesh::VertexHandle(topo.to[p.halfedge])));
      continue;
    }
    for (int s = 1; s <= n; ++s) {
      Rat t(s, n);
      FacePoint q{p.a.u + t * (p.b.u - p.a.u), p.a.v + t * (p.b.v - p.a.v)};
      pts.push_back(facePointPosition(mesh, topo, p.face, q));
    }
  }
  return pts;
}

} // namespace ql
