// The phased solve of warm_start.h.
#include "algo/pipeline/warm_start.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <future>
#include <memory>
#include <mutex>
#include <string>

namespace ql {

namespace {

// The problem of a phase before the last: the candidates that are not held, with those held that the options force
// in, renumbered in id order, so that the phase is a plain solve of the smaller problem (with the paper's candidates
// held in, exactly the paper's problem).
struct PhaseProblem {
  LayoutProblem problem;
  std::vector<int> whole; // phase id -> whole id (ascending)
  std::vector<int> phase; // whole id -> phase id (-1: held out)

  PhaseProblem(const LayoutProblem& p, const std::vector<int>& held, const std::vector<int>& forceIn)
      : phase(p.candidates.size(), 0) {
    for (int id : held) phase[size_t(id)] = -1;
    for (int id : forceIn) phase[size_t(id)] = 0;
    problem.numPorts = p.numPorts;
    for (size_t id = 0; id < p.candidates.size(); ++id) {
      if (phase[id] < 0) continue;
      phase[id] = int(whole.size());
      whole.push_back(int(id));
      problem.candidates.push_back(p.candidates[id]);
    }
  }
  // Ids of the phase; `complete`: false when some id is held out (then the result is empty).
  std::vector<int> toPhase(const std::vector<int>& ids, bool complete) const {
    std::vector<int> out;
    for (int id : ids) {
      if (phase[size_t(id)] >= 0) out.push_back(phase[size_t(id)]);
      else if (complete) return {};
    }
    return out;
  }
  std::vector<int> toWhole(const std::vector<int>& ids) const {
    std::vector<int> out;
    out.reserve(ids.size());
    for (int id : ids) out.push_back(whole[size_t(id)]);
    return out;
  }
  // A cut of the whole problem in the phase: none when an S member is held out (no selection of the phase holds all
  // of S); C loses its held members, which no selection of the phase holds.
  bool toPhase(const SelectionCut& cut, SelectionCut& out) const {
    out.S.clear();
    out.C.clear();
    for (int id : cut.S) {
      if (phase[size_t(id)] < 0) return false;
      out.S.push_back(phase[size_t(id)]);
    }
    for (int id : cut.C)
      if (phase[size_t(id)] >= 0) out.C.push_back(phase[size_t(id)]);
    return true;
  }
};

// Adds the counts of `from` to `into`.
void addCounts(SolverResult& into, const SolverResult& from) {
  into.nodes += from.nodes;
  into.relaxations += from.relaxations;
  into.validityChecks += from.validityChecks;
  into.improvements += from.improvements;
}

// One phase before the last: its alternatives side by side, the cheapest result kept (the first of equal ones), the
// counts of all of them added. `o` holds the phase's share of the limits.
SolverResult solveAlternatives(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& o,
                               const WarmPhase& phase) {
  const int n = int(phase.held.size());
  const bool together = n > 1 && o.threads >= n;
  std::vector<SolverOptions> each(static_cast<size_t>(n), o);
  for (int a = 0; a < n; ++a) {
    SolverOptions& e = each[size_t(a)];
    if (o.nodeLimit >= 0) e.nodeLimit = o.nodeLimit / n;
    if (o.timeLimitSeconds > 0 && !together) e.timeLimitSeconds = o.timeLimitSeconds / n;
    // The memory limit is shared either way, so that a stop at it does not depend on the threads either.
    if (o.memoryLimitMB > 0) e.memoryLimitMB = std::max<int64_t>(1, o.memoryLimitMB / n);
    if (together) e.threads = std::max(1, o.threads / n);
    if (a < int(phase.searchEscalations.size())) e.searchEscalations = phase.searchEscalations[size_t(a)];
  }
  // The caller's callback hears from every alternative, one call at a time: their nodes added, the least of their
  // bounds and of their incumbents.
  if (o.progress) {
    struct Heard {
      std::mutex lock;
      std::vector<SolverProgress> latest; // per alternative: its last report
      std::vector<char> from;             // per alternative: it has reported
    };
    auto heard = std::make_shared<Heard>();
    heard->latest.resize(size_t(n));
    heard->from.assign(size_t(n), 0);
    for (int a = 0; a < n; ++a)
      each[size_t(a)].progress = [heard, a, report = o.progress](const SolverProgress& p) {
        const std::lock_guard<std::mutex> hold(heard->lock);
        heard->latest[size_t(a)] = p;
        heard->from[size_t(a)] = 1;
        SolverProgress all;
        bool bound = false;
        for (size_t k = 0; k < heard->latest.size(); ++k) {
          if (!heard->from[k]) continue;
          const SolverProgress& q = heard->latest[k];
          all.nodes += q.nodes;
          if (!bound || q.leastOpenBound < all.leastOpenBound) all.leastOpenBound = q.leastOpenBound;
          bound = true;
          if (q.hasIncumbent && (!all.hasIncumbent || q.incumbent < all.incumbent)) {
            all.incumbent = q.incumbent;
            all.hasIncumbent = true;
          }
        }
        report(all);
      };
  }
  std::vector<SolverResult> results(static_cast<size_t>(n));
  if (together) {
    std::vector<std::future<SolverResult>> jobs;
    for (int a = 1; a < n; ++a)
      jobs.push_back(std::async(std::launch::async, [&, a] {
        return solveWithoutHeld(problem, oracle, each[size_t(a)], phase.held[size_t(a)]);
      }));
    std::exception_ptr failure;
    try {
      results[0] = solveWithoutHeld(problem, oracle, each[0], phase.held[0]);
    } catch (...) {
      failure = std::current_exception();
    }
    for (int a = 1; a < n; ++a) {
      try {
        results[size_t(a)] = jobs[size_t(a - 1)].get();
      } catch (...) {
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
  } else {
    for (int a = 0; a < n; ++a) {
      results[size_t(a)] = solveWithoutHeld(problem, oracle, each[size_t(a)], phase.held[size_t(a)]);
      if (results[size_t(a)].status == SolverStatus::Cancelled) {
        results.resize(size_t(a) + 1);
        break;
      }
    }
  }
  // A cancelled alternative ends the solve; otherwise the cheapest layout.
  size_t best = 0;
  for (size_t a = 1; a < results.size(); ++a) {
    const SolverResult &r = results[a], &b = results[best];
    if (b.status == SolverStatus::Cancelled) break;
    if (r.status == SolverStatus::Cancelled || (!r.best.empty() && (b.best.empty() || r.energy < b.energy))) best = a;
  }
  SolverResult out = std::move(results[best]);
  for (size_t a = 0; a < results.size(); ++a)
    if (a != best) addCounts(out, results[a]);
  return out;
}

} // namespace

SolverResult solveWithoutHeld(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<int>& held) {
  // The ids are renumbered below: each must name a candidate (solveLayout then checks the rest).
  const int n = int(problem.candidates.size());
  checkCandidateIds(held, n, "held");
  checkCandidateIds(options.forceIn, n, "forceIn");
  checkCandidateIds(options.forceOut, n, "forceOut");
  checkCandidateIds(options.incumbent, n, "incumbent");
  checkCutIds(options.initialCuts, n, "initial cut");
  const PhaseProblem pp(problem, held, options.forceIn);
  SolverOptions o = options;
  o.forceIn = pp.toPhase(options.forceIn, false);
  o.forceOut = pp.toPhase(options.forceOut, false);
  o.incumbent = pp.toPhase(options.incumbent, true);
  o.initialCuts.clear();
  for (const SelectionCut& cut : options.initialCuts) {
    SelectionCut c;
    if (pp.toPhase(cut, c)) o.initialCuts.push_back(std::move(c));
  }
  // The oracle's cuts as it gave them (whole ids). The tree and its searches' helper thread call the oracle at once.
  std::vector<SelectionCut> found;
  std::mutex foundLock;
  const SelectionOracle phaseOracle = [&](const std::vector<int>& selection) {
    SelectionCheck check = oracle(pp.toWhole(selection));
    SelectionCheck out;
    out.valid = check.valid;
    for (const SelectionCut& cut : check.cuts) {
      SelectionCut c;
      if (pp.toPhase(cut, c)) out.cuts.push_back(std::move(c));
    }
    const std::lock_guard<std::mutex> hold(foundLock);
    for (SelectionCut& cut : check.cuts) found.push_back(std::move(cut));
    return out;
  };
  SolverResult r = solveLayout(pp.problem, phaseOracle, o);
  r.best = pp.toWhole(r.best);
  for (std::vector<int>& tie : r.ties) tie = pp.toWhole(tie);
  for (SolverStep& step : r.steps) {
    step.selection = pp.toWhole(step.selection);
    step.cuts.clear();
  }
  // The cuts found are those of a deterministic search; sorted, they do not depend on which thread met them first.
  auto less = [](const SelectionCut& x, const SelectionCut& y) { return x.S != y.S ? x.S < y.S : x.C < y.C; };
  std::sort(found.begin(), found.end(), less);
  found.erase(std::unique(found.begin(), found.end()), found.end());
  r.cutPool = std::move(found);
  return r;
}

SolverResult solveWarmStarted(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<WarmPhase>& early) {
  if (early.empty()) return solveLayout(problem, oracle, options);
  const auto t0 = std::chrono::steady_clock::now();
  const bool timed = options.timeLimitSeconds > 0, counted = options.nodeLimit >= 0;
  const int phases = int(early.size()) + 1;
  std::vector<int> incumbent = options.incumbent;
  SolverResult total;
  int64_t nodesLeft = options.nodeLimit;
  // A phase before the last ends the solve: its result's pool gets the given cuts in front of the oracle's.
  auto withGivenCuts = [&]() {
    std::vector<SelectionCut> pool = options.initialCuts.list();
    pool.insert(pool.end(), std::make_move_iterator(total.cutPool.begin()),
                std::make_move_iterator(total.cutPool.end()));
    total.cutPool = std::move(pool);
  };
  // The limits ran out before the last phase: an optimum of a restricted problem is not the whole problem's, and
  // no bound is known for the whole problem.
  auto endEarly = [&]() {
    withGivenCuts();
    if (total.status == SolverStatus::Optimal) {
      total.status = SolverStatus::LimitReached;
      total.failure = "the limits ran out before the phase with every candidate: no bound is known for it";
      total.gap = total.energy;
      total.ties.assign(1, total.best);
    }
    return total;
  };
  for (int k = 0; k < phases; ++k) {
    SolverOptions o = options;
    o.incumbent = incumbent;
    // Progress counts the nodes of the phases before this one too.
    if (options.progress)
      o.progress = [before = total.nodes, report = options.progress](const SolverProgress& p) {
        SolverProgress q = p;
        q.nodes += before;
        report(q);
      };
    const bool last = k + 1 == phases;
    // A phase before the last gets kEarlyShare of what is left, divided by the phases before the last still to
    // come; the last phase gets all that is left.
    const double share = last ? 1.0 : kEarlyShare / double(phases - 1 - k);
    if (timed) {
      const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double left = options.timeLimitSeconds - spent;
      if (k > 0 && left <= 0) return endEarly();
      o.timeLimitSeconds = (k == 0 ? options.timeLimitSeconds : left) * share;
    }
    if (counted) {
      if (k > 0 && nodesLeft <= 0) return endEarly();
      o.nodeLimit = last ? nodesLeft : int64_t(double(nodesLeft) * share);
    }
    if (!last) {
      o.maxTies = 1;
      o.recordSteps = false;
      if (!timed && !counted) o.nodeLimit = kWarmStartNodes;
    }
    SolverResult r = last ? solveLayout(problem, oracle, o) : solveAlternatives(problem, oracle, o, early[size_t(k)]);
    addCounts(r, total);
    if (counted) nodesLeft = options.nodeLimit - r.nodes;
    total = std::move(r);
    if (total.status == SolverStatus::Cancelled) {
      if (!last) withGivenCuts();
      return total;
    }
    if (!total.best.empty() && (incumbent.empty() || total.energy < selectionEnergy(problem, incumbent)))
      incumbent = total.best;
  }
  return total;
}

} // namespace ql
