// The exact arrangement of a selection and the quad-layout test (ALGORITHM.md 6), with the defect cuts of 7.1.
// Steps: read the polylines (joints, face chords, edge runs: arrangement_polylines.cpp); overlaps; crossings in
// faces; group every pass of a polyline through a surface point, a point where two passes interleave is a node; arcs
// between nodes; the rotation system (port order at irregular nodes, exact ray angles at crossings); trace its faces;
// label the mesh faces; test the patches and collect the defects (layout_defects.cpp).
#include "algo/arrangement/arrangement.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "algo/arrangement/arrangement_geometry.h"
#include "algo/arrangement/arrangement_internal.h"
#include "algo/arrangement/arrangement_polylines.h"
#include "algo/arrangement/arrangement_regions.h"
#include "algo/arrangement/layout_defects.h"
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

// Sorts the joint keys by (key, poly, piece). They were listed poly after poly, piece after piece: a stable
// counting sort by the point (vertices, then edges, then faces, each by id) gives that order.
void sortJointKeys(const QuadTopology& t, std::vector<JointKey>& keys) {
  const size_t V = size_t(t.numVertices), E = size_t(t.numHalfedges / 2), F = size_t(t.numFaces);
  auto slot = [&](const JointKey& k) {
    const size_t id = size_t(k.key & 0xffffffffu);
    switch (SurfaceLocation::Kind(k.key >> 32)) {
      case SurfaceLocation::Vertex: return id;
      case SurfaceLocation::Edge: return V + id;
      default: return V + E + id;
    }
  };
  std::vector<int> start(V + E + F + 1, 0);
  for (const JointKey& k : keys) ++start[slot(k) + 1];
  for (size_t i = 0; i + 1 < start.size(); ++i) start[i + 1] += start[i];
  std::vector<JointKey> sorted(keys.size());
  for (const JointKey& k : keys) sorted[size_t(start[slot(k)]++)] = k;
  keys.swap(sorted);
}

// The joints that may meet another pass: several joints at one vertex or edge, or a joint on an edge that a
// polyline runs along. Returns their occurrences (rays computed only for these).
std::vector<Occurrence> sharedJoints(const Built& b, std::vector<JointKey>& keys) {
  sortJointKeys(*b.topo, keys);
  std::vector<Occurrence> occ;
  size_t shared = 0;
  for (size_t i = 0; i + 1 < keys.size(); ++i)
    shared += keys[i].key == keys[i + 1].key ? 2 : 0;
  occ.reserve(shared + 16);
  auto edgeHasRun = [&](int e) { return b.runStart[size_t(e) + 1] > b.runStart[size_t(e)]; };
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

// The arrangement's nodes and arcs: the passes at shared joints and at face crossings grouped by point, a node where
// two interleave (crossLoc gets these nodes' locations), then the arcs between the nodes along every poly.
void buildNodesAndArcs(Built& b, std::vector<JointKey>& jointKeys, std::vector<SurfaceLocation>& crossLoc) {
  std::vector<Occurrence> occ = sharedJoints(b, jointKeys);
  faceCrossings(b, occ);
  makeCrossings(b, occ, crossLoc);
  makeArcs(b);
}

// The vertex nodes of the result: the irregular vertices, then the boundary node vertices (open meshes).
void addVertexNodes(const Built& b, const ArrangementOptions& options, LayoutCheck& out) {
  auto add = [&](int v, bool irregular) {
    LayoutNode n;
    n.irregular = irregular;
    n.boundary = !irregular;
    n.vertex = v;
    n.location = vertexLocation(v);
    if (options.computeGeometry) n.position = b.mesh->point(Mesh::VertexHandle(v));
    out.nodes.push_back(n);
  };
  for (int v : b.topo->irregularVertices) add(v, true);
  for (int v : b.boundaryNodeVertex) add(v, false);
}

// The result of a selection with overlaps: invalid, the overlaps as defects; the arcs are the whole polylines (for
// display), no crossings, no patches.
void overlapLayout(Built& b, const std::vector<std::pair<int, int>>& overlaps, const ArrangementOptions& options,
                   LayoutCheck& out) {
  const int P = b.numSelected;
  addVertexNodes(b, options, out);
  makeArcs(b);
  for (int j = 0; j < P; ++j) {
    LayoutArc a;
    a.node0 = b.hits[j].front().node;
    a.node1 = b.hits[j].back().node;
    a.candidate = b.selection[j];
    if (options.computeGeometry)
      for (int i = 0; i < int(b.joints[j].size()); ++i)
        a.points.push_back(locationPosition(*b.mesh, *b.topo, b.joints[j][i]));
    out.arcs.push_back(std::move(a));
  }
  for (int j = 0; j < P; ++j) {
    ++out.nodes[b.hits[j].front().node].valence;
    ++out.nodes[b.hits[j].back().node].valence;
  }
  if (options.collectDefects) addOverlapDefects(overlaps, out);
  if (options.computeLabels) out.patchOfFace.assign(b.topo->numFaces, -1);
}

// The nodes (vertex nodes, then the crossings at crossLoc) and the arcs of the result, with their valences and,
// when asked, their positions and polylines.
void addNodesAndArcs(const Built& b, const std::vector<SurfaceLocation>& crossLoc, const ArrangementOptions& options,
                     LayoutCheck& out) {
  const Mesh& mesh = *b.mesh;
  const QuadTopology& topo = *b.topo;
  const int numNodes = b.numVertexNodes + int(crossLoc.size());
  out.nodes.reserve(numNodes);
  addVertexNodes(b, options, out);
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
        arc.points.push_back(locationPosition(mesh, topo, b.joints[j][i]));
      arc.points.push_back(out.nodes[h1.node].position);
    }
}

// The labels (the patch of every mesh face's centroid) and the face pieces, when asked.
void labelFaces(const Built& b, RegionFinder& regions, const ArrangementOptions& options, LayoutCheck& out) {
  if (options.computeLabels) {
    out.patchOfFace.resize(b.topo->numFaces);
    for (int f = 0; f < b.topo->numFaces; ++f) {
      const RegionInfo& r = regions.region(regions.regionOfFaceCentroid(f));
      out.patchOfFace[f] = r.cycles.empty() ? -1 : r.cycles.front();
    }
  }
  if (options.computePieces) out.pieces = regions.facePieces();
}

} // namespace

LayoutCheck checkLayout(const Mesh& mesh, const QuadTopology& topo, const CandidateSet& candidates,
                        const std::vector<int>& selection, const ArrangementOptions& options) {
  Built b;
  setSelection(b, mesh, topo, candidates, selection);
  ScratchLease lease(b);
  std::vector<JointKey> jointKeys;
  readSelection(b, jointKeys);

  LayoutCheck out;
  const std::vector<std::pair<int, int>> overlaps = selectionOverlaps(b);
  if (!overlaps.empty()) {
    overlapLayout(b, overlaps, options, out);
    return out;
  }
  std::vector<SurfaceLocation> crossLoc;
  buildNodesAndArcs(b, jointKeys, crossLoc);
  const int numNodes = b.numVertexNodes + int(crossLoc.size());
  std::vector<int> dartNode;
  traceFaces(b, numNodes, dartNode);
  addNodesAndArcs(b, crossLoc, options, out);
  const std::vector<char> repeated = testPatches(b, dartNode, numNodes, out);

  if (!regionsNeeded(b, repeated, options, out)) {
    if (options.collectDefects && !out.valid) collectDiskDefects(b, out);
    return out;
  }
  RegionFinder regions(b);
  labelFaces(b, regions, options, out);
  if (options.collectDefects && !out.valid) collectDefects(b, regions, repeated, out);
  return out;
}

} // namespace ql
