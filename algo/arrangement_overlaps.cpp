#include "algo/arrangement_overlaps.h"

#include <algorithm>
#include <climits>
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

// A face piece as an exact key: face, then the chord's two endpoints (each coordinate packed exactly, see packCoordinate) in a
// canonical order. Equal keys are the same chord.
struct ChordKey {
  int32_t face = -1, candidate = -1;
  uint64_t lo[2] = {0, 0}, hi[2] = {0, 0};
};

// A face-frame coordinate in [0, 1], exactly: denominator in the high 32 bits, numerator in the low 32 bits
// (rationals are kept reduced, so equal values pack equally).
uint64_t packCoordinate(const Rat& r, int candidate, size_t piece) {
  if (r.n < 0 || r.n > r.d || r.d > int64_t(UINT32_MAX))
    throw InputError("candidate " + std::to_string(candidate) + " piece " + std::to_string(piece) + ": face point " +
                     "coordinate " + r.str() + " is outside [0, 1] or has a denominator above 2^32");
  return (uint64_t(r.d) << 32) | uint64_t(r.n);
}

// Lexicographic order of packed points (an order of the packed values, not of the coordinates).
int comparePacked(const uint64_t* x, const uint64_t* y) {
  if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
  if (x[1] != y[1]) return x[1] < y[1] ? -1 : 1;
  return 0;
}

bool sameKey(const ChordKey& x, const ChordKey& y) {
  return x.face == y.face && comparePacked(x.lo, y.lo) == 0 && comparePacked(x.hi, y.hi) == 0;
}

bool chordKeyLess(const ChordKey& x, const ChordKey& y) {
  if (x.face != y.face) return x.face < y.face;
  int c = comparePacked(x.lo, y.lo);
  if (c != 0) return c < 0;
  c = comparePacked(x.hi, y.hi);
  if (c != 0) return c < 0;
  return x.candidate < y.candidate;
}

// Appends every pair of distinct candidates within each run of equal keys of a sorted, de-duplicated list.
void pairsOfChordRuns(const std::vector<ChordKey>& v, std::vector<std::pair<int, int>>& out) {
  for (size_t i = 0; i < v.size();) {
    size_t k = i + 1;
    while (k < v.size() && sameKey(v[i], v[k]))
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        out.emplace_back(v[x].candidate, v[y].candidate);
    i = k;
  }
}

} // namespace

std::vector<std::pair<int, int>> findOverlapPairs(const QuadTopology& topo, const CandidateSet& candidates) {
  const int n = int(candidates.candidates.size());
  // Every piece, generated one candidate at a time, kept as a compact exact key.
  std::vector<std::pair<int32_t, int32_t>> edges; // (edge, candidate)
  std::vector<ChordKey> chords;
  std::vector<PolylinePiece> pieces;
  for (int id = 0; id < n; ++id) {
    candidatePieces(topo, candidates.candidates[id], pieces);
    for (size_t i = 0; i < pieces.size(); ++i) {
      const PolylinePiece& p = pieces[i];
      if (p.isEdge()) {
        edges.emplace_back(p.halfedge / 2, id);
        continue;
      }
      ChordKey k;
      k.face = p.face;
      k.candidate = id;
      uint64_t a[2] = {packCoordinate(p.a.u, id, i), packCoordinate(p.a.v, id, i)};
      uint64_t b[2] = {packCoordinate(p.b.u, id, i), packCoordinate(p.b.v, id, i)};
      const bool aFirst = comparePacked(a, b) <= 0;
      k.lo[0] = aFirst ? a[0] : b[0];
      k.lo[1] = aFirst ? a[1] : b[1];
      k.hi[0] = aFirst ? b[0] : a[0];
      k.hi[1] = aFirst ? b[1] : a[1];
      chords.push_back(k);
    }
  }
  std::vector<std::pair<int, int>> out;
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t k = i + 1;
    while (k < edges.size() && edges[k].first == edges[i].first)
      ++k;
    for (size_t x = i; x < k; ++x)
      for (size_t y = x + 1; y < k; ++y)
        out.emplace_back(edges[x].second, edges[y].second);
    i = k;
  }
  std::sort(chords.begin(), chords.end(), chordKeyLess);
  chords.erase(
      std::unique(chords.begin(), chords.end(),
                  [](const ChordKey& x, const ChordKey& y) { return sameKey(x, y) && x.candidate == y.candidate; }),
      chords.end());
  pairsOfChordRuns(chords, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace ql
