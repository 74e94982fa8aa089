#include "algo/solve/problem.h"

#include <algorithm>

#include "algo/core/error.h"

namespace ql {

int64_t selectionEnergy(const LayoutProblem& problem, const std::vector<int>& selection) {
  int64_t e = 0;
  for (int id : selection) e += problem.candidates[id].weight;
  return e;
}

bool isPerfect(const LayoutProblem& problem, const std::vector<int>& selection) {
  std::vector<int> cover(problem.numPorts, 0);
  for (int id : selection) {
    ++cover[problem.candidates[id].a];
    ++cover[problem.candidates[id].b];
  }
  return std::all_of(cover.begin(), cover.end(), [](int c) { return c == 1; });
}

void checkCandidateIds(const std::vector<int>& ids, int n, const std::string& what) {
  for (int id : ids)
    if (id < 0 || id >= n)
      throw InputError(what + ": candidate " + std::to_string(id) + " out of range [0, " + std::to_string(n) + ")");
}

void checkCutIds(const std::vector<SelectionCut>& cuts, int n, const std::string& what) {
  auto inRange = [n](const SmallIds& ids) {
    return std::all_of(ids.begin(), ids.end(), [n](int id) { return id >= 0 && id < n; });
  };
  for (size_t k = 0; k < cuts.size(); ++k)
    if (!inRange(cuts[k].S) || !inRange(cuts[k].C)) {
      // The message is built only for the cut at fault.
      checkCandidateIds(cuts[k].S.toVector(), n, what + " " + std::to_string(k));
      checkCandidateIds(cuts[k].C.toVector(), n, what + " " + std::to_string(k));
    }
}

} // namespace ql
