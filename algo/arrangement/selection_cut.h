// The cuts of ALGORITHM.md 7.1 as the arrangement finds them and the solver adds them: the language that the
// quad-layout test and the integer program share.
#pragma once
#include <vector>

#include "algo/core/small_ids.h"

namespace ql {

// sum_{i in S} delta_i - sum_{j in C} delta_j <= |S| - 1 : no valid selection holds all of S and none of C.
struct SelectionCut {
  SmallIds S; // candidate ids, ascending
  SmallIds C; // candidate ids, ascending (empty for overlap pairs and bad disk faces)
  bool operator==(const SelectionCut& o) const { return S == o.S && C == o.C; }
};

// What the oracle says of one selection (a perfect matching: candidate ids ascending).
struct SelectionCheck {
  bool valid = false;              // the selection is a quad layout
  std::vector<SelectionCut> cuts;  // when invalid: cuts that this selection violates (may be empty: then the
                                   // solver excludes exactly this selection, the no-good of Eqn. 4)
};

} // namespace ql
