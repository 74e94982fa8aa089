// The exact arrangement of a selection and the quad-layout test (ALGORITHM.md 6), with the defect cuts of 7.1.
// Steps: read the polylines (joints, face chords, edge runs); overlaps; crossings in faces; group every pass of a
// polyline through a surface point, a point where two passes interleave is a node; arcs between nodes; the
// rotation system (port order at irregular nodes, exact ray angles at crossings); trace its faces; test them.
#include "algo/arrangement/arrangement.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include "algo/arrangement/arrangement_geometry.h"
#include "algo/arrangement/arrangement_internal.h"
#include "algo/arrangement/arrangement_overlaps.h"
#include "algo/arrangement/arrangement_regions.h"
#include "algo/core/error.h"

namespace ql {

using namespace arrangement_detail;

int LayoutCheck::numCrossings() const {
  int n = 0;
  for (const LayoutNode& v : nodes)
    if (!v.irregular && !v.boundary) ++n;
  return n;
}

int arrangement_detail::Built::arcAt(int poly, const PolyPos& pos) const {
  const std::vector<NodeHit>& hs = hits[poly];
  auto it = std::upper_bound(hs.begin(), hs.end(), pos,
                             [](const PolyPos& p, const NodeHit& h) { return comparePos(p, h.pos) < 0; });
  const int k = int(it - hs.begin()) - 1;
  QL_ASSERT(k >= 0 && k + 1 < int(hs.size()) && comparePos(hs[k].pos, pos) < 0,
            "position on polyline " + std::to_string(poly) + " is not inside an arc");
  return firstArc[poly] + k;
}

namespace {

// One pass of a polyline through a surface point.
struct Occurrence {
  SurfaceLocation loc;
  int poly = -1;
  PolyPos pos;
  RayDir back, fwd;
};

bool occurrenceLess(const Occurrence& a, const Occurrence& b) {
  int c = compareLocation(a.loc, b.loc);
  if (c != 0) return c < 0;
  if (a.poly != b.poly) return a.poly < b.poly;
  return comparePos(a.pos, b.pos) < 0;
}

SurfaceLocation vertexLocation(int v) {
  SurfaceLocation l;
  l.kind = SurfaceLocation::Vertex;
  l.id = v;
  return l;
}

std::string candidateText(int id) {
  return "candidate " + std::to_string(id);
}

// A joint between two pieces of a polyline, keyed by its point's kind and id (edge joints are refined by t later).
struct JointKey {
  uint64_t key = 0; // kind << 32 | id
  int poly = -1, piece = -1;
  bool operator<(const JointKey& o) const {
    if (key != o.key) return key < o.key;
    return poly != o.poly ? poly < o.poly : piece < o.piece;
  }
};

uint64_t locationKey(const SurfaceLocation& l) {
  return (uint64_t(l.kind) << 32) | uint64_t(uint32_t(l.id));
}

// Per-thread storage reused by successive checks (several checks may run at once on different threads), lent to
// the largest arrays of Built during a check: on the large meshes they would otherwise be fresh memory each time.
struct CheckScratch {
  std::vector<PolylinePiece> pieces;
  std::vector<int> cycleDarts, cycleStart, cycleOfDart;
  // traceFaces' own arrays (not lent: used only inside it)
  std::vector<const NodeHit*> dartHit;
  std::vector<char> dartBack;
  std::vector<int> start, list, fill, posInNode;
};
thread_local CheckScratch checkScratch;

// Lends the thread's storage to b for the duration of one check.
class ScratchLease {
public:
  explicit ScratchLease(Built& b) : b_(b) { swapAll(); }
  ~ScratchLease() {
    b_.pieces.clear();
    b_.cycleDarts.clear();
    b_.cycleStart.clear();
    b_.cycleOfDart.clear();
    swapAll();
  }
  ScratchLease(const ScratchLease&) = delete;
  ScratchLease& operator=(const ScratchLease&) = delete;

private:
  void swapAll() {
    b_.pieces.swap(checkScratch.pieces);
    b_.cycleDarts.swap(checkScratch.cycleDarts);
    b_.cycleStart.swap(checkScratch.cycleStart);
    b_.cycleOfDart.swap(checkScratch.cycleOfDart);
  }
  Built& b_;
};

// True when vertex v is a vertex node: irregular, or one of b's boundary node vertices.
bool isVertexNode(const Built& b, int v) {
  return b.topo->irregular(v) || std::binary_search(b.boundaryNodeVertex.begin(), b.boundaryNodeVertex.end(), v);
}

// Materializes the pieces of the selected candidates into b.pieces, poly after poly.
void gatherPieces(Built& b) {
  const int P = b.numSelected;
  PieceCounts total;
  for (int id : b.selection) {
    const PieceCounts n = candidatePieceCounts(b.set->candidates[id]);
    total.face += n.face;
    total.edge += n.edge;
  }
  b.pieces.clear();
  b.pieces.reserve(size_t(total.face + total.edge));
  b.chords.reserve(size_t(total.face));
  b.runs.reserve(size_t(total.edge));
  b.pieceStart.assign(P + 1, 0);
  for (int j = 0; j < P; ++j) {
    appendCandidatePieces(*b.topo, b.set->candidates[b.selection[j]], b.pieces);
    b.pieceStart[j + 1] = int(b.pieces.size());
  }
}

// Open meshes (ALGORITHM.md 9): the boundary loops are fixed arcs of every layout. Each loop becomes one closed poly
// of edge pieces along its boundary halfedges (the outside on their left), appended after the selected candidates.
// Its nodes are the irregular boundary vertices (corners of valence 2 included) and the regular boundary vertices
// where a selected polyline ends; a loop with none of these gets its first vertex as a node, so that it is an arc.
// A poly starts at its loop's first node in loop order.
void addBoundaryPolys(Built& b) {
  const QuadTopology& t = *b.topo;
  b.boundaryNodeVertex.clear();
  if (t.boundaryLoops == 0) return;
  for (int j = 0; j < b.numSelected; ++j) {
    const int n = b.numPieces(j);
    if (n == 0) continue;
    const PolylinePiece& last = b.piece(j, n - 1);
    if (!last.isEdge() || last.halfedge >= t.numHalfedges) continue; // readPolylines names the problem
    const int v = t.to[last.halfedge];
    if (t.boundaryVertex[v] && !t.irregular(v)) b.boundaryNodeVertex.push_back(v);
  }
  std::sort(b.boundaryNodeVertex.begin(), b.boundaryNodeVertex.end());
  b.boundaryNodeVertex.erase(std::unique(b.boundaryNodeVertex.begin(), b.boundaryNodeVertex.end()),
                             b.boundaryNodeVertex.end());
  std::vector<int> loopStarts;
  for (int k = 0; k < t.boundaryLoops; ++k) {
    const int first = t.boundaryLoopStart[k], len = t.boundaryLoopStart[k + 1] - first;
    int start = -1;
    for (int i = 0; i < len && start < 0; ++i)
      if (isVertexNode(b, t.from(t.boundaryHalfedges[first + i]))) start = i;
    if (start < 0) {
      start = 0;
      loopStarts.push_back(t.from(t.boundaryHalfedges[first]));
    }
    for (int i = 0; i < len; ++i)
      b.pieces.emplace_back().halfedge = t.boundaryHalfedges[first + (start + i) % len];
    b.pieceStart.push_back(int(b.pieces.size()));
  }
  if (!loopStarts.empty()) {
    b.boundaryNodeVertex.insert(b.boundaryNodeVertex.end(), loopStarts.begin(), loopStarts.end());
    std::sort(b.boundaryNodeVertex.begin(), b.boundaryNodeVertex.end());
  }
}

// Reads the pieces of boundary poly j: its joints (the loop's vertices) and its runs.
void readBoundaryPoly(Built& b, int j) {
  const QuadTopology& t = *b.topo;
  const int n = b.numPieces(j);
  std::vector<SurfaceLocation>& js = b.joints[j];
  js.resize(n + 1);
  b.pieceRec[j].assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const int h = b.piece(j, i).halfedge;
    if (i == 0) js[0] = vertexLocation(t.from(h));
    js[i + 1] = vertexLocation(t.to[h]);
    b.runs.push_back(RunRec{h / 2, j, i, h});
  }
  QL_ASSERT(sameLocation(js[0], js[n]), "boundary loop poly " + std::to_string(j) + " does not close");
}

// Reads the selected polylines into b (joints, chords, runs) and lists every interior joint; then the boundary
// loops (whose joints meet no candidate's: a candidate's polyline reaches the boundary only at its end).
void readPolylines(Built& b, std::vector<JointKey>& jointKeys) {
  const QuadTopology& t = *b.topo;
  const int P = b.numSelected;
  b.joints.resize(b.numPolys());
  b.pieceRec.resize(b.numPolys());
  for (int j = P; j < b.numPolys(); ++j)
    readBoundaryPoly(b, j);
  for (int j = 0; j < P; ++j) {
    const int id = b.selection[j];
    const Candidate& c = b.set->candidates[id];
    const int n = b.numPieces(j);
    if (n == 0) throw InputError(candidateText(id) + " has no polyline pieces");
    const bool generated = c.explicitPieces.empty();
    std::vector<SurfaceLocation>& js = b.joints[j];
    js.resize(n + 1);
    b.pieceRec[j].assign(n, -1);
    for (int i = 0; i < n; ++i) {
      const PolylinePiece& p = b.piece(j, i);
      SurfaceLocation start, end;
      if (p.isEdge()) {
        if (p.halfedge >= t.numHalfedges)
          throw InputError(candidateText(id) + " piece " + std::to_string(i) + ": halfedge " +
                           std::to_string(p.halfedge) + " does not exist");
        start = vertexLocation(t.from(p.halfedge));
        end = vertexLocation(t.to[p.halfedge]);
        b.runs.push_back(RunRec{p.halfedge / 2, j, i, p.halfedge});
      } else {
        if (p.face < 0 || p.face >= t.numFaces)
          throw InputError(candidateText(id) + " piece " + std::to_string(i) + ": face " + std::to_string(p.face) +
                           " does not exist");
        // Pieces generated from a chart are joined by construction (the tests check it): their starts are not
        // located again. Explicit pieces are checked joint by joint.
        start = generated && i > 0 ? js[i] : locateBoundaryPoint(t, p.face, p.a, "candidate", id, i).loc;
        end = locateBoundaryPoint(t, p.face, p.b, "candidate", id, i).loc;
        const Rat zero(0), one(1);
        bool alongEdge =
            (p.a.u == p.b.u && (p.a.u == zero || p.a.u == one)) || (p.a.v == p.b.v && (p.a.v == zero || p.a.v == one));
        if (alongEdge)
          throw InputError(candidateText(id) + " piece " + std::to_string(i) + ": face piece of face " +
                           std::to_string(p.face) + " runs along an edge or is empty");
        b.chords.push_back(ChordRec{p.face, j, i, p.a, p.b});
      }
      if (i == 0)
        js[0] = start;
      else if (!sameLocation(js[i], start))
        throw InputError(candidateText(id) + " piece " + std::to_string(i) + " does not start where piece " +
                         std::to_string(i - 1) + " ends");
      js[i + 1] = end;
    }
    for (int e : {0, n}) {
      const bool atVertex = js[e].kind == SurfaceLocation::Vertex;
      const bool onBoundary = e == n && atVertex && t.boundaryVertex[js[e].id]; // ends on the boundary (open mesh)
      if (!atVertex || !(t.irregular(js[e].id) || onBoundary))
        throw InputError(candidateText(id) + ": its polyline does not " + (e == 0 ? "start" : "end") +
                         " at an irregular vertex" + (e == n && t.boundaryLoops > 0 ? " or on the boundary" : ""));
    }
    if (!b.piece(j, 0).isEdge() || !b.piece(j, n - 1).isEdge())
      throw InputError(candidateText(id) + ": its polyline must leave and enter its irregular vertices along edges");
    if (c.vertex0 >= 0 && c.vertex0 != js[0].id)
      throw InputError(candidateText(id) + ": its polyline does not start at its vertex0 " + std::to_string(c.vertex0));
    if (c.vertex1 >= 0 && c.vertex1 != js[n].id)
      throw InputError(candidateText(id) + ": its polyline does not end at its vertex1 " + std::to_string(c.vertex1));
    for (int i = 1; i < n; ++i) {
      if (js[i].kind == SurfaceLocation::Vertex && (t.irregular(js[i].id) || t.boundaryVertex[js[i].id]))
        throw InputError(candidateText(id) + " passes through " +
                         (t.irregular(js[i].id) ? "irregular" : "boundary") + " vertex " + std::to_string(js[i].id) +
                         " between its pieces " + std::to_string(i - 1) + " and " + std::to_string(i));
      jointKeys.push_back(JointKey{locationKey(js[i]), j, i});
    }
  }
  std::sort(b.runs.begin(), b.runs.end(), [](const RunRec& x, const RunRec& y) {
    if (x.edge != y.edge) return x.edge < y.edge;
    return x.poly != y.poly ? x.poly < y.poly : x.piece < y.piece;
  });
  // Keep the (stable) order by face; remember where each piece went.
  std::vector<int> order(b.chords.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = int(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return b.chords[x].face < b.chords[y].face; });
  std::vector<ChordRec> sorted(b.chords.size());
  for (size_t i = 0; i < order.size(); ++i)
    sorted[i] = b.chords[order[i]];
  b.chords.swap(sorted);
  for (size_t i = 0; i < b.chords.size(); ++i)
    b.pieceRec[b.chords[i].poly][b.chords[i].piece] = int(i);
  for (size_t i = 0; i < b.runs.size(); ++i)
    b.pieceRec[b.runs[i].poly][b.runs[i].piece] = int(i);
}

// The pass of poly j through its joint i (between pieces i-1 and i), with its rays in the point's local frame.
Occurrence jointOccurrence(const Built& b, int j, int i) {
  const QuadTopology& t = *b.topo;
  const Candidate& c = b.set->candidates[b.selection[j]];
  const PolylinePiece& in = b.piece(j, i - 1);
  const PolylinePiece& out = b.piece(j, i);
  Occurrence o;
  o.loc = b.joints[j][i];
  o.poly = j;
  o.pos = PolyPos{i, Rat(0)};
  if (in.isEdge()) {
    o.back = halfedgeDirAtVertex(t, in.halfedge ^ 1);
  } else {
    BoundaryPoint bp = locateBoundaryPoint(t, in.face, in.b, "candidate", c.id, i - 1);
    o.back = faceDirAtPoint(t, in.face, bp, rayDir(in.a.u - in.b.u, in.a.v - in.b.v));
  }
  if (out.isEdge()) {
    o.fwd = halfedgeDirAtVertex(t, out.halfedge);
  } else {
    BoundaryPoint bp = locateBoundaryPoint(t, out.face, out.a, "candidate", c.id, i);
    o.fwd = faceDirAtPoint(t, out.face, bp, rayDir(out.b.u - out.a.u, out.b.v - out.a.v));
  }
  return o;
}

// The joints that may meet another pass: several joints at one vertex or edge, or a joint on an edge that a
// polyline runs along. Returns their occurrences (rays computed only for these).
std::vector<Occurrence> sharedJoints(const Built& b, std::vector<JointKey>& keys) {
  std::sort(keys.begin(), keys.end());
  std::vector<Occurrence> occ;
  size_t shared = 0;
  for (size_t i = 0; i + 1 < keys.size(); ++i)
    shared += keys[i].key == keys[i + 1].key ? 2 : 0;
  occ.reserve(shared + 16);
  auto edgeHasRun = [&](int e) {
    auto it = std::lower_bound(b.runs.begin(), b.runs.end(), e, [](const RunRec& r, int x) { return r.edge < x; });
    return it != b.runs.end() && it->edge == e;
  };
  for (size_t i = 0; i < keys.size();) {
    size_t k = i + 1;
    while (k < keys.size() && keys[k].key == keys[i].key)
      ++k;
    const bool onEdge = (keys[i].key >> 32) == uint64_t(SurfaceLocation::Edge);
    if (k - i >= 2 || (onEdge && edgeHasRun(int(keys[i].key & 0xffffffffu))))
      for (size_t x = i; x < k; ++x)
        occ.push_back(jointOccurrence(b, keys[x].poly, keys[x].piece));
    i = k;
  }
  return occ;
}

// Collinear overlaps of positive length among the selected polylines, as candidate id pairs (a <= b).
std::vector<std::pair<int, int>> selectionOverlaps(const Built& b) {
  std::vector<std::pair<int, int>> out;
  auto add = [&](int pa, int pb) {
    // A candidate along the mesh boundary overlaps a fixed arc: the pair (a, a), a cut of that candidate alone.
    int a = b.polyCandidate(pa), c = b.polyCandidate(pb);
    if (a < 0) a = c;
    if (c < 0) c = a;
    if (a < 0) return; // two boundary loops share no edge
    out.emplace_back(std::min(a, c), std::max(a, c));
  };
  for (size_t i = 0; i < b.runs.size();) {
    size_t k = i;
    while (k < b.runs.size() && b.runs[k].edge == b.runs[i].edge)
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        add(b.runs[x].poly, b.runs[y].poly);
    i = k;
  }
  for (size_t i = 0; i < b.chords.size();) {
    size_t k = i;
    while (k < b.chords.size() && b.chords[k].face == b.chords[i].face)
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        if (sameChord(b.chords[x].a, b.chords[x].b, b.chords[y].a, b.chords[y].b))
          add(b.chords[x].poly, b.chords[y].poly);
    i = k;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Rat cross(const Rat& ax, const Rat& ay, const Rat& bx, const Rat& by) {
  return ax * by - ay * bx;
}

// Proper crossings of chords inside each face: one pass per chord at the crossing point.
void faceCrossings(const Built& b, std::vector<Occurrence>& occ) {
  for (size_t i = 0; i < b.chords.size();) {
    size_t k = i;
    while (k < b.chords.size() && b.chords[k].face == b.chords[i].face)
      ++k;
    for (size_t x = i; x < k; ++x) {
      const ChordRec& p = b.chords[x];
      const Rat pu = p.b.u - p.a.u, pv = p.b.v - p.a.v;
      for (size_t y = x + 1; y < k; ++y) {
        const ChordRec& q = b.chords[y];
        const Rat qu = q.b.u - q.a.u, qv = q.b.v - q.a.v;
        Rat oqa = cross(pu, pv, q.a.u - p.a.u, q.a.v - p.a.v), oqb = cross(pu, pv, q.b.u - p.a.u, q.b.v - p.a.v);
        if (sign(oqa) * sign(oqb) >= 0) continue;
        Rat opa = cross(qu, qv, p.a.u - q.a.u, p.a.v - q.a.v), opb = cross(qu, qv, p.b.u - q.a.u, p.b.v - q.a.v);
        if (sign(opa) * sign(opb) >= 0) continue;
        Rat sp = opa / (opa - opb), sq = oqa / (oqa - oqb);
        Occurrence o;
        o.loc.kind = SurfaceLocation::Face;
        o.loc.id = p.face;
        o.loc.p = FacePoint{p.a.u + sp * pu, p.a.v + sp * pv};
        o.poly = p.poly;
        o.pos = PolyPos{p.piece, sp};
        o.fwd = rayDir(pu, pv);
        o.back = turn(o.fwd, 2);
        occ.push_back(o);
        o.poly = q.poly;
        o.pos = PolyPos{q.piece, sq};
        o.fwd = rayDir(qu, qv);
        o.back = turn(o.fwd, 2);
        occ.push_back(o);
      }
    }
    i = k;
  }
}

bool interleave(const Occurrence& p, const Occurrence& q) {
  return ccwBetween(p.back, q.back, p.fwd) != ccwBetween(p.back, q.fwd, p.fwd);
}

// Groups the passes by surface point; makes a node wherever two passes interleave and records the hits.
void makeCrossings(Built& b, std::vector<Occurrence>& occ, std::vector<SurfaceLocation>& nodeLoc) {
  std::sort(occ.begin(), occ.end(), occurrenceLess);
  std::vector<Occurrence> passes;
  for (size_t i = 0; i < occ.size();) {
    size_t k = i + 1;
    while (k < occ.size() && sameLocation(occ[k].loc, occ[i].loc))
      ++k;
    passes.clear();
    for (size_t x = i; x < k; ++x)
      if (passes.empty() || passes.back().poly != occ[x].poly || comparePos(passes.back().pos, occ[x].pos) != 0)
        passes.push_back(occ[x]);
    const SurfaceLocation loc = occ[i].loc;
    i = k;
    if (loc.kind == SurfaceLocation::Edge) {
      auto range = std::equal_range(b.runs.begin(), b.runs.end(), RunRec{loc.id, -1, -1, -1},
                                    [](const RunRec& x, const RunRec& y) { return x.edge < y.edge; });
      for (auto r = range.first; r != range.second; ++r) {
        Occurrence o;
        o.loc = loc;
        o.poly = r->poly;
        o.pos = PolyPos{r->piece, (r->halfedge & 1) == 0 ? loc.t : Rat(1) - loc.t};
        o.fwd = halfedgeDirAtEdge(r->halfedge);
        o.back = turn(o.fwd, 2);
        passes.push_back(o);
      }
    }
    if (passes.size() < 2) continue;
    bool crossing = false;
    for (size_t x = 0; x < passes.size() && !crossing; ++x)
      for (size_t y = x + 1; y < passes.size() && !crossing; ++y)
        crossing = interleave(passes[x], passes[y]);
    QL_ASSERT(crossing || loc.kind != SurfaceLocation::Face,
              "chords of face " + std::to_string(loc.id) + " meet inside it without crossing");
    if (!crossing) { // touching only: no node
      Touch t;
      t.loc = loc;
      for (const Occurrence& o : passes)
        t.passes.emplace_back(o.back, o.fwd);
      b.touches.push_back(std::move(t));
      continue;
    }
    const int node = b.numVertexNodes + int(nodeLoc.size());
    nodeLoc.push_back(loc);
    for (const Occurrence& o : passes) {
      NodeHit h;
      h.pos = o.pos;
      h.node = node;
      h.back = o.back;
      h.fwd = o.fwd;
      b.hits[o.poly].push_back(h);
    }
  }
}

// The node of a vertex node (an irregular vertex or a boundary node vertex).
int vertexNode(const Built& b, int v) {
  const QuadTopology& t = *b.topo;
  if (t.irregular(v)) {
    auto it = std::lower_bound(t.irregularVertices.begin(), t.irregularVertices.end(), v);
    QL_ASSERT(it != t.irregularVertices.end() && *it == v, "irregular vertex " + std::to_string(v) + " not listed");
    return int(it - t.irregularVertices.begin());
  }
  auto it = std::lower_bound(b.boundaryNodeVertex.begin(), b.boundaryNodeVertex.end(), v);
  QL_ASSERT(it != b.boundaryNodeVertex.end() && *it == v, "vertex " + std::to_string(v) + " is not a node");
  return b.numIrregular + int(it - b.boundaryNodeVertex.begin());
}

// Adds the end hits of every polyline (and a boundary loop's hits at its node vertices), sorts the hits and numbers
// the arcs.
void makeArcs(Built& b) {
  const QuadTopology& t = *b.topo;
  const int P = b.numPolys();
  b.firstArc.assign(P + 1, 0);
  b.arcPoly.clear();
  for (int j = 0; j < P; ++j) {
    const int n = b.numPieces(j);
    NodeHit start, end;
    start.pos = PolyPos{0, Rat(0)};
    start.node = vertexNode(b, b.joints[j][0].id);
    start.slot = start.slotBack = fanSlot(t, b.piece(j, 0).halfedge);
    end.pos = PolyPos{n, Rat(0)};
    end.node = vertexNode(b, b.joints[j][n].id);
    end.slot = end.slotBack = fanSlot(t, b.piece(j, n - 1).halfedge ^ 1);
    std::vector<NodeHit>& hs = b.hits[j];
    hs.push_back(start);
    hs.push_back(end);
    if (j >= b.numSelected) {
      for (int i = 1; i < n; ++i) {
        const int v = b.joints[j][i].id;
        if (!isVertexNode(b, v)) continue;
        NodeHit mid;
        mid.pos = PolyPos{i, Rat(0)};
        mid.node = vertexNode(b, v);
        mid.slot = fanSlot(t, b.piece(j, i).halfedge);
        mid.slotBack = fanSlot(t, b.piece(j, i - 1).halfedge ^ 1);
        hs.push_back(mid);
      }
    }
    std::sort(hs.begin(), hs.end(), [](const NodeHit& x, const NodeHit& y) { return comparePos(x.pos, y.pos) < 0; });
    for (size_t k = 1; k < hs.size(); ++k)
      QL_ASSERT(comparePos(hs[k - 1].pos, hs[k].pos) < 0,
                "two nodes at one position of " +
                    (j < b.numSelected ? candidateText(b.selection[j])
                                       : "boundary loop " + std::to_string(j - b.numSelected)));
    b.firstArc[j] = int(b.arcPoly.size());
    for (size_t k = 0; k + 1 < hs.size(); ++k)
      b.arcPoly.push_back(j);
  }
  b.firstArc[P] = int(b.arcPoly.size());
}

// The rotation system and its faces: next dart = the clockwise successor of the twin at the head node, which keeps
// the face on the left (faces traced counter-clockwise seen from outside). The forward darts of a boundary loop run
// along boundary halfedges, the outside on their left: their faces (one per loop) are traced last and are no
// patches.
void traceFaces(Built& b, int numNodes, std::vector<int>& dartNode) {
  const int A = b.numArcs(), D = 2 * A;
  dartNode.assign(D, -1);
  std::vector<const NodeHit*>& dartHit = checkScratch.dartHit;
  std::vector<char>& dartBack = checkScratch.dartBack;
  std::vector<int>& start = checkScratch.start;
  std::vector<int>& list = checkScratch.list;
  std::vector<int>& fill = checkScratch.fill;
  std::vector<int>& posInNode = checkScratch.posInNode;
  dartHit.assign(D, nullptr);
  dartBack.assign(D, 0);
  for (int j = 0; j < b.numPolys(); ++j)
    for (int a = b.firstArc[j]; a < b.firstArc[j + 1]; ++a) {
      const int k = a - b.firstArc[j];
      dartHit[2 * a] = &b.hits[j][k];
      dartHit[2 * a + 1] = &b.hits[j][k + 1];
      dartBack[2 * a + 1] = 1;
      dartNode[2 * a] = b.hits[j][k].node;
      dartNode[2 * a + 1] = b.hits[j][k + 1].node;
    }
  start.assign(numNodes + 1, 0);
  for (int d = 0; d < D; ++d)
    ++start[dartNode[d] + 1];
  for (int v = 0; v < numNodes; ++v)
    start[v + 1] += start[v];
  list.resize(D);
  fill.assign(start.begin(), start.end() - 1);
  for (int d = 0; d < D; ++d)
    list[fill[dartNode[d]]++] = d;
  posInNode.resize(D);
  b.nodeValence.assign(numNodes, 0);
  for (int v = 0; v < numNodes; ++v) {
    auto first = list.begin() + start[v], last = list.begin() + start[v + 1];
    b.nodeValence[v] = int(last - first);
    if (v < b.numVertexNodes) {
      auto slot = [&](int d) { return dartBack[d] ? dartHit[d]->slotBack : dartHit[d]->slot; };
      std::sort(first, last, [&](int x, int y) { return slot(x) < slot(y); });
      for (auto it = first; it + 1 < last; ++it)
        QL_ASSERT(slot(*it) != slot(*(it + 1)), "two arcs in one port slot at node " + std::to_string(v));
    } else {
      auto dir = [&](int d) { return dartBack[d] ? dartHit[d]->back : dartHit[d]->fwd; };
      std::sort(first, last, [&](int x, int y) { return angleLess(dir(x), dir(y)); });
      for (auto it = first; it + 1 < last; ++it)
        QL_ASSERT(!(dir(*it) == dir(*(it + 1))), "two arcs leave node " + std::to_string(v) + " in one direction");
    }
    for (int i = start[v]; i < start[v + 1]; ++i)
      posInNode[list[i]] = i - start[v];
  }
  b.cycleOfDart.assign(D, -1);
  b.cycleDarts.clear();
  b.cycleDarts.reserve(D); // every dart is in one traced face
  b.cycleStart.assign(1, 0);
  auto outside = [&](int d) { return (d & 1) == 0 && b.arcPoly[d / 2] >= b.numSelected; };
  for (int pass = 0; pass < 2; ++pass) {
    for (int d0 = 0; d0 < D; ++d0) {
      if (b.cycleOfDart[d0] >= 0 || outside(d0) != (pass == 1)) continue;
      const int c = b.numCycles();
      int d = d0;
      do {
        QL_ASSERT(outside(d) == (pass == 1), "a traced face mixes the outside and the inside of the boundary");
        b.cycleOfDart[d] = c;
        b.cycleDarts.push_back(d);
        const int tw = d ^ 1, v = dartNode[tw], m = start[v + 1] - start[v];
        d = list[start[v] + (posInNode[tw] + m - 1) % m];
      } while (d != d0);
      b.cycleStart.push_back(int(b.cycleDarts.size()));
    }
    if (pass == 0) b.numPatchCycles = b.numCycles();
  }
}

std::vector<int> cutCandidates(const Built& b, const std::vector<int>& cycles) {
  std::vector<int> s;
  for (int c : cycles)
    for (int d : b.cycle(c))
      if (b.arcPoly[d / 2] < b.numSelected) s.push_back(b.selection[b.arcPoly[d / 2]]);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

// Candidates of the whole set whose polylines pass through (or along the boundary of) given mesh faces: from the
// set's index, or from one built for this check when the set's index is missing or stale (hand-made sets).
class FaceCandidates {
public:
  FaceCandidates(const QuadTopology& t, const CandidateSet& set) : stamp_(set.candidates.size(), 0) {
    if (set.index.builtFor(int(set.candidates.size()), t.numFaces)) {
      index_ = &set.index;
    } else {
      own_ = buildCandidateIndex(t, set.candidates);
      index_ = &own_;
    }
  }
  std::vector<int> collect(const std::vector<int>& faces, const std::vector<int>& exclude) {
    ++round_;
    for (int id : exclude)
      stamp_[id] = round_;
    std::vector<int> out;
    const std::vector<int32_t>& start = index_->faceOffsets;
    const std::vector<int32_t>& ids = index_->faceCandidates;
    for (int f : faces)
      for (int i = start[f]; i < start[f + 1]; ++i)
        if (stamp_[ids[i]] != round_) {
          stamp_[ids[i]] = round_;
          out.push_back(ids[i]);
        }
    std::sort(out.begin(), out.end());
    return out;
  }

private:
  const CandidateIndex* index_ = nullptr;
  CandidateIndex own_;
  std::vector<int> stamp_;
  int round_ = 0;
};

} // namespace

LayoutCheck checkLayout(const Mesh& mesh, const QuadTopology& topo, const CandidateSet& candidates,
                        const std::vector<int>& selectionIn, const ArrangementOptions& options) {
  Built b;
  b.mesh = &mesh;
  b.topo = &topo;
  b.set = &candidates;
  b.selection = selectionIn;
  std::sort(b.selection.begin(), b.selection.end());
  for (size_t i = 0; i < b.selection.size(); ++i) {
    const int id = b.selection[i];
    if (id < 0 || id >= int(candidates.candidates.size()))
      throw InputError("selection names candidate " + std::to_string(id) + ", which does not exist");
    if (i > 0 && b.selection[i - 1] == id) throw InputError("selection holds " + candidateText(id) + " twice");
  }
  b.numIrregular = int(topo.irregularVertices.size());
  b.numSelected = int(b.selection.size());
  const int P = b.numSelected;
  ScratchLease lease(b);
  gatherPieces(b);
  addBoundaryPolys(b);
  b.numVertexNodes = b.numIrregular + int(b.boundaryNodeVertex.size());
  std::vector<JointKey> jointKeys;
  readPolylines(b, jointKeys);
  b.hits.assign(b.numPolys(), {});

  LayoutCheck out;
  // The vertex nodes: the irregular vertices, then the boundary node vertices (open meshes).
  auto irregularNodes = [&]() {
    auto add = [&](int v, bool irregular) {
      LayoutNode n;
      n.irregular = irregular;
      n.boundary = !irregular;
      n.vertex = v;
      n.location = vertexLocation(v);
      if (options.computeGeometry) n.position = mesh.point(Mesh::VertexHandle(v));
      out.nodes.push_back(n);
    };
    for (int v : topo.irregularVertices) add(v, true);
    for (int v : b.boundaryNodeVertex) add(v, false);
  };
  auto jointPosition = [&](int j, int i) { return locationPosition(mesh, topo, b.joints[j][i]); };

  const std::vector<std::pair<int, int>> overlaps = selectionOverlaps(b);
  if (!overlaps.empty()) {
    // Invalid: report the overlaps; arcs are the whole polylines (for display), no crossings, no patches.
    irregularNodes();
    makeArcs(b);
    for (int j = 0; j < P; ++j) {
      LayoutArc a;
      a.node0 = b.hits[j].front().node;
      a.node1 = b.hits[j].back().node;
      a.candidate = b.selection[j];
      if (options.computeGeometry)
        for (int i = 0; i < int(b.joints[j].size()); ++i)
          a.points.push_back(jointPosition(j, i));
      out.arcs.push_back(std::move(a));
    }
    for (int j = 0; j < P; ++j) {
      ++out.nodes[b.hits[j].front().node].valence;
      ++out.nodes[b.hits[j].back().node].valence;
    }
    if (options.collectDefects)
      for (const auto& pr : overlaps) {
        LayoutDefect d;
        d.kind = LayoutDefect::Overlap;
        d.cut.S = pr.first == pr.second ? std::vector<int>{pr.first} : std::vector<int>{pr.first, pr.second};
        out.defects.push_back(d);
      }
    if (options.computeLabels) out.patchOfFace.assign(topo.numFaces, -1);
    return out;
  }

  std::vector<Occurrence> occ = sharedJoints(b, jointKeys);
  faceCrossings(b, occ);
  std::vector<SurfaceLocation> crossLoc;
  makeCrossings(b, occ, crossLoc);
  makeArcs(b);
  const int numNodes = b.numVertexNodes + int(crossLoc.size());
  std::vector<int> dartNode;
  traceFaces(b, numNodes, dartNode);

  // Nodes, arcs, patches.
  out.nodes.reserve(numNodes);
  irregularNodes();
  for (const SurfaceLocation& l : crossLoc) {
    LayoutNode n;
    n.location = l;
    n.vertex = l.kind == SurfaceLocation::Vertex ? l.id : -1;
    if (options.computeGeometry) n.position = locationPosition(mesh, topo, l);
    out.nodes.push_back(n);
  }
  for (int v = 0; v < numNodes; ++v)
    out.nodes[v].valence = b.nodeValence[v];
  out.arcs.resize(b.numArcs());
  for (int j = 0; j < b.numPolys(); ++j)
    for (int a = b.firstArc[j]; a < b.firstArc[j + 1]; ++a) {
      const NodeHit& h0 = b.hits[j][a - b.firstArc[j]];
      const NodeHit& h1 = b.hits[j][a - b.firstArc[j] + 1];
      LayoutArc& arc = out.arcs[a];
      arc.node0 = h0.node;
      arc.node1 = h1.node;
      arc.candidate = b.polyCandidate(j);
      if (!options.computeGeometry) continue;
      arc.points.push_back(out.nodes[h0.node].position);
      int i = h0.pos.piece + 1;
      for (; i < h1.pos.piece || (i == h1.pos.piece && sign(h1.pos.s) > 0); ++i)
        arc.points.push_back(jointPosition(j, i));
      arc.points.push_back(out.nodes[h1.node].position);
    }
  const int F = b.numPatchCycles;
  out.patches.resize(F);
  bool allQuads = true;
  std::vector<char> repeated(F, 0);
  for (int c = 0; c < F; ++c) {
    LayoutPatch& p = out.patches[c];
    for (int d : b.cycle(c)) {
      p.nodes.push_back(dartNode[d]);
      p.arcs.push_back(d / 2);
      p.forward.push_back(d % 2 == 0 ? 1 : 0);
    }
    std::vector<int> ns = p.nodes, as = p.arcs;
    std::sort(ns.begin(), ns.end());
    std::sort(as.begin(), as.end());
    repeated[c] =
        std::adjacent_find(ns.begin(), ns.end()) != ns.end() || std::adjacent_find(as.begin(), as.end()) != as.end();
    p.quad = p.nodes.size() == 4 && !repeated[c];
    allQuads = allQuads && p.quad;
  }
  out.euler = numNodes - b.numArcs() + F;
  out.allDisks = b.numArcs() > 0 && out.euler == topo.euler;
  out.valid = out.allDisks && allQuads;

  // Regions: needed for labels, and for the cuts of bad faces that are not (known) simple disks.
  const bool needRegions =
      options.computeLabels || options.computePieces || (options.collectDefects && !out.valid && b.numArcs() > 0 &&
                                (!out.allDisks || std::find(repeated.begin(), repeated.end(), 1) != repeated.end()));
  if (!needRegions) {
    if (options.collectDefects && !out.valid)
      for (int c = 0; c < F; ++c)
        if (b.cycle(c).size() != 4) {
          LayoutDefect d;
          d.kind = LayoutDefect::BadDiskPatch;
          d.patch = c;
          d.cut.S = cutCandidates(b, {c});
          out.defects.push_back(std::move(d));
        }
    return out;
  }
  RegionFinder regions(b);
  if (options.computeLabels) {
    out.patchOfFace.resize(topo.numFaces);
    for (int f = 0; f < topo.numFaces; ++f) {
      const RegionInfo& r = regions.region(regions.regionOfFaceCentroid(f));
      out.patchOfFace[f] = r.cycles.empty() ? -1 : r.cycles.front();
    }
  }
  if (options.computePieces) out.pieces = regions.facePieces();
  if (!options.collectDefects || out.valid) return out;
  std::unique_ptr<FaceCandidates> index;
  std::vector<char> regionDone;
  auto badPatch = [&](int ri) {
    if (int(regionDone.size()) <= ri) regionDone.resize(ri + 1, 0);
    if (regionDone[ri]) return;
    regionDone[ri] = 1;
    const RegionInfo& r = regions.region(ri);
    if (!index) index = std::make_unique<FaceCandidates>(topo, candidates);
    LayoutDefect d;
    d.kind = LayoutDefect::BadPatch;
    d.patch = r.cycles.front();
    d.cut.S = cutCandidates(b, r.cycles);
    d.cut.C = index->collect(r.faces, d.cut.S);
    out.defects.push_back(std::move(d));
  };
  for (int c = 0; c < F; ++c) {
    bool disk = out.allDisks;
    int ri = -1;
    if (!out.allDisks) {
      ri = regions.regionOfCycle(c);
      disk = regions.region(ri).disk();
    }
    if (disk && out.patches[c].quad) continue;
    if (disk && !repeated[c]) {
      LayoutDefect d;
      d.kind = LayoutDefect::BadDiskPatch;
      d.patch = c;
      d.cut.S = cutCandidates(b, {c});
      out.defects.push_back(std::move(d));
      continue;
    }
    badPatch(ri >= 0 ? ri : regions.regionOfCycle(c));
  }
  return out;
}

} // namespace ql
