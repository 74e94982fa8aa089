#include "algo/solve/boundary_gadget.h"

#include <algorithm>

#include "algo/core/error.h"

namespace ql {

BoundaryPorts boundaryPorts(const CandidateSet& set, int numPorts) {
  BoundaryPorts bp;
  bp.numPorts = numPorts;
  bp.numCandidates = int(set.candidates.size());
  bp.terminalOfPort.assign(size_t(numPorts), -1);
  std::vector<char> has(size_t(numPorts), 0);
  for (const Candidate& c : set.candidates)
    if (c.endsOnBoundary()) {
      QL_ASSERT(c.port0 >= 0 && c.port0 < numPorts, "candidate " + std::to_string(c.id) + " has no port");
      has[size_t(c.port0)] = 1;
    }
  int k = 0;
  for (int p = 0; p < numPorts; ++p)
    if (has[size_t(p)]) bp.terminalOfPort[size_t(p)] = k++;
  if (k == 0) return bp;
  // Ports matched to the boundary (m of them) leave numPorts - m to pair, and k - m free terminals: both even only
  // when numPorts and k have one parity. Otherwise a terminal without a port makes the count even.
  bp.numTerminals = (numPorts - k) % 2 == 0 ? k : k + 1;
  return bp;
}

LayoutProblem layoutProblem(const CandidateSet& set, int numPorts, const BoundaryPorts& bp, int64_t alphaMilli) {
  LayoutProblem p;
  p.numPorts = bp.active() ? bp.numNodes() : numPorts;
  const int K = bp.numTerminals;
  p.candidates.reserve(set.candidates.size() + (K > 0 ? size_t(4 * K - 1) : 0));
  for (const Candidate& c : set.candidates) {
    MatchingEdge e;
    e.a = c.port0;
    e.b = c.endsOnBoundary() ? numPorts + bp.terminalOfPort[size_t(c.port0)] : c.port1;
    e.weight = candidateEnergy(c, alphaMilli);
    p.candidates.push_back(e);
  }
  if (!bp.active()) return p;
  const int firstHelper = numPorts + K;
  for (int i = 0; i < K; ++i) {
    p.candidates.push_back(MatchingEdge{numPorts + i, firstHelper + 2 * i, 0});
    p.candidates.push_back(MatchingEdge{numPorts + i, firstHelper + 2 * i + 1, 0});
  }
  for (int x = 0; x + 1 < 2 * K; ++x)
    p.candidates.push_back(MatchingEdge{firstHelper + x, firstHelper + x + 1, 0});
  return p;
}

std::vector<int> completeSelection(const BoundaryPorts& bp, const CandidateSet& set,
                                   const std::vector<int>& selection) {
  std::vector<int> out(selection);
  std::sort(out.begin(), out.end());
  if (!bp.active()) return out;
  const int K = bp.numTerminals;
  std::vector<int> coverPort(size_t(bp.numPorts), 0);
  std::vector<char> taken(size_t(K), 0);
  for (int id : out) {
    if (id < 0 || id >= bp.numCandidates) return {};
    const Candidate& c = set.candidates[size_t(id)];
    ++coverPort[size_t(c.port0)];
    if (c.endsOnBoundary())
      taken[size_t(bp.terminalOfPort[size_t(c.port0)])] = 1;
    else
      ++coverPort[size_t(c.port1)];
  }
  for (int n : coverPort)
    if (n != 1) return {};
  // Free terminals alternately take their a and their b; the helpers left pair off along the path.
  const int firstAux = bp.firstAuxEdge(), firstPathEdge = firstAux + 2 * K;
  std::vector<char> used(size_t(2 * K), 0);
  int freeCount = 0;
  for (int i = 0; i < K; ++i) {
    if (taken[size_t(i)]) continue;
    const int which = freeCount++ % 2; // 0: a_i, 1: b_i
    used[size_t(2 * i + which)] = 1;
    out.push_back(firstAux + 2 * i + which);
  }
  if (freeCount % 2 != 0) return {};
  for (int x = 0; x < 2 * K;) {
    if (used[size_t(x)]) {
      ++x;
      continue;
    }
    QL_ASSERT(x + 1 < 2 * K && !used[size_t(x + 1)], "boundary gadget: helper " + std::to_string(x) + " left alone");
    out.push_back(firstPathEdge + x);
    x += 2;
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> candidatesOf(const BoundaryPorts& bp, const std::vector<int>& matching) {
  std::vector<int> out;
  out.reserve(matching.size());
  for (int e : matching)
    if (!bp.isAux(e)) out.push_back(e);
  return out;
}

} // namespace ql
