// The phased solve of warm_start.h.
#include "algo/pipeline/warm_start.h"

#include <algorithm>
#include <chrono>

namespace ql {

SolverResult solveWarmStarted(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<std::vector<int>>& held) {
  if (held.empty()) return solveLayout(problem, oracle, options);
  const auto t0 = std::chrono::steady_clock::now();
  const bool timed = options.timeLimitSeconds > 0, counted = options.nodeLimit >= 0;
  const int phases = int(held.size()) + 1;
  std::vector<int> incumbent = options.incumbent;
  SolverResult total;
  int64_t nodesLeft = options.nodeLimit;
  // The limits ran out before the last phase: an optimum of a restricted problem is not the whole problem's, and
  // no bound is known for the whole problem.
  auto endEarly = [&]() {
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
    const int toCome = phases - k;
    if (timed) {
      const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double left = options.timeLimitSeconds - spent;
      if (k > 0 && left <= 0) return endEarly();
      o.timeLimitSeconds = (k == 0 ? options.timeLimitSeconds : left) / toCome;
    }
    if (counted) {
      if (k > 0 && nodesLeft <= 0) return endEarly();
      o.nodeLimit = nodesLeft / toCome;
    }
    if (k + 1 < phases) {
      for (int id : held[size_t(k)])
        if (std::find(options.forceIn.begin(), options.forceIn.end(), id) == options.forceIn.end())
          o.forceOut.push_back(id);
      o.maxTies = 1;
      o.recordSteps = false;
      if (!timed && !counted) o.nodeLimit = kWarmStartNodes;
    } else if (counted) {
      o.nodeLimit = nodesLeft;
    }
    SolverResult r = solveLayout(problem, oracle, o);
    r.nodes += total.nodes;
    r.relaxations += total.relaxations;
    r.validityChecks += total.validityChecks;
    r.improvements += total.improvements;
    if (counted) nodesLeft = options.nodeLimit - r.nodes;
    total = std::move(r);
    if (total.status == SolverStatus::Cancelled) return total;
    if (!total.best.empty() && (incumbent.empty() || total.energy < selectionEnergy(problem, incumbent)))
      incumbent = total.best;
  }
  return total;
}

} // namespace ql
