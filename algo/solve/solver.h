// The binary integer program of ALGORITHM.md 7: the branch-and-bound and the paper's GLPK no-good loop.
// The solver knows nothing of geometry: a selection is checked by an oracle that returns cuts.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "algo/solve/cut_list.h"
#include "algo/solve/problem.h"

namespace ql {

enum class SolverMethod { BranchAndBound, GlpkNoGood };
enum class SolverStatus { Optimal, LimitReached, Cancelled, Infeasible };
const char* toString(SolverMethod m); // "bnb", "glpk-nogood"
const char* toString(SolverStatus s); // "optimal", "limit", "cancelled", "infeasible"

struct SolverProgress {
  int64_t nodes = 0;          // nodes popped (bnb) or BIP solves (glpk)
  int64_t leastOpenBound = 0; // least bound among open nodes (thousandths)
  int64_t incumbent = 0;      // energy of the best valid selection so far (thousandths)
  bool hasIncumbent = false;  // a valid selection is known (else `incumbent` means nothing)
};

// One step of the search, for the viewer to replay.
struct SolverStep {
  std::vector<int> selection;      // the matching (relaxation solution) examined
  int64_t bound = 0;               // its energy
  bool valid = false;              // it is a quad layout
  bool fromPool = false;           // rejected by a pooled cut without building the arrangement
  bool fractional = false;         // fromPool: the relaxation's optimum was fractional (half-integral with an odd
                                   // cycle) and `selection` is its support, not a matching
  bool fromSearch = false;         // not a node: a better incumbent found by a search (valid; bound is its
                                   // energy): the cycle-exchange search, or
  bool fromNeighbourhood = false;  // the neighbourhood search (neighbourhood_search.h)
  std::vector<SelectionCut> cuts;  // the defects found (overlaps, bad patches)
};

// The most escalations SolverOptions::searchEscalations may ask for: 4^16 times the first node limit per
// neighbourhood, far past any time limit, and still a count that an int64_t holds.
constexpr int kMaxSearchEscalations = 16;

struct SolverOptions {
  SolverMethod method = SolverMethod::BranchAndBound; // which solver
  int64_t nodeLimit = -1;          // stop after this many popped nodes / BIP solves (-1: none)
  double timeLimitSeconds = -1;    // stop after this long (-1: none)
  int64_t memoryLimitMB = 4096;    // bnb: stop when the open nodes (their matchings, branchings and kept
                                   // fixings, counted by size, not measured) pass this many MB (-1: none)
  int maxTies = 16;                // equal-optimal layouts to collect, the optimum included (>= 1)
  std::vector<int> forceIn;        // candidates fixed into the layout (root F1)
  std::vector<int> forceOut;       // candidates fixed out of the layout (root F0)
  CutList initialCuts;             // cuts known before solving (overlap pairs); copies share them
  bool useDefectCuts = true;       // glpk mode: add the oracle's cuts (true) or only Eqn. 4 no-goods (false)
  std::vector<int> incumbent;      // a valid selection known up front (the base complex), may be empty
  int64_t improveEvery = 256;      // bnb: popped nodes between two slices of the searches that improve the
                                   // incumbent (the cycle-exchange search, then the neighbourhood search:
                                   // cycle_search.h, neighbourhood_search.h); 0: never
  int64_t improveFirstAt = 1024;   // bnb: popped nodes before the first slice of those searches
  int searchEscalations = -1;      // bnb: when the neighbourhood search ends a round at its largest neighbourhood
                                   // without improvement, it starts again with four times the nodes per
                                   // neighbourhood, up to this many times (<= kMaxSearchEscalations); 0: it ends
                                   // there (the paper mode). -1: the candidate family's choice, made by
                                   // LayoutPipeline::solvePlan; the solver itself reads -1 as 0
  int threads = 1;                 // bnb: threads that evaluate the open nodes (>= 1); the result does not depend on it
  int batchNodes = 16;             // bnb: open nodes taken and evaluated together per step, against one snapshot of
                                   // the cut pool and the incumbent (>= 1; 1: one node at a time); the result
                                   // depends on it, not on `threads`
  const std::atomic<bool>* cancel = nullptr;          // set to stop the solve (checked between steps)
  std::function<void(const SolverProgress&)> progress; // called now and then from a solving thread, one call at a
                                                       // time (solveWarmStarted's side-by-side phases included)
  bool recordSteps = false;        // keep a SolverStep per examined selection
  int64_t maxRecordedSteps = 10000; // cap on recorded steps
};

struct SolverResult {
  SolverStatus status = SolverStatus::Infeasible;
  std::string failure;                  // why, when not optimal
  std::vector<int> best;                // best valid selection found (candidate ids ascending)
  int64_t energy = 0;                   // its energy (thousandths)
  std::vector<std::vector<int>> ties;   // equal-optimal selections, ascending (as id lists); ties[0] == best
  int64_t gap = 0;                      // incumbent minus least open bound (0 when optimal)
  int64_t relaxations = 0;              // matchings / LPs solved
  int64_t nodes = 0;                    // nodes popped / BIP solves
  int64_t validityChecks = 0;           // oracle calls
  int64_t M = 0;                        // selections checked until the optimum was proven (paper's Table 1)
  int64_t improvements = 0;             // bnb: better incumbents found by the searches
  std::vector<SelectionCut> cutPool;    // every cut known at the end (initial ones included)
  std::vector<SolverStep> steps;        // when recordSteps
};

// Solves with options.method. Throws InputError when the fixings name unknown candidates.
SolverResult solveLayout(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options);

// Writes the integer program (Eqn. 5 with fixings and every cut) in CPLEX LP format, readable by `glpsol --lp`.
void writeLp(std::ostream& out, const LayoutProblem& problem, const std::vector<SelectionCut>& cuts,
             const std::vector<int>& forceIn, const std::vector<int>& forceOut);

} // namespace ql
