// The zig-zag path search from one port: a Dijkstra search over (halfedge, last move) states.
#include "algo/candidates/zigzag.h"

#include <algorithm>
#include <climits>
#include <cstdint>

#include "algo/core/error.h"

namespace ql {

namespace {

// The last move of a path: an advance before any shift, an advance after one, or a shift.
enum Move : int { Straight = 0, Advance = 1, ShiftLeft = 2, ShiftRight = 3 };
constexpr int kMoves = 4;
bool isAdvance(int m) { return m == Straight || m == Advance; }

// A state is (h, m): the path stands at from(h) heading along h, and its last move was m.
// The search's key orders by X + Y, then by switches; kSwitchRange bounds the switches of one path.
constexpr int64_t kSwitchRange = int64_t(1) << 24;

struct Scratch {
  // One state's entry, kept together so that a state is read from one place.
  struct Entry {
    int stamp = 0;   // the search that reached it last: +search while open, -search once settled
    int pred = -1;   // the state it was reached from (-1: the start)
    int64_t key = 0; // the best key found in that search
  };
  std::vector<Entry> entries; // per state
  int current = 0;
  void begin(int numStates) {
    if (int(entries.size()) < numStates) {
      entries.assign(size_t(numStates), Entry());
      current = 0;
    }
    if (++current == INT_MAX) {
      for (Entry& e : entries) e.stamp = 0;
      current = 1;
    }
  }
  void release() { *this = Scratch(); }
};

thread_local Scratch scratch;

FacePoint cornerPoint(const QuadTopology& t, int f, int v) {
  int h = t.faceHalfedge[f];
  for (int k = 0; k < 4; ++k, h = t.next[h]) {
    if (t.from(h) != v) continue;
    const int u = (k == 1 || k == 2) ? 1 : 0, w = (k >= 2) ? 1 : 0;
    return FacePoint{Rat(u), Rat(w)};
  }
  QL_ASSERT(false, "vertex " + std::to_string(v) + " is not a corner of face " + std::to_string(f));
  return {};
}

struct Terminal {
  int64_t key = 0;
  int state = -1; // the state whose advance reaches v1
};

} // namespace

std::vector<ZigzagPath> zigzagPathsFrom(const QuadTopology& t, int port, int perPort, long stateBudget,
                                        bool* budgetSpent) {
  std::vector<ZigzagPath> out;
  if (budgetSpent) *budgetSpent = false;
  if (perPort <= 0) return out;
  const int h0 = t.ports[size_t(port)];
  const int a = t.to[h0];
  if (t.blockingVertex[a]) return out; // the port's edge alone reaches a blocking vertex
  const int numStates = kMoves * t.numHalfedges;
  Scratch& sc = scratch;
  sc.begin(numStates);
  std::vector<Terminal> best(t.ports.size()); // per far port: its cheapest path so far (state -1: none)
  std::vector<int> reached;                   // far ports with a path, in the order first reached
  // The open entries by length X + Y, in three rings: a move adds 1 or 2 to the length, so while the entries of
  // one length are taken, new ones go to the next two, and a ring holds one length at a time. The entries of one
  // length are all known when its turn comes, and are taken in the order (key, state), the order of a priority
  // queue on that pair. An entry is its switches and its state in one word (switches < kSwitchRange < 2^31).
  std::vector<uint64_t> ring[3];
  auto ringOf = [](int64_t key) { return size_t((key / kSwitchRange) % 3); };
  auto relax = [&](int s, int64_t key, int pred) {
    Scratch::Entry& e = sc.entries[size_t(s)];
    if (e.stamp == -sc.current || (e.stamp == sc.current && e.key <= key)) return;
    e.stamp = sc.current;
    e.key = key;
    e.pred = pred;
    ring[ringOf(key)].push_back((uint64_t(key % kSwitchRange) << 32) | uint32_t(s));
  };
  relax(kMoves * t.straight(h0) + Straight, kSwitchRange, -1);
  // The perPort-th least key among the far ports reached so far (INT64_MAX while fewer are reached).
  auto bound = [&]() {
    if (int(reached.size()) < perPort) return INT64_MAX;
    std::vector<int64_t> keys;
    keys.reserve(reached.size());
    for (int p : reached) keys.push_back(best[size_t(p)].key);
    std::nth_element(keys.begin(), keys.begin() + (perPort - 1), keys.end());
    return keys[size_t(perPort - 1)];
  };
  int64_t cutoff = INT64_MAX;
  long settledCount = 0;
  // Settles the entry (key, s) unless it is stale; false once the search ends.
  auto visit = [&](int64_t key, int s) {
    Scratch::Entry& e = sc.entries[size_t(s)];
    if (e.stamp == -sc.current || e.key != key) return true; // a later, dearer entry of a settled state
    if (cutoff != INT64_MAX && key + kSwitchRange > cutoff) return false;
    if (++settledCount > stateBudget) {
      if (budgetSpent) *budgetSpent = true;
      return false;
    }
    e.stamp = -sc.current;
    const int h = s / kMoves, m = s % kMoves;
    auto step = [&](int move, int64_t cost) {
      const bool same = isAdvance(move) ? isAdvance(m) : move == m;
      return key + cost * kSwitchRange + (same ? 0 : 1);
    };
    const int advance = m == Straight ? Straight : Advance;
    // Advance along h.
    const int u = t.to[h];
    if (t.blockingVertex[u]) {
      const int p1 = t.portOfHalfedge[size_t(h ^ 1)];
      if (m != Straight && p1 >= 0 && p1 != port && !t.boundaryVertex[u]) {
        Terminal& b = best[size_t(p1)];
        const int64_t k = step(Advance, 1);
        if (b.state < 0) reached.push_back(p1);
        if (b.state < 0 || k < b.key) {
          b = Terminal{k, s};
          cutoff = bound();
        }
      }
    } else {
      relax(kMoves * t.straight(h) + advance, step(advance, 1), s);
    }
    // Shift left: the diagonal of the face left of h, to the corner opposite from(h).
    if (t.face[h] >= 0) {
      const int w = t.to[t.next[h]];
      if (!t.blockingVertex[w]) relax(kMoves * t.straight(t.upLeft(h)) + ShiftLeft, step(ShiftLeft, 2), s);
    }
    // Shift right: the diagonal of the face right of h.
    if (t.face[h ^ 1] >= 0) {
      const int up = t.upRight(h);
      const int w = t.to[up];
      if (!t.blockingVertex[w]) relax(kMoves * t.straight(up) + ShiftRight, step(ShiftRight, 2), s);
    }
    return true;
  };
  bool searching = true;
  for (int64_t length = 1; searching && !(ring[0].empty() && ring[1].empty() && ring[2].empty()); ++length) {
    std::vector<uint64_t>& level = ring[length % 3];
    std::sort(level.begin(), level.end());
    for (size_t i = 0; i < level.size() && searching; ++i)
      searching = visit(length * kSwitchRange + int64_t(level[i] >> 32), int(uint32_t(level[i])));
    level.clear();
  }
  std::sort(reached.begin(), reached.end(), [&](int p, int q) {
    return best[size_t(p)].key != best[size_t(q)].key ? best[size_t(p)].key < best[size_t(q)].key : p < q;
  });
  if (int(reached.size()) > perPort) reached.resize(size_t(perPort));
  for (int p1 : reached) {
    const Terminal& b = best[size_t(p1)];
    ZigzagPath z;
    z.port0 = port;
    z.port1 = p1;
    z.halfedge1 = t.ports[size_t(p1)];
    z.switches = int(b.key % kSwitchRange);
    // The moves, from the last state back to the start.
    std::vector<PolylinePiece> rev;
    PolylinePiece last;
    last.halfedge = b.state / kMoves;
    rev.push_back(last);
    for (int s = b.state; s >= 0;) {
      const int prev = sc.entries[size_t(s)].pred;
      const int m = s % kMoves;
      const int hs = s / kMoves;
      const int hp = prev >= 0 ? prev / kMoves : h0;
      PolylinePiece p;
      if (prev < 0) {
        p.halfedge = h0;
      } else if (isAdvance(m)) {
        p.halfedge = hp;
      } else {
        p.face = m == ShiftLeft ? t.face[hp] : t.face[hp ^ 1];
        p.a = cornerPoint(t, p.face, t.from(hp));
        p.b = cornerPoint(t, p.face, t.from(hs));
      }
      rev.push_back(p);
      s = prev;
    }
    z.pieces.assign(rev.rbegin(), rev.rend());
    for (const PolylinePiece& p : z.pieces) z.Y += p.isEdge() ? 0 : 1;
    z.X = int(b.key / kSwitchRange) - z.Y;
    out.push_back(std::move(z));
  }
  return out;
}

void releaseZigzagScratch() { scratch.release(); }

} // namespace ql
