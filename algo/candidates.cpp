// Candidates from the STAs of every port: de-duplication, energies and the geodesic pieces (ALGORITHM.md 4-5).
#include <algorithm>
#include <tuple>

#include "algo/candidates.h"
#include "algo/error.h"

namespace ql {

namespace {

const FacePoint kCorner[4] = {{Rat(0), Rat(0)}, {Rat(1), Rat(0)}, {Rat(1), Rat(1)}, {Rat(0), Rat(1)}};

int cornerIndex(const QuadTopology& t, int f, int h) {
  int g = t.faceHalfedge[f];
  for (int k = 0; k < 4; ++k, g = t.next[g])
    if (g == h) return k;
  throw InternalError("halfedge " + std::to_string(h) + " is not on face " + std::to_string(f));
}

// p + a (q - p) + b (r - p), exactly.
FacePoint affine(const FacePoint& p, const FacePoint& q, const FacePoint& r, const Rat& a, const Rat& b) {
  return {p.u + a * (q.u - p.u) + b * (r.u - p.u), p.v + a * (q.v - p.v) + b * (r.v - p.v)};
}

// Chart cell (i, j) of a candidate, given the x-direction hx at (i, j): the mesh face and a map of the cell's
// local coordinates (a, b) in [0,1]^2 into that face's frame.
struct CellMap {
  int face = -1;
  FacePoint origin, xEnd, yEnd; // images of local (0,0), (1,0), (0,1)
  FacePoint map(const Rat& a, const Rat& b) const { return affine(origin, xEnd, yEnd, a, b); }
};

CellMap cellMap(const QuadTopology& t, int hx, bool left) {
  CellMap m;
  if (left) {
    m.face = t.face[hx];
    int k = cornerIndex(t, m.face, hx);
    m.origin = kCorner[k];
    m.xEnd = kCorner[(k + 1) % 4];
    m.yEnd = kCorner[(k + 3) % 4];
  } else {
    int g = hx ^ 1;
    m.face = t.face[g];
    int k = cornerIndex(t, m.face, g);
    m.origin = kCorner[(k + 1) % 4];
    m.xEnd = kCorner[k];
    m.yEnd = kCorner[(k + 2) % 4];
  }
  QL_ASSERT(m.face >= 0, "chart cell outside the mesh");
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
    // Straight segment from (1,0) to (X-1,Y): breakpoints where x or y is an integer.
    const int64_t dx = c.X - 2, dy = c.Y;
    std::vector<Rat> ts;
    for (int64_t k = 0; k <= dx; ++k) ts.push_back(Rat(k, dx));
    for (int64_t l = 1; l < dy; ++l) ts.push_back(Rat(l, dy));
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    int ci = 1, cj = 0; // current cell, hx is its x-direction
    for (size_t s = 0; s + 1 < ts.size(); ++s) {
      Rat mid = (ts[s] + ts[s + 1]) * Rat(1, 2);
      Rat xm = Rat(1) + mid * Rat(dx), ym = mid * Rat(dy);
      int wantI = int(xm.n / xm.d), wantJ = int(ym.n / ym.d); // floors (positive values)
      while (ci < wantI) { hx = t.straight(hx); ++ci; }
      while (cj < wantJ) { hx = left ? t.upLeft(hx) : t.upRight(hx); ++cj; }
      CellMap m = cellMap(t, hx, left);
      Rat x0 = Rat(1) + ts[s] * Rat(dx), y0 = ts[s] * Rat(dy);
      Rat x1 = Rat(1) + ts[s + 1] * Rat(dx), y1 = ts[s + 1] * Rat(dy);
      PolylinePiece p;
      p.face = m.face;
      p.a = m.map(x0 - Rat(ci), y0 - Rat(cj));
      p.b = m.map(x1 - Rat(ci), y1 - Rat(cj));
      pieces.push_back(p);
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
