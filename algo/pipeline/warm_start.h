// A solve in phases: first without some candidates, then with more, each phase from the layout of the one before.
#pragma once
#include <vector>

#include "algo/solve/solver.h"

namespace ql {

// With neither a time limit nor a node limit, each phase before the last gets this many nodes.
constexpr int64_t kWarmStartNodes = 16384;

// One plain solve of the smaller problem that has every candidate of `problem` except those of `held` that `options`
// does not force in, renumbered in id order: with the zig-zag family's immersed and zig-zag candidates held, exactly
// the paper's problem. The options and the result name the ids of `problem`; held candidates in the incumbent leave
// the solve without one, and the result's cut pool holds the oracle's cuts as it gave them, in ascending order, and
// not the given ones (the solve itself saw them without their held members, which none of its selections holds).
SolverResult solveWithoutHeld(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<int>& held);

// A phase before the last: one restricted problem per entry of `held`, each solved without those candidates
// (solveWithoutHeld). With as many threads as alternatives they run side by side, each with its share of the
// threads and the phase's whole time; otherwise one after the other, each with its share of the time. Each gets its
// share of the phase's node limit and of the memory limit either way, so that a solve stopped by either does not
// depend on the threads. The phase ends with the cheapest of their layouts (the first of equal ones) and the counts
// of all of them. The caller's progress callback hears from all of them, one call at a time: their nodes added, the
// least of their bounds and of their incumbents.
struct WarmPhase {
  std::vector<std::vector<int>> held;
  std::vector<int> searchEscalations; // per alternative, its SolverOptions::searchEscalations (empty: the caller's)
};

// The share of what is left of the limits that a phase before the last gets, divided by the phases before the last
// still to come (with one such phase, as for --candidates zigzag: 70% of the limits).
constexpr double kEarlyShare = 0.7;

// Solves `problem` in phases: the phases of `early`, then the whole problem. A phase before the last gets
// kEarlyShare of what the phases before it left of the limits (the time limit and the node limit), divided by the
// phases before the last still to come (kWarmStartNodes nodes when neither limit is set); the last phase gets what
// is left. Each phase starts from the layout of the phase before it when that is cheaper than its own incumbent
// (options.incumbent for the first). The counts of the result (nodes, relaxations, validity checks, improvements)
// add every phase; everything else is the last phase's. A phase that is cancelled, or that leaves nothing of the
// limits, ends the solve with its result; that result is never optimal (the limit is reached, with the layout as
// its only tie and a gap of its whole energy) unless the phase was the last. The first phase always runs. The
// progress callback counts the nodes of every phase so far. With `early` empty, one plain solve.
SolverResult solveWarmStarted(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<WarmPhase>& early);

} // namespace ql
