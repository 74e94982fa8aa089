// The STA sweep of one port and side (ALGORITHM.md 4).
#include <algorithm>
#include <climits>

#include "algo/candidates/candidates.h"
#include "algo/core/error.h"

namespace ql {

namespace {

// Per-thread scratch marks: which vertices this sweep met, and at which chart position.
struct SweepMarks {
  struct Mark {
    int stamp = 0;  // sweep number of the last sweep that met the vertex
    int column = 0; // least column it was met at in that sweep
  };
  std::vector<Mark> marks;
  int current = 0;
  void begin(int numVertices) {
    if (int(marks.size()) < numVertices) {
      marks.assign(numVertices, Mark{});
      current = 0;
    }
    if (++current == INT_MAX) {
      std::fill(marks.begin(), marks.end(), Mark{});
      current = 1;
    }
  }
  // Records v at column i; returns the least column it was met at before, or -1. (A vertex can be met many
  // times in a chart that winds round the surface; the least earlier column gives the strongest narrowing.)
  int visit(int v, int i) {
    Mark& m = marks[v];
    if (m.stamp == current) {
      int before = m.column;
      if (i < before) m.column = i;
      return before;
    }
    m.stamp = current;
    m.column = i;
    return -1;
  }
};

thread_local SweepMarks marks;

bool blocks(const QuadTopology& t, int v) { return t.blockingVertex[v] != 0; }

} // namespace

std::vector<StaFind> sweepPort(const QuadTopology& topo, int port, StaSide side, int maxWid, SweepRule rule,
                               bool* budgetSpent) {
  QL_ASSERT(side == StaSide::Left || side == StaSide::Right, "sweep side must be left or right");
  QL_ASSERT(port >= 0 && port < int(topo.ports.size()), "port index out of range");
  std::vector<StaFind> finds;
  const bool immersed = rule == SweepRule::Immersed;
  // The immersed rule's budget: the chart vertices it meets above row 0 (a rectangle that covers the surface more
  // than once is cut at the mesh's vertex count, and a column walk round a cylinder ends).
  long budget = topo.numVertices;
  marks.begin(topo.numVertices);
  // The injective rule narrows a row at a vertex met before (at the least earlier column); the immersed rule never.
  auto narrowAtRepeat = [&](long& ext, int v, int i) {
    if (immersed) return;
    const int before = marks.visit(v, i);
    if (before >= 0) ext = std::min<long>(ext, std::max(before, i) - 1);
  };
  const bool left = side == StaSide::Left;
  const int e0 = topo.ports[port];
  // e1 leaves the blocking vertex v1 back along the walk: a port when v1 is irregular; when v1 is a regular boundary
  // vertex (valence 3, reached along its one interior edge) the STA ends on the boundary (ALGORITHM.md 9).
  auto emit = [&](int e1, int X, int Y) {
    const int p1 = topo.portOfHalfedge[e1];
    QL_ASSERT(p1 >= 0 || (topo.boundaryVertex[topo.from(e1)] && !topo.irregular(topo.from(e1))),
              "STA of port " + std::to_string(port) + " ends at vertex " + std::to_string(topo.from(e1)) +
                  " without a port there");
    StaFind f;
    f.port0 = port;
    f.port1 = p1;
    f.halfedge1 = e1;
    f.side = side;
    f.X = X;
    f.Y = Y;
    finds.push_back(f);
  };

  // Row 0: straight from (1,0) to the first irregular (or boundary) vertex, whatever repeats on the way.
  long ext = LONG_MAX;
  int h = e0; // halfedge arriving at column i
  int i = 1;
  int hx1 = -1; // x-direction at (1, j)
  for (;;) {
    int v = topo.to[h];
    if (blocks(topo, v)) break;
    narrowAtRepeat(ext, v, i);
    int hn = topo.straight(h);
    if (i == 1) hx1 = hn;
    h = hn;
    ++i;
    QL_ASSERT(i <= topo.numHalfedges + 1, "row 0 of port " + std::to_string(port) + " does not end");
  }
  const int c0 = i;
  emit(h ^ 1, c0, 0);
  ext = std::min<long>(ext, c0 - 1);
  const int hxStart = hx1; // x-direction at (1, 0); -1 when row 0 ends at (1, 0)

  for (int j = 1;; ++j) {
    if (ext < 1 || (maxWid >= 0 && j > maxWid)) break;
    // The immersed rule keeps only Y <= X, and X <= ext + 1 from here on: no later row can add an STA.
    if (immersed && j > ext + 1) break;
    // Up column 1 from (1, j-1) to (1, j).
    int up = left ? topo.left(hx1) : topo.right(hx1);
    if (topo.face[left ? hx1 : (hx1 ^ 1)] < 0) break; // no face on this side (boundary)
    int v = topo.to[up];
    if (blocks(topo, v)) break;
    if (immersed && --budget < 0) break;
    narrowAtRepeat(ext, v, 1);
    if (ext < 1) break;
    hx1 = left ? topo.upLeft(hx1) : topo.upRight(hx1);
    // Column 1 back at (1, 0) with the same x-direction: every later row repeats an earlier one (immersed rule;
    // the injective rule has stopped before, at the repeated vertex).
    if (hx1 == hxStart) break;
    h = hx1; // arriving at column 2
    for (i = 2; i <= ext + 1; ++i) {
      int w = topo.to[h];
      if (immersed && --budget < 0) break;
      if (blocks(topo, w)) {
        if (!immersed || j <= i) emit(h ^ 1, i, j); // immersed STAs wider than long are left out
        ext = i - 1;
        break;
      }
      narrowAtRepeat(ext, w, i);
      if (i >= ext + 1) break;
      h = topo.straight(h);
    }
    if (budget < 0) break;
  }
  if (budgetSpent) *budgetSpent = budget < 0; // only the immersed rule spends it
  return finds;
}

} // namespace ql
