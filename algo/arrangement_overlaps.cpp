#include "algo/arrangement_overlaps.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "algo/arrangement.h"
#include "algo/error.h"

namespace ql {

int compareFacePoint(const FacePoint& a, const FacePoint& b) {
  int c = cmp(a.u, b.u);
  return c != 0 ? c : cmp(a.v, b.v);
}

bool sameChord(const FacePoint& a0, const FacePoint& b0, const FacePoint& a1, const FacePoint& b1) {
  return (compareFacePoint(a0, a1) == 0 && compareFacePoint(b0, b1) == 0) ||
         (compareFacePoint(a0, b1) == 0 && compareFacePoint(b0, a1) == 0);
}

namespace {

// A face piece as an exact key: its face and its two endpoints (packed, see packBoundaryPoint) in increasing order.
// Equal keys are the same chord.
struct ChordKey {
  int32_t face = -1, candidate = -1;
  uint64_t lo = 0, hi = 0;
};

// A boundary point of the unit square as one exact 64-bit code: a corner k as (k, 0/0); a point inside side k
// (0: v = 0, 1: u = 1, 2: v = 1, 3: u = 0) as (k, n/d), its u (sides 0, 2) or v (sides 1, 3); k in the top 2 bits,
// then 31 bits of n and 31 of d (rationals are kept reduced, so equal points pack equally).
uint64_t packBoundaryPoint(const FacePoint& p, int candidate, size_t piece) {
  auto bad = [&](const char* why) {
    throw InputError("candidate " + std::to_string(candidate) + " piece " + std::to_string(piece) + ": face point (" +
                     p.u.str() + ", " + p.v.str() + ") " + why);
  };
  const int64_t kMax = (int64_t(1) << 31) - 1;
  for (const Rat* r : {&p.u, &p.v})
    if (r->n < 0 || r->n > r->d) bad("is outside the face");
    else if (r->d > kMax) bad("has a denominator of 2^31 or more");
  const bool u0 = p.u.n == 0, u1 = p.u.n == p.u.d, v0 = p.v.n == 0, v1 = p.v.n == p.v.d;
  auto code = [](uint64_t side, const Rat& r) { return side << 62 | uint64_t(r.n) << 31 | uint64_t(r.d); };
  if ((u0 || u1) && (v0 || v1)) return uint64_t(v0 ? (u0 ? 0 : 1) : (u1 ? 2 : 3)) << 62; // a corner
  if (v0) return code(0, p.u);
  if (u1) return code(1, p.v);
  if (v1) return code(2, p.u);
  if (u0) return code(3, p.v);
  bad("is not on the face boundary");
  return 0;
}

bool sameKey(const ChordKey& x, const ChordKey& y) {
  return x.face == y.face && x.lo == y.lo && x.hi == y.hi;
}

bool chordKeyLess(const ChordKey& x, const ChordKey& y) {
  if (x.face != y.face) return x.face < y.face;
  if (x.lo != y.lo) return x.lo < y.lo;
  if (x.hi != y.hi) return x.hi < y.hi;
  return x.candidate < y.candidate;
}

// The candidate sets (ascending, two or more members) of each run of equal keys of a sorted list.
template <class T, class Same, class CandidateOf>
void groupsOfRuns(const std::vector<T>& v, Same same, CandidateOf candidateOf, std::vector<std::vector<int>>& groups) {
  for (size_t i = 0; i < v.size();) {
    size_t k = i + 1;
    while (k < v.size() && same(v[i], v[k]))
      ++k;
    if (k - i >= 2) {
      std::vector<int> g;
      for (size_t x = i; x < k; ++x) g.push_back(candidateOf(v[x]));
      std::sort(g.begin(), g.end());
      g.erase(std::unique(g.begin(), g.end()), g.end());
      if (g.size() >= 2) groups.push_back(std::move(g));
    }
    i = k;
  }
}

} // namespace

std::vector<std::pair<int, int>> findOverlapPairs(const QuadTopology& topo, const CandidateSet& candidates) {
  const int n = int(candidates.candidates.size());
  // Every piece, generated one candidate at a time, kept as a compact exact key (arrays sized exactly up front).
  PieceCounts total;
  for (const Candidate& c : candidates.candidates) {
    const PieceCounts k = candidatePieceCounts(c);
    total.face += k.face;
    total.edge += k.edge;
  }
  std::vector<std::pair<int32_t, int32_t>> edges; // (edge, candidate)
  std::vector<ChordKey> chords;
  edges.reserve(size_t(total.edge));
  chords.reserve(size_t(total.face));
  std::vector<PolylinePiece> pieces;
  for (int id = 0; id < n; ++id) {
    candidatePieces(topo, candidates.candidates[id], pieces);
    for (size_t i = 0; i < pieces.size(); ++i) {
      const PolylinePiece& p = pieces[i];
      if (p.isEdge()) {
        edges.emplace_back(p.halfedge / 2, id);
        continue;
      }
      const uint64_t a = packBoundaryPoint(p.a, id, i), b = packBoundaryPoint(p.b, id, i);
      ChordKey k;
      k.face = p.face;
      k.candidate = id;
      k.lo = std::min(a, b);
      k.hi = std::max(a, b);
      chords.push_back(k);
    }
  }
  // Candidates sharing a piece form a group; two polylines that run together share the same group along many
  // pieces, so groups are de-duplicated before their pairs are listed (penguin_catmullclark_L2: 210k pairs).
  std::vector<std::vector<int>> groups;
  std::sort(edges.begin(), edges.end());
  groupsOfRuns(
      edges, [](const auto& x, const auto& y) { return x.first == y.first; }, [](const auto& x) { return x.second; },
      groups);
  std::vector<std::pair<int32_t, int32_t>>().swap(edges);
  std::sort(chords.begin(), chords.end(), chordKeyLess);
  groupsOfRuns(chords, sameKey, [](const ChordKey& x) { return x.candidate; }, groups);
  std::vector<ChordKey>().swap(chords);
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  std::vector<std::pair<int, int>> out;
  for (const std::vector<int>& g : groups)
    for (size_t x = 0; x < g.size(); ++x)
      for (size_t y = x + 1; y < g.size(); ++y)
        out.emplace_back(g[x], g[y]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace ql
