// Pieces shared by the two solvers of solver.h: input checks, the cut pool, limits and progress.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "algo/solve/cut_index.h"
#include "algo/solve/solver.h"

namespace ql {
namespace detail {

// Throws InputError when a candidate names an unknown port, or an option names an unknown candidate.
void validateInput(const LayoutProblem& problem, const SolverOptions& options);

// Sorted, duplicate-free copy of a cut; returns false when S and C share a candidate (never violated).
bool normalizeCut(SelectionCut& cut);

// Seconds for messages, with up to 4 significant digits: "60", "9.88", "0.25".
std::string secondsText(double seconds);

// "{1, 4, 7}" for messages.
std::string idList(const std::vector<int>& ids);

// The fixings as text, e.g. "forceIn {3} and forceOut {}".
std::string fixingsText(const SolverOptions& options);

// True when the selection holds every forceIn candidate and no forceOut one.
bool respectsFixings(const std::vector<int>& selection, const SolverOptions& options);

// A set of cuts, kept in insertion order, with a fast test of which pooled cuts a selection violates.
class CutPool {
public:
  explicit CutPool(int numCandidates) : bySFirst_(numCandidates), inS_(numCandidates), inC_(numCandidates) {}
  // Adds a cut (normalized first); returns its index, or -1 when it is a duplicate or never violated.
  int add(SelectionCut cut);
  // Adds the cuts in order, as `add` one at a time would, looking many up at once.
  void addAll(std::vector<SelectionCut> cuts);
  const std::vector<SelectionCut>& cuts() const { return cuts_; }
  // Moves the cuts out and leaves the pool empty (for the result of a solve that is over).
  std::vector<SelectionCut> release();
  // Indices of the pooled cuts violated by a selection given as a membership flag per candidate, ascending.
  std::vector<int> violated(const std::vector<int>& selection, const std::vector<char>& member) const;
  // Indices of the pooled cuts that hold a candidate in S / in C, ascending.
  const std::vector<int>& withInS(int id) const { return inS_[id]; }
  const std::vector<int>& withInC(int id) const { return inC_[id]; }
  // Indices of the pooled cuts with at most one member (they fix that member for the whole problem).
  const std::vector<int>& tiny() const { return tiny_; }

private:
  // `add` of a normalized cut with its hash (CutIndex::hashOf).
  int addNormalized(SelectionCut&& cut, uint32_t hash);

  std::vector<SelectionCut> cuts_;
  CutIndex index_; // finds a cut in cuts_
  struct Probe {
    int second; // the cut's second smallest S member (-1: none), looked at before the cut itself
    int cut;
  };
  std::vector<std::vector<Probe>> bySFirst_; // candidate -> cuts whose smallest S member it is
  std::vector<int> emptyS_;                // cuts with an empty S (violated when no C member is selected)
  std::vector<std::vector<int>> inS_, inC_; // candidate -> cuts that hold it in S / in C
  std::vector<int> tiny_;                  // cuts with |S| + |C| <= 1
};

// True when the selection (membership flags) holds all of S and none of C.
bool violates(const SelectionCut& cut, const std::vector<char>& member);

// Wall clock, time limit, cancel flag and throttled progress of one solve.
class SolveControl {
public:
  explicit SolveControl(const SolverOptions& options);
  // True when the cancel flag is set.
  bool cancelled() const;
  // True when the time limit has passed.
  bool timeUp() const;
  // Milliseconds left before the time limit (a large number without one).
  double remainingMs() const;
  // Calls the progress callback when ~20 ms have passed since the last call (or `force`).
  void progress(const SolverProgress& p, bool force = false);

private:
  using Clock = std::chrono::steady_clock;
  const SolverOptions& options_;
  Clock::time_point start_, lastProgress_;
  bool progressed_ = false;
};

// How a solve ended, as both solvers describe it.
struct SolveEnd {
  bool optimal = false;       // an optimum was proven: the result's ties are the optimal selections found
  int64_t optimum = 0;        // its energy
  bool stopped = false;       // a limit or a cancel stopped the search before the end
  bool cancelled = false;     // ... it was the cancel flag
  std::string stopWhy;        // stopped: "time limit of 10 s reached", "cancelled", ...
  std::string searched;       // what was searched, for messages: "812 nodes", "3 BIP solves"
  std::string boundName;      // stopped: the name of the bound ("least open bound", "lower bound")
  int64_t bound = 0;          // ... and its value
  const std::vector<int>* incumbent = nullptr; // the best valid selection known (null: none)
  int64_t incumbentEnergy = 0;
};

// Sets the result's status, best, energy, ties, gap and failure from how the solve ended: an optimum (ties sorted
// ascending), a stop (the incumbent, if any, and its gap to the bound), the incumbent proven optimal by an exhausted
// search, or no valid selection.
void finishResult(const SolverOptions& options, const SolveEnd& end, SolverResult& result);

// Appends a step when steps are recorded and the cap is not reached.
void recordStep(const SolverOptions& options, SolverResult& result, SolverStep step);

SolverResult solveBranchAndBound(const LayoutProblem& problem, const SelectionOracle& oracle,
                                 const SolverOptions& options);
SolverResult solveGlpkNoGood(const LayoutProblem& problem, const SelectionOracle& oracle,
                             const SolverOptions& options);

} // namespace detail
} // namespace ql
