#include "algo/solve/fixing_propagation.h"

#include <string>
#include <utility>

#include "algo/core/error.h"

namespace ql {
namespace detail {

FixingPropagation::FixingPropagation(const LayoutProblem& problem, const CutPool& pool, int64_t closureBudgetBytes,
                                     std::shared_ptr<std::atomic<int64_t>> closureBytes)
    : problem_(problem), pool_(pool), closureBudgetBytes_(closureBudgetBytes), state_(problem.candidates.size(), 0),
      ofPort_(problem.numPorts), closureBytes_(std::move(closureBytes)), freeAt_(problem.numPorts, 0),
      inAt_(problem.numPorts, 0) {
  for (int id = 0; id < int(problem.candidates.size()); ++id) {
    ofPort_[problem.candidates[id].a].push_back(id);
    ofPort_[problem.candidates[id].b].push_back(id);
    ++freeAt_[problem.candidates[id].a];
    ++freeAt_[problem.candidates[id].b];
  }
}

void FixingPropagation::setState(int id, char v) {
  const int a = problem_.candidates[id].a, b = problem_.candidates[id].b;
  const int step = v == 0 ? 1 : -1; // from or to undecided
  const char counted = v == 0 ? state_[id] : v;
  freeAt_[a] += step;
  freeAt_[b] += step;
  if (counted == 1) inAt_[a] -= step, inAt_[b] -= step;
  state_[id] = v;
}

void FixingPropagation::loadFixings(const FixLink* link) {
  for (int id : touched_) setState(id, 0);
  touched_.clear();
  auto set = [&](int id, char v) {
    QL_ASSERT(state_[id] == 0 || state_[id] == v, "contradicting fixings of candidate " + std::to_string(id));
    if (state_[id] != 0) return;
    touched_.push_back(id);
    setState(id, v);
  };
  for (; link; link = link->parent.get()) {
    for (int i = 0; i < link->inCount; ++i) set((*link->inList)[i], 1);
    for (int i = 0; i < link->outCount; ++i) set((*link->outList)[i], 2);
    if (link->extra >= 0) set(link->extra, link->extraIn ? 1 : 2);
  }
}

void FixingPropagation::imply(int id, char v) {
  setState(id, v);
  touched_.push_back(id);
  implied_.push_back(id);
}

std::shared_ptr<const Closure> FixingPropagation::snapshot() {
  const int64_t size = int64_t(sizeof(Closure) + touched_.size() * sizeof(int32_t));
  const int64_t live = gateBase_ >= 0 ? gateBase_ + gateOwn_ : closureBytes_->load();
  if (live + size > closureBudgetBytes_) return nullptr;
  auto c = std::make_shared<Closure>();
  c->fixed.reserve(touched_.size());
  for (int id : touched_) c->fixed.push_back(2 * id + (state_[id] == 2));
  c->poolSize = propagatedPool_;
  *closureBytes_ += c->size();
  gateOwn_ += c->size();
  c->bytes = closureBytes_;
  return c;
}

bool FixingPropagation::loadClosure(const Closure& closure, const FixLink* own) {
  for (int id : touched_) setState(id, 0);
  touched_.clear();
  for (int32_t f : closure.fixed) {
    touched_.push_back(f >> 1);
    setState(f >> 1, (f & 1) ? 2 : 1);
  }
  if (!own) return true;
  auto set = [&](int id, char v) {
    if (state_[id] != 0) return state_[id] == v; // implied the other way: nothing is left below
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

bool FixingPropagation::propagate(size_t from, int sinceCut) {
  propagatedPool_ = int(pool_.cuts().size());
  implied_.assign(touched_.begin() + std::ptrdiff_t(from), touched_.end());
  // 1: the undecided member was put the other way; 0: nothing to do; -1: violated by the fixings.
  auto settleCut = [&](int k) {
    const SelectionCut& cut = pool_.cuts()[k];
    int open = -1, numOpen = 0;
    char way = 0;
    for (int id : cut.S) {
      if (state_[id] == 2) return 0;
      if (state_[id] == 0 && ++numOpen == 1) open = id, way = 2;
    }
    for (int id : cut.C) {
      if (state_[id] == 1) return 0;
      if (state_[id] == 0 && ++numOpen == 1) open = id, way = 1;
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
        if (state_[e] == 0) {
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
    if (state_[id] == 1) {
      for (int port : {c.a, c.b})
        for (int e : ofPort_[port]) {
          if (e == id) continue;
          if (state_[e] == 1) return false; // two candidates in at one port
          if (state_[e] == 0) imply(e, 2);
        }
    } else if (!settlePort(c.a) || !settlePort(c.b)) {
      return false;
    }
    // Only a member on the violating side brings a cut closer to forcing its last member.
    for (int k : state_[id] == 1 ? pool_.withInS(id) : pool_.withInC(id))
      if (settleCut(k) < 0) return false;
  }
  return true;
}

} // namespace detail
} // namespace ql
