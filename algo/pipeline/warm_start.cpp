// The two-phase solve of warm_start.h.
#include "algo/pipeline/warm_start.h"

#include <algorithm>
#include <chrono>

namespace ql {

SolverResult solveWarmStarted(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<int>& held) {
  if (held.empty()) return solveLayout(problem, oracle, options);
  const auto t0 = std::chrono::steady_clock::now();
  SolverOptions first = options;
  for (int id : held)
    if (std::find(options.forceIn.begin(), options.forceIn.end(), id) == options.forceIn.end())
      first.forceOut.push_back(id);
  first.maxTies = 1;
  first.recordSteps = false;
  const bool timed = options.timeLimitSeconds > 0, counted = options.nodeLimit >= 0;
  if (timed) first.timeLimitSeconds = options.timeLimitSeconds / 2;
  if (counted) first.nodeLimit = options.nodeLimit / 2;
  if (!timed && !counted) first.nodeLimit = kWarmStartNodes;
  SolverResult w = solveLayout(problem, oracle, first);
  if (w.status == SolverStatus::Cancelled) return w;
  SolverOptions second = options;
  if (timed) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (spent >= options.timeLimitSeconds) return w;
    second.timeLimitSeconds = options.timeLimitSeconds - spent;
  }
  if (counted) {
    if (w.nodes >= options.nodeLimit) return w;
    second.nodeLimit = options.nodeLimit - w.nodes;
  }
  if (!w.best.empty() &&
      (second.incumbent.empty() || w.energy < selectionEnergy(problem, second.incumbent)))
    second.incumbent = w.best;
  SolverResult r = solveLayout(problem, oracle, second);
  r.nodes += w.nodes;
  r.relaxations += w.relaxations;
  r.validityChecks += w.validityChecks;
  r.improvements += w.improvements;
  return r;
}

} // namespace ql
