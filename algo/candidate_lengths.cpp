#include "algo/candidate_lengths.h"

#include <cmath>

#include "algo/error.h"

namespace ql {

double meanEdgeLength(const Mesh& mesh) {
  double total = 0;
  size_t count = 0;
  for (auto eh : mesh.edges()) {
    total += mesh.calc_edge_length(eh);
    ++count;
  }
  return count > 0 ? total / double(count) : 0.0;
}

namespace {

// The rectangle of candidate c in its chart, measured: the lengths of its four sides.
struct Sides {
  double bottom = 0, top = 0, left = 0, right = 0;
};

Sides measureRectangle(const Mesh& mesh, const QuadTopology& t, const Candidate& c) {
  auto point = [&](int v) { return mesh.point(Mesh::VertexHandle(v)); };
  auto dist = [&](int a, int b) { return (point(a) - point(b)).norm(); };
  Sides s;
  const bool left = c.side == StaSide::Left;
  // Row j: hx is the x-direction at (1, j) (from (1, j) to (2, j)); (0, j) lies behind (1, j).
  int hx = -1;
  int prevFirst = -1, prevLast = -1; // (0, j-1) and (X, j-1)
  for (int j = 0; j <= c.Y; ++j) {
    int first, last;
    double rowLength = 0;
    if (j == 0) {
      // Row 0: e0 from (0, 0) and on straight to (X, 0).
      int h = c.halfedge0;
      first = t.from(h);
      rowLength += dist(t.from(h), t.to[h]);
      for (int i = 1; i < c.X; ++i) {
        h = t.straight(h);
        if (i == 1) hx = h;
        rowLength += dist(t.from(h), t.to[h]);
      }
      last = t.to[h];
      if (c.X == 1) hx = -1; // a candidate of one edge (Y = 0 only)
    } else {
      QL_ASSERT(hx >= 0, "candidate " + std::to_string(c.id) + ": chart row without an x-direction");
      hx = left ? t.upLeft(hx) : t.upRight(hx);
      const int back = t.left(t.left(hx)); // (1, j) -> (0, j): (1, j) is regular
      first = t.to[back];
      rowLength += dist(t.from(hx), first);
      int h = hx;
      for (int i = 1; i < c.X; ++i) {
        if (i > 1) h = t.straight(h);
        if (j == c.Y) rowLength += dist(t.from(h), t.to[h]);
      }
      last = c.X == 1 ? t.from(hx) : t.to[h];
      s.left += dist(prevFirst, first);
      s.right += dist(prevLast, last);
    }
    if (j == 0) s.bottom = rowLength;
    if (j == c.Y) s.top = rowLength;
    prevFirst = first;
    prevLast = last;
  }
  QL_ASSERT(prevLast == c.vertex1, "candidate " + std::to_string(c.id) + ": the measured chart misses its far vertex");
  return s;
}

int64_t milli(double length, double unit) { return std::llround(1000.0 * length / unit); }

} // namespace

void measureGeometricLengths(const Mesh& mesh, const QuadTopology& topo, CandidateSet& set, int64_t alphaMilli) {
  const double unit = meanEdgeLength(mesh);
  for (Candidate& c : set.candidates) {
    if (!c.explicitPieces.empty() || c.halfedge0 < 0) continue;
    if (!(unit > 0)) throw InputError("--length geometric: the mesh's edges have no length");
    const Sides s = measureRectangle(mesh, topo, c);
    c.extMilli = milli(0.5 * (s.bottom + s.top), unit);
    c.widMilli = milli(0.5 * (s.left + s.right), unit);
  }
  setAlpha(set, alphaMilli);
}

} // namespace ql
