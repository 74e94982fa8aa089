// A mesh of several connected components is laid out one component at a time (ALGORITHM.md 1).
//
// The components share no port and no cut (a candidate, a patch and the faces a cut names all lie in one component),
// so the optimum of the whole mesh is the optimum of each component. Searching them together multiplies their
// trees. Here each component is solved with every other one held at a selection of its own (forced in; the oracle
// ignores their defects), and the results are put together.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "algo/solve/solver.h"

namespace ql {

struct ComponentBlocks {
  int count = 0;                     // components
  std::vector<int> ofCandidate;      // per candidate: its component
  std::vector<int> firstFace;        // per component: its smallest face (for messages)
  std::vector<int> background;       // a selection covering every port (candidate ids), e.g. the base complex
  std::vector<char> backgroundValid; // per component: the background's part there is a quad layout of it
  std::vector<int64_t> weight;       // per candidate: its energy in thousandths
};

// Solves the whole problem once (the caller's solver on the whole mesh) with an oracle that judges only the given
// component, whose candidates are free while the fixings hold the others; the result names candidates only.
using WholeSolve = std::function<SolverResult(const SolverOptions&, int component)>;

// Solves component by component with `solve`, the fewest candidates first, then once more for those not proved optimal
// while a time or node limit leaves room. A limit is shared out: each component gets what is left divided by the
// components still to come. The result reads as one solve of the whole mesh:
// - best is the union of the components' best parts (empty while one component has no valid part), energy its
//   energy, gap the sum of their gaps;
// - ties are the up to maxTies least (as ascending id lists) unions of the components' ties;
// - the counters are sums, the cut pool the union, the steps each component's in turn (whole selections);
// - status: Infeasible when one component is (no best then), Cancelled when a component's search was (best is
//   the layout so far, the components after it keep their background part), LimitReached when one is not proved,
//   else Optimal; failure names the component ("component 2 of 3 (face 120): ...").
// The user's fixings and initial cuts go to the component their candidates lie in. Progress reports count all
// nodes so far; their bound and incumbent are those of the whole selection with the other components held.
SolverResult solveByComponents(const ComponentBlocks& blocks, const SolverOptions& options, const WholeSolve& solve);

} // namespace ql
