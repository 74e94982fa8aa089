#include "algo/arrangement_overlaps.h"

#include <algorithm>
#include <tuple>

#include "algo/arrangement.h"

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

struct ChordKey {
  int face = -1;
  FacePoint lo, hi; // endpoints, lo <= hi
  int candidate = -1;
};

bool chordKeyLess(const ChordKey& x, const ChordKey& y) {
  if (x.face != y.face) return x.face < y.face;
  int c = compareFacePoint(x.lo, y.lo);
  if (c != 0) return c < 0;
  c = compareFacePoint(x.hi, y.hi);
  if (c != 0) return c < 0;
  return x.candidate < y.candidate;
}

bool sameKey(const ChordKey& x, const ChordKey& y) {
  return x.face == y.face && compareFacePoint(x.lo, y.lo) == 0 && compareFacePoint(x.hi, y.hi) == 0;
}

// Appends every pair of distinct candidates within each run of equal keys of a sorted, de-duplicated list.
template <class T, class Same>
void pairsOfRuns(const std::vector<T>& v, Same same, std::vector<std::pair<int, int>>& out) {
  for (size_t i = 0; i < v.size();) {
    size_t k = i + 1;
    while (k < v.size() && same(v[i], v[k]))
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        out.emplace_back(v[x].candidate, v[y].candidate);
    i = k;
  }
}

} // namespace

std::vector<std::pair<int, int>> findOverlapPairs(const QuadTopology& topo, const CandidateSet& candidates) {
  (void)topo;
  struct EdgeKey {
    int edge, candidate;
  };
  std::vector<EdgeKey> edges;
  std::vector<ChordKey> chords;
  for (const Candidate& c : candidates.candidates)
    for (const PolylinePiece& p : c.pieces) {
      if (p.isEdge()) {
        edges.push_back(EdgeKey{p.halfedge / 2, c.id});
        continue;
      }
      ChordKey k;
      k.face = p.face;
      k.candidate = c.id;
      bool aFirst = compareFacePoint(p.a, p.b) <= 0;
      k.lo = aFirst ? p.a : p.b;
      k.hi = aFirst ? p.b : p.a;
      chords.push_back(k);
    }
  std::sort(edges.begin(), edges.end(), [](const EdgeKey& x, const EdgeKey& y) {
    return std::make_tuple(x.edge, x.candidate) < std::make_tuple(y.edge, y.candidate);
  });
  edges.erase(
      std::unique(edges.begin(), edges.end(),
                  [](const EdgeKey& x, const EdgeKey& y) { return x.edge == y.edge && x.candidate == y.candidate; }),
      edges.end());
  std::sort(chords.begin(), chords.end(), chordKeyLess);
  chords.erase(
      std::unique(chords.begin(), chords.end(),
                  [](const ChordKey& x, const ChordKey& y) { return sameKey(x, y) && x.candidate == y.candidate; }),
      chords.end());
  std::vector<std::pair<int, int>> out;
  pairsOfRuns(
      edges, [](const EdgeKey& x, const EdgeKey& y) { return x.edge == y.edge; }, out);
  pairsOfRuns(chords, sameKey, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace ql
