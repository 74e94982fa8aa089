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
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "algo/core/error.h"
#include "algo/solve/bnb_nodes.h"
#include "algo/solve/fixing_propagation.h"
#include "algo/solve/matching.h"
#include "algo/solve/relaxation.h"
#include "algo/solve/search_slices.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {
namespace {

constexpr int64_t kInf = INT64_MAX / 4;
constexpr int64_t kNeighbourhoodChecks = 48; // oracle calls per slice of the neighbourhood search (about)
constexpr int64_t kClosureBudgetBytes = int64_t(128) << 20; // fixing closures kept alive at once (about)

// ceil(x / 4): reduced costs are scaled by 4.
int64_t quarterUp(int64_t x) { return x >= 0 ? (x + 3) / 4 : -(-x / 4); }

enum class Stop { None, Cancel, Time, Nodes, Memory };

class BranchAndBound {
public:
  BranchAndBound(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options)
      : problem_(problem), oracle_(oracle), options_(options), control_(options), n_(int(problem.candidates.size())),
        pool_(n_), relaxation_(problem.numPorts, problem.candidates), fix_(problem, pool_, kClosureBudgetBytes),
        member_(n_, 0), altOf_(n_, kInf), portMark_(problem.numPorts, -1) {}

  SolverResult run();

private:
  const LayoutProblem& problem_;
  const SelectionOracle& oracle_;
  const SolverOptions& options_;
  SolveControl control_;
  const int n_;
  CutPool pool_;
  MatchingRelaxation relaxation_;
  SolverResult result_;
  std::vector<Node> heap_;
  int64_t nextOrder_ = 0;
  FixingPropagation fix_;                // the fixings of the node being handled
  std::vector<char> member_;             // per candidate: in the selection being looked at
  std::vector<int64_t> rc4_;             // reduced costs x 4 of the last relaxation
  int64_t rcOwner_ = -1;                 // order of the node whose relaxation rc4_ holds
  std::vector<int64_t> altOf_;           // per candidate: its `alt` in the selection being looked at
  std::vector<int64_t> portMark_;        // scratch: ports of the cuts counted in a bound
  std::vector<int> violated_;            // violatedCuts(): the last answer, for the node of order violatedOrder_
  int64_t violatedOrder_ = -1;           // ... and a pool of violatedPool_ cuts
  size_t violatedPool_ = 0;
  int64_t oddGapSum_ = 0, oddGapSamples_ = 0; // integral minus fractional optimum, over the nodes that had both
  int64_t markStamp_ = 0;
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

  int64_t openBytes_ = 0; // bytes of the heap entries (their kept fixings are counted by fix_)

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
  // True when the open entries and the kept fixings pass the memory limit.
  bool overMemory() const {
    return options_.memoryLimitMB >= 0 && openBytes_ + fix_.closureBytes() > (options_.memoryLimitMB << 20);
  }
  // Marks a node's matching in member_ and altOf_; unmark undoes it.
  void mark(const Node& node);
  void unmark(const Node& node);
  // Minimum-weight perfect matching under fix_ (its reduced costs in rc4_); with `mode` AllowFractional it
  // may be the fractional optimum instead (relaxation.h).
  MatchingResult relax(MatchingRelaxation::Mode mode = MatchingRelaxation::Mode::Warm);
  // Makes an evaluated node from the last relaxation; false when a violated pooled cut cannot be broken under
  // the fixings (no valid selection below the node).
  // With `again`, node is re-evaluated from the integral relaxation of its fractional one: it keeps its order and
  // closure.
  bool evaluate(MatchingResult r, std::shared_ptr<const FixLink> fix, Node& node, bool again = false);
  // For a node about to be examined: a fractional one that no pooled cut rejects gets its integral relaxation now.
  // True when it is to be examined now; false when it was pushed back (its bound rose) or nothing is below it.
  bool settleFractional(Node& node);
  // The pooled cuts that a node's matching (marked in member_) violates; kept for the next call about the same
  // node while the pool has not grown (evaluate, settleFractional and examine ask in turn).
  const std::vector<int>& violatedCuts(const Node& node);
  // The node's bound puts it after another open entry or beyond what is still sought.
  bool comesLater(const Node& node) const;
  // Examines an evaluated node's matching: pool, oracle, then ties or branching. Returns the branching made
  // (null when none).
  std::shared_ptr<Branching> examine(const Node& node);
  // Takes the running slice's report of the searches (merge) and starts the next slice (search_slices.h).
  void improveIncumbent();
  // The report of a slice: its cuts pooled, its better layouts the incumbent (recorded as steps).
  void mergeSlice(SliceReport report);
  // Evaluates the next child of a generator into `child` (false when infeasible); advances gen.next.
  bool nextChild(Node& gen, Node& child);
  // The children of a branching on (S, C) below `node`, with their lower bounds; `poolIndex` names the cut when it
  // is pooled (-1 otherwise).
  std::shared_ptr<Branching> plan(const Node& node, const std::vector<int>& S, const std::vector<int>& C,
                                  int poolIndex);
  // Pushes the generator of a planned branching (nothing when it has no children).
  void push(std::shared_ptr<Branching> b);
  // A generator heap entry for a planned branching (gen null when it has no children).
  Node generator(std::shared_ptr<Branching> b);
  // Branches on the violated cut with the fewest children (the first on ties).
  std::shared_ptr<Branching> branchOnBest(const Node& node, const std::vector<const SelectionCut*>& cuts,
                                          const std::vector<int>& poolIndex);
  // Lawler-Murty on the whole selection, with the members named by `cuts` first.
  std::shared_ptr<Branching> branchOnSelection(const Node& node, const std::vector<SelectionCut>& cuts);
  void reportProgress(bool force);
  void finish(Stop stop);
};

void BranchAndBound::mark(const Node& node) {
  for (size_t i = 0; i < node.matching.size(); ++i) {
    member_[node.matching[i]] = 1;
    altOf_[node.matching[i]] = node.alt[i];
  }
}

void BranchAndBound::unmark(const Node& node) {
  for (int id : node.matching) {
    member_[id] = 0;
    altOf_[id] = kInf;
  }
}

MatchingResult BranchAndBound::relax(MatchingRelaxation::Mode mode) {
  MatchingResult r = relaxation_.solve(fix_.state(), &rc4_, mode);
  ++result_.relaxations;
  rcOwner_ = -1;
  return r;
}

bool BranchAndBound::evaluate(MatchingResult r, std::shared_ptr<const FixLink> fix, Node& node, bool again) {
  const int64_t order = node.order;
  std::shared_ptr<const Closure> closure = std::move(node.closure);
  violatedOrder_ = -1; // `again` keeps the order with a new matching
  node = Node();
  node.weight = r.weight;
  node.fractional = r.fractional;
  node.base4 = r.fractional ? r.weight4 : 4 * r.weight;
  node.order = again ? order : nextOrder_++;
  if (again) node.closure = std::move(closure);
  node.fix = std::move(fix);
  node.matching = std::move(r.edges);
  node.alt.resize(node.matching.size());
  rcOwner_ = node.order;
  if (!again) relaxation_.remember(node.order); // its children's relaxations start from this one's state
  // To drop s = uv, a matching must cover u and v by other usable edges: one u-v edge, or one at each end.
  for (size_t i = 0; i < node.matching.size(); ++i) {
    const int s = node.matching[i];
    const int u = problem_.candidates[s].a, v = problem_.candidates[s].b;
    int64_t both = kInf, atU = kInf, atV = kInf;
    for (int e : fix_.ofPort(u)) {
      if (e == s || rc4_[e] < 0) continue;
      const MatchingEdge& c = problem_.candidates[e];
      if ((c.a == u ? c.b : c.a) == v)
        both = std::min(both, rc4_[e]);
      else
        atU = std::min(atU, rc4_[e]);
    }
    for (int e : fix_.ofPort(v)) {
      if (e == s || rc4_[e] < 0) continue;
      const MatchingEdge& c = problem_.candidates[e];
      if ((c.a == v ? c.b : c.a) != u) atV = std::min(atV, rc4_[e]);
    }
    node.alt[i] = std::min(both, atU >= kInf || atV >= kInf ? kInf : atU + atV);
  }

  // The violated pooled cuts: each must be broken; those whose ports are apart add their costs.
  mark(node);
  const std::vector<int>& violated = violatedCuts(node);
  const int64_t stamp = markStamp_++;
  bool breakable = true;
  // Each violated cut's least breaking cost; a cut that cannot be broken leaves nothing below the node.
  std::vector<BoundCut> costs;
  costs.reserve(violated.size());
  for (int k : violated) {
    const SelectionCut& cut = pool_.cuts()[k];
    int64_t cost = kInf;
    for (int s : cut.S) cost = std::min(cost, altOf_[s]);
    for (int c : cut.C)
      if (rc4_[c] >= 0) cost = std::min(cost, rc4_[c]);
    if (cost >= kInf) {
      breakable = false;
      break;
    }
    costs.push_back({k, cost});
  }
  // Count a set of pairwise apart cuts, dearest first (then in pool order: deterministic); an unbreakable cut
  // leaves nothing to count.
  if (!breakable) costs.clear();
  std::stable_sort(costs.begin(), costs.end(), [](const BoundCut& x, const BoundCut& y) { return x.cost4 > y.cost4; });
  for (const BoundCut& bc : costs) {
    if (bc.cost4 == 0) break; // the rest add nothing and would only block others
    const SelectionCut& cut = pool_.cuts()[bc.cut];
    bool apart = true;
    auto visit = [&](int port) {
      if (portMark_[port] == stamp) apart = false;
      for (int e : fix_.ofPort(port)) {
        if (rc4_[e] < 0) continue;
        const MatchingEdge& c = problem_.candidates[e];
        if (portMark_[c.a == port ? c.b : c.a] == stamp) apart = false;
      }
    };
    for (int id : cut.S) visit(problem_.candidates[id].a), visit(problem_.candidates[id].b);
    for (int id : cut.C) visit(problem_.candidates[id].a), visit(problem_.candidates[id].b);
    if (!apart) continue;
    for (auto* ids : {&cut.S, &cut.C})
      for (int id : *ids) portMark_[problem_.candidates[id].a] = portMark_[problem_.candidates[id].b] = stamp;
    node.boundCuts.push_back(bc);
    node.boundCuts4 += bc.cost4;
  }
  unmark(node);
  node.bound = quarterUp(node.base4 + node.boundCuts4);
  return breakable;
}

std::shared_ptr<Branching> BranchAndBound::plan(const Node& node, const std::vector<int>& S, const std::vector<int>& C,
                                                int poolIndex) {
  auto b = std::make_shared<Branching>();
  b->parent = node.fix;
  b->parentOrder = node.order;
  // The node's own closure when it is still what fix_ holds (nothing implied or pooled since); else a new one.
  const bool current = node.closure && node.closure->poolSize == fix_.propagatedPool() &&
                       node.closure->fixed.size() == fix_.fixedCount();
  b->parentClosure = current ? node.closure : fix_.snapshot();
  auto freeS = std::make_shared<std::vector<int>>();
  auto freeC = std::make_shared<std::vector<int>>();
  for (int s : S)
    if (fix_[s] != 1) freeS->push_back(s);
  for (int c : C)
    if (fix_[c] != 2) freeC->push_back(c);
  // Lower bounds of the children: the node's own bound, or better W + the child's breaking cost + the costs of
  // the node's other bound cuts (when this cut is one of them, the others lie apart from it).
  int64_t others4 = 0;
  for (const BoundCut& bc : node.boundCuts)
    if (bc.cut == poolIndex) others4 = node.boundCuts4 - bc.cost4;
  const bool fresh = rcOwner_ == node.order;
  auto lowerBound = [&](int64_t cost4) { return std::max(node.bound, quarterUp(node.base4 + others4 + cost4)); };
  for (int t = 0; t < int(freeS->size()); ++t) {
    const int64_t alt = altOf_[(*freeS)[t]];
    if (alt >= kInf) continue; // the member's ends cannot be covered otherwise: no matching
    b->queue.emplace_back(lowerBound(alt), t);
  }
  for (int j = 0; j < int(freeC->size()); ++j) {
    const int64_t rc = fresh ? rc4_[(*freeC)[j]] : 0;
    if (rc < 0) continue; // unusable under the fixings
    b->queue.emplace_back(lowerBound(rc), int(freeS->size()) + j);
  }
  std::sort(b->queue.begin(), b->queue.end());
  b->S = std::move(freeS);
  b->C = std::move(freeC);
  return b;
}

Node BranchAndBound::generator(std::shared_ptr<Branching> b) {
  Node gen;
  if (!b || b->queue.empty()) return gen; // every matching of the node violates the cut: nothing is left
  gen.bound = b->queue.front().first;
  gen.order = nextOrder_++;
  gen.gen = std::move(b);
  return gen;
}

void BranchAndBound::push(std::shared_ptr<Branching> b) {
  Node gen = generator(std::move(b));
  if (gen.gen) push(std::move(gen));
}

std::shared_ptr<Branching> BranchAndBound::branchOnBest(const Node& node,
                                                        const std::vector<const SelectionCut*>& cuts,
                                                        const std::vector<int>& poolIndex) {
  // The fewest children (members not yet fixed), the first on ties.
  size_t best = 0;
  int bestCost = 0;
  for (size_t i = 0; i < cuts.size(); ++i) {
    int cost = 0;
    for (int s : cuts[i]->S) cost += fix_[s] != 1;
    for (int c : cuts[i]->C) cost += fix_[c] != 2;
    if (i == 0 || cost < bestCost) {
      best = i;
      bestCost = cost;
    }
  }
  return plan(node, cuts[best]->S, cuts[best]->C, poolIndex[best]);
}

std::shared_ptr<Branching> BranchAndBound::branchOnSelection(const Node& node,
                                                             const std::vector<SelectionCut>& cuts) {
  std::vector<int> ordered;
  std::vector<char> taken(n_, 0);
  for (const SelectionCut& cut : cuts)
    for (int s : cut.S)
      if (member_[s] && !taken[s]) {
        taken[s] = 1;
        ordered.push_back(s);
      }
  for (int s : node.matching)
    if (!taken[s]) ordered.push_back(s);
  return plan(node, ordered, {}, -1);
}

const std::vector<int>& BranchAndBound::violatedCuts(const Node& node) {
  if (violatedOrder_ != node.order || violatedPool_ != pool_.cuts().size()) {
    violated_ = pool_.violated(node.matching, member_);
    violatedOrder_ = node.order;
    violatedPool_ = pool_.cuts().size();
  }
  return violated_;
}

bool BranchAndBound::comesLater(const Node& node) const {
  return (!heap_.empty() && ComesAfter()(node, heap_.front())) || (optimal_ && node.bound > optimum_) ||
         (!optimal_ && haveIncumbent_ && node.bound > incumbentEnergy_);
}

bool BranchAndBound::settleFractional(Node& node) {
  if (!node.fractional) return true;
  // A pooled cut that the support violates is branched on as for a matching: every child excludes the fractional
  // optimum. Near the energy sought (within twice the mean gap between the integral and the fractional optimum
  // seen so far), the integral bound is computed as well: it may settle the node outright.
  mark(node);
  const bool rejected = !violatedCuts(node).empty();
  unmark(node);
  const int64_t sought = optimal_ ? optimum_ : haveIncumbent_ ? incumbentEnergy_ : kInf;
  const bool near = oddGapSamples_ > 0 && node.bound + 2 * oddGapSum_ / oddGapSamples_ >= sought;
  if (rejected && !near) return true;
  // fix_ holds the node's fixings: its integral optimum now.
  const int64_t before = node.bound; // stays valid: it may hold its generator's bound
  MatchingResult r = relax(MatchingRelaxation::Mode::Integral);
  const int64_t base4 = node.base4;
  if (!r.feasible || !evaluate(std::move(r), node.fix, node, true)) return false;
  oddGapSum_ += quarterUp(node.base4 - base4);
  ++oddGapSamples_;
  node.bound = std::max(node.bound, before);
  if (comesLater(node)) {
    push(std::move(node));
    return false;
  }
  return true;
}

std::shared_ptr<Branching> BranchAndBound::examine(const Node& node) {
  const std::vector<int>& sel = node.matching;
  mark(node);
  struct Unmark {
    BranchAndBound& b;
    const Node& n;
    ~Unmark() { b.unmark(n); }
  } unmarkLater{*this, node};

  SolverStep step;
  step.bound = node.weight;
  if (options_.recordSteps) step.selection = sel;
  step.fractional = node.fractional;

  // A pooled cut rejects the matching without asking the oracle.
  const std::vector<int>& violated = violatedCuts(node);
  if (!violated.empty()) {
    std::vector<const SelectionCut*> cuts;
    for (int k : violated) cuts.push_back(&pool_.cuts()[k]);
    step.fromPool = true;
    step.cuts = {pool_.cuts()[violated.front()]};
    recordStep(options_, result_, std::move(step));
    return branchOnBest(node, cuts, violated);
  }

  QL_ASSERT(!node.fractional, "the oracle asked about a fractional relaxation");
  SelectionCheck check = oracle_(sel);
  ++result_.validityChecks;
  ++treeChecks_;
  if (!optimal_) ++result_.M;
  step.valid = check.valid;
  step.cuts = check.cuts;
  recordStep(options_, result_, std::move(step));

  if (check.valid) {
    QL_ASSERT(node.bound == node.weight, "a valid selection violates a pooled cut");
    if (!optimal_) {
      optimal_ = true;
      optimum_ = node.weight;
    }
    QL_ASSERT(node.weight == optimum_, "a tie with a different energy");
    result_.ties.push_back(sel);
    if (int(result_.ties.size()) >= options_.maxTies) {
      tiesFull_ = true;
      return nullptr;
    }
    return branchOnSelection(node, {});
  }

  // Pool the oracle's cuts; branch on the best violated one.
  std::vector<SelectionCut> normalized;
  normalized.reserve(check.cuts.size());
  for (const SelectionCut& raw : check.cuts) {
    SelectionCut cut = raw;
    for (int id : cut.S) QL_ASSERT(id >= 0 && id < n_, "oracle cut names candidate " + std::to_string(id));
    for (int id : cut.C) QL_ASSERT(id >= 0 && id < n_, "oracle cut names candidate " + std::to_string(id));
    if (!normalizeCut(cut)) continue;
    pool_.add(cut);
    normalized.push_back(std::move(cut));
  }
  std::vector<const SelectionCut*> cuts;
  for (const SelectionCut& cut : normalized)
    if (violates(cut, member_)) cuts.push_back(&cut);
  if (!cuts.empty()) return branchOnBest(node, cuts, std::vector<int>(cuts.size(), -1));
  return branchOnSelection(node, normalized);
}

bool BranchAndBound::nextChild(Node& gen, Node& child) {
  const Branching& b = *gen.gen;
  const int64_t lowerBound = b.queue[gen.next].first;
  auto link = b.child(b.queue[gen.next].second);
  ++gen.next;
  if (gen.next < int(b.queue.size())) gen.bound = b.queue[gen.next].first;
  if (b.parentClosure) {
    if (!fix_.loadClosure(*b.parentClosure, link.get())) return false;
    if (!fix_.propagate(b.parentClosure->fixed.size(), b.parentClosure->poolSize)) return false;
  } else {
    fix_.loadFixings(link.get());
    if (!fix_.propagate()) return false;
  }
  relaxation_.startFrom(b.parentOrder);
  MatchingResult r = relax(MatchingRelaxation::Mode::AllowFractional);
  if (!r.feasible || !evaluate(std::move(r), std::move(link), child)) return false;
  child.closure = fix_.snapshot();
  // The child's valid selections also lie below the generator: its bound is at least the generator's.
  child.bound = std::max(child.bound, lowerBound);
  return true;
}


void BranchAndBound::improveIncumbent() {
  if (searches_->running()) mergeSlice(searches_->take());
  if (searchesDone_ || optimal_) return;
  std::vector<SelectionCut> fresh = std::move(unsent_);
  unsent_.clear();
  for (size_t k = sentCuts_; k < pool_.cuts().size(); ++k) fresh.push_back(pool_.cuts()[k]);
  sentCuts_ = pool_.cuts().size();
  // Neighbourhoods: their sub-solves' nodes up to improveEvery / 2 per slice (half as many as the tree's), and
  // oracle calls up to kNeighbourhoodChecks plus those of the tree since the last slice (an oracle call traces a
  // whole arrangement, and the tree mostly rejects its matchings by pooled cuts).
  const int64_t budget = std::max<int64_t>(1, options_.improveEvery / 2);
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
  for (const SelectionCut& cut : options_.initialCuts) pool_.add(cut);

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
      nextSearch_ = options_.improveEvery; // not at once: most easy problems are solved before
    }
  }

  fix_.loadFixings(root.get());
  MatchingResult r = relax();
  if (!r.feasible) {
    result_.status = SolverStatus::Infeasible;
    result_.failure = "no perfect matching of the " + std::to_string(problem_.numPorts) + " ports by the " +
                      std::to_string(n_) + " candidates with " + fixingsText(options_);
    result_.cutPool = pool_.cuts();
    return std::move(result_);
  }
  // What the fixings and the pooled cuts imply, then the root relaxation under it.
  Node rootNode;
  if (fix_.propagate()) {
    r = relax(MatchingRelaxation::Mode::AllowFractional);
    if (r.feasible && evaluate(std::move(r), root, rootNode)) {
      rootNode.closure = fix_.snapshot();
      push(std::move(rootNode));
    }
  }
  reportProgress(true);

  Stop stop = Stop::None;
  while (!heap_.empty() && !tiesFull_) {
    const Node& top = heap_.front();
    if (optimal_ && top.bound > optimum_) break;
    if (!optimal_ && haveIncumbent_ && top.bound > incumbentEnergy_) break;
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
    Node node = pop();
    Node ready; // an evaluated node to examine now
    if (node.gen) {
      // Yield the generator's next child and evaluate it.
      Node child;
      const bool feasible = nextChild(node, child);
      if (node.next < int(node.gen->queue.size())) push(std::move(node));
      if (!feasible) {
        ++result_.nodes;
        continue;
      }
      if (comesLater(child)) {
        push(std::move(child));
        continue;
      }
      ready = std::move(child);
    } else {
      // Cuts pooled since the node was evaluated may leave nothing below it.
      bool feasible;
      if (node.closure) {
        fix_.loadClosure(*node.closure, nullptr);
        feasible = fix_.propagate(fix_.fixedCount(), node.closure->poolSize);
      } else {
        fix_.loadFixings(node.fix.get());
        feasible = fix_.propagate();
      }
      if (!feasible) {
        ++result_.nodes;
        continue;
      }
      ready = std::move(node);
    }
    ++result_.nodes;
    if (!settleFractional(ready)) continue;
    push(examine(ready));
    if (!optimal_ && searches_ && !searchesDone_ && result_.nodes >= nextSearch_) {
      nextSearch_ = result_.nodes + options_.improveEvery;
      improveIncumbent();
    }
    reportProgress(false);
  }
  if (searches_ && searches_->running()) mergeSlice(searches_->take()); // its better layout counts at a limit
  finish(stop);
  return std::move(result_);
}

void BranchAndBound::finish(Stop stop) {
  result_.cutPool = pool_.cuts();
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
