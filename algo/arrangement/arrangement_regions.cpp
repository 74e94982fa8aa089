#include "algo/arrangement/arrangement_regions.h"

#include <algorithm>
#include <string>

#include "algo/core/error.h"

namespace ql {
namespace arrangement_detail {

namespace {

Rat crossAt(const FacePoint& a, const FacePoint& b, const FacePoint& p) {
  return (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u);
}

FacePoint along(const FacePoint& a, const FacePoint& b, const Rat& s) {
  return {a.u + s * (b.u - a.u), a.v + s * (b.v - a.v)};
}

int cornerIndexOf(const QuadTopology& t, int f, int h) {
  int g = t.faceHalfedge[f];
  for (int k = 0; k < 4; ++k, g = t.next[g])
    if (g == h) return k;
  throw InternalError("halfedge " + std::to_string(h) + " is not on face " + std::to_string(f));
}

const Rat kHalf(1, 2);

// regionOfCell_ of a dirty face: the face itself is not a cell, its cells have ids of their own.
const int kSplitFace = -2;

// 1 - s without a gcd: (d - n) / d is reduced when n / d is.
Rat oneMinus(const Rat& s) {
  Rat r;
  r.n = s.d - s.n;
  r.d = s.d;
  return r;
}

} // namespace

RegionFinder::RegionFinder(const Built& built) : b_(built) {
  const QuadTopology& t = *b_.topo;
  dirtyOf_.assign(t.numFaces, -1);
  runOf_.assign(t.numEdges, -1);
  onLine_.assign(t.numVertices, 0);
  vertexMark_.assign(t.numVertices, -1);
  for (size_t i = 0; i < b_.runs.size(); ++i) {
    QL_ASSERT(runOf_[b_.runs[i].edge] < 0, "two polylines along edge " + std::to_string(b_.runs[i].edge));
    runOf_[b_.runs[i].edge] = int(i);
  }
  for (const auto& js : b_.joints)
    for (const SurfaceLocation& l : js)
      if (l.kind == SurfaceLocation::Vertex) onLine_[l.id] = 1;
  for (size_t i = 0; i < b_.chords.size(); ++i) {
    int f = b_.chords[i].face;
    if (dirtyOf_[f] < 0) {
      dirtyOf_[f] = int(dirty_.size());
      dirty_.emplace_back();
      dirty_.back().face = f;
    }
    dirty_[dirtyOf_[f]].chords.push_back(int(i));
  }
  int total = 0;
  for (DirtyFace& df : dirty_) {
    buildDirty(df);
    df.base = total;
    total += int(df.cells.size());
  }
  regionOfCell_.assign(t.numFaces + total, -1);
  for (const DirtyFace& df : dirty_)
    regionOfCell_[df.face] = kSplitFace;
  regionOfCycle_.assign(size_t(b_.numCycles()), -1);
  for (const Touch& tc : b_.touches)
    addTouch(tc);
  for (size_t i = 0; i < bridges_.size(); ++i) {
    bridgeOfCell_.emplace_back(bridges_[i].first, int(i));
    bridgeOfCell_.emplace_back(bridges_[i].second, int(i));
  }
  std::sort(bridgeOfCell_.begin(), bridgeOfCell_.end());
}

namespace {

// A direction strictly inside the counter-clockwise sector from a to b (a != b).
RayDir bisector(const RayDir& a, const RayDir& b) {
  __int128 c = (__int128)a.x * b.y - (__int128)a.y * b.x;
  if (c > 0) return RayDir{a.x + b.x, a.y + b.y};
  if (c < 0) return RayDir{-(a.x + b.x), -(a.y + b.y)};
  return turn(a, 1); // opposite directions: the sector is a half-plane
}

// A direction strictly inside the sector from a to b that lies along no axis of `axes`.
RayDir offAxisInside(const RayDir& a, const RayDir& b, const std::vector<RayDir>& axes) {
  RayDir end = b;
  bool found = false;
  for (const RayDir& x : axes)
    if (!(x == a) && !(x == b) && ccwBetween(a, x, b) && (!found || ccwBetween(a, x, end))) {
      end = x;
      found = true;
    }
  return bisector(a, end);
}

} // namespace

int RegionFinder::cellNear(int face, const FacePoint& w, const RayDir& d) const {
  int di = dirtyOf_[face];
  if (di < 0) return face;
  const DirtyFace& df = dirty_[di];
  std::vector<int8_t> s(df.chords.size());
  for (size_t i = 0; i < df.chords.size(); ++i) {
    const ChordRec& c = b_.chords[df.chords[i]];
    int sg = sign(crossAt(c.a, c.b, w));
    if (sg == 0) sg = sign((c.b.u - c.a.u) * Rat(d.y) - (c.b.v - c.a.v) * Rat(d.x));
    QL_ASSERT(sg != 0, "direction along a chord at a touching point in face " + std::to_string(face));
    s[i] = int8_t(sg);
  }
  int c = cellOf(df, s);
  QL_ASSERT(c >= 0, "no cell next to a touching point in face " + std::to_string(face));
  return b_.topo->numFaces + df.base + c;
}

void RegionFinder::addTouch(const Touch& tc) {
  const QuadTopology& t = *b_.topo;
  struct Ray {
    RayDir d;
    int pass;
  };
  std::vector<Ray> rays;
  for (size_t p = 0; p < tc.passes.size(); ++p) {
    rays.push_back(Ray{tc.passes[p].first, int(p)});
    rays.push_back(Ray{tc.passes[p].second, int(p)});
  }
  std::sort(rays.begin(), rays.end(), [](const Ray& x, const Ray& y) { return angleLess(x.d, y.d); });
  const int m = int(rays.size());
  // Sector i runs from ray i to ray i+1. Pass p with rays at positions i < j encloses sectors i..j-1; two sectors
  // stay connected when the polylines are pulled apart iff no pass separates them.
  std::vector<int> lo(tc.passes.size(), -1), hi(tc.passes.size(), -1);
  for (int i = 0; i < m; ++i)
    (lo[rays[i].pass] < 0 ? lo[rays[i].pass] : hi[rays[i].pass]) = i;
  auto signature = [&](int s) {
    std::vector<char> sig(tc.passes.size());
    for (size_t p = 0; p < tc.passes.size(); ++p)
      sig[p] = s >= lo[p] && s < hi[p];
    return sig;
  };
  const bool atVertex = tc.loc.kind == SurfaceLocation::Vertex;
  const std::vector<RayDir> axes =
      atVertex ? std::vector<RayDir>{{1, 0}, {0, 1}, {-1, 0}, {0, -1}} : std::vector<RayDir>{{1, 0}, {-1, 0}};
  auto sectorCell = [&](int s) {
    RayDir d = offAxisInside(rays[s].d, rays[(s + 1) % m].d, axes);
    if (atVertex) {
      const int q = d.y > 0 ? (d.x > 0 ? 0 : 1) : (d.x < 0 ? 2 : 3);
      int g = t.vertexHalfedge[tc.loc.id];
      for (int i = 0; i < q; ++i)
        g = t.left(g);
      const int f = t.face[g], k = cornerIndexOf(t, f, g);
      return cellNear(f, sidePoint(k, Rat(0)), turn(d, k - q));
    }
    const int h = d.y > 0 ? 2 * tc.loc.id : 2 * tc.loc.id + 1;
    const int f = t.face[h], k = cornerIndexOf(t, f, h);
    return d.y > 0 ? cellNear(f, sidePoint(k, tc.loc.t), turn(d, k))
                   : cellNear(f, sidePoint(k, Rat(1) - tc.loc.t), turn(d, k - 2));
  };
  std::vector<bool> done(m, false);
  for (int s = 0; s < m; ++s) {
    if (done[s]) continue;
    const std::vector<char> sig = signature(s);
    const int first = sectorCell(s);
    for (int u = s + 1; u < m; ++u)
      if (!done[u] && signature(u) == sig) {
        done[u] = true;
        bridges_.emplace_back(first, sectorCell(u));
      }
  }
}

std::vector<int8_t> RegionFinder::signs(const DirtyFace& df, const FacePoint& p, int own, int ownSign) const {
  std::vector<int8_t> s(df.chords.size());
  for (size_t i = 0; i < df.chords.size(); ++i) {
    if (int(i) == own) {
      s[i] = int8_t(ownSign);
      continue;
    }
    const ChordRec& c = b_.chords[df.chords[i]];
    int sg = sign(crossAt(c.a, c.b, p));
    if (sg == 0 && own == -2) {
      // Centroid rule: the point (1/2 + eps, 1/2 + eps^2): cross(d, (eps, eps^2)) = d.u eps^2 - d.v eps.
      Rat du = c.b.u - c.a.u, dv = c.b.v - c.a.v;
      sg = sign(dv) != 0 ? -sign(dv) : sign(du);
    }
    QL_ASSERT(sg != 0, "cell sample point on a chord of face " + std::to_string(df.face));
    s[i] = int8_t(sg);
  }
  return s;
}

int RegionFinder::cellOf(const DirtyFace& df, const std::vector<int8_t>& s) const {
  for (size_t i = 0; i < df.cells.size(); ++i)
    if (df.cells[i] == s) return int(i);
  return -1;
}

namespace {

// A boundary point of the unit square as its side (0..3) and its parameter t in [0, 1) along that side: the
// perimeter parameter side + t, ordered without arithmetic.
struct SidePos {
  int side = 0;
  Rat t;
};

bool sidePosLess(const SidePos& a, const SidePos& b) {
  return a.side != b.side ? a.side < b.side : a.t < b.t;
}

bool sameSidePos(const SidePos& a, const SidePos& b) {
  return a.side == b.side && a.t == b.t; // reduced rationals: equal values have equal terms
}

// The side position of a boundary point (the same split as perimeterParam).
SidePos sidePos(const FacePoint& p, int face) {
  const Rat zero(0), one(1);
  if (p.v == zero && p.u < one) return {0, p.u};
  if (p.u == one && p.v < one) return {1, p.v};
  if (p.v == one && p.u > zero) return {2, oneMinus(p.u)};
  QL_ASSERT(p.u == zero, "chord end of face " + std::to_string(face) + " is not on the face boundary");
  return {3, oneMinus(p.v)};
}

// (lo + hi) / 2 with a single reduction.
Rat midpoint(const Rat& lo, const Rat& hi) {
  return Rat::fromWide((__int128)lo.n * hi.d + (__int128)hi.n * lo.d, (__int128)2 * lo.d * hi.d);
}

} // namespace

std::vector<std::pair<int, int>> RegionFinder::buildIntervals(DirtyFace& df) {
  std::vector<SidePos> bounds;
  for (int k = 0; k < 4; ++k)
    bounds.push_back(SidePos{k, Rat(0)}); // every side starts an interval
  for (int ci : df.chords) {
    bounds.push_back(sidePos(b_.chords[ci].a, df.face));
    bounds.push_back(sidePos(b_.chords[ci].b, df.face));
  }
  std::sort(bounds.begin(), bounds.end(), sidePosLess);
  bounds.erase(std::unique(bounds.begin(), bounds.end(), sameSidePos), bounds.end());
  const int nb = int(bounds.size());
  df.intervals.resize(nb);
  for (int k = 0; k < nb; ++k) {
    Interval& iv = df.intervals[k];
    const bool sameSide = k + 1 < nb && bounds[k + 1].side == bounds[k].side;
    iv.side = bounds[k].side;
    iv.lo = bounds[k].t;
    iv.mid = midpoint(iv.lo, sameSide ? bounds[k + 1].t : Rat(1));
    iv.corner = sign(iv.lo) == 0 ? iv.side : -1;
  }
  for (int k = nb - 1; k >= 0; --k)
    df.firstOfSide[df.intervals[k].side] = k;
  df.firstOfSide[4] = nb;
  std::vector<std::pair<int, int>> ends; // per chord: the intervals starting at its two ends
  for (int ci : df.chords) {
    auto at = [&](const FacePoint& p) {
      return int(std::lower_bound(bounds.begin(), bounds.end(), sidePos(p, df.face), sidePosLess) - bounds.begin());
    };
    ends.emplace_back(at(b_.chords[ci].a), at(b_.chords[ci].b));
    QL_ASSERT(ends.back().first != ends.back().second,
              "chord of face " + std::to_string(df.face) + " with both ends at one point");
  }
  return ends;
}

void RegionFinder::buildDirty(DirtyFace& df) {
  const QuadTopology& t = *b_.topo;
  auto getCell = [&](const std::vector<int8_t>& s) {
    int c = cellOf(df, s);
    if (c >= 0) return c;
    df.cells.push_back(s);
    return int(df.cells.size()) - 1;
  };
  int h = t.faceHalfedge[df.face];
  for (int k = 0; k < 4; ++k, h = t.next[h])
    df.halfedges[k] = h;
  const std::vector<std::pair<int, int>> ends = buildIntervals(df);
  // The sign of chord a -> b on the boundary: the boundary runs counter-clockwise, so the intervals from a round to b
  // lie on its right (-1), the others on its left (+1). No chord meets the inside of an interval.
  std::vector<int8_t> s(df.chords.size());
  for (int k = 0; k < int(df.intervals.size()); ++k) {
    for (size_t i = 0; i < ends.size(); ++i) {
      const int a = ends[i].first, b = ends[i].second;
      const bool right = a < b ? (k >= a && k < b) : (k >= a || k < b);
      s[i] = int8_t(right ? -1 : 1);
    }
    df.intervals[k].cell = getCell(s);
  }
  for (int i = 0; i < int(df.chords.size()); ++i) {
    const ChordRec& c = b_.chords[df.chords[i]];
    // The nodes inside the chord cut it into portions.
    const std::vector<NodeHit>& hs = b_.hits[c.poly];
    auto it = std::lower_bound(hs.begin(), hs.end(), c.piece,
                               [](const NodeHit& x, int piece) { return x.pos.piece < piece; });
    std::vector<Rat> cuts{Rat(0)};
    for (; it != hs.end() && it->pos.piece == c.piece; ++it)
      if (sign(it->pos.s) > 0) cuts.push_back(it->pos.s);
    cuts.push_back(Rat(1));
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      Portion p;
      p.chord = i;
      p.s0 = cuts[k];
      p.s1 = cuts[k + 1];
      Rat mid = midpoint(p.s0, p.s1);
      FacePoint m = along(c.a, c.b, mid);
      p.left = getCell(signs(df, m, i, 1));
      p.right = getCell(signs(df, m, i, -1));
      p.dartLeft = 2 * b_.arcAt(c.poly, PolyPos{c.piece, mid});
      df.portions.push_back(p);
    }
  }
}

int RegionFinder::sideIndex(const DirtyFace& df, int h) const {
  for (int k = 0; k < 4; ++k)
    if (df.halfedges[k] == h) return k;
  throw InternalError("halfedge " + std::to_string(h) + " is not on face " + std::to_string(df.face));
}

int RegionFinder::intervalAt(const DirtyFace& df, int side, const Rat& s) const {
  QL_ASSERT(sign(s) > 0 && s.n < s.d,
            "boundary parameter " + s.str() + " of face " + std::to_string(df.face) + " is not inside a side");
  // The last interval of the side starting at or before s; the first one starts at 0 < s.
  auto first = df.intervals.begin() + df.firstOfSide[side], last = df.intervals.begin() + df.firstOfSide[side + 1];
  auto it = std::upper_bound(first, last, s, [](const Rat& x, const Interval& iv) { return x < iv.lo; }) - 1;
  QL_ASSERT(it->lo != s, "boundary point of face " + std::to_string(df.face) + " is a chord end, in no cell");
  return int(it - df.intervals.begin());
}

int RegionFinder::cellInside(int h, const Rat& s) const {
  const int f = b_.topo->face[h], d = dirtyOf_[f];
  if (d < 0) return f; // a clean face is one cell
  const DirtyFace& df = dirty_[d];
  return b_.topo->numFaces + df.base + df.intervals[intervalAt(df, sideIndex(df, h), s)].cell;
}

int RegionFinder::leftCellOfDart(int dart) const {
  const QuadTopology& t = *b_.topo;
  const int arc = dart / 2, poly = b_.arcPoly[arc], k = arc - b_.firstArc[poly];
  const NodeHit& h0 = b_.hits[poly][k];
  const NodeHit& h1 = b_.hits[poly][k + 1];
  const int piece = h0.pos.piece;
  Rat s1 = h1.pos.piece == piece ? h1.pos.s : Rat(1);
  Rat mid = (h0.pos.s + s1) * kHalf;
  const bool forward = (dart & 1) == 0;
  const PolylinePiece& pc = b_.piece(poly, piece);
  if (pc.isEdge()) return forward ? cellInside(pc.halfedge, mid) : cellInside(pc.halfedge ^ 1, oneMinus(mid));
  const int rec = b_.pieceRec[poly][piece];
  const DirtyFace& df = dirty_[dirtyOf_[pc.face]];
  int own = int(std::find(df.chords.begin(), df.chords.end(), rec) - df.chords.begin());
  int c = cellOf(df, signs(df, along(pc.a, pc.b, mid), own, forward ? 1 : -1));
  QL_ASSERT(c >= 0, "side of a chord of face " + std::to_string(pc.face) + " in no cell");
  return t.numFaces + df.base + c;
}

void RegionFinder::addCycle(RegionInfo& r, int dart) {
  int cyc = b_.cycleOfDart[dart];
  int region = int(&r - regions_.data());
  if (regionOfCycle_[cyc] < 0) {
    regionOfCycle_[cyc] = region;
    r.cycles.push_back(cyc);
  } else {
    QL_ASSERT(regionOfCycle_[cyc] == region, "traced face " + std::to_string(cyc) + " borders two regions");
  }
}

void RegionFinder::sideOf(RegionInfo& r, int h, const Rat& s, int region) {
  const QuadTopology& t = *b_.topo;
  const int run = runOf_[h / 2];
  if (run >= 0) {
    const RunRec& rr = b_.runs[run];
    if (rr.halfedge == h)
      addCycle(r, 2 * b_.arcAt(rr.poly, PolyPos{rr.piece, s}));
    else
      addCycle(r, 2 * b_.arcAt(rr.poly, PolyPos{rr.piece, oneMinus(s)}) + 1);
    return;
  }
  const int g = t.face[h ^ 1];
  if (g < 0) return; // mesh boundary
  // Across a plain mesh edge: a clean face is its own cell (no look-up in dirtyOf_).
  const int cell = regionOfCell_[g] == kSplitFace ? cellInside(h ^ 1, oneMinus(s)) : g;
  ++r.edgeSides;
  if (regionOfCell_[cell] < 0) {
    regionOfCell_[cell] = region;
    stack_.push_back(cell);
  } else {
    QL_ASSERT(regionOfCell_[cell] == region, "cell " + std::to_string(cell) + " in two regions");
  }
}

void RegionFinder::corner(RegionInfo& r, int v, int region) {
  if (onLine_[v]) return;
  if (vertexMark_[v] >= 0) {
    QL_ASSERT(vertexMark_[v] == region, "vertex " + std::to_string(v) + " in two regions");
    return;
  }
  vertexMark_[v] = region;
  if (b_.topo->irregular(v))
    ++r.punctures;
  else
    ++r.interiorVertices;
}

void RegionFinder::joinBridges(RegionInfo& r, int cell, int region) {
  for (auto it = std::lower_bound(bridgeOfCell_.begin(), bridgeOfCell_.end(), std::make_pair(cell, -1));
       it != bridgeOfCell_.end() && it->first == cell; ++it) {
    const auto& br = bridges_[it->second];
    if (br.first == cell) ++r.bridges; // each bridge counted once, from its first cell
    const int other = br.first == cell ? br.second : br.first;
    if (regionOfCell_[other] < 0) {
      regionOfCell_[other] = region;
      stack_.push_back(other);
    }
  }
}

void RegionFinder::flood(int cell) {
  const QuadTopology& t = *b_.topo;
  const int region = int(regions_.size());
  regions_.emplace_back();
  stack_.assign(1, cell);
  regionOfCell_[cell] = region;
  while (!stack_.empty()) {
    const int c = stack_.back();
    stack_.pop_back();
    RegionInfo& r = regions_[region];
    ++r.cells;
    joinBridges(r, c, region);
    if (c < t.numFaces) {
      // A clean face is one cell: each side is met at its midpoint, each corner is a mesh vertex.
      r.faces.push_back(c);
      int h = t.faceHalfedge[c];
      for (int k = 0; k < 4; ++k, h = t.next[h]) {
        sideOf(r, h, kHalf, region);
        corner(r, t.from(h), region);
      }
      continue;
    }
    // A cell of a dirty face: find its face (dirty faces are stored in base order).
    const int g = c - t.numFaces;
    auto it = std::upper_bound(dirty_.begin(), dirty_.end(), g, [](int x, const DirtyFace& df) { return x < df.base; });
    DirtyFace& df = *(it - 1);
    const int local = g - df.base;
    if (df.listedIn != region) {
      df.listedIn = region;
      r.faces.push_back(df.face);
    }
    for (const Interval& iv : df.intervals) {
      if (iv.cell != local) continue;
      sideOf(r, df.halfedges[iv.side], iv.mid, region);
      if (iv.corner >= 0) corner(r, t.from(df.halfedges[iv.corner]), region);
    }
    for (const Portion& p : df.portions) {
      if (p.left == local) addCycle(r, p.dartLeft);
      if (p.right == local) addCycle(r, p.dartLeft ^ 1);
    }
  }
  RegionInfo& r = regions_[region];
  std::sort(r.cycles.begin(), r.cycles.end());
}

int RegionFinder::regionOfCycle(int cycle) {
  if (regionOfCycle_[cycle] >= 0) return regionOfCycle_[cycle];
  const int cell = leftCellOfDart(*b_.cycle(cycle).begin());
  if (regionOfCell_[cell] < 0) flood(cell);
  QL_ASSERT(regionOfCycle_[cycle] == regionOfCell_[cell],
            "traced face " + std::to_string(cycle) + " not found on the border of its region");
  return regionOfCycle_[cycle];
}

void RegionFinder::floodAll() {
  for (int c = 0; c < int(regionOfCell_.size()); ++c)
    if (regionOfCell_[c] == -1) flood(c);
}

int RegionFinder::regionOfFaceCentroid(int f) {
  int cell = f;
  if (dirtyOf_[f] >= 0) {
    const DirtyFace& df = dirty_[dirtyOf_[f]];
    int c = cellOf(df, signs(df, FacePoint{kHalf, kHalf}, -2, 0));
    QL_ASSERT(c >= 0, "centroid of face " + std::to_string(f) + " in no cell");
    cell = b_.topo->numFaces + df.base + c;
  }
  if (regionOfCell_[cell] < 0) flood(cell);
  return regionOfCell_[cell];
}

} // namespace arrangement_detail
} // namespace ql
