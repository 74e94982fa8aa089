// A primal heuristic for the branch-and-bound: improve a valid selection by exchanging alternating cycles.
//
// Two perfect matchings differ by alternating cycles, and on real meshes the optimum is often the base complex
// with a few short cycles exchanged. The search lists
// every alternating cycle of the current selection with at most `maxOut` candidates leaving it whose exchange
// lowers the energy, tries them dearest gain first (pooled cuts first, then the oracle) and takes the first one
// that gives a quad layout; then lists again. Resumable in slices of oracle calls, deterministic.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {

struct CycleSearchOptions {
  int maxOut = 5;                  // candidates leaving the selection per exchange (cycle length 2 x maxOut)
  int64_t maxListed = 200000;      // cap on the exchanges listed per round
  int64_t maxVisits = 20000000;    // cap on the candidates looked at while listing one round (dense port graphs)
};

class CycleExchangeSearch {
public:
  // `start` is a valid selection that respects the fixings of `options` (so it breaks no valid cut: exchanges are
  // checked against the pool only through the cuts they can newly break).
  CycleExchangeSearch(const LayoutProblem& problem, const SolverOptions& options, std::vector<int> start,
                      const CycleSearchOptions& searchOptions = {});

  // Tries exchanges until one improves the selection, `maxChecks` oracle calls are spent, none is left, or `stop`
  // (when given) says so before a call. The oracle's cuts go into `pool` (and exchanges violating pooled cuts are
  // skipped without a call). Adds the oracle calls to `checks`. Returns true when the selection improved.
  bool run(const SelectionOracle& oracle, CutPool& pool, int maxChecks, int64_t& checks,
           const std::function<bool()>& stop = {});

  bool exhausted() const { return listed_ && next_ >= moves_.size(); } // every listed exchange was tried
  const std::vector<int>& selection() const { return current_; } // ascending candidate ids, always valid
  int64_t energy() const { return energy_; }

private:
  struct Move {
    int64_t gain = 0;
    std::vector<int> out, in; // candidates leaving / entering the selection
  };
  void list(const std::function<bool()>& stop); // lists the improving exchanges of current_ into moves_

  const LayoutProblem& problem_;
  CycleSearchOptions searchOptions_;
  std::vector<char> fixed_;               // per candidate: 1 forced in, 2 forced out
  std::vector<std::vector<int>> ofPort_;  // port -> candidate ids
  std::vector<int> current_;
  int64_t energy_ = 0;
  std::vector<Move> moves_;
  size_t next_ = 0;
  bool listed_ = false;
  std::vector<char> member_; // scratch: membership of the selection being tried
};

} // namespace detail
} // namespace ql
