// NeighbourhoodSearch: free the ports near a seed, keep the rest of the incumbent, solve exactly (node-limited).
#include "algo/solve/neighbourhood_search.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

#include "algo/core/error.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {

std::vector<int> cutsOfSubproblem(const CutPool& pool, const std::vector<char>& state) {
  std::vector<int> out, kept;
  std::vector<char> member(state.size(), 0);
  for (int id = 0; id < int(state.size()); ++id) {
    if (state[id] == 2) {
      out.insert(out.end(), pool.withInS(id).begin(), pool.withInS(id).end());
      out.insert(out.end(), pool.withInC(id).begin(), pool.withInC(id).end());
    } else if (state[id] == 1) {
      kept.push_back(id);
      member[id] = 1;
    }
  }
  const std::vector<int> violated = pool.violated(kept, member);
  out.insert(out.end(), violated.begin(), violated.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  const std::vector<SelectionCut>& cuts = pool.cuts();
  auto possible = [&](int k) {
    for (int id : cuts[size_t(k)].S)
      if (state[id] == 0) return false;
    for (int id : cuts[size_t(k)].C)
      if (state[id] == 1) return false;
    return true;
  };
  out.erase(std::remove_if(out.begin(), out.end(), [&](int k) { return !possible(k); }), out.end());
  return out;
}

NeighbourhoodSearch::NeighbourhoodSearch(const LayoutProblem& problem, const SolverOptions& options,
                                         const NeighbourhoodOptions& searchOptions)
    : problem_(problem), options_(options), searchOptions_(searchOptions), ofPort_(problem.numPorts),
      size_(std::max(1, searchOptions.firstSize)) {
  for (int id = 0; id < int(problem.candidates.size()); ++id) {
    ofPort_[problem.candidates[id].a].push_back(id);
    ofPort_[problem.candidates[id].b].push_back(id);
  }
  exhausted_ = problem.numPorts == 0;
}

std::vector<int> NeighbourhoodSearch::neighbourhood(int seed, int size, const std::vector<int>& incumbent) const {
  const int P = problem_.numPorts;
  std::vector<int> partner(P, -1);
  for (int id : incumbent) {
    const MatchingEdge& e = problem_.candidates[id];
    partner[e.a] = e.b;
    partner[e.b] = e.a;
  }
  // Dijkstra from the seed over the ports, candidates as edges weighted by their energy; ties by port index.
  std::vector<int64_t> dist(P, -1);
  std::vector<char> taken(P, 0);
  using Entry = std::pair<int64_t, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[seed] = 0;
  heap.emplace(0, seed);
  std::vector<int> ports;
  while (!heap.empty() && int(ports.size()) < size) {
    const auto [d, p] = heap.top();
    heap.pop();
    if (taken[p] || d != dist[p]) continue;
    taken[p] = 1;
    ports.push_back(p);
    for (int id : ofPort_[p]) {
      const MatchingEdge& e = problem_.candidates[id];
      const int q = e.a == p ? e.b : e.a;
      const int64_t nd = d + std::max<int64_t>(0, e.weight);
      if (!taken[q] && (dist[q] < 0 || nd < dist[q])) {
        dist[q] = nd;
        heap.emplace(nd, q);
      }
    }
  }
  for (size_t i = 0, n = ports.size(); i < n; ++i)
    if (partner[ports[i]] >= 0 && !taken[partner[ports[i]]]) {
      taken[partner[ports[i]]] = 1;
      ports.push_back(partner[ports[i]]);
    }
  std::sort(ports.begin(), ports.end());
  return ports;
}

NeighbourhoodResult NeighbourhoodSearch::run(const std::vector<int>& incumbent, const SelectionOracle& oracle,
                                             const CutPool& pool, double timeLimitSeconds) {
  NeighbourhoodResult out;
  if (exhausted_) return out;
  const int P = problem_.numPorts;
  const std::vector<int> freed = neighbourhood(nextSeed_, size_, incumbent);
  std::vector<char> isFree(P, 0);
  for (int p : freed) isFree[p] = 1;
  SolverOptions sub;
  sub.method = SolverMethod::BranchAndBound;
  sub.nodeLimit = nodeLimit();
  sub.timeLimitSeconds = timeLimitSeconds;
  sub.maxTies = 1;
  sub.forceIn = options_.forceIn;
  sub.forceOut = options_.forceOut;
  for (int id : incumbent) {
    const MatchingEdge& e = problem_.candidates[id];
    if (!isFree[e.a] || !isFree[e.b]) sub.forceIn.push_back(id); // the partners are freed together: both or none
  }
  // Only the cuts the sub-problem can still violate (on real meshes the pool may hold millions of overlap pairs,
  // almost all about candidates the fixings settle).
  std::vector<char> state(problem_.candidates.size(), 0); // 1 kept (fixed in), 2 free, 0 out
  for (int id = 0; id < int(problem_.candidates.size()); ++id) {
    const MatchingEdge& e = problem_.candidates[id];
    if (isFree[e.a] && isFree[e.b]) state[id] = 2;
  }
  for (int id : options_.forceOut) state[id] = 0;
  for (int id : sub.forceIn) state[id] = 1;
  const std::vector<SelectionCut>& cuts = pool.cuts();
  for (int k : cutsOfSubproblem(pool, state)) sub.initialCuts.push_back(cuts[size_t(k)]);
  sub.incumbent = incumbent;
  sub.improveEvery = 0; // no searches inside the search
  sub.batchNodes = 1;   // one node at a time: a sub-solve is small
  sub.cancel = options_.cancel;
  const size_t given = sub.initialCuts.size();
  SolverResult r = solveBranchAndBound(problem_, oracle, sub);
  // The sub-solve's pool starts with the given cuts (from a pool: normalized and distinct, so all kept, in order):
  // only what follows is new.
  out.cuts.assign(r.cutPool.begin() + std::min(r.cutPool.size(), given), r.cutPool.end());
  out.validityChecks = r.validityChecks;
  out.nodes = r.nodes;
  out.relaxations = r.relaxations;
  const int64_t before = selectionEnergy(problem_, incumbent);
  if (!r.best.empty() && r.energy < before) {
    QL_ASSERT(isPerfect(problem_, r.best) && respectsFixings(r.best, options_),
              "neighbourhood search: the better selection breaks the matching or the fixings");
    out.improved = true;
    out.selection = std::move(r.best);
    out.energy = r.energy;
  }
  advance(out.improved, int(freed.size()) >= P);
  return out;
}

void NeighbourhoodSearch::advance(bool improved, bool coveredAll) {
  // A round without improvement doubles the size; a round at the cap (or one neighbourhood holding every port)
  // without improvement ends the search, or starts it again with four times the nodes while escalations are left.
  improvedThisRound_ = improvedThisRound_ || improved;
  if (++nextSeed_ < problem_.numPorts && !coveredAll) return;
  nextSeed_ = 0;
  if (!improvedThisRound_) {
    if (size_ >= searchOptions_.maxSize || coveredAll) {
      if (escalations_ < options_.searchEscalations && searchOptions_.nodeLimit > 0) {
        ++escalations_;
      } else {
        exhausted_ = true;
      }
    }
    size_ = std::min(2 * size_, std::max(searchOptions_.maxSize, 1));
  }
  improvedThisRound_ = false;
}

} // namespace detail
} // namespace ql
