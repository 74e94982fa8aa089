// A solve in two phases: first without some candidates, then with every one, from the first phase's layout.
#pragma once
#include <vector>

#include "algo/solve/solver.h"

namespace ql {

// The first phase's share of the limits: half the time limit and half the node limit; with neither, this many
// nodes.
constexpr int64_t kWarmStartNodes = 16384;

// Solves `problem` with the candidates `held` fixed out (those of them that `options` forces in excepted), within
// the first phase's share of the limits, then solves it whole with the rest of the limits, starting from the
// first phase's layout when that is cheaper than options.incumbent. The counts of the result (nodes, relaxations,
// validity checks, improvements) add both phases; everything else is the second phase's. A first phase that is
// cancelled, or that leaves nothing of the limits, is the result. With `held` empty, one plain solve.
SolverResult solveWarmStarted(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                              const std::vector<int>& held);

} // namespace ql
