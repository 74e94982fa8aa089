// One thread's share of the branch-and-bound (branch_and_bound.cpp): it takes an open heap entry and evaluates it
// against a frozen view of the tree (the cut pool, the incumbent, the least open entry), and returns what the
// tree is to do with it. Nothing shared is written while a batch of entries is evaluated, so what an entry gives
// does not depend on the thread that evaluates it nor on the other entries of its batch.
#pragma once
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "algo/solve/bnb_nodes.h"
#include "algo/solve/fixing_propagation.h"
#include "algo/solve/relaxation.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {

// Every heap entry made while one entry is evaluated gets an order from the entry's own range, so that orders
// stay unique and increase with the batch position: at most this many per entry.
constexpr int64_t kOrdersPerEntry = 2;

// What the tree was when a batch of entries was taken from its heap; read-only while the batch is evaluated.
struct TreeView {
  const WarmStateRing* states = nullptr; // the kept relaxation states of evaluated nodes, by order
  const WarmState* rootState = nullptr;  // the start when a parent's state has been dropped
  bool hasFront = false;                 // the heap holds entries beyond the batch ...
  HeapKey front;                         // ... and this is the least of them
  bool optimal = false;                  // an optimum is proven ...
  int64_t optimum = 0;                   // ... of this energy
  bool haveIncumbent = false;            // a valid selection is known ...
  int64_t incumbentEnergy = 0;           // ... of this energy
  int64_t oddGapSum = 0, oddGapSamples = 0; // integral minus fractional optimum, over the nodes that had both
  int64_t liveClosureBytes = 0;          // bytes of the fixing closures alive when the batch was taken
};

// What the evaluation of one entry gave, for the tree to merge in batch order.
struct EntryOutcome {
  bool counted = false;             // the entry counts as a popped node
  std::vector<Node> pushes;         // entries back to the heap, in the order the serial tree pushes them
  std::vector<SelectionCut> cuts;   // the oracle's new cuts (normalized), to pool in order
  std::vector<SolverStep> steps;    // steps to record, in order
  std::vector<std::pair<int64_t, std::shared_ptr<const WarmState>>> states; // relaxation states to keep, by order
  bool valid = false;               // `examined` was checked and is a quad layout
  Node examined;                    // valid or needsOracle: the evaluated node
  Node tieGenerator;                // valid: the generator that goes on collecting ties below it (gen null: none)
  bool examinedEntry = false;       // a node's matching was examined (pool or oracle)
  bool needsOracle = false;         // no pooled cut rejects `examined`: it waits for checkByOracle
  bool rcFresh = false;             // needsOracle: rc4 holds its relaxation's reduced costs
  std::vector<int64_t> rc4;
  int64_t nextOrder = 0;            // needsOracle: the next of the entry's orders
  int64_t relaxations = 0, validityChecks = 0;
  int64_t oddGapSum = 0, oddGapSamples = 0;
};

class NodeWorker {
public:
  NodeWorker(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
             const CutPool& pool, std::shared_ptr<std::atomic<int64_t>> closureBytes, int64_t closureBudgetBytes);

  // Evaluates one entry popped from the heap, with orders from firstOrder on (kOrdersPerEntry of them), up to
  // the oracle: when no pooled cut rejects its node's matching, the outcome is left needing the oracle.
  EntryOutcome evaluateEntry(Node entry, const TreeView& view, int64_t firstOrder);
  // The oracle's check of an outcome that needs it, and the branching after it (on any worker: it restores the
  // node's fixings and reduced costs from the outcome).
  void checkByOracle(EntryOutcome& outcome, const TreeView& view, int64_t firstOrder);

  // The bytes of one worker's scratch (relaxation, fixings, marks), counted from the problem's sizes.
  static int64_t scratchBytes(const LayoutProblem& problem);

  // The root: its fixings propagated and relaxed (the first solve from scratch). False when nothing is feasible:
  // `infeasibleRoot` then tells whether the fixings alone admit no perfect matching.
  bool evaluateRoot(std::shared_ptr<const FixLink> root, int64_t order, Node& node, EntryOutcome& out,
                    bool& infeasibleRoot);

private:
  const LayoutProblem& problem_;
  const SelectionOracle& oracle_;
  const SolverOptions& options_;
  const CutPool& pool_;
  const int n_;
  MatchingRelaxation relaxation_;
  FixingPropagation fix_;              // the fixings of the entry being evaluated
  std::vector<char> member_;           // per candidate: in the selection being looked at
  std::vector<int64_t> rc4_;           // reduced costs x 4 of the last relaxation
  int64_t rcOwner_ = -1;               // order of the node whose relaxation rc4_ holds
  std::vector<int64_t> altOf_;         // per candidate: its `alt` in the selection being looked at
  std::vector<int64_t> portMark_;      // scratch: ports of the cuts counted in a bound
  std::vector<int> violated_;          // violatedCuts(): the last answer, for the node of order violatedOrder_
  int64_t violatedOrder_ = -1;
  int64_t markStamp_ = 0;

  // The entry being evaluated.
  const TreeView* view_ = nullptr;
  EntryOutcome* out_ = nullptr;
  int64_t nextOrder_ = 0, lastOrder_ = 0; // orders left to this entry: [nextOrder_, lastOrder_)
  const Node* regenerated_ = nullptr;     // the entry's generator, back in the heap with its next child

  // Sets up the evaluation of one entry: its outcome, the view, its orders [nextOrder, firstOrder + kOrdersPerEntry).
  void startEntry(EntryOutcome& out, const TreeView& view, int64_t nextOrder, int64_t firstOrder);
  // Loads a node's fixings (its closure, or its chain of fixings) and propagates the cuts pooled since; false when
  // nothing is left below it.
  bool loadFixingsOf(const Node& node);
  // A step about a node's matching, to be completed by what examines it.
  SolverStep stepOf(const Node& node) const;
  int64_t takeOrder();
  void mark(const Node& node);
  void unmark(const Node& node);
  // Marks a node's matching for the scope's life.
  struct MarkScope {
    NodeWorker& worker;
    const Node& node;
    MarkScope(NodeWorker& w, const Node& n) : worker(w), node(n) { worker.mark(node); }
    ~MarkScope() { worker.unmark(node); }
    MarkScope(const MarkScope&) = delete;
    MarkScope& operator=(const MarkScope&) = delete;
  };
  // Minimum-weight perfect matching under fix_ (its reduced costs in rc4_); with `mode` AllowFractional it
  // may be the fractional optimum instead (relaxation.h).
  MatchingResult relax(MatchingRelaxation::Mode mode);
  // Makes an evaluated node from the last relaxation; false when a violated pooled cut cannot be broken under
  // the fixings (no valid selection below the node). With `again`, node is re-evaluated from the integral
  // relaxation of its fractional one: it keeps its order and closure.
  bool evaluate(MatchingResult r, std::shared_ptr<const FixLink> fix, Node& node, bool again = false);
  // For a node about to be examined: a fractional one that no pooled cut rejects gets its integral relaxation now.
  // True when it is to be examined now; false when it goes back to the heap (its bound rose) or nothing is below it.
  bool settleFractional(Node& node);
  // The pooled cuts that a node's matching (marked in member_) violates; kept for the next call about the same
  // node (evaluate, settleFractional and examine ask in turn).
  const std::vector<int>& violatedCuts(const Node& node);
  // The node's bound puts it after another open entry or beyond what is still sought.
  bool comesLater(const Node& node) const;
  // Examines an evaluated node's matching against the pool: the branching on a violated cut, or null with
  // out_->needsOracle set when none is violated.
  std::shared_ptr<Branching> examine(const Node& node);
  // The oracle's check of the matching, then ties or branching. Returns the branching made (null when none).
  std::shared_ptr<Branching> examineByOracle(const Node& node);
  // Evaluates the next child of a generator into `child` (false when infeasible); advances gen.next.
  bool nextChild(Node& gen, Node& child);
  // Plans the children of a branching on (S, C); `poolIndex` names the cut when it is pooled (-1 otherwise).
  void planChildren(const Node& node, const SmallIds& S, const SmallIds& C, int poolIndex,
                    ChildPlan& out) const;
  // The branching of a planned set of children (taken from `children`).
  std::shared_ptr<Branching> plan(const Node& node, ChildPlan& children);
  // A generator heap entry for a planned branching (gen null when it has no children).
  Node generator(std::shared_ptr<Branching> b);
  // Branches on the violated cut that branchesBetter prefers (the first on ties).
  std::shared_ptr<Branching> branchOnBest(const Node& node, const std::vector<const SelectionCut*>& cuts,
                                          const std::vector<int>& poolIndex);
  // Lawler-Murty on the whole selection, with the members named by `cuts` first.
  std::shared_ptr<Branching> branchOnSelection(const Node& node, const std::vector<SelectionCut>& cuts);
  void record(SolverStep step);
};

// A generator heap entry for a planned branching, of the given order (gen null when it has no children).
Node makeGenerator(std::shared_ptr<Branching> b, int64_t order);

} // namespace detail
} // namespace ql
