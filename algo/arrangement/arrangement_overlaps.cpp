#include "algo/arrangement/arrangement_overlaps.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "algo/arrangement/arrangement.h"
#include "algo/core/error.h"
#include "algo/core/hash_mix.h"
#include "algo/core/work_team.h"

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

// A stable counting sort of n items by an integer key in [0, numKeys), as item indices: bucket k is
// order[start[k] .. start[k + 1]), in the items' original order. Indices rather than copies of the items keep the
// memory a fresh process must fault in small.
struct Buckets {
  std::vector<int32_t> start, order;
};

template <class KeyOf> Buckets bucketByKey(size_t n, int numKeys, KeyOf keyOf) {
  Buckets b;
  b.start.assign(size_t(numKeys) + 1, 0);
  for (size_t i = 0; i < n; ++i)
    ++b.start[size_t(keyOf(i)) + 1];
  for (int k = 0; k < numKeys; ++k)
    b.start[k + 1] += b.start[k];
  // Filling advances start[k] to the start of k + 1; shifting it back by one key restores it.
  b.order.resize(n);
  for (size_t i = 0; i < n; ++i)
    b.order[size_t(b.start[size_t(keyOf(i))]++)] = int32_t(i);
  for (int k = numKeys; k > 0; --k)
    b.start[k] = b.start[k - 1];
  b.start[0] = 0;
  return b;
}

// Groups of candidates that share a piece, stored flat (no allocation per group): group g holds
// members[start[g] .. start[g + 1]), two or more distinct candidates, ascending.
struct Groups {
  std::vector<int32_t> members;
  std::vector<int32_t> start{0};

  int size() const { return int(start.size()) - 1; }
  // Adds the candidates of one shared piece, given in ascending order with repeats (a polyline may retrace a
  // piece); a single distinct candidate makes no group.
  template <class Iter, class CandidateOf> void addSorted(Iter first, Iter last, CandidateOf candidateOf) {
    const size_t begin = members.size();
    for (Iter it = first; it != last; ++it)
      if (members.size() == begin || members.back() != candidateOf(*it)) members.push_back(candidateOf(*it));
    if (members.size() - begin >= 2)
      start.push_back(int32_t(members.size()));
    else
      members.resize(begin);
  }
  // Appends the groups of `other`.
  void append(const Groups& other) {
    const int32_t base = int32_t(members.size());
    members.insert(members.end(), other.members.begin(), other.members.end());
    for (size_t g = 1; g < other.start.size(); ++g) start.push_back(base + other.start[g]);
  }
  // The groups in a canonical order with the repeated ones left out.
  std::vector<int32_t> distinct() const {
    auto less = [&](int32_t a, int32_t b) {
      return std::lexicographical_compare(members.begin() + start[a], members.begin() + start[a + 1],
                                          members.begin() + start[b], members.begin() + start[b + 1]);
    };
    auto same = [&](int32_t a, int32_t b) {
      return std::equal(members.begin() + start[a], members.begin() + start[a + 1], members.begin() + start[b],
                        members.begin() + start[b + 1]);
    };
    std::vector<int32_t> order(static_cast<size_t>(size()));
    for (int g = 0; g < size(); ++g)
      order[size_t(g)] = g;
    std::sort(order.begin(), order.end(), less);
    order.erase(std::unique(order.begin(), order.end(), same), order.end());
    return order;
  }
};

// Edge pieces: candidates on the same edge share it. The counting sort keeps each edge's candidates ascending.
void addEdgeGroups(const std::vector<std::pair<int32_t, int32_t>>& edges, int numEdges, Groups& groups) {
  const Buckets b = bucketByKey(edges.size(), numEdges, [&](size_t i) { return edges[i].first; });
  for (int e = 0; e < numEdges; ++e)
    if (b.start[e + 1] - b.start[e] >= 2)
      groups.addSorted(b.order.begin() + b.start[e], b.order.begin() + b.start[e + 1],
                       [&](int32_t i) { return edges[size_t(i)].second; });
}

// Face pieces of faces [firstFace, lastFace), bucketed by face (`b`, each bucket in candidate order): the pieces of a
// face with equal keys share the chord. They are found through a small hash table per face (a sort would compare
// pieces scattered over all of `chords` many times each), and each group lists its candidates in bucket order.
void addChordGroups(const std::vector<ChordKey>& chords, const Buckets& b, int firstFace, int lastFace,
                    Groups& groups) {
  std::vector<int32_t> slots;                        // group of a slot, or -1
  std::vector<std::pair<uint64_t, uint64_t>> keyOf;  // per group: (lo, hi)
  std::vector<int32_t> head, tail, next, members;    // per group its first and last piece; per piece the next one
  for (int f = firstFace; f < lastFace; ++f) {
    const int32_t begin = b.start[f], count = b.start[f + 1] - begin;
    if (count < 2) continue;
    size_t size = 4;
    while (size < 2 * size_t(count)) size *= 2;
    slots.assign(size, -1);
    keyOf.clear();
    head.clear();
    tail.clear();
    next.assign(size_t(count), -1);
    for (int32_t j = 0; j < count; ++j) {
      const ChordKey& k = chords[size_t(b.order[size_t(begin + j)])];
      size_t s = size_t(mixHash(mixHash(0, k.lo), k.hi)) & (size - 1);
      while (slots[s] >= 0 && keyOf[size_t(slots[s])] != std::make_pair(k.lo, k.hi)) s = (s + 1) & (size - 1);
      if (slots[s] < 0) {
        slots[s] = int32_t(keyOf.size());
        keyOf.emplace_back(k.lo, k.hi);
        head.push_back(j);
        tail.push_back(j);
      } else {
        next[size_t(tail[size_t(slots[s])])] = j;
        tail[size_t(slots[s])] = j;
      }
    }
    for (size_t g = 0; g < head.size(); ++g) {
      if (head[g] == tail[g]) continue;
      members.clear();
      for (int32_t j = head[g]; j >= 0; j = next[size_t(j)])
        members.push_back(chords[size_t(b.order[size_t(begin + j)])].candidate);
      groups.addSorted(members.begin(), members.end(), [](int32_t c) { return c; });
    }
  }
}

// Whether two candidates have a port in common (hand-made candidates may have none: port -1).
bool sharePort(const Candidate& a, const Candidate& b) {
  for (int p : {a.port0, a.port1})
    if (p >= 0 && (p == b.port0 || p == b.port1)) return true;
  return false;
}

// The pairs of candidates that share a group and no port, sorted and unique. Each candidate a lists the later
// members of its groups once (a stamp per candidate), so no pair is listed twice and only a's own partners are
// sorted.
std::vector<std::pair<int, int>> pairsOfGroups(const Groups& groups, const std::vector<Candidate>& candidates) {
  const int numCandidates = int(candidates.size());
  const std::vector<int32_t> kept = groups.distinct();
  // Per candidate: (index of the member after it, end of its group), over the distinct groups.
  std::vector<int32_t> start(size_t(numCandidates) + 1, 0);
  for (int32_t g : kept)
    for (int32_t k = groups.start[g]; k < groups.start[g + 1]; ++k)
      ++start[size_t(groups.members[k]) + 1];
  for (int c = 0; c < numCandidates; ++c)
    start[c + 1] += start[c];
  std::vector<std::pair<int32_t, int32_t>> later(static_cast<size_t>(start[size_t(numCandidates)]));
  std::vector<int32_t> fill(start.begin(), start.end() - 1);
  for (int32_t g : kept)
    for (int32_t k = groups.start[g]; k < groups.start[g + 1]; ++k)
      later[size_t(fill[size_t(groups.members[k])]++)] = {k + 1, groups.start[g + 1]};
  std::vector<std::pair<int, int>> out;
  std::vector<int32_t> stamp(size_t(numCandidates), -1);
  for (int a = 0; a < numCandidates; ++a) {
    const size_t first = out.size();
    for (int32_t i = start[a]; i < start[a + 1]; ++i)
      for (int32_t k = later[i].first; k < later[i].second; ++k) {
        const int32_t b = groups.members[k];
        if (stamp[b] == a) continue;
        stamp[b] = a;
        if (!sharePort(candidates[size_t(a)], candidates[size_t(b)])) out.emplace_back(a, b);
      }
    std::sort(out.begin() + first, out.end());
  }
  return out;
}

} // namespace

std::vector<std::pair<int, int>> findOverlapPairs(const QuadTopology& topo, const CandidateSet& candidates,
                                                  int threads) {
  const int n = int(candidates.candidates.size());
  // Every piece, kept as a compact exact key in arrays sized exactly up front: candidate id's pieces go to
  // edges[edgeStart[id] ..) and chords[faceStart[id] ..), so that the candidates can be taken in chunks on several
  // threads and the arrays still hold the pieces in candidate order.
  std::vector<int64_t> edgeStart(size_t(n) + 1, 0), faceStart(size_t(n) + 1, 0);
  int64_t longest = 0;
  for (int id = 0; id < n; ++id) {
    const PieceCounts k = candidatePieceCounts(candidates.candidates[id]);
    edgeStart[size_t(id) + 1] = edgeStart[size_t(id)] + k.edge;
    faceStart[size_t(id) + 1] = faceStart[size_t(id)] + k.face;
    longest = std::max(longest, k.face + k.edge);
  }
  std::vector<std::pair<int32_t, int32_t>> edges(size_t(edgeStart.back())); // (edge, candidate)
  std::vector<ChordKey> chords(size_t(faceStart.back()));
  WorkTeam team(std::max(1, std::min(threads, std::max(n, 1))));
  const int chunks = team.size() == 1 ? 1 : 8 * team.size();
  // One piece buffer per thread, reserved to the longest polyline: growing it would touch about twice the memory
  // (page faults dominate a first call).
  std::vector<std::vector<PolylinePiece>> buffers(size_t(team.size()));
  team.run(chunks, [&](int chunk, int thread) {
    std::vector<PolylinePiece>& pieces = buffers[size_t(thread)];
    if (pieces.capacity() < size_t(longest)) pieces.reserve(size_t(longest));
    for (int id = int(int64_t(n) * chunk / chunks); id < int(int64_t(n) * (chunk + 1) / chunks); ++id) {
      candidatePieces(topo, candidates.candidates[id], pieces);
      int64_t e = edgeStart[size_t(id)], f = faceStart[size_t(id)];
      for (size_t i = 0; i < pieces.size(); ++i) {
        const PolylinePiece& p = pieces[i];
        // Explicit pieces are not checked elsewhere before the buckets index by their edge or face.
        if (p.isEdge() ? p.halfedge >= topo.numHalfedges : (p.face < 0 || p.face >= topo.numFaces))
          throw InputError("candidate " + std::to_string(id) + " piece " + std::to_string(i) + ": " +
                           (p.isEdge() ? "halfedge " + std::to_string(p.halfedge)
                                       : "face " + std::to_string(p.face)) +
                           " does not exist");
        QL_ASSERT(p.isEdge() ? e < edgeStart[size_t(id) + 1] : f < faceStart[size_t(id) + 1],
                  "candidate " + std::to_string(id) + " has more pieces than candidatePieceCounts says");
        if (p.isEdge()) {
          edges[size_t(e++)] = {p.halfedge / 2, id};
          continue;
        }
        const uint64_t a = packBoundaryPoint(p.a, id, i), b = packBoundaryPoint(p.b, id, i);
        ChordKey& k = chords[size_t(f++)];
        k.face = p.face;
        k.candidate = id;
        k.lo = std::min(a, b);
        k.hi = std::max(a, b);
      }
      QL_ASSERT(e == edgeStart[size_t(id) + 1] && f == faceStart[size_t(id) + 1],
                "candidate " + std::to_string(id) + " has fewer pieces than candidatePieceCounts says");
    }
  });
  std::vector<std::vector<PolylinePiece>>().swap(buffers);
  // Candidates sharing a piece form a group; two polylines that run together share the same group along many
  // pieces, so groups are de-duplicated before their pairs are listed.
  // The pieces are in candidate order, so bucketing them by edge or face keeps each bucket's candidates ascending.
  Groups groups;
  addEdgeGroups(edges, topo.numEdges, groups);
  std::vector<std::pair<int32_t, int32_t>>().swap(edges);
  // The faces in chunks on the threads, each chunk's groups apart, joined in face order.
  Buckets b = bucketByKey(chords.size(), topo.numFaces, [&](size_t i) { return chords[i].face; });
  std::vector<Groups> ofChunk(static_cast<size_t>(chunks));
  team.run(chunks, [&](int chunk, int) {
    addChordGroups(chords, b, int(int64_t(topo.numFaces) * chunk / chunks),
                   int(int64_t(topo.numFaces) * (chunk + 1) / chunks), ofChunk[size_t(chunk)]);
  });
  for (const Groups& g : ofChunk) groups.append(g);
  std::vector<Groups>().swap(ofChunk);
  std::vector<ChordKey>().swap(chords);
  return pairsOfGroups(groups, candidates.candidates);
}

} // namespace ql
