// NodeWorker: the evaluation of one open heap entry of the branch-and-bound (bnb_worker.h). The bounds, the
// fractional nodes and the branchings are described at the top of branch_and_bound.cpp.
#include "algo/solve/bnb_worker.h"

#include <algorithm>
#include <string>

#include "algo/core/error.h"

namespace ql {
namespace detail {
namespace {

constexpr int64_t kInf = INT64_MAX / 4;

// ceil(x / 4): reduced costs are scaled by 4.
int64_t quarterUp(int64_t x) { return x >= 0 ? (x + 3) / 4 : -(-x / 4); }

} // namespace

Node makeGenerator(std::shared_ptr<Branching> b, int64_t order) {
  Node gen;
  if (!b || b->queue.empty()) return gen; // every matching of the node violates the cut: nothing is left
  gen.bound = b->queue.front().first;
  gen.order = order;
  gen.gen = std::move(b);
  return gen;
}

NodeWorker::NodeWorker(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options,
                       const CutPool& pool, std::shared_ptr<std::atomic<int64_t>> closureBytes,
                       int64_t closureBudgetBytes)
    : problem_(problem), oracle_(oracle), options_(options), pool_(pool), n_(int(problem.candidates.size())),
      relaxation_(problem.numPorts, problem.candidates),
      fix_(problem, pool, closureBudgetBytes, std::move(closureBytes)), member_(n_, 0), altOf_(n_, kInf),
      portMark_(problem.numPorts, -1) {}

int64_t NodeWorker::scratchBytes(const LayoutProblem& problem) {
  // Per candidate: its state, mark, reduced cost, alt, both ports' lists, the warm matching's two arcs and LEMON's
  // edge with its maps; per port: counts, marks, the warm matching's arrays and LEMON's node.
  const int64_t perCandidate = 1 + 1 + 8 + 8 + 2 * 4 + 2 * (4 + 4 + 8) + 64;
  const int64_t perPort = 4 * 3 + 8 + 24 + 10 * 8 + 64;
  return int64_t(sizeof(NodeWorker)) + perCandidate * int64_t(problem.candidates.size()) +
         perPort * int64_t(problem.numPorts);
}

int64_t NodeWorker::takeOrder() {
  QL_ASSERT(nextOrder_ < lastOrder_, "an entry made more heap entries than it has orders for");
  return nextOrder_++;
}

void NodeWorker::mark(const Node& node) {
  for (size_t i = 0; i < node.matching.size(); ++i) {
    member_[node.matching[i]] = 1;
    altOf_[node.matching[i]] = node.alt[i];
  }
}

void NodeWorker::unmark(const Node& node) {
  for (int id : node.matching) {
    member_[id] = 0;
    altOf_[id] = kInf;
  }
}

MatchingResult NodeWorker::relax(MatchingRelaxation::Mode mode) {
  MatchingResult r = relaxation_.solve(fix_.state(), &rc4_, mode);
  ++out_->relaxations;
  rcOwner_ = -1;
  return r;
}

const std::vector<int>& NodeWorker::violatedCuts(const Node& node) {
  if (violatedOrder_ != node.order) {
    violated_ = pool_.violated(node.matching, member_);
    violatedOrder_ = node.order;
  }
  return violated_;
}

bool NodeWorker::comesLater(const Node& node) const {
  const TreeView& v = *view_;
  const bool afterFront = v.hasFront && comesAfter(keyOf(node), v.front);
  return afterFront || (regenerated_ && ComesAfter()(node, *regenerated_)) || (v.optimal && node.bound > v.optimum) ||
         (!v.optimal && v.haveIncumbent && node.bound > v.incumbentEnergy);
}

Node NodeWorker::generator(std::shared_ptr<Branching> b) {
  if (!b || b->queue.empty()) return Node();
  return makeGenerator(std::move(b), takeOrder());
}

void NodeWorker::record(SolverStep step) {
  if (options_.recordSteps) out_->steps.push_back(std::move(step));
}

void NodeWorker::startEntry(EntryOutcome& out, const TreeView& view, int64_t nextOrder, int64_t firstOrder) {
  view_ = &view;
  out_ = &out;
  nextOrder_ = nextOrder;
  lastOrder_ = firstOrder + kOrdersPerEntry;
  regenerated_ = nullptr;
  violatedOrder_ = -1; // the pool may have grown since this worker last saw the node
  rcOwner_ = -1;
  fix_.startItem(view.liveClosureBytes);
}

bool NodeWorker::loadFixingsOf(const Node& node) {
  if (node.closure) {
    fix_.loadClosure(*node.closure, nullptr);
    return fix_.propagate(fix_.fixedCount(), node.closure->poolSize);
  }
  fix_.loadFixings(node.fix.get());
  return fix_.propagate();
}

SolverStep NodeWorker::stepOf(const Node& node) const {
  SolverStep step;
  step.bound = node.weight;
  if (options_.recordSteps) step.selection = node.matching;
  step.fractional = node.fractional;
  return step;
}

EntryOutcome NodeWorker::evaluateEntry(Node entry, const TreeView& view, int64_t firstOrder) {
  EntryOutcome out;
  out.pushes.reserve(3); // regenerated_ points into it
  startEntry(out, view, firstOrder, firstOrder);
  Node ready; // an evaluated node to examine now
  if (entry.gen) {
    // Yield the generator's next child and evaluate it; the generator goes back with its next child first.
    Node child;
    const bool feasible = nextChild(entry, child);
    if (entry.next < int(entry.gen->queue.size())) {
      out.pushes.push_back(std::move(entry));
      regenerated_ = &out.pushes.back();
    }
    if (!feasible) {
      out.counted = true;
      return out;
    }
    if (comesLater(child)) {
      out.pushes.push_back(std::move(child));
      return out;
    }
    ready = std::move(child);
  } else {
    // Cuts pooled since the node was evaluated may leave nothing below it.
    if (!loadFixingsOf(entry)) {
      out.counted = true;
      return out;
    }
    ready = std::move(entry);
  }
  out.counted = true;
  if (!settleFractional(ready)) return out;
  out.examinedEntry = true;
  Node gen = generator(examine(ready));
  if (out.needsOracle) {
    // Kept for checkByOracle: the node, the orders left, and its relaxation's reduced costs when they are its own.
    out.rcFresh = rcOwner_ == ready.order;
    if (out.rcFresh) out.rc4 = rc4_;
    out.nextOrder = nextOrder_;
    out.examined = std::move(ready);
    return out;
  }
  if (out.valid) { // known valid: its node came back to the heap
    out.examined = std::move(ready);
    out.tieGenerator = std::move(gen);
  } else if (gen.gen) {
    out.pushes.push_back(std::move(gen));
  }
  return out;
}

void NodeWorker::checkByOracle(EntryOutcome& out, const TreeView& view, int64_t firstOrder) {
  QL_ASSERT(out.needsOracle, "checkByOracle: the entry does not wait for the oracle");
  out.needsOracle = false;
  startEntry(out, view, out.nextOrder, firstOrder);
  // The node's fixings as its evaluation left them (the pool has not changed since), and its reduced costs.
  Node& node = out.examined;
  loadFixingsOf(node);
  if (out.rcFresh) {
    rc4_ = std::move(out.rc4);
    rcOwner_ = node.order;
  }
  Node gen = generator(examineByOracle(node));
  if (out.valid) {
    out.tieGenerator = std::move(gen);
  } else {
    if (gen.gen) out.pushes.push_back(std::move(gen));
    out.examined = Node();
  }
}

bool NodeWorker::evaluateRoot(std::shared_ptr<const FixLink> root, int64_t order, Node& node, EntryOutcome& out,
                              bool& infeasibleRoot) {
  out_ = &out;
  nextOrder_ = order;
  lastOrder_ = order + 1;
  infeasibleRoot = false;
  fix_.loadFixings(root.get());
  MatchingResult r = relax(MatchingRelaxation::Mode::Warm);
  if (!r.feasible) {
    infeasibleRoot = true;
    return false;
  }
  // What the fixings and the pooled cuts imply, then the root relaxation under it.
  if (!fix_.propagate()) return false;
  r = relax(MatchingRelaxation::Mode::AllowFractional);
  if (!r.feasible || !evaluate(std::move(r), root, node)) return false;
  node.closure = fix_.snapshot();
  return true;
}

bool NodeWorker::evaluate(MatchingResult r, std::shared_ptr<const FixLink> fix, Node& node, bool again) {
  const int64_t order = node.order;
  std::shared_ptr<const Closure> closure = std::move(node.closure);
  violatedOrder_ = -1; // `again` keeps the order with a new matching
  node = Node();
  node.weight = r.weight;
  node.fractional = r.fractional;
  node.base4 = r.fractional ? r.weight4 : 4 * r.weight;
  node.order = again ? order : takeOrder();
  if (again) node.closure = std::move(closure);
  node.fix = std::move(fix);
  node.matching = std::move(r.edges);
  node.alt.resize(node.matching.size());
  rcOwner_ = node.order;
  if (!again) out_->states.emplace_back(node.order, relaxation_.state()); // its children's start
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

void NodeWorker::planChildren(const Node& node, const SmallIds& S, const SmallIds& C, int poolIndex,
                              ChildPlan& out) const {
  out.freeS.clear();
  out.freeC.clear();
  out.queue.clear();
  out.costs4.clear();
  for (int s : S)
    if (fix_[s] != 1) out.freeS.push_back(s);
  for (int c : C)
    if (fix_[c] != 2) out.freeC.push_back(c);
  // Lower bounds of the children: the node's own bound, or better W + the child's breaking cost + the costs of
  // the node's other bound cuts (when this cut is one of them, the others lie apart from it).
  int64_t others4 = 0;
  for (const BoundCut& bc : node.boundCuts)
    if (bc.cut == poolIndex) others4 = node.boundCuts4 - bc.cost4;
  const bool fresh = rcOwner_ == node.order;
  auto lowerBound = [&](int64_t cost4) { return std::max(node.bound, quarterUp(node.base4 + others4 + cost4)); };
  for (int t = 0; t < int(out.freeS.size()); ++t) {
    const int64_t alt = altOf_[out.freeS[t]];
    if (alt >= kInf) continue; // the member's ends cannot be covered otherwise: no matching
    out.queue.emplace_back(lowerBound(alt), t);
    out.costs4.push_back(alt);
  }
  for (int j = 0; j < int(out.freeC.size()); ++j) {
    const int64_t rc = fresh ? rc4_[out.freeC[j]] : 0;
    if (rc < 0) continue; // unusable under the fixings
    out.queue.emplace_back(lowerBound(rc), int(out.freeS.size()) + j);
    out.costs4.push_back(rc);
  }
  std::sort(out.queue.begin(), out.queue.end());
  std::sort(out.costs4.begin(), out.costs4.end());
  out.flat = 0;
  for (const auto& [bound, child] : out.queue) out.flat += bound <= node.bound;
}

bool branchesBetter(const ChildPlan& x, const ChildPlan& y) {
  if (x.flat != y.flat) return x.flat < y.flat;
  const size_t xMembers = x.freeS.size() + x.freeC.size(), yMembers = y.freeS.size() + y.freeC.size();
  if (xMembers != yMembers) return xMembers < yMembers;
  return x.costs4 > y.costs4;
}

std::shared_ptr<Branching> NodeWorker::plan(const Node& node, ChildPlan& children) {
  auto b = std::make_shared<Branching>();
  b->parent = node.fix;
  b->parentOrder = node.order;
  // The node's own closure when it is still what fix_ holds (nothing implied or pooled since); else a new one.
  const bool current = node.closure && node.closure->poolSize == fix_.propagatedPool() &&
                       node.closure->fixed.size() == fix_.fixedCount();
  b->parentClosure = current ? node.closure : fix_.snapshot();
  b->queue = std::move(children.queue);
  b->S = std::make_shared<const std::vector<int>>(std::move(children.freeS));
  b->C = std::make_shared<const std::vector<int>>(std::move(children.freeC));
  return b;
}

std::shared_ptr<Branching> NodeWorker::branchOnBest(const Node& node,
                                                        const std::vector<const SelectionCut*>& cuts,
                                                        const std::vector<int>& poolIndex) {
  ChildPlan best, trial;
  for (size_t i = 0; i < cuts.size(); ++i) {
    planChildren(node, cuts[i]->S, cuts[i]->C, poolIndex[i], i == 0 ? best : trial);
    if (i > 0 && branchesBetter(trial, best)) std::swap(best, trial);
  }
  return plan(node, best);
}

std::shared_ptr<Branching> NodeWorker::branchOnSelection(const Node& node,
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
  ChildPlan children;
  planChildren(node, ordered, {}, -1, children);
  return plan(node, children);
}

bool NodeWorker::settleFractional(Node& node) {
  if (!node.fractional) return true;
  // A pooled cut that the support violates is branched on as for a matching: every child excludes the fractional
  // optimum. Near the energy sought (within twice the mean gap between the integral and the fractional optimum
  // seen so far), the integral bound is computed as well: it may settle the node outright.
  mark(node);
  const bool rejected = !violatedCuts(node).empty();
  unmark(node);
  const int64_t sought = view_->optimal ? view_->optimum : view_->haveIncumbent ? view_->incumbentEnergy : kInf;
  const int64_t gapSum = view_->oddGapSum, gapSamples = view_->oddGapSamples;
  const bool near = gapSamples > 0 && node.bound + 2 * gapSum / gapSamples >= sought;
  if (rejected && !near) return true;
  // fix_ holds the node's fixings: its integral optimum now.
  const int64_t before = node.bound; // stays valid: it may hold its generator's bound
  MatchingResult r = relax(MatchingRelaxation::Mode::Integral);
  const int64_t base4 = node.base4;
  if (!r.feasible || !evaluate(std::move(r), node.fix, node, true)) return false;
  out_->oddGapSum += quarterUp(node.base4 - base4);
  ++out_->oddGapSamples;
  node.bound = std::max(node.bound, before);
  if (comesLater(node)) {
    out_->pushes.push_back(std::move(node));
    return false;
  }
  return true;
}

std::shared_ptr<Branching> NodeWorker::examine(const Node& node) {
  const MarkScope marked(*this, node);
  SolverStep step = stepOf(node);

  // A layout that the oracle has seen before (its node came back to the heap) is not asked about again.
  if (node.knownValid) {
    step.valid = true;
    record(std::move(step));
    out_->valid = true;
    return branchOnSelection(node, {});
  }
  // A pooled cut rejects the matching without asking the oracle.
  const std::vector<int>& violated = violatedCuts(node);
  if (!violated.empty()) {
    std::vector<const SelectionCut*> cuts;
    for (int k : violated) cuts.push_back(&pool_.cuts()[k]);
    step.fromPool = true;
    step.cuts = {pool_.cuts()[violated.front()]};
    record(std::move(step));
    return branchOnBest(node, cuts, violated);
  }

  // The oracle is asked in a second step (checkByOracle), for one entry of the batch.
  out_->needsOracle = true;
  return nullptr;
}

std::shared_ptr<Branching> NodeWorker::examineByOracle(const Node& node) {
  const MarkScope marked(*this, node);
  SolverStep step = stepOf(node);
  QL_ASSERT(!node.fractional, "the oracle asked about a fractional relaxation");
  SelectionCheck check = oracle_(node.matching);
  ++out_->validityChecks;
  step.valid = check.valid;
  step.cuts = check.cuts;
  record(std::move(step));

  if (check.valid) {
    QL_ASSERT(node.bound == node.weight, "a valid selection violates a pooled cut");
    out_->valid = true; // the tree decides whether it is the optimum, a tie or an incumbent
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
    out_->cuts.push_back(cut);
    normalized.push_back(std::move(cut));
  }
  std::vector<const SelectionCut*> cuts;
  for (const SelectionCut& cut : normalized)
    if (violates(cut, member_)) cuts.push_back(&cut);
  if (!cuts.empty()) return branchOnBest(node, cuts, std::vector<int>(cuts.size(), -1));
  return branchOnSelection(node, normalized);
}

bool NodeWorker::nextChild(Node& gen, Node& child) {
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
  const WarmState* start = view_->states->find(b.parentOrder);
  relaxation_.startFrom(start ? *start : *view_->rootState);
  MatchingResult r = relax(MatchingRelaxation::Mode::AllowFractional);
  if (!r.feasible || !evaluate(std::move(r), std::move(link), child)) return false;
  child.closure = fix_.snapshot();
  // The child's valid selections also lie below the generator: its bound is at least the generator's.
  child.bound = std::max(child.bound, lowerBound);
  return true;
}



} // namespace detail
} // namespace ql
