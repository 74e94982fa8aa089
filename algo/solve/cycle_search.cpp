#include "algo/solve/cycle_search.h"

#include <algorithm>
#include <utility>

#include "algo/core/error.h"

namespace ql {
namespace detail {

CycleExchangeSearch::CycleExchangeSearch(const LayoutProblem& problem, const SolverOptions& options,
                                         std::vector<int> start, const CycleSearchOptions& searchOptions)
    : problem_(problem), searchOptions_(searchOptions), fixed_(problem.candidates.size(), 0),
      ofPort_(problem.numPorts), current_(std::move(start)), member_(problem.candidates.size(), 0) {
  for (int id : options.forceIn) fixed_[id] = 1;
  for (int id : options.forceOut) fixed_[id] = 2;
  for (int id = 0; id < int(problem.candidates.size()); ++id) {
    ofPort_[problem.candidates[id].a].push_back(id);
    ofPort_[problem.candidates[id].b].push_back(id);
  }
  std::sort(current_.begin(), current_.end());
  QL_ASSERT(isPerfect(problem, current_), "the cycle search starts from a selection that is no perfect matching");
  energy_ = selectionEnergy(problem, current_);
}

void CycleExchangeSearch::list(const std::function<bool()>& stop) {
  listed_ = true;
  moves_.clear();
  next_ = 0;
  const auto& cand = problem_.candidates;
  std::vector<int> mate(problem_.numPorts, -1);
  std::vector<char> inSel(cand.size(), 0);
  for (int id : current_) {
    mate[cand[id].a] = mate[cand[id].b] = id;
    inSel[id] = 1;
  }
  auto other = [&](int id, int port) { return cand[id].a == port ? cand[id].b : cand[id].a; };

  // A cycle is listed once, from its smallest port s: s -> mate -> x, then a candidate not in the selection from
  // x to a new port w, w's mate to x', ... until a candidate closes back to s. Every port of the cycle is > s.
  std::vector<char> onPath(problem_.numPorts, 0);
  std::vector<int> out, in;
  int64_t listed = 0, visits = 0;
  struct Frame {
    int port;        // the end of the path, reached through a member of the selection
    int64_t gain;    // weights out minus weights in so far
    size_t next;     // next index into ofPort_[port]
  };
  std::vector<Frame> stack;
  bool stopped = false; // asked now and then: a listing may take a while
  auto full = [&] {
    if (stop && !stopped && (visits & 0xffff) == 0xffff) stopped = stop();
    return stopped || listed >= searchOptions_.maxListed || visits >= searchOptions_.maxVisits;
  };
  for (int s = 0; s < problem_.numPorts && !full(); ++s) {
    const int first = mate[s];
    const int x0 = other(first, s);
    if (x0 < s || fixed_[first] == 1) continue;
    onPath[s] = onPath[x0] = 1;
    out.assign(1, first);
    in.clear();
    stack.assign(1, Frame{x0, cand[first].weight, 0});
    while (!stack.empty() && !full()) {
      Frame& f = stack.back();
      if (f.next >= ofPort_[f.port].size()) {
        // Backtrack: drop the frame's member and the candidate that led to it.
        onPath[f.port] = 0;
        if (stack.size() > 1) {
          onPath[other(out.back(), f.port)] = 0;
          out.pop_back();
          in.pop_back();
        }
        stack.pop_back();
        continue;
      }
      const int e = ofPort_[f.port][f.next++];
      ++visits;
      if (inSel[e] || fixed_[e] == 2) continue;
      const int w = other(e, f.port);
      const int64_t gain = f.gain - cand[e].weight;
      if (w == s) {
        if (gain > 0) {
          Move m;
          m.gain = gain;
          m.out = out;
          m.in = in;
          m.in.push_back(e);
          moves_.push_back(std::move(m));
          ++listed;
        }
        continue;
      }
      if (w < s || onPath[w] || int(out.size()) >= searchOptions_.maxOut) continue;
      const int f2 = mate[w];
      const int x = other(f2, w);
      if (x < s || onPath[x] || fixed_[f2] == 1) continue;
      onPath[w] = onPath[x] = 1;
      out.push_back(f2);
      in.push_back(e);
      stack.push_back(Frame{x, gain + cand[f2].weight, 0});
    }
    // Unwind whatever a stopped listing left marked.
    for (const Frame& f : stack) onPath[f.port] = 0;
    for (int id : out) onPath[cand[id].a] = onPath[cand[id].b] = 0;
    onPath[s] = onPath[x0] = 0;
  }
  // Dearest gain first; equal gains keep the listing order (deterministic).
  std::stable_sort(moves_.begin(), moves_.end(), [](const Move& a, const Move& b) { return a.gain > b.gain; });
}

bool CycleExchangeSearch::run(const SelectionOracle& oracle, CutPool& pool, int maxChecks, int64_t& checks,
                              const std::function<bool()>& stop) {
  if (!listed_) list(stop); // on the first slice: most solves end before one
  int spent = 0;
  std::vector<int> trial;
  while (next_ < moves_.size() && spent < maxChecks && !(stop && stop())) {
    const Move& m = moves_[next_++];
    trial.clear();
    for (int id : current_)
      if (std::find(m.out.begin(), m.out.end(), id) == m.out.end()) trial.push_back(id);
    trial.insert(trial.end(), m.in.begin(), m.in.end());
    std::sort(trial.begin(), trial.end());
    // The current selection is valid, so it breaks no pooled cut: only cuts with an entering candidate in S or a
    // leaving one in C can be broken by the trial.
    for (int id : trial) member_[id] = 1;
    bool rejected = false;
    for (int id : m.in)
      for (int k : pool.withInS(id))
        rejected = rejected || violates(pool.cuts()[k], member_);
    for (int id : m.out)
      for (int k : pool.withInC(id))
        rejected = rejected || violates(pool.cuts()[k], member_);
    for (int id : trial) member_[id] = 0;
    if (rejected) continue;
    ++spent;
    ++checks;
    SelectionCheck check = oracle(trial);
    if (!check.valid) {
      for (const SelectionCut& cut : check.cuts) pool.add(cut);
      continue;
    }
    current_ = trial;
    energy_ -= m.gain;
    list(stop);
    return true;
  }
  return false;
}

} // namespace detail
} // namespace ql
