#include "algo/solve/problem.h"

#include <algorithm>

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

} // namespace ql
