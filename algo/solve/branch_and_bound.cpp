// Best-first branch-and-bound over perfect matchings (ALGORITHM.md 7 and 7.1).
//
// A node is a set of fixings (candidates in / out). Its relaxation is the minimum-weight perfect matching under
// them (weight W, with reduced costs from the dual solution). Its bound is W plus what the pooled cuts that the
// matching violates must still cost: every valid selection breaks each such cut, and by the reduced costs
// breaking cut K costs at least alt(K) (dropping s = uv means covering u and v by other edges; forcing c in means
// paying c's reduced cost). For cuts whose end ports are pairwise apart (no usable edge between them) these
// costs use distinct edges and add up.
//
// When the relaxation's fractional optimum has an odd cycle, the node may stay fractional: its support stands for
// the matching and the fractional value (raised by its odd cycles) for W; only a pooled cut that the support
// violates is branched on, and the integral matching is solved when none does (settleFractional).
//
// Branching on a cut (S, C) or on a whole selection (Lawler-Murty) partitions the node's matchings into children
// that together hold every matching except those violating the cut. Children are produced lazily: one heap entry
// (a "generator") stands for the not yet evaluated children of one branching and yields them one at a time in the
// order of their lower bounds. The heap order is (bound, creation order): deterministic. The searches for better
// incumbents run on a helper thread between fixed node counts (search_slices.h).
//
// Batches: each step takes the SolverOptions::batchNodes least open entries and evaluates them (bnb_worker.h) on
// SolverOptions::threads threads against one frozen view of the tree: the cut pool, the incumbent and the least
// entry left in the heap. Only the first entry (in batch order) whose matching no pooled cut rejects is then
// checked by the oracle; the others that would need it go back to the heap unchanged, to meet its cuts. The
// outcomes are merged in the order the entries were taken: cuts pooled, entries pushed, a valid selection taken
// as the optimum only when no open entry comes before it (else it is an incumbent and goes back to the heap).
// What a batch gives depends on the batch size, never on the threads.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "algo/core/error.h"
#include "algo/solve/bnb_nodes.h"
#include "algo/solve/bnb_worker.h"
#include "algo/solve/relaxation.h"
#include "algo/solve/search_slices.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"
#include "algo/core/work_team.h"

namespace ql {
namespace detail {
namespace {

constexpr int64_t kNeighbourhoodChecks = 48; // oracle calls per slice of the neighbourhood search (about)
constexpr int64_t kClosureBudgetBytes = int64_t(128) << 20; // fixing closures kept alive at once (about)

enum class Stop { None, Cancel, Time, Nodes, Memory };

class BranchAndBound {
public:
  BranchAndBound(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options)
      : problem_(problem), oracle_(oracle), options_(options), control_(options), n_(int(problem.candidates.size())),
        pool_(n_), states_(problem.numPorts), batch_(std::max(1, options.batchNodes)),
        team_(std::max(1, std::min(options.threads, batch_))) {
    for (int t = 0; t < team_.size(); ++t)
      workers_.push_back(
          std::make_unique<NodeWorker>(problem, oracle, options, pool_, closureBytes_, kClosureBudgetBytes));
  }

  SolverResult run();

private:
  const LayoutProblem& problem_;
  const SelectionOracle& oracle_;
  const SolverOptions& options_;
  SolveControl control_;
  const int n_;
  CutPool pool_;
  SolverResult result_;
  std::vector<Node> heap_;
  int64_t nextOrder_ = 0;
  std::shared_ptr<std::atomic<int64_t>> closureBytes_ = std::make_shared<std::atomic<int64_t>>(0);
  WarmStateRing states_;                      // relaxation states of evaluated nodes, for their children
  std::shared_ptr<const WarmState> rootState_; // where a child starts when its parent's state was dropped
  const int batch_;
  WorkTeam team_;
  std::vector<std::unique_ptr<NodeWorker>> workers_; // one per thread of the team
  int64_t oddGapSum_ = 0, oddGapSamples_ = 0; // integral minus fractional optimum, over the nodes that had both
  bool haveIncumbent_ = false;
  std::vector<int> incumbent_;
  int64_t incumbentEnergy_ = 0;
  bool optimal_ = false; // an optimum is proven; now collecting ties
  int64_t optimum_ = 0;
  bool tiesFull_ = false;
  std::unique_ptr<IncumbentSearches> searches_; // improve the incumbent on a helper thread (null without one)
  bool searchesDone_ = false;                    // they have nothing left to try
  int64_t nextSearch_ = 0;                       // node count at which the next slice of them starts
  size_t sentCuts_ = 0;                          // pooled cuts up to here are known to the searches, except
  std::vector<SelectionCut> unsent_;             // these (pooled by the tree while the last slice ran)
  int64_t treeChecks_ = 0, treeChecksAtSlice_ = 0; // oracle calls of the tree itself: all, and at the last slice

  int64_t openBytes_ = 0; // bytes of the heap entries (their kept fixings are counted in closureBytes_)

  void push(Node node) {
    openBytes_ += entryBytes(node);
    heap_.push_back(std::move(node));
    std::push_heap(heap_.begin(), heap_.end(), ComesAfter());
  }
  Node pop() {
    std::pop_heap(heap_.begin(), heap_.end(), ComesAfter());
    Node node = std::move(heap_.back());
    heap_.pop_back();
    openBytes_ -= entryBytes(node);
    return node;
  }
  // The bytes a heap entry holds (a generator's branching is held by that entry alone), counted from sizes so
  // that a memory stop falls at the same node on every machine.
  static int64_t entryBytes(const Node& node) {
    int64_t bytes = int64_t(sizeof(Node) + node.matching.capacity() * sizeof(int) +
                            node.alt.capacity() * sizeof(int64_t) + node.boundCuts.capacity() * sizeof(BoundCut));
    if (const Branching* b = node.gen.get())
      bytes += int64_t(sizeof(Branching) + b->queue.capacity() * sizeof(b->queue[0]) +
                       (b->S ? b->S->capacity() * sizeof(int) : 0) + (b->C ? b->C->capacity() * sizeof(int) : 0));
    return bytes;
  }
  // True when the open entries, the kept fixings and relaxation states and the workers' scratch pass the memory
  // limit. The scratch is counted for a worker per batch entry (the team has no more), so that a memory stop
  // does not depend on the threads.
  bool overMemory() const {
    const int64_t scratch = batch_ * NodeWorker::scratchBytes(problem_);
    return options_.memoryLimitMB >= 0 &&
           openBytes_ + closureBytes_->load() + states_.bytes() + scratch > (options_.memoryLimitMB << 20);
  }
  // The least open entry's bound is beyond what is still sought: nothing open can be better.
  bool beyondSought(const Node& top) const {
    return (optimal_ && top.bound > optimum_) || (!optimal_ && haveIncumbent_ && top.bound > incumbentEnergy_);
  }
  // The tree as the workers see it while a batch is evaluated.
  TreeView view() const;
  // Evaluates the entries taken from the heap (in heap order) and merges their outcomes.
  void runBatch(std::vector<Node>& batch);
  // One oracle call per batch: the first entry (in batch order) that needs one gets it; the others go back to
  // the heap, to meet its cuts (neighbouring matchings of a batch share most defects).
  void askOracleOnce(std::vector<EntryOutcome>& outcomes, const TreeView& frozen, int64_t firstOrder);
  // Merges the outcome of one batch entry; `next` is the batch's next entry as it was taken (null: none). False
  // when the search is over (the ties are full).
  bool merge(EntryOutcome& outcome, const HeapKey* next);
  // A valid selection found by the tree: the optimum (or a tie) when nothing open comes before it.
  void mergeValid(EntryOutcome& outcome, const HeapKey* next);
  // Takes the running slice's report of the searches (merge) and starts the next slice (search_slices.h).
  void improveIncumbent();
  // The report of a slice: its cuts pooled, its better layouts the incumbent (recorded as steps).
  void mergeSlice(SliceReport report);
  void reportProgress(bool force);
  void finish(Stop stop);
};

TreeView BranchAndBound::view() const {
  TreeView v;
  v.states = &states_;
  v.rootState = rootState_.get();
  v.hasFront = !heap_.empty();
  if (v.hasFront) v.front = keyOf(heap_.front());
  v.optimal = optimal_;
  v.optimum = optimum_;
  v.haveIncumbent = haveIncumbent_;
  v.incumbentEnergy = incumbentEnergy_;
  v.oddGapSum = oddGapSum_;
  v.oddGapSamples = oddGapSamples_;
  v.liveClosureBytes = closureBytes_->load();
  return v;
}

bool BranchAndBound::merge(EntryOutcome& o, const HeapKey* next) {
  for (auto& [key, state] : o.states) states_.keep(key, std::move(state));
  for (SelectionCut& cut : o.cuts) pool_.add(std::move(cut));
  for (SolverStep& step : o.steps) recordStep(options_, result_, std::move(step));
  result_.relaxations += o.relaxations;
  result_.validityChecks += o.validityChecks;
  treeChecks_ += o.validityChecks;
  if (!optimal_) result_.M += o.validityChecks;
  oddGapSum_ += o.oddGapSum;
  oddGapSamples_ += o.oddGapSamples;
  if (o.counted) ++result_.nodes;
  for (Node& node : o.pushes) push(std::move(node));
  if (o.valid) mergeValid(o, next);
  if (tiesFull_) return false;
  if (o.examinedEntry && !optimal_ && searches_ && !searchesDone_ && result_.nodes >= nextSearch_) {
    nextSearch_ = result_.nodes + options_.improveEvery;
    improveIncumbent();
  }
  return true;
}

void BranchAndBound::mergeValid(EntryOutcome& o, const HeapKey* next) {
  Node& node = o.examined;
  if (optimal_) {
    if (node.weight > optimum_) return; // found in the batch that proved a cheaper optimum: no tie
  } else {
    // Best first, a valid selection is optimal when no open entry comes before it: none in the heap, none of the
    // batch's entries still to merge (they were taken in heap order: `next` is the least of them).
    const HeapKey key = keyOf(node);
    const bool first = (heap_.empty() || !comesAfter(key, keyOf(heap_.front()))) && (!next || !comesAfter(key, *next));
    if (!first) {
      if (!haveIncumbent_ || node.weight < incumbentEnergy_) {
        haveIncumbent_ = true;
        incumbent_ = node.matching;
        incumbentEnergy_ = node.weight;
      }
      node.knownValid = true;
      push(std::move(node)); // examined again when its turn comes
      return;
    }
    optimal_ = true;
    optimum_ = node.weight;
  }
  QL_ASSERT(node.weight == optimum_, "a tie with a different energy");
  result_.ties.push_back(node.matching);
  if (int(result_.ties.size()) >= options_.maxTies) {
    tiesFull_ = true;
    return;
  }
  if (o.tieGenerator.gen) push(std::move(o.tieGenerator));
}

void BranchAndBound::improveIncumbent() {
  if (searches_->running()) mergeSlice(searches_->take());
  if (searchesDone_ || optimal_) return;
  std::vector<SelectionCut> fresh = std::move(unsent_);
  unsent_.clear();
  for (size_t k = sentCuts_; k < pool_.cuts().size(); ++k) fresh.push_back(pool_.cuts()[k]);
  sentCuts_ = pool_.cuts().size();
  // Neighbourhoods: their sub-solves' nodes up to twice the tree's between two slices (when the slice needs
  // longer, the tree waits for it at the next one: the searches' cuts save the tree more nodes than the wait
  // costs), and oracle calls up to kNeighbourhoodChecks plus those of the tree since the last slice (an oracle
  // call traces a whole arrangement, and the tree mostly rejects its matchings by pooled cuts).
  const int64_t budget = 2 * options_.improveEvery;
  const int64_t checks = kNeighbourhoodChecks + (treeChecks_ - treeChecksAtSlice_);
  treeChecksAtSlice_ = treeChecks_;
  searches_->start(std::move(fresh), budget, checks);
}

void BranchAndBound::mergeSlice(SliceReport report) {
  // The tree's cuts pooled while the slice ran go to the searches with the next slice; theirs they know.
  for (size_t k = sentCuts_; k < pool_.cuts().size(); ++k) unsent_.push_back(pool_.cuts()[k]);
  for (SelectionCut& cut : report.cuts) pool_.add(std::move(cut));
  sentCuts_ = pool_.cuts().size();
  result_.validityChecks += report.validityChecks;
  result_.M += report.validityChecks;
  searchesDone_ = report.exhausted;
  for (SliceReport::Improvement& better : report.improvements) {
    if (better.energy >= incumbentEnergy_) continue;
    incumbent_ = std::move(better.selection);
    incumbentEnergy_ = better.energy;
    ++result_.improvements;
    SolverStep step;
    step.fromSearch = true;
    step.fromNeighbourhood = better.neighbourhood;
    step.valid = true;
    step.bound = incumbentEnergy_;
    if (options_.recordSteps) step.selection = incumbent_;
    recordStep(options_, result_, std::move(step));
    reportProgress(true);
  }
}

void BranchAndBound::reportProgress(bool force) {
  if (!options_.progress) return;
  SolverProgress p;
  p.nodes = result_.nodes;
  p.leastOpenBound = heap_.empty() ? (optimal_ ? optimum_ : 0) : heap_.front().bound;
  p.hasIncumbent = optimal_ || haveIncumbent_;
  p.incumbent = optimal_ ? optimum_ : incumbentEnergy_;
  control_.progress(p, force);
}

SolverResult BranchAndBound::run() {
  pool_.addAll(options_.initialCuts.list());

  // Root fixings.
  std::vector<int> in = options_.forceIn, out = options_.forceOut;
  for (auto* v : {&in, &out}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  for (int id : in)
    if (std::binary_search(out.begin(), out.end(), id)) {
      result_.status = SolverStatus::Infeasible;
      result_.failure = "candidate " + std::to_string(id) + " is in both forceIn and forceOut";
      result_.cutPool = pool_.cuts();
      return std::move(result_);
    }
  auto root = std::make_shared<FixLink>();
  root->inList = std::make_shared<const std::vector<int>>(in);
  root->inCount = int(in.size());
  root->outList = std::make_shared<const std::vector<int>>(out);
  root->outCount = int(out.size());

  if (!options_.incumbent.empty() && respectsFixings(options_.incumbent, options_)) {
    haveIncumbent_ = true;
    incumbent_ = options_.incumbent;
    std::sort(incumbent_.begin(), incumbent_.end());
    incumbentEnergy_ = selectionEnergy(problem_, incumbent_);
    if (options_.improveEvery > 0) {
      searches_ = std::make_unique<IncumbentSearches>(problem_, options_, oracle_, control_, incumbent_);
      // Not at once: most easy problems are solved before, and on meshes whose oracle call takes a large part
      // of a second a slice that starts early makes the tree wait for its checks.
      nextSearch_ = std::max<int64_t>(0, options_.improveFirstAt);
    }
  }

  Node rootNode;
  EntryOutcome rootOutcome;
  bool noMatching = false;
  const bool rootFeasible = workers_[0]->evaluateRoot(root, nextOrder_++, rootNode, rootOutcome, noMatching);
  result_.relaxations += rootOutcome.relaxations;
  if (noMatching) {
    result_.status = SolverStatus::Infeasible;
    result_.failure = "no perfect matching of the " + std::to_string(problem_.numPorts) + " ports by the " +
                      std::to_string(n_) + " candidates with " + fixingsText(options_);
    result_.cutPool = pool_.cuts();
    return std::move(result_);
  }
  if (rootFeasible) {
    rootState_ = rootOutcome.states.front().second;
    states_.keep(rootOutcome.states.front().first, rootState_);
    push(std::move(rootNode));
  }
  reportProgress(true);

  Stop stop = Stop::None;
  std::vector<Node> batch;
  while (!heap_.empty() && !tiesFull_) {
    if (beyondSought(heap_.front())) break;
    if (control_.cancelled()) {
      stop = Stop::Cancel;
      break;
    }
    if (control_.timeUp()) {
      stop = Stop::Time;
      break;
    }
    if (options_.nodeLimit >= 0 && result_.nodes >= options_.nodeLimit) {
      stop = Stop::Nodes;
      break;
    }
    if (overMemory()) {
      stop = Stop::Memory;
      break;
    }
    // The batch: the least open entries, no more than the node limit leaves, none beyond what is sought.
    const int64_t room = options_.nodeLimit >= 0 ? options_.nodeLimit - result_.nodes : batch_;
    batch.clear();
    do
      batch.push_back(pop());
    while (int64_t(batch.size()) < std::min<int64_t>(batch_, room) && !heap_.empty() && !beyondSought(heap_.front()));
    runBatch(batch);
    reportProgress(false);
  }
  if (searches_ && searches_->running()) {
    // At a limit the running slice's better layout counts; after a proof (or a cancel) nothing it finds can.
    if (stop == Stop::None || stop == Stop::Cancel) searches_->abandon();
    else mergeSlice(searches_->take());
  }
  finish(stop);
  return std::move(result_);
}

void BranchAndBound::runBatch(std::vector<Node>& batch) {
  std::vector<HeapKey> taken; // each entry's key as it was taken
  for (const Node& node : batch) taken.push_back(keyOf(node));
  const TreeView frozen = view();
  const int64_t firstOrder = nextOrder_;
  nextOrder_ += kOrdersPerEntry * int64_t(batch.size());
  std::vector<EntryOutcome> outcomes(batch.size());
  team_.run(int(batch.size()), [&](int i, int thread) {
    outcomes[i] = workers_[thread]->evaluateEntry(std::move(batch[i]), frozen, firstOrder + kOrdersPerEntry * i);
  });
  askOracleOnce(outcomes, frozen, firstOrder);
  for (size_t i = 0; i < outcomes.size(); ++i) {
    // Once an optimum is proven, entries taken beyond it would not have been looked at.
    if (optimal_ && taken[i].bound > optimum_) continue;
    if (!merge(outcomes[i], i + 1 < taken.size() ? &taken[i + 1] : nullptr)) break;
  }
  // Entries not merged (the ties are full) die here, on this thread.
}

void BranchAndBound::askOracleOnce(std::vector<EntryOutcome>& outcomes, const TreeView& frozen, int64_t firstOrder) {
  int asked = -1;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    EntryOutcome& o = outcomes[i];
    if (!o.needsOracle) continue;
    if (asked < 0) {
      asked = int(i);
      continue;
    }
    // Back to the heap as it was, not counted: it is looked at again with the asked entry's cuts pooled.
    o.needsOracle = false;
    o.counted = false;
    o.examinedEntry = false;
    o.rc4.clear();
    o.pushes.push_back(std::move(o.examined));
    o.examined = Node();
  }
  if (asked >= 0) workers_[0]->checkByOracle(outcomes[asked], frozen, firstOrder + kOrdersPerEntry * asked);
}

void BranchAndBound::finish(Stop stop) {
  result_.cutPool = pool_.release(); // the tree and its searches are done with it
  SolveEnd end;
  end.optimal = optimal_;
  end.optimum = optimum_;
  end.stopped = stop != Stop::None;
  end.cancelled = stop == Stop::Cancel;
  end.stopWhy = stop == Stop::Cancel   ? "cancelled"
                : stop == Stop::Time   ? "time limit of " + secondsText(options_.timeLimitSeconds) + " s reached"
                : stop == Stop::Memory ? "memory limit of " + std::to_string(options_.memoryLimitMB) +
                                             " MB for the open nodes reached"
                                       : "node limit of " + std::to_string(options_.nodeLimit) + " reached";
  end.searched = std::to_string(result_.nodes) + " nodes";
  end.boundName = "least open bound";
  if (end.stopped && !optimal_) end.bound = heap_.front().bound;
  end.incumbent = haveIncumbent_ ? &incumbent_ : nullptr;
  end.incumbentEnergy = incumbentEnergy_;
  finishResult(options_, end, result_);
  reportProgress(true);
}

} // namespace

SolverResult solveBranchAndBound(const LayoutProblem& problem, const SelectionOracle& oracle,
                                 const SolverOptions& options) {
  BranchAndBound bnb(problem, oracle, options);
  return bnb.run();
}

} // namespace detail
} // namespace ql
