// Reading a selection into an arrangement build: the selected candidates' pieces, checked joint by joint, and the
// boundary loops of an open mesh (ALGORITHM.md 6, 9).
#include "algo/arrangement/arrangement_polylines.h"

#include "algo/core/error.h"

namespace ql {
namespace arrangement_detail {

namespace {

uint64_t locationKey(const SurfaceLocation& l) {
  return (uint64_t(l.kind) << 32) | uint64_t(uint32_t(l.id));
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

// Sorts b.runs by (edge, poly, piece) and fills b.runStart. The runs were read poly after poly, the boundary loops
// (the last polys) first: a stable counting sort by edge over the selected polys' runs, then the loops', gives
// that order.
void sortRuns(Built& b) {
  const int E = b.topo->numHalfedges / 2;
  b.runStart.assign(size_t(E) + 1, 0);
  for (const RunRec& r : b.runs) ++b.runStart[size_t(r.edge) + 1];
  for (int e = 0; e < E; ++e) b.runStart[size_t(e) + 1] += b.runStart[size_t(e)];
  std::vector<int> next(b.runStart.begin(), b.runStart.end() - 1);
  std::vector<RunRec> sorted(b.runs.size());
  for (bool loops : {false, true})
    for (const RunRec& r : b.runs)
      if ((r.poly >= b.numSelected) == loops) sorted[size_t(next[size_t(r.edge)]++)] = r;
  b.runs.swap(sorted);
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
  sortRuns(b);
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

} // namespace

void setSelection(Built& b, const Mesh& mesh, const QuadTopology& topo, const CandidateSet& candidates,
                  const std::vector<int>& selection) {
  b.mesh = &mesh;
  b.topo = &topo;
  b.set = &candidates;
  b.selection = selection;
  std::sort(b.selection.begin(), b.selection.end());
  for (size_t i = 0; i < b.selection.size(); ++i) {
    const int id = b.selection[i];
    if (id < 0 || id >= int(candidates.candidates.size()))
      throw InputError("selection names candidate " + std::to_string(id) + ", which does not exist");
    if (i > 0 && b.selection[i - 1] == id) throw InputError("selection holds " + candidateText(id) + " twice");
  }
  b.numIrregular = int(topo.irregularVertices.size());
  b.numSelected = int(b.selection.size());
}

void readSelection(Built& b, std::vector<JointKey>& jointKeys) {
  gatherPieces(b);
  addBoundaryPolys(b);
  b.numVertexNodes = b.numIrregular + int(b.boundaryNodeVertex.size());
  readPolylines(b, jointKeys);
  b.hits.assign(b.numPolys(), {});
}

} // namespace arrangement_detail
} // namespace ql
