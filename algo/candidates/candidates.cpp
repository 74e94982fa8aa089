// Candidates from the STAs of every port: de-duplication, energies, the geodesic pieces generated on demand and the
// face index (ALGORITHM.md 4-5).
#include <algorithm>
#include <map>
#include <string>
#include <tuple>

#include "algo/candidates/candidates.h"
#include "algo/candidates/zigzag.h"

#include "algo/core/error.h"
#include "algo/core/work_team.h"

namespace ql {

namespace {

// Index k (0..3) of halfedge h in its quad face f: compares corner 0 with h and h's neighbours in the face, whose
// loads do not wait for f.
int cornerIndex(const QuadTopology& t, int f, int h) {
  const int g = t.faceHalfedge[f];
  if (g == h) return 0;
  if (g == t.prev[h]) return 1;
  if (g == t.next[h]) return 3;
  if (g == t.next[t.next[h]]) return 2;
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

// Exact piece counts of a candidate's geodesic: edges for Y = 0 (X) or X = 2 (Y + 2); otherwise the two port edges
// and one face piece per cell the segment crosses, (X-2) + Y - gcd(X-2, Y).
PieceCounts geodesicPieceCounts(const Candidate& c) {
  PieceCounts n;
  if (c.Y == 0) {
    n.edge = c.X;
  } else if (c.X == 2) {
    n.edge = c.Y + 2;
  } else {
    n.edge = 2;
    n.face = (c.X - 2) + c.Y - int64_t(Rat::gcd64(uint64_t(c.X - 2), uint64_t(c.Y)));
  }
  return n;
}

// Throws InputError unless c's chart can be walked: port halfedges on the mesh and extents of a kept STA.
void checkChart(const QuadTopology& t, const Candidate& c) {
  auto bad = [&](const std::string& what) {
    throw InputError("candidate " + std::to_string(c.id) + " has no explicit pieces and " + what);
  };
  if (c.halfedge0 < 0 || c.halfedge0 >= t.numHalfedges || c.halfedge1 < 0 || c.halfedge1 >= t.numHalfedges)
    bad("its port halfedges are not on the mesh");
  if (c.X < 1 || c.Y < 0 || (c.Y > 0 && c.X < 2)) bad("its chart corner (X, Y) is not that of an STA");
  if (c.Y > 0 && c.side != StaSide::Left && c.side != StaSide::Right) bad("no side (left or right) for Y >= 1");
}

// Walks c's geodesic representative (0,0)->(1,0)->(X-1,Y)->(X,Y) through its chart, in order: edge(h) for an
// edge piece along halfedge h, cell(hx, ci, cj, sa, sb, endX, endY) for a face piece, the part s in [sa, sb] of the
// straight segment x = 1 + s/dy, y = s/dx (dx = X-2, dy = Y) inside chart cell (ci, cj), whose x-direction is hx;
// endX / endY tell whether x / y is an integer at sb (the piece ends on the cell's right / top side).
// Checks that the walk ends on c's far port.
template <class EdgeFn, class CellFn>
void walkGeodesic(const QuadTopology& t, const Candidate& c, EdgeFn&& edge, CellFn&& cell) {
  const int e0 = c.halfedge0;
  if (c.Y == 0) {
    int h = e0;
    for (int i = 0; i < c.X; ++i) {
      edge(h);
      if (i + 1 < c.X) h = t.straight(h);
    }
    QL_ASSERT((h ^ 1) == c.halfedge1, "initial separatrix of candidate " + std::to_string(c.id) + " misses its end");
    return;
  }
  const bool left = c.side == StaSide::Left;
  edge(e0);
  int hx = t.straight(e0); // x-direction at (1, 0)
  if (c.X == 2) {
    for (int j = 0; j < c.Y; ++j) {
      edge(left ? t.left(hx) : t.right(hx));
      hx = left ? t.upLeft(hx) : t.upRight(hx);
    }
  } else {
    // Breakpoints of the segment (x or y an integer) are the multiples of dy and of dx, merged; passing one moves
    // to the next cell on the right or above (both at a lattice point). The last one, D, reaches (X-1, Y).
    const int64_t dx = c.X - 2, dy = c.Y, D = dx * dy;
    int ci = 1, cj = 0; // current cell, hx is its x-direction
    int64_t sa = 0, nextX = dy, nextY = dx;
    while (sa < D) {
      const int64_t sb = std::min(nextX, nextY);
      const bool endX = sb == nextX, endY = sb == nextY;
      cell(hx, ci, cj, sa, sb, endX, endY);
      if (endX) { hx = t.straight(hx); ++ci; nextX += dy; }
      if (endY) { hx = left ? t.upLeft(hx) : t.upRight(hx); ++cj; nextY += dx; }
      sa = sb;
    }
    QL_ASSERT(ci == c.X - 1 && cj == c.Y, "walk of candidate " + std::to_string(c.id) + " misses (X-1, Y)");
  }
  // hx is now the x-direction at (X-1, Y), the reverse of e1.
  QL_ASSERT(hx == (c.halfedge1 ^ 1), "candidate " + std::to_string(c.id) + " does not reach its far port");
  edge(hx);
}

// Appends the pieces of the geodesic representative to `pieces`.
void appendGeodesicPieces(const QuadTopology& t, const Candidate& c, std::vector<PolylinePiece>& pieces) {
  const PieceCounts counts = geodesicPieceCounts(c);
  const size_t need = size_t(counts.face + counts.edge);
  if (pieces.capacity() - pieces.size() < need) pieces.reserve(std::max(pieces.size() + need, 2 * pieces.capacity()));
  const bool left = c.side == StaSide::Left;
  const int64_t dx = c.X - 2, dy = c.Y;
  // The piece's start in the current cell's local coordinates (a, b) in [0,1]^2; consecutive pieces share their
  // joint, so each piece computes (and reduces) only its end.
  Rat a0(0), b0(0);
  // Pieces are filled in place (no copy through a temporary).
  walkGeodesic(
      t, c, [&](int h) { pieces.emplace_back().halfedge = h; },
      [&](int hx, int ci, int cj, int64_t, int64_t sb, bool endX, bool endY) {
        const Rat a1 = endX ? Rat(1) : Rat(sb - dy * (ci - 1), dy);
        const Rat b1 = endY ? Rat(1) : Rat(sb - dx * cj, dx);
        const CellMap m = cellMap(t, hx, left);
        PolylinePiece& p = pieces.emplace_back();
        p.face = m.face;
        p.a = m.map(a0, b0);
        p.b = m.map(a1, b1);
        a0 = endX ? Rat(0) : a1; // local coordinates of the joint in the next cell
        b0 = endY ? Rat(0) : b1;
      });
}

// The face index of n candidates; visit(id, addFace) reports the faces candidate id meets (repeats allowed, faces
// < 0 ignored). Visits every candidate twice: once to count, once to fill.
template <class Visit>
CandidateIndex makeIndex(const QuadTopology& t, int n, Visit&& visit) {
  CandidateIndex idx;
  idx.numCandidates = n;
  idx.faceOffsets.assign(size_t(t.numFaces) + 1, 0);
  std::vector<int32_t> lastCandidate(t.numFaces, -1); // per face: the last candidate added (repeats)
  for (int pass = 0; pass < 2; ++pass) {
    for (int id = 0; id < n; ++id) {
      auto addFace = [&](int f) {
        if (f < 0 || lastCandidate[f] == id) return;
        lastCandidate[f] = id;
        if (pass == 0) ++idx.faceOffsets[f + 1];
        else idx.faceCandidates[idx.faceOffsets[f]++] = id;
      };
      visit(id, addFace);
    }
    if (pass == 0) {
      // Prefix sums; the fill pass then advances faceOffsets[f] from the start of f to the start of f + 1.
      for (int f = 0; f < t.numFaces; ++f) idx.faceOffsets[f + 1] += idx.faceOffsets[f];
      idx.faceCandidates.resize(size_t(idx.faceOffsets[t.numFaces]));
      std::fill(lastCandidate.begin(), lastCandidate.end(), -1);
    }
  }
  // Shift the advanced offsets back by one face.
  for (int f = t.numFaces; f > 0; --f) idx.faceOffsets[f] = idx.faceOffsets[f - 1];
  idx.faceOffsets[0] = 0;
  return idx;
}

// Reports the faces a geodesic candidate meets (both faces of each edge piece), walking its chart without building
// pieces.
template <class AddFace>
void visitGeodesic(const QuadTopology& t, const Candidate& c, AddFace& addFace) {
  const bool left = c.side == StaSide::Left;
  walkGeodesic(
      t, c,
      [&](int h) {
        addFace(t.face[h]);
        addFace(t.face[h ^ 1]);
      },
      [&](int hx, int, int, int64_t, int64_t, bool, bool) {
        const int f = t.face[left ? hx : (hx ^ 1)];
        QL_ASSERT(f >= 0, "chart cell of candidate " + std::to_string(c.id) + " outside the mesh");
        addFace(f);
      });
}

// Adds the zig-zag separatrices (zigzag.h): per unordered port pair, the cheapest path that either port's search
// found (least X + Y, then fewest switches, then found from the lesser port), unless a candidate already joins the
// pair with X + Y at most the path's.
void addZigzags(const QuadTopology& topo, CandidateSet& set, int perPort, long stateBudget, int threads) {
  const int P = int(topo.ports.size());
  std::map<std::pair<int, int>, int> bestOfPair; // unordered port pair -> least X + Y of its candidates
  for (const Candidate& c : set.candidates) {
    if (c.port1 < 0) continue;
    const auto key = std::make_pair(std::min(c.port0, c.port1), std::max(c.port0, c.port1));
    auto it = bestOfPair.find(key);
    if (it == bestOfPair.end()) bestOfPair.emplace(key, c.X + c.Y);
    else it->second = std::min(it->second, c.X + c.Y);
  }
  // The ports' searches are independent: they run on a team of `threads` threads, and are read below in port
  // order, so the candidates do not depend on the thread count. A helper's search arrays go with its thread when
  // the team ends; the calling thread's are freed after it.
  std::vector<std::vector<ZigzagPath>> pathsOf(static_cast<size_t>(P));
  std::vector<char> spentOf(size_t(P), 0);
  {
    struct Release {
      ~Release() { releaseZigzagScratch(); }
    } release;
    WorkTeam team(std::max(1, std::min(threads, P)));
    team.run(P, [&](int p, int) {
      bool spent = false;
      pathsOf[size_t(p)] = zigzagPathsFrom(topo, p, perPort, stateBudget, &spent);
      spentOf[size_t(p)] = spent ? 1 : 0;
    });
  }
  std::map<std::pair<int, int>, ZigzagPath> chosen;
  for (int p = 0; p < P; ++p) {
    if (spentOf[size_t(p)]) ++set.stats.zigzagBudgetStops;
    for (ZigzagPath& z : pathsOf[size_t(p)]) {
      const auto key = std::make_pair(std::min(z.port0, z.port1), std::max(z.port0, z.port1));
      auto it = bestOfPair.find(key);
      if (it != bestOfPair.end() && it->second <= z.X + z.Y) {
        ++set.stats.zigzagDominated;
        continue;
      }
      auto c = chosen.find(key);
      if (c == chosen.end()) chosen.emplace(key, std::move(z));
      else if (std::make_pair(z.X + z.Y, z.switches) < std::make_pair(c->second.X + c->second.Y, c->second.switches))
        c->second = std::move(z);
    }
    std::vector<ZigzagPath>().swap(pathsOf[size_t(p)]);
  }
  for (auto& [key, z] : chosen) {
    Candidate c;
    c.id = int(set.candidates.size());
    c.port0 = z.port0;
    c.port1 = z.port1;
    c.halfedge0 = topo.ports[size_t(c.port0)];
    c.halfedge1 = z.halfedge1;
    c.vertex0 = topo.from(c.halfedge0);
    c.vertex1 = topo.from(c.halfedge1);
    c.side = StaSide::None;
    c.X = z.X;
    c.Y = z.Y;
    c.zigzag = true;
    c.explicitPieces = std::move(z.pieces);
    if (overlapsItself(topo, c)) {
      ++set.stats.zigzagSelfOverlap;
      continue;
    }
    ++set.stats.zigzag;
    set.ofPort[size_t(c.port0)].push_back(c.id);
    set.ofPort[size_t(c.port1)].push_back(c.id);
    ++set.stats.count;
    set.candidates.push_back(std::move(c));
  }
}

} // namespace

const char* toString(LengthMode m) { return m == LengthMode::Geometric ? "geometric" : "edges"; }

LengthMode parseLengthMode(const std::string& text) {
  if (text == "edges") return LengthMode::Edges;
  if (text == "geometric") return LengthMode::Geometric;
  throw InputError("--length '" + text + "' is not one of edges, geometric");
}

const char* toString(CandidateFamily f) {
  return f == CandidateFamily::Extended ? "extended" : f == CandidateFamily::Zigzag ? "zigzag" : "paper";
}

CandidateFamily parseCandidateFamily(const std::string& text) {
  if (text == "paper") return CandidateFamily::Paper;
  if (text == "extended") return CandidateFamily::Extended;
  if (text == "zigzag") return CandidateFamily::Zigzag;
  throw InputError("--candidates '" + text + "' is not one of paper, extended, zigzag");
}

int countImmersed(const CandidateSet& set, const std::vector<int>& ids) {
  int n = 0;
  for (int id : ids) n += set.candidates[size_t(id)].immersed ? 1 : 0;
  return n;
}

int countZigzag(const CandidateSet& set, const std::vector<int>& ids) {
  int n = 0;
  for (int id : ids) n += set.candidates[size_t(id)].zigzag ? 1 : 0;
  return n;
}

bool overlapsItself(const QuadTopology& topo, const Candidate& c) {
  // Edge pieces by undirected edge; face pieces by face and unordered end points (a chord crosses its face from
  // boundary to boundary, so two collinear chords of one face that share a piece are the same chord).
  std::vector<int> edges;
  struct Chord {
    int face;
    FacePoint lo, hi;
  };
  std::vector<Chord> chords;
  auto pointLess = [](const FacePoint& x, const FacePoint& y) { return x.u < y.u || (x.u == y.u && x.v < y.v); };
  for (const PolylinePiece& p : candidatePieces(topo, c)) {
    if (p.isEdge()) {
      edges.push_back(p.halfedge / 2);
      continue;
    }
    const bool swap = pointLess(p.b, p.a);
    chords.push_back({p.face, swap ? p.b : p.a, swap ? p.a : p.b});
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return true;
  std::sort(chords.begin(), chords.end(), [&](const Chord& x, const Chord& y) {
    if (x.face != y.face) return x.face < y.face;
    if (pointLess(x.lo, y.lo) || pointLess(y.lo, x.lo)) return pointLess(x.lo, y.lo);
    return pointLess(x.hi, y.hi);
  });
  auto same = [](const FacePoint& x, const FacePoint& y) { return x.u == y.u && x.v == y.v; };
  for (size_t i = 1; i < chords.size(); ++i)
    if (chords[i].face == chords[i - 1].face && same(chords[i].lo, chords[i - 1].lo) &&
        same(chords[i].hi, chords[i - 1].hi))
      return true;
  return false;
}

CandidateSet findCandidates(const QuadTopology& topo, const CandidateOptions& options) {
  struct Keyed {
    int a, b, side, X, Y, sweepPort, otherPort, halfedge1;
    StaSide sweepSide;
    bool immersedOnly; // found by the immersed sweep and not by the injective one
    auto key() const { return std::make_tuple(a, b, side, X, Y); }
  };
  std::vector<Keyed> all;
  all.reserve(topo.ports.size() * 8);
  CandidateSet set;
  const int P = int(topo.ports.size());
  const bool extended = options.family != CandidateFamily::Paper;
  std::vector<SweepRule> rules{SweepRule::Injective};
  if (extended) rules.push_back(SweepRule::Immersed);
  for (int p = 0; p < P; ++p) {
    for (StaSide s : {StaSide::Left, StaSide::Right}) {
      for (SweepRule rule : rules) {
        bool spent = false;
        const std::vector<StaFind> finds = sweepPort(topo, p, s, options.maxWid, rule, &spent);
        if (spent) ++set.stats.budgetStops;
        for (const StaFind& f : finds) {
          if (f.port1 == f.port0) {
            if (rule == SweepRule::Injective) ++set.stats.droppedSelfPort;
            continue;
          }
          Keyed k;
          // A candidate to the boundary is keyed by its one port (b = -1): found once per side, or twice for Y = 0.
          k.a = f.port1 < 0 ? f.port0 : std::min(f.port0, f.port1);
          k.b = f.port1 < 0 ? -1 : std::max(f.port0, f.port1);
          k.side = f.Y == 0 ? 0 : int(f.side);
          k.X = f.X;
          k.Y = f.Y;
          k.sweepPort = f.port0;
          k.otherPort = f.port1;
          k.halfedge1 = f.halfedge1;
          k.sweepSide = f.side;
          k.immersedOnly = rule == SweepRule::Immersed;
          all.push_back(k);
        }
      }
    }
  }
  // Within one key the injective finds come first, so a kept candidate is immersed only when no find of its key is
  // injective. (Both rules find the same chart for one key: the immersed rule narrows less, and a chart is fixed by
  // its port, side and corner.)
  std::sort(all.begin(), all.end(), [](const Keyed& l, const Keyed& r) {
    return std::make_tuple(l.a, l.b, l.side, l.X, l.Y, l.immersedOnly, l.sweepPort, int(l.sweepSide)) <
           std::make_tuple(r.a, r.b, r.side, r.X, r.Y, r.immersedOnly, r.sweepPort, int(r.sweepSide));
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
    c.halfedge1 = k.halfedge1;
    c.vertex0 = topo.from(c.halfedge0);
    c.vertex1 = topo.from(c.halfedge1);
    c.side = k.Y == 0 ? StaSide::None : k.sweepSide;
    c.X = k.X;
    c.Y = k.Y;
    if (k.immersedOnly && overlapsItself(topo, c)) {
      ++set.stats.droppedSelfOverlap;
      continue;
    }
    c.immersed = k.immersedOnly;
    if (c.immersed) ++set.stats.immersed;
    set.ofPort[c.port0].push_back(c.id);
    if (c.port1 >= 0) set.ofPort[c.port1].push_back(c.id);
    else ++set.stats.toBoundary;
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
  if (options.family == CandidateFamily::Zigzag)
    addZigzags(topo, set, options.zigzagPerPort, long(options.zigzagStatesPerVertex) * topo.numVertices,
               std::max(1, options.threads));
  // The index walks every chart once more (integers only), which also checks that each reaches its far port.
  set.index = buildCandidateIndex(topo, set.candidates);
  return set;
}

void appendCandidatePieces(const QuadTopology& topo, const Candidate& c, std::vector<PolylinePiece>& out) {
  if (!c.explicitPieces.empty()) {
    out.insert(out.end(), c.explicitPieces.begin(), c.explicitPieces.end());
    return;
  }
  checkChart(topo, c);
  appendGeodesicPieces(topo, c, out);
}

PieceCounts candidatePieceCounts(const Candidate& c) {
  if (c.explicitPieces.empty()) return geodesicPieceCounts(c);
  PieceCounts n;
  for (const PolylinePiece& p : c.explicitPieces)
    (p.isEdge() ? n.edge : n.face) += 1;
  return n;
}

void candidatePieces(const QuadTopology& topo, const Candidate& c, std::vector<PolylinePiece>& out) {
  out.clear();
  appendCandidatePieces(topo, c, out);
}

std::vector<PolylinePiece> candidatePieces(const QuadTopology& topo, const Candidate& c) {
  std::vector<PolylinePiece> out;
  candidatePieces(topo, c, out);
  return out;
}

CandidateIndex buildCandidateIndex(const QuadTopology& topo, const std::vector<Candidate>& candidates) {
  return makeIndex(topo, int(candidates.size()), [&](int id, auto& addFace) {
    const Candidate& c = candidates[id];
    if (c.explicitPieces.empty()) {
      checkChart(topo, c);
      visitGeodesic(topo, c, addFace);
      return;
    }
    for (size_t i = 0; i < c.explicitPieces.size(); ++i) {
      const PolylinePiece& p = c.explicitPieces[i];
      const std::string where = "candidate " + std::to_string(c.id) + " piece " + std::to_string(i);
      if (p.isEdge()) {
        if (p.halfedge >= topo.numHalfedges)
          throw InputError(where + ": halfedge " + std::to_string(p.halfedge) + " does not exist");
        addFace(topo.face[p.halfedge]);
        addFace(topo.face[p.halfedge ^ 1]);
      } else {
        if (p.face < 0 || p.face >= topo.numFaces)
          throw InputError(where + ": face " + std::to_string(p.face) + " does not exist");
        addFace(p.face);
      }
    }
  });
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
  for (const PolylinePiece& p : candidatePieces(topo, c)) {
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
