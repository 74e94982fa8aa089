#include "algo/candidates/candidate_lengths.h"

#include <cmath>
#include <string>

#include "algo/core/error.h"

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
  auto length = [&](int h) { return dist(t.from(h), t.to[h]); };
  Sides s;
  const bool left = c.side == StaSide::Left;
  // The same x-edge one row up (the far side of its cell).
  auto up = [&](int h) { return left ? t.upLeft(h) : t.upRight(h); };
  // Row 0: e0 from (0, 0), then straight on to (X, 0). hx: the x-edge from (1, j) to (2, j); hLast: the x-edge that
  // arrives at (X, j).
  int h = c.halfedge0;
  s.bottom = length(h);
  int hx = -1;
  for (int i = 1; i < c.X; ++i) {
    h = t.straight(h);
    if (i == 1) hx = h;
    s.bottom += length(h);
  }
  int hLast = h;
  int first = t.from(c.halfedge0), last = t.to[hLast]; // (0, j) and (X, j)
  for (int j = 1; j <= c.Y; ++j) {
    QL_ASSERT(hx >= 0, "candidate " + std::to_string(c.id) + ": chart row without an x-direction");
    hx = up(hx);
    hLast = up(hLast); // the cells of column X-1 lie in the rectangle: every x-edge of them is a mesh edge
    const int nextFirst = t.to[t.left(t.left(hx))]; // behind (1, j), a regular vertex
    s.left += dist(first, nextFirst);
    s.right += dist(last, t.to[hLast]);
    first = nextFirst;
    last = t.to[hLast];
  }
  if (c.Y == 0) {
    s.top = s.bottom;
  } else {
    // Row Y: from (0, Y) to (1, Y), then along to (X, Y).
    s.top = dist(first, t.from(hx));
    int g = hx;
    for (int i = 1; i < c.X; ++i) {
      if (i > 1) g = t.straight(g);
      s.top += length(g);
    }
    QL_ASSERT(g == hLast, "candidate " + std::to_string(c.id) + ": row Y of its chart does not reach (X, Y)");
  }
  QL_ASSERT(last == c.vertex1, "candidate " + std::to_string(c.id) + ": the measured chart misses its far vertex");
  return s;
}

int64_t milli(double length, double unit) {
  return std::llround(1000.0 * length / unit);
}

} // namespace

void measureGeometricLengths(const Mesh& mesh, const QuadTopology& topo, CandidateSet& set) {
  // Coordinates far beyond 1e150 make an edge's squared length, and so its length, overflow to infinity.
  for (auto eh : mesh.edges())
    if (!std::isfinite(mesh.calc_edge_length(eh))) {
      const auto h = mesh.halfedge_handle(eh, 0);
      throw InputError("--length geometric: the edge from vertex " + std::to_string(mesh.from_vertex_handle(h).idx()) +
                       " to vertex " + std::to_string(mesh.to_vertex_handle(h).idx()) +
                       " is too long to measure (its length overflows; huge coordinates?)");
    }
  const double unit = meanEdgeLength(mesh);
  if (!std::isfinite(unit))
    throw InputError(
        "--length geometric: the mesh's edge lengths add up beyond the range of doubles (huge coordinates?)");
  for (Candidate& c : set.candidates) {
    if (!c.explicitPieces.empty() || c.halfedge0 < 0) continue;
    if (!(unit > 0)) throw InputError("--length geometric: the mesh's edges have no length");
    const Sides s = measureRectangle(mesh, topo, c);
    c.extMilli = milli(0.5 * (s.bottom + s.top), unit);
    c.widMilli = milli(0.5 * (s.left + s.right), unit);
  }
}

} // namespace ql
