#include "algo/solve/solve_by_components.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <queue>
#include <set>
#include <string>

#include "algo/core/error.h"
#include "algo/solve/solver_internal.h"

namespace ql {

namespace {

using Clock = std::chrono::steady_clock;

// The candidates of `selection` that lie in component k (ascending when selection is).
std::vector<int> partOf(const ComponentBlocks& blocks, const std::vector<int>& selection, int k) {
  std::vector<int> part;
  for (int id : selection)
    if (blocks.ofCandidate[id] == k) part.push_back(id);
  return part;
}

// The union of one part per component, ascending.
std::vector<int> unionOf(const std::vector<const std::vector<int>*>& parts) {
  std::vector<int> all;
  for (const auto* p : parts)
    all.insert(all.end(), p->begin(), p->end());
  std::sort(all.begin(), all.end());
  return all;
}

// The up to maxTies least unions (ascending id lists) that take one tie per component. The union is monotone in
// each component's part (two unions that differ in one part compare as those parts do), so the least ones are
// found best first from the tuple of first ties, as the k smallest sums of sorted lists are.
std::vector<std::vector<int>> combineTies(const std::vector<std::vector<std::vector<int>>>& ties, int maxTies) {
  const size_t n = ties.size();
  using Tuple = std::vector<int>;
  auto unionOfTuple = [&](const Tuple& t) {
    std::vector<const std::vector<int>*> parts(n);
    for (size_t k = 0; k < n; ++k)
      parts[k] = &ties[k][t[k]];
    return unionOf(parts);
  };
  using Entry = std::pair<std::vector<int>, Tuple>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::set<Tuple> seen;
  const Tuple first(n, 0);
  open.push({unionOfTuple(first), first});
  seen.insert(first);
  std::vector<std::vector<int>> out;
  while (!open.empty() && int(out.size()) < maxTies) {
    Entry e = open.top();
    open.pop();
    out.push_back(e.first);
    for (size_t k = 0; k < n; ++k) {
      if (e.second[k] + 1 >= int(ties[k].size())) continue;
      Tuple t = e.second;
      ++t[k];
      if (seen.insert(t).second) open.push({unionOfTuple(t), t});
    }
  }
  return out;
}

// What is known of one component.
struct ComponentState {
  std::vector<int> part;              // its candidates in the current selection
  std::vector<std::vector<int>> ties; // its parts of the equal-optimal selections (part first)
  bool validPart = false;             // `part` is a quad layout of the component
  bool solved = false;                // solved at least once
  bool optimal = false;
  int64_t gap = 0;
  std::string failure; // when not optimal
};

} // namespace

SolverResult solveByComponents(const ComponentBlocks& blocks, const SolverOptions& options, const WholeSolve& solve) {
  const int n = blocks.count;
  const int numCandidates = int(blocks.ofCandidate.size());
  QL_ASSERT(n >= 1 && int(blocks.firstFace.size()) == n && int(blocks.weight.size()) == numCandidates,
            "component blocks do not fit the candidates");
  const auto start = Clock::now();
  auto secondsLeft = [&] {
    return options.timeLimitSeconds - std::chrono::duration<double>(Clock::now() - start).count();
  };
  auto label = [&](int k) {
    return "component " + std::to_string(k + 1) + " of " + std::to_string(n) + " (face " +
           std::to_string(blocks.firstFace[k]) + ")";
  };

  std::vector<int> candidatesIn(n, 0);
  for (int id = 0; id < numCandidates; ++id)
    ++candidatesIn[blocks.ofCandidate[id]];
  std::vector<ComponentState> comp(n);
  for (int k = 0; k < n; ++k) {
    comp[k].part = partOf(blocks, blocks.background, k);
    comp[k].ties = {comp[k].part};
    comp[k].optimal = candidatesIn[k] == 0; // nothing to choose
    comp[k].validPart = blocks.backgroundValid.empty() || blocks.backgroundValid[k];
  }
  for (int k = 0; k < n; ++k)
    if (candidatesIn[k] == 0 && !comp[k].validPart) {
      SolverResult none;
      none.failure = label(k) + " has no candidate and is no quad layout as it is (a boundary loop without a "
                                "corner, say)";
      return none; // Infeasible
    }
  std::vector<std::vector<int>> userIn(n), userOut(n);
  for (int id : options.forceIn)
    if (id >= 0 && id < numCandidates) userIn[blocks.ofCandidate[id]].push_back(id);
  for (int id : options.forceOut)
    if (id >= 0 && id < numCandidates) userOut[blocks.ofCandidate[id]].push_back(id);
  auto cutComponent = [&](const SelectionCut& cut) {
    const SmallIds& members = cut.S.empty() ? cut.C : cut.S;
    return members.empty() ? -1 : blocks.ofCandidate[members.front()];
  };
  std::vector<std::vector<SelectionCut>> cutsOf(n);
  for (const SelectionCut& cut : options.initialCuts) {
    const int k = cutComponent(cut);
    if (k >= 0) cutsOf[k].push_back(cut);
  }

  SolverResult out;
  CutIndex pooled; // finds a cut in out.cutPool
  // Adds the cuts not pooled yet; `known` (optional) is a list of pooled cuts that `cuts` usually starts with (the
  // cuts a component's solve was given), so that those are passed over without a look-up.
  auto addCuts = [&](const std::vector<SelectionCut>& cuts, const std::vector<SelectionCut>* known = nullptr) {
    size_t first = 0;
    if (known)
      while (first < cuts.size() && first < known->size() && cuts[first] == (*known)[first]) ++first;
    pooled.reserve(out.cutPool.size() + (cuts.size() - first));
    pooled.forEachHashed(
        cuts.size() - first, [&](size_t i) -> const SelectionCut& { return cuts[first + i]; },
        [&](size_t i, uint32_t hash) {
          const SelectionCut& cut = cuts[first + i];
          if (pooled.find(cut, hash, out.cutPool) >= 0) return;
          out.cutPool.push_back(cut);
          pooled.insert(int(out.cutPool.size()) - 1, hash, out.cutPool);
          const int k = cutComponent(cut);
          if (k >= 0) cutsOf[k].push_back(cut);
        });
  };
  for (int k = 0; k < n; ++k) {
    std::vector<SelectionCut> initial;
    initial.swap(cutsOf[k]);
    addCuts(initial);
  }

  int64_t nodesLeft = options.nodeLimit;
  bool stopped = false;  // cancelled or infeasible: no further solves
  std::string cancelled; // when cancelled: which component and the solver's words
  auto solveComponent = [&](int k, int componentsToCome) {
    SolverOptions o = options;
    o.forceIn = userIn[k];
    for (int j = 0; j < n; ++j)
      if (j != k) o.forceIn.insert(o.forceIn.end(), comp[j].part.begin(), comp[j].part.end());
    o.forceOut = userOut[k];
    // The component's cuts move into the options and back after the solve (they may number millions).
    o.initialCuts = CutList(std::move(cutsOf[k]));
    cutsOf[k].clear();
    std::vector<const std::vector<int>*> parts(n);
    for (int j = 0; j < n; ++j)
      parts[j] = &comp[j].part;
    o.incumbent.clear();
    if (comp[k].validPart) o.incumbent = unionOf(parts); // the solver drops it when it breaks the user's fixings
    if (options.timeLimitSeconds >= 0) o.timeLimitSeconds = std::max(0.0, secondsLeft() / componentsToCome);
    if (options.nodeLimit >= 0) o.nodeLimit = nodesLeft / componentsToCome;
    o.maxRecordedSteps = std::max<int64_t>(0, options.maxRecordedSteps - int64_t(out.steps.size()));
    const int64_t nodesBefore = out.nodes;
    if (options.progress)
      o.progress = [&options, nodesBefore](const SolverProgress& p) {
        SolverProgress q = p;
        q.nodes += nodesBefore;
        options.progress(q);
      };

    SolverResult r = solve(o, k);
    out.relaxations += r.relaxations;
    out.nodes += r.nodes;
    out.validityChecks += r.validityChecks;
    out.M += r.M;
    out.improvements += r.improvements;
    if (nodesLeft >= 0) nodesLeft = std::max<int64_t>(0, nodesLeft - r.nodes);
    for (SolverStep& s : r.steps)
      out.steps.push_back(std::move(s));
    cutsOf[k] = o.initialCuts.take();
    addCuts(r.cutPool, &cutsOf[k]); // appends to cutsOf[k] only after reading its start

    ComponentState& c = comp[k];
    c.solved = true;
    if (r.status == SolverStatus::Cancelled) {
      // Like a cancelled solve of one component: the best layout so far, with what is known of the gap.
      if (!r.best.empty()) {
        c.part = partOf(blocks, r.best, k);
        c.validPart = true;
      }
      c.ties = {c.part};
      c.optimal = false;
      c.gap = r.gap;
      cancelled = label(k) + ": " + r.failure;
      stopped = true;
      return;
    }
    if (r.status == SolverStatus::Infeasible) {
      out.status = r.status;
      if (r.failure.rfind("candidate ", 0) == 0) {
        out.failure = label(k) + ": " + r.failure; // a fixing's own contradiction: names only the user's ids
      } else {
        SolverOptions user;
        user.forceIn = userIn[k];
        user.forceOut = userOut[k];
        out.failure = label(k) + ": no quad layout with " + detail::fixingsText(user);
      }
      stopped = true;
      return;
    }
    if (!r.best.empty()) {
      c.part = partOf(blocks, r.best, k);
      c.validPart = true;
      c.ties.clear();
      for (const auto& t : r.ties)
        c.ties.push_back(partOf(blocks, t, k));
      if (c.ties.empty() || c.ties.front() != c.part) c.ties.insert(c.ties.begin(), c.part);
    }
    c.optimal = r.status == SolverStatus::Optimal;
    c.gap = c.optimal ? 0 : r.gap;
    c.failure = r.failure;
  };

  // Round 1: every component with candidates, the fewest candidates first: small ones mostly finish well inside
  // their share of a limit and leave the rest to the large ones.
  std::vector<int> todo;
  for (int k = 0; k < n; ++k)
    if (candidatesIn[k] > 0) todo.push_back(k);
  std::stable_sort(todo.begin(), todo.end(), [&](int a, int b) { return candidatesIn[a] < candidatesIn[b]; });
  for (size_t i = 0; i < todo.size() && !stopped; ++i)
    solveComponent(todo[i], int(todo.size() - i));
  // Round 2: what a limit left unproved, with what is left of the limit and the cuts found so far.
  const bool limited = options.timeLimitSeconds >= 0 || options.nodeLimit >= 0;
  if (!stopped && limited) {
    std::vector<int> again;
    for (int k : todo)
      if (!comp[k].optimal) again.push_back(k);
    for (size_t i = 0; i < again.size() && !stopped; ++i) {
      if (options.timeLimitSeconds >= 0 && secondsLeft() <= 0) break;
      if (options.nodeLimit >= 0 && nodesLeft <= 0) break;
      solveComponent(again[i], int(again.size() - i));
    }
  }
  if (stopped && cancelled.empty()) { // infeasible
    out.best.clear();
    return out;
  }

  std::vector<const std::vector<int>*> parts(n);
  for (int k = 0; k < n; ++k)
    parts[k] = &comp[k].part;
  out.best = unionOf(parts);
  out.energy = 0;
  for (int id : out.best)
    out.energy += blocks.weight[id];
  out.status = SolverStatus::Optimal;
  out.gap = 0;
  int notSearched = 0;
  for (int k = 0; k < n; ++k) {
    if (comp[k].optimal) continue;
    out.status = SolverStatus::LimitReached;
    out.gap += comp[k].gap;
    if (!comp[k].solved) {
      ++notSearched;
      continue;
    }
    if (cancelled.empty()) out.failure += (out.failure.empty() ? "" : "; ") + label(k) + ": " + comp[k].failure;
  }
  if (!cancelled.empty()) {
    // The components after the cancelled one keep their base complex; their gap is not known.
    out.status = SolverStatus::Cancelled;
    out.failure = cancelled;
    if (notSearched > 0) out.failure += "; " + std::to_string(notSearched) + " components not searched";
  }
  for (int k = 0; k < n; ++k)
    if (!comp[k].validPart) {
      // No layout of this component is known, so none of the mesh.
      out.best.clear();
      out.energy = 0;
      out.gap = 0;
      return out;
    }
  std::vector<std::vector<std::vector<int>>> ties(n);
  for (int k = 0; k < n; ++k)
    ties[k] = std::move(comp[k].ties);
  out.ties = combineTies(ties, out.status == SolverStatus::Optimal ? options.maxTies : 1);
  return out;
}

} // namespace ql
