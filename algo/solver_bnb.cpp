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
// incumbents run on a helper thread between fixed node counts (solver_slices.h).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "algo/error.h"
#include "algo/json_writer.h"
#include "algo/matching.h"
#include "algo/solver.h"
#include "algo/solver_internal.h"
#include "algo/solver_relaxation.h"
#include "algo/solver_slices.h"

namespace ql {
namespace detail {
namespace {

constexpr int64_t kInf = INT64_MAX / 4;
constexpr int64_t kNeighbourhoodChecks = 48; // oracle calls per slice of the neighbourhood search (about)
constexpr int64_t kClosureBudgetBytes = int64_t(128) << 20; // fixing closures kept alive at once (about)

// ceil(x / 4): reduced costs are scaled by 4.
int64_t quarterUp(int64_t x) { return x >= 0 ? (x + 3) / 4 : -(-x / 4); }

// Fixings added by one node on top of its parent's: inList[0..inCount) in, outList[0..outCount) out, and `extra`.
struct FixLink {
  std::shared_ptr<const FixLink> parent;
  std::shared_ptr<const std::vector<int>> inList;
  int inCount = 0;
  std::shared_ptr<const std::vector<int>> outList;
  int outCount = 0;
  int extra = -1;
  bool extraIn = false;
};

// Every fixing of a node after propagation (explicit and implied; 2 id + 1 for out, 2 id for in), found with the
// first `poolSize` pooled cuts. A child starts from its parent's closure and propagates only its own fixings and
// the cuts pooled since, instead of its whole chain of fixings through every cut again. The live closures' bytes
// are counted in *bytes (the branch-and-bound keeps them under kClosureBudgetBytes).
struct Closure {
  std::vector<int32_t> fixed;
  int poolSize = 0;
  std::shared_ptr<int64_t> bytes;
  int64_t size() const { return int64_t(sizeof(Closure) + fixed.capacity() * sizeof(int32_t)); }
  ~Closure() {
    if (bytes) *bytes -= size();
  }
};

// The children of one branching on (S, C) (C empty for Lawler-Murty): child t < |S| fixes S[0..t) in and S[t]
// out; child |S| + j fixes all of S in, C[0..j) out and C[j] in. S and C hold only members not yet fixed.
struct Branching {
  std::shared_ptr<const FixLink> parent;
  int64_t parentOrder = -1; // the branched node: its relaxation's state starts the children's
  std::shared_ptr<const Closure> parentClosure; // the branched node's fixings after propagation (null: none kept)
  std::shared_ptr<const std::vector<int>> S, C;
  std::vector<std::pair<int64_t, int>> queue; // (lower bound, child index) of the children to make, ascending

  // The fixings of child t.
  std::shared_ptr<const FixLink> child(int t) const {
    auto link = std::make_shared<FixLink>();
    link->parent = parent;
    link->inList = S;
    const int s = int(S->size());
    if (t < s) {
      link->inCount = t;
      link->extra = (*S)[t];
      link->extraIn = false;
    } else {
      link->inCount = s;
      link->outList = C;
      link->outCount = t - s;
      link->extra = (*C)[t - s];
      link->extraIn = true;
    }
    return link;
  }
};

// A pooled cut counted in a node's bound, with 4 x its least breaking cost.
struct BoundCut {
  int cut = -1;
  int64_t cost4 = 0;
};

// A heap entry: either an evaluated node (fix + matching) or a generator of a branching's children from `next`.
struct Node {
  int64_t bound = 0;                     // priority: a lower bound on every valid selection below this entry
  int64_t order = 0;                     // creation order, breaks ties of bound
  int64_t weight = 0;                    // evaluated node: its matching's energy W (fractional: ceil of its value)
  int64_t base4 = 0;                     // evaluated node: 4 x its relaxation's value (the reduced costs' base)
  bool fractional = false;               // evaluated node: `matching` is the support of a fractional optimum
  std::shared_ptr<const FixLink> fix;    // evaluated node: its fixings
  std::shared_ptr<const Closure> closure; // evaluated node: fix after propagation (null: none kept)
  std::vector<int> matching;             // evaluated node: its relaxation solution
  std::vector<int64_t> alt;              // evaluated node: per matching[i], 4 x the least cost of dropping it
  std::vector<BoundCut> boundCuts;       // evaluated node: the violated pooled cuts counted in `bound`
  int64_t boundCuts4 = 0;                // evaluated node: the sum of their cost4
  std::shared_ptr<const Branching> gen;  // generator
  int next = 0;                          // generator: index into gen->queue of the next child to yield
};

// Heap comparator: true when x comes after y (min-heap on (bound, order)).
struct ComesAfter {
  bool operator()(const Node& x, const Node& y) const {
    return x.bound != y.bound ? x.bound > y.bound : x.order > y.order;
  }
};

enum class Stop { None, Cancel, Time, Nodes, Memory };

class BranchAndBound {
public:
  BranchAndBound(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options)
      : problem_(problem), oracle_(oracle), options_(options), control_(options), n_(int(problem.candidates.size())),
        pool_(n_), relaxation_(problem.numPorts, problem.candidates), fixState_(n_, 0), member_(n_, 0),
        altOf_(n_, kInf),
        ofPort_(problem.numPorts), portMark_(problem.numPorts, -1), freeAt_(problem.numPorts, 0),
        inAt_(problem.numPorts, 0) {
    for (int id = 0; id < n_; ++id) {
      ofPort_[problem.candidates[id].a].push_back(id);
      ofPort_[problem.candidates[id].b].push_back(id);
      ++freeAt_[problem.candidates[id].a];
      ++freeAt_[problem.candidates[id].b];
    }
  }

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
  std::vector<char> fixState_;           // per candidate: 0 free, 1 in, 2 out (for the node being handled)
  std::vector<int> touched_;             // candidates with fixState_ != 0
  std::vector<char> member_;             // per candidate: in the selection being looked at
  std::vector<int64_t> rc4_;             // reduced costs x 4 of the last relaxation
  int64_t rcOwner_ = -1;                 // order of the node whose relaxation rc4_ holds
  std::vector<int64_t> altOf_;           // per candidate: its `alt` in the selection being looked at
  std::vector<std::vector<int>> ofPort_; // port -> candidate ids
  std::vector<int64_t> portMark_;        // scratch: ports of the cuts counted in a bound
  std::vector<int> implied_;             // scratch: queue of propagate()
  int propagatedPool_ = 0;               // pooled cuts that the last propagate() used
  std::vector<int> violated_;            // violatedCuts(): the last answer, for the node of order violatedOrder_
  int64_t violatedOrder_ = -1;           // ... and a pool of violatedPool_ cuts
  size_t violatedPool_ = 0;
  int64_t oddGapSum_ = 0, oddGapSamples_ = 0; // integral minus fractional optimum, over the nodes that had both
  std::shared_ptr<int64_t> closureBytes_ = std::make_shared<int64_t>(0); // bytes of the live closures
  std::vector<int> freeAt_, inAt_;       // per port: candidates with fixState_ 0 / 1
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

  int64_t openBytes_ = 0; // bytes of the heap entries (their kept fixings are in closureBytes_)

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
    return options_.memoryLimitMB >= 0 && openBytes_ + *closureBytes_ > (options_.memoryLimitMB << 20);
  }
  // Marks a node's matching in member_ and altOf_; unmark undoes it.
  void mark(const Node& node);
  void unmark(const Node& node);
  // Sets fixState_ from a chain of fixings.
  void loadFixings(const FixLink* link);
  // Adds to fixState_ what the fixings imply: a candidate in puts the others at its ports out; a port left with
  // one usable candidate puts it in; a pooled cut with one member undecided and every other member on its
  // violating side puts that member the other way. Only selections that are no perfect matching or violate a
  // pooled cut are lost. False when no such selection is left (a port with no usable candidate, a violated cut).
  // With `from`, only touched_[from..) and the pooled cuts from `sinceCut` on are new: the fixings before them
  // are a closure already (Closure).
  bool propagate(size_t from = 0, int sinceCut = -1);
  // The fixings now (after a propagate()) as a closure; null when the live closures are over budget.
  std::shared_ptr<const Closure> snapshot();
  // Sets fixState_ from a closure and then the node's own fixings (`own`, not its parents'; may be null); false
  // when they contradict the closure. The own fixings are then the new ones for propagate(touched_ size before).
  bool loadClosure(const Closure& closure, const FixLink* own);
  // Sets fixState_[id] = v for an undecided candidate and queues it for propagate().
  void imply(int id, char v);
  // Sets fixState_[id] = v (from 0, or back to 0) and keeps freeAt_ / inAt_ up to date.
  void setState(int id, char v);
  // Minimum-weight perfect matching under fixState_ (its reduced costs in rc4_); with `mode` AllowFractional it
  // may be the fractional optimum instead (solver_relaxation.h).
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
  // Takes the running slice's report of the searches (merge) and starts the next slice (solver_slices.h).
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

void BranchAndBound::setState(int id, char v) {
  const int a = problem_.candidates[id].a, b = problem_.candidates[id].b;
  const int step = v == 0 ? 1 : -1; // from or to undecided
  const char counted = v == 0 ? fixState_[id] : v;
  freeAt_[a] += step;
  freeAt_[b] += step;
  if (counted == 1) inAt_[a] -= step, inAt_[b] -= step;
  fixState_[id] = v;
}

void BranchAndBound::loadFixings(const FixLink* link) {
  for (int id : touched_) setState(id, 0);
  touched_.clear();
  auto set = [&](int id, char v) {
    QL_ASSERT(fixState_[id] == 0 || fixState_[id] == v, "contradicting fixings of candidate " + std::to_string(id));
    if (fixState_[id] != 0) return;
    touched_.push_back(id);
    setState(id, v);
  };
  for (; link; link = link->parent.get()) {
    for (int i = 0; i < link->inCount; ++i) set((*link->inList)[i], 1);
    for (int i = 0; i < link->outCount; ++i) set((*link->outList)[i], 2);
    if (link->extra >= 0) set(link->extra, link->extraIn ? 1 : 2);
  }
}

void BranchAndBound::imply(int id, char v) {
  setState(id, v);
  touched_.push_back(id);
  implied_.push_back(id);
}

std::shared_ptr<const Closure> BranchAndBound::snapshot() {
  const int64_t size = int64_t(sizeof(Closure) + touched_.size() * sizeof(int32_t));
  if (*closureBytes_ + size > kClosureBudgetBytes) return nullptr;
  auto c = std::make_shared<Closure>();
  c->fixed.reserve(touched_.size());
  for (int id : touched_) c->fixed.push_back(2 * id + (fixState_[id] == 2));
  c->poolSize = propagatedPool_;
  *closureBytes_ += c->size();
  c->bytes = closureBytes_;
  return c;
}

bool BranchAndBound::loadClosure(const Closure& closure, const FixLink* own) {
  for (int id : touched_) setState(id, 0);
  touched_.clear();
  for (int32_t f : closure.fixed) {
    touched_.push_back(f >> 1);
    setState(f >> 1, (f & 1) ? 2 : 1);
  }
  if (!own) return true;
  auto set = [&](int id, char v) {
    if (fixState_[id] != 0) return fixState_[id] == v; // implied the other way: nothing is left below
    touched_.push_back(id);
    setState(id, v);
    return true;
  };
  for (int i = 0; i < own->inCount; ++i)
    if (!set((*own->inList)[i], 1)) return false;
  for (int i = 0; i < own->outCount; ++i)
    if (!set((*own->outList)[i], 2)) return false;
  return own->extra < 0 || set(own->extra, own->extraIn ? 1 : 2);
}

bool BranchAndBound::propagate(size_t from, int sinceCut) {
  propagatedPool_ = int(pool_.cuts().size());
  implied_.assign(touched_.begin() + std::ptrdiff_t(from), touched_.end());
  // 1: the undecided member was put the other way; 0: nothing to do; -1: violated by the fixings.
  auto settleCut = [&](int k) {
    const SelectionCut& cut = pool_.cuts()[k];
    int open = -1, numOpen = 0;
    char way = 0;
    for (int id : cut.S) {
      if (fixState_[id] == 2) return 0;
      if (fixState_[id] == 0 && ++numOpen == 1) open = id, way = 2;
    }
    for (int id : cut.C) {
      if (fixState_[id] == 1) return 0;
      if (fixState_[id] == 0 && ++numOpen == 1) open = id, way = 1;
    }
    if (numOpen == 0) return -1;
    if (numOpen > 1) return 0;
    imply(open, way);
    return 1;
  };
  // False when a port has no usable candidate; puts the only usable one in.
  auto settlePort = [&](int port) {
    if (inAt_[port] > 0) return true;
    if (freeAt_[port] == 0) return false;
    if (freeAt_[port] == 1)
      for (int e : ofPort_[port])
        if (fixState_[e] == 0) {
          imply(e, 1);
          break;
        }
    return true;
  };
  if (sinceCut < 0) {
    for (int k : pool_.tiny())
      if (settleCut(k) < 0) return false;
  } else {
    for (int k = sinceCut; k < propagatedPool_; ++k)
      if (settleCut(k) < 0) return false;
  }
  for (size_t q = 0; q < implied_.size(); ++q) {
    const int id = implied_[q];
    const MatchingEdge& c = problem_.candidates[id];
    if (fixState_[id] == 1) {
      for (int port : {c.a, c.b})
        for (int e : ofPort_[port]) {
          if (e == id) continue;
          if (fixState_[e] == 1) return false; // two candidates in at one port
          if (fixState_[e] == 0) imply(e, 2);
        }
    } else if (!settlePort(c.a) || !settlePort(c.b)) {
      return false;
    }
    // Only a member on the violating side brings a cut closer to forcing its last member.
    for (int k : fixState_[id] == 1 ? pool_.withInS(id) : pool_.withInC(id))
      if (settleCut(k) < 0) return false;
  }
  return true;
}

MatchingResult BranchAndBound::relax(MatchingRelaxation::Mode mode) {
  MatchingResult r = relaxation_.solve(fixState_, &rc4_, mode);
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
    for (int e : ofPort_[u]) {
      if (e == s || rc4_[e] < 0) continue;
      const MatchingEdge& c = problem_.candidates[e];
      if ((c.a == u ? c.b : c.a) == v)
        both = std::min(both, rc4_[e]);
      else
        atU = std::min(atU, rc4_[e]);
    }
    for (int e : ofPort_[v]) {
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
      for (int e : ofPort_[port]) {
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
  // The node's own closure when it is still what fixState_ holds (nothing implied or pooled since); else a new one.
  const bool current = node.closure && node.closure->poolSize == propagatedPool_ &&
                       node.closure->fixed.size() == touched_.size();
  b->parentClosure = current ? node.closure : snapshot();
  auto freeS = std::make_shared<std::vector<int>>();
  auto freeC = std::make_shared<std::vector<int>>();
  for (int s : S)
    if (fixState_[s] != 1) freeS->push_back(s);
  for (int c : C)
    if (fixState_[c] != 2) freeC->push_back(c);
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
    for (int s : cuts[i]->S) cost += fixState_[s] != 1;
    for (int c : cuts[i]->C) cost += fixState_[c] != 2;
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
  // fixState_ holds the node's fixings: its integral optimum now.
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
    if (!loadClosure(*b.parentClosure, link.get())) return false;
    if (!propagate(b.parentClosure->fixed.size(), b.parentClosure->poolSize)) return false;
  } else {
    loadFixings(link.get());
    if (!propagate()) return false;
  }
  relaxation_.startFrom(b.parentOrder);
  MatchingResult r = relax(MatchingRelaxation::Mode::AllowFractional);
  if (!r.feasible || !evaluate(std::move(r), std::move(link), child)) return false;
  child.closure = snapshot();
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

  loadFixings(root.get());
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
  if (propagate()) {
    r = relax(MatchingRelaxation::Mode::AllowFractional);
    if (r.feasible && evaluate(std::move(r), root, rootNode)) {
      rootNode.closure = snapshot();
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
        loadClosure(*node.closure, nullptr);
        feasible = propagate(touched_.size(), node.closure->poolSize);
      } else {
        loadFixings(node.fix.get());
        feasible = propagate();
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
  if (optimal_) {
    result_.status = SolverStatus::Optimal;
    // Ties in ascending order of their candidate ids: the same layouts come out in the same order whichever
    // equal-weight matchings the relaxations happened to return on the way.
    std::sort(result_.ties.begin(), result_.ties.end());
    result_.best = result_.ties.front();
    result_.energy = optimum_;
    result_.gap = 0;
  } else if (stop != Stop::None) {
    result_.status = stop == Stop::Cancel ? SolverStatus::Cancelled : SolverStatus::LimitReached;
    const int64_t least = heap_.front().bound;
    std::string why = stop == Stop::Cancel ? "cancelled"
                      : stop == Stop::Time   ? "time limit of " + secondsText(options_.timeLimitSeconds) + " s reached"
                      : stop == Stop::Memory ? "memory limit of " + std::to_string(options_.memoryLimitMB) +
                                                   " MB for the open nodes reached"
                                             : "node limit of " + std::to_string(options_.nodeLimit) + " reached";
    why += " after " + std::to_string(result_.nodes) + " nodes, least open bound " + JsonWriter::milliText(least);
    if (haveIncumbent_) {
      result_.best = incumbent_;
      result_.energy = incumbentEnergy_;
      result_.ties = {incumbent_};
      result_.gap = incumbentEnergy_ - least;
      why += ", incumbent " + JsonWriter::milliText(incumbentEnergy_);
    } else {
      why += ", no valid selection found";
    }
    result_.failure = why;
  } else if (haveIncumbent_) {
    // Every open node's bound exceeds the incumbent (or none is left): the incumbent is optimal.
    result_.status = SolverStatus::Optimal;
    result_.best = incumbent_;
    result_.energy = incumbentEnergy_;
    result_.ties = {incumbent_};
    result_.gap = 0;
  } else {
    result_.status = SolverStatus::Infeasible;
    result_.failure = "no selection with " + fixingsText(options_) + " is valid (" + std::to_string(result_.nodes) +
                      " nodes, " + std::to_string(result_.validityChecks) + " validity checks)";
  }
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
