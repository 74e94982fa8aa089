// The entries of the branch-and-bound's heap (branch_and_bound.cpp): evaluated nodes and the generators that yield
// a branching's children lazily, in the order of their lower bounds.
#pragma once
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "algo/solve/fixing_propagation.h"

namespace ql {
namespace detail {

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

// The children that a branching on (S, C) would give below a node, before it is made: the members not yet
// fixed, each child's lower bound and breaking cost, and how many children would not rise above the node's bound.
struct ChildPlan {
  std::vector<int> freeS, freeC;
  std::vector<std::pair<int64_t, int>> queue; // (lower bound, child index), ascending
  std::vector<int64_t> costs4;                // each child's breaking cost (x 4), ascending
  int flat = 0;                               // children whose lower bound is the node's own
};

// True when branching as x is preferred to branching as y, for the same node: fewer flat children, then fewer
// members not yet fixed, then dearer breaking costs (compared from the least up, a longer list winning a tie).
bool branchesBetter(const ChildPlan& x, const ChildPlan& y);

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
  bool knownValid = false;               // evaluated node: the oracle found `matching` a quad layout
  std::shared_ptr<const FixLink> fix;    // evaluated node: its fixings
  std::shared_ptr<const Closure> closure; // evaluated node: fix after propagation (null: none kept)
  std::vector<int> matching;             // evaluated node: its relaxation solution
  std::vector<int64_t> alt;              // evaluated node: per matching[i], 4 x the least cost of dropping it
  std::vector<BoundCut> boundCuts;       // evaluated node: the violated pooled cuts counted in `bound`
  int64_t boundCuts4 = 0;                // evaluated node: the sum of their cost4
  std::shared_ptr<const Branching> gen;  // generator
  int next = 0;                          // generator: index into gen->queue of the next child to yield
};

// Where an entry stands in the heap: by bound, then by creation order.
struct HeapKey {
  int64_t bound = 0, order = 0;
};
inline HeapKey keyOf(const Node& node) { return {node.bound, node.order}; }
// True when x comes after y.
inline bool comesAfter(const HeapKey& x, const HeapKey& y) {
  return x.bound != y.bound ? x.bound > y.bound : x.order > y.order;
}

// Heap comparator: true when x comes after y (min-heap on (bound, order)).
struct ComesAfter {
  bool operator()(const Node& x, const Node& y) const { return comesAfter(keyOf(x), keyOf(y)); }
};

} // namespace detail
} // namespace ql
