// writeLp: the binary program (Eqn. 5, fixings, cuts) in CPLEX LP format, as `glpsol --lp` reads it.
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "algo/core/error.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace {

// Writes a linear form "c1 x1 + c2 x2 ..." with at most a few terms per line (LP readers limit line length);
// coefficients of magnitude 1 are written only when `allCoefficients`.
void writeTerms(std::ostream& out, const std::vector<std::pair<int64_t, std::string>>& terms,
                bool allCoefficients = false) {
  for (size_t i = 0; i < terms.size(); ++i) {
    int64_t c = terms[i].first;
    if (i > 0 && i % 8 == 0) out << "\n   ";
    if (i == 0)
      out << (c < 0 ? "- " : "");
    else
      out << (c < 0 ? " - " : " + ");
    int64_t a = c < 0 ? -c : c;
    if (a != 1 || allCoefficients) out << a << ' ';
    out << terms[i].second;
  }
}

std::string var(int id) { return "x" + std::to_string(id); }

} // namespace

void writeLp(std::ostream& out, const LayoutProblem& problem, const std::vector<SelectionCut>& cuts,
             const std::vector<int>& forceIn, const std::vector<int>& forceOut) {
  SolverOptions check;
  check.forceIn = forceIn;
  check.forceOut = forceOut;
  detail::validateInput(problem, check);
  const int n = int(problem.candidates.size());
  checkCutIds(cuts, n, "initial cut"); // as validateInput would (the cuts are not copied into the options)
  // A zero-coefficient term stands in for an empty form (a port no candidate touches); with no candidates at
  // all it uses a placeholder variable fixed at 0.
  const std::string none = n > 0 ? var(0) : "unused";

  out << "\\ quadlayout binary program: " << problem.numPorts << " ports, " << n << " candidates, " << cuts.size()
      << " cuts\n";
  out << "Minimize\n obj: ";
  std::vector<std::pair<int64_t, std::string>> terms;
  for (int id = 0; id < n; ++id) terms.emplace_back(problem.candidates[id].weight, var(id));
  if (terms.empty()) terms.emplace_back(0, none);
  writeTerms(out, terms, true); // zero coefficients too: they declare the variable
  out << "\nSubject To\n";

  std::vector<std::vector<int>> ofPort(problem.numPorts);
  for (int id = 0; id < n; ++id) {
    ofPort[problem.candidates[id].a].push_back(id);
    ofPort[problem.candidates[id].b].push_back(id);
  }
  for (int p = 0; p < problem.numPorts; ++p) {
    out << " p" << p << ": ";
    if (ofPort[p].empty()) {
      out << "0 " << none;
    } else {
      terms.clear();
      for (int id : ofPort[p]) terms.emplace_back(1, var(id));
      writeTerms(out, terms);
    }
    out << " = 1\n";
  }
  SelectionCut cut; // each cut normalized in turn (the buffers are kept)
  for (size_t k = 0; k < cuts.size(); ++k) {
    cut.S.assign(cuts[k].S.begin(), cuts[k].S.end());
    cut.C.assign(cuts[k].C.begin(), cuts[k].C.end());
    detail::normalizeCut(cut);
    terms.clear();
    for (int s : cut.S) terms.emplace_back(1, var(s));
    for (int c : cut.C) terms.emplace_back(-1, var(c));
    out << " c" << k << ": ";
    if (terms.empty())
      out << "0 " << none;
    else
      writeTerms(out, terms);
    out << " <= " << int64_t(cut.S.size()) - 1 << "\n";
  }
  // A candidate both forced in and out: the bound says 0, an extra row says 1 (infeasible, as it should be).
  std::vector<char> fix(n, 0);
  for (int id : forceIn) fix[id] |= 1;
  for (int id : forceOut) fix[id] |= 2;
  for (int id = 0; id < n; ++id)
    if (fix[id] == 3) out << " f" << id << ": " << var(id) << " = 1\n";

  out << "Bounds\n";
  for (int id = 0; id < n; ++id)
    if (fix[id]) out << " " << var(id) << " = " << (fix[id] == 1 ? 1 : 0) << "\n";
  if (n == 0) out << " unused = 0\n";
  out << "Binary\n";
  int written = 0;
  for (int id = 0; id < n; ++id) {
    if (fix[id]) continue; // fixed variables keep their bound (a binary declaration would reset it)
    out << (written % 10 == 0 ? (written ? "\n " : " ") : " ") << var(id);
    ++written;
  }
  if (written) out << "\n";
  out << "End\n";
}

} // namespace ql
