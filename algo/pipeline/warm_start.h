// A solve in phases: first without some candidates, then with more, each phase from the layout of the one before.
#pragma once
#include <vector>

#include "algo/solve/solver.h"

namespace ql {

// With neither a time limit nor a node limit, each phase before the last gets this many nodes.
constexpr int64_t kWarmStartNodes = 16384;

// Solves `problem` in phases. Phase k < n (n = held.size()) fixes out the candidates held[k] (those of them that
// `options` forces in excepted); the last phase, n, solves the whole problem. Each phase gets an equal share of
// what the phases before it left of the limits: the time limit and the node limit divided by the phases still to
// come (kWarmStartNodes nodes for a phase before the last when neither limit is set). Each phase starts from the
// layout of the phase before it when that is cheaper than its own incumbent (options.incumbent for the first).
// The counts of the result (nodes, relaxations, validity checks, improvements) add every phase; everything else is
// the last phase's. A phase that is cancelled, or that leaves nothing of the limits, ends the solve with its
// result; that result is never optimal (the limit is reached, with the layout as its only tie and a gap of its whole
// energy) unless the phase was the last. The first phase always runs. With `held` empty, one plain solve.
SolverResult solveWarmStarted(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<std::vector<int>>& held);

} // namespace ql
