// The fixings of one branch-and-bound node and what they imply (ALGORITHM.md 7: a node is a set of fixings).
// Per candidate a state (free, in, out) with, per port, how many candidates are still free or in; propagation
// adds what the fixings and the pooled cuts force; a closure keeps the result for a node's children.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "algo/solve/problem.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {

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
// are counted in *bytes (FixingPropagation keeps them under its budget); a closure may die on any thread.
struct Closure {
  std::vector<int32_t> fixed;
  int poolSize = 0;
  std::shared_ptr<std::atomic<int64_t>> bytes;
  int64_t size() const { return int64_t(sizeof(Closure) + fixed.capacity() * sizeof(int32_t)); }
  ~Closure() {
    if (bytes) *bytes -= size();
  }
};

class FixingPropagation {
public:
  // The live closures are kept under `closureBudgetBytes` (snapshot() returns null beyond it); `closureBytes`
  // counts them, and may be shared by the propagations of several threads.
  FixingPropagation(const LayoutProblem& problem, const CutPool& pool, int64_t closureBudgetBytes,
                    std::shared_ptr<std::atomic<int64_t>> closureBytes);

  // Per candidate: 0 free, 1 in, 2 out (for the node being handled).
  const std::vector<char>& state() const { return state_; }
  char operator[](int id) const { return state_[id]; }
  // Candidates with a state other than free.
  size_t fixedCount() const { return touched_.size(); }
  // Pooled cuts that the last propagate() used.
  int propagatedPool() const { return propagatedPool_; }
  // The candidates at a port.
  const std::vector<int>& ofPort(int port) const { return ofPort_[port]; }
  // Bytes of the live closures.
  int64_t closureBytes() const { return closureBytes_->load(); }
  // From now on snapshot() decides by `liveBytes` (the live closures' bytes when a batch of nodes started) plus
  // the closures it made since, not by the shared count, which other threads change meanwhile.
  void startItem(int64_t liveBytes) {
    gateBase_ = liveBytes;
    gateOwn_ = 0;
  }

  // Sets the state from a chain of fixings.
  void loadFixings(const FixLink* link);
  // Adds to the state what the fixings imply: a candidate in puts the others at its ports out; a port left with
  // one usable candidate puts it in; a pooled cut with one member undecided and every other member on its
  // violating side puts that member the other way. Only selections that are no perfect matching or violate a
  // pooled cut are lost. False when no such selection is left (a port with no usable candidate, a violated cut).
  // With `from`, only the fixings from the from-th on and the pooled cuts from `sinceCut` on are new: the fixings before them
  // are a closure already (Closure).
  bool propagate(size_t from = 0, int sinceCut = -1);
  // The fixings now (after a propagate()) as a closure; null when the live closures are over budget.
  std::shared_ptr<const Closure> snapshot();
  // Sets the state from a closure and then the node's own fixings (`own`, not its parents'; may be null); false
  // when they contradict the closure. The own fixings are then the new ones for propagate(fixedCount() before).
  bool loadClosure(const Closure& closure, const FixLink* own);

private:
  // Sets state[id] = v for an undecided candidate and queues it for propagate().
  void imply(int id, char v);
  // Sets state[id] = v (from 0, or back to 0) and keeps freeAt_ / inAt_ up to date.
  void setState(int id, char v);

  const LayoutProblem& problem_;
  const CutPool& pool_;
  const int64_t closureBudgetBytes_;
  std::vector<char> state_;
  std::vector<int> touched_;             // candidates with a state other than free
  std::vector<std::vector<int>> ofPort_; // port -> candidate ids
  std::vector<int> implied_;             // scratch: queue of propagate()
  int propagatedPool_ = 0;
  std::shared_ptr<std::atomic<int64_t>> closureBytes_; // bytes of the live closures
  int64_t gateBase_ = -1, gateOwn_ = 0;                 // startItem(); gateBase_ < 0: decide by closureBytes_
  std::vector<int> freeAt_, inAt_;       // per port: candidates with state 0 / 1
};

} // namespace detail
} // namespace ql
