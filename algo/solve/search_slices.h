// The branch-and-bound's two searches for better incumbents (cycle_search.h, neighbourhood_search.h), run
// slice by slice on a helper thread while the tree goes on.
//
// A slice starts at a node count the tree fixes (every SolverOptions::improveEvery nodes) from the cuts pooled up
// to then, and its report is taken at the next such count: what a slice does depends only on what it was given,
// never on how far the tree got meanwhile, so a solve with a node limit stays deterministic. The searches keep
// their own incumbent (only they improve it) and their own copy of every pooled cut.
#pragma once
#include <atomic>
#include <cstdint>
#include <future>
#include <memory>
#include <vector>

#include "algo/solve/cycle_search.h"
#include "algo/solve/neighbourhood_search.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {

// What one slice gave.
struct SliceReport {
  struct Improvement {
    std::vector<int> selection; // valid, respects the fixings (ascending)
    int64_t energy = 0;
    bool neighbourhood = false; // found by the neighbourhood search (else by the cycle-exchange search)
  };
  std::vector<Improvement> improvements; // in the order found, each cheaper than the one before
  std::vector<SelectionCut> cuts;        // cuts the searches found (the oracle's, normalized), in order
  int64_t validityChecks = 0;
  bool exhausted = false;                // neither search has anything left to try
};

class IncumbentSearches {
public:
  // `incumbent`: a valid selection that respects the fixings of `options`. Everything given must outlive this.
  IncumbentSearches(const LayoutProblem& problem, const SolverOptions& options, const SelectionOracle& oracle,
                    const SolveControl& control, std::vector<int> incumbent);
  ~IncumbentSearches(); // waits for a running slice
  IncumbentSearches(const IncumbentSearches&) = delete;
  IncumbentSearches& operator=(const IncumbentSearches&) = delete;

  // Starts a slice on the helper thread, after adding `newCuts` (pooled since the last start) to the searches'
  // copy: the cycle-exchange search's share of oracle calls, then neighbourhoods up to `nodeBudget` sub-solve nodes
  // and `checkBudget` oracle calls. One slice at a time: the last one's report must have been taken.
  void start(std::vector<SelectionCut> newCuts, int64_t nodeBudget, int64_t checkBudget);
  bool running() const { return job_.valid(); }
  // Waits for the running slice and returns its report (rethrows what it threw).
  SliceReport take();
  // Stops the running slice before its next cycle check or neighbourhood and drops its report: the tree has
  // proved its optimum (or was cancelled) and needs nothing more, so no count of the result depends on how far the
  // slice got.
  void abandon();

private:
  SliceReport slice(std::vector<SelectionCut> newCuts, int64_t nodeBudget, int64_t checkBudget);

  const LayoutProblem& problem_;
  const SolverOptions& options_;
  const SelectionOracle& oracle_;
  const SolveControl& control_;
  std::vector<int> incumbent_;
  int64_t energy_ = 0;
  CutPool pool_;
  std::unique_ptr<CycleExchangeSearch> cycles_; // null once exhausted
  NeighbourhoodSearch neighbourhoods_;
  std::atomic<bool> abandoned_{false}; // abandon(): the slice stops before its next cycle check or neighbourhood
  std::future<SliceReport> job_;
};

} // namespace detail
} // namespace ql
