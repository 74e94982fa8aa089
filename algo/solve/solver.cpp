// solveLayout: input checks, dispatch to the two solvers, and the helpers they share.
#include "algo/solve/solver.h"

#include <algorithm>
#include <cstdio>

#include "algo/core/decimal.h"
#include "algo/core/error.h"
#include "algo/solve/solver_internal.h"

namespace ql {

const char* toString(SolverMethod m) {
  switch (m) {
  case SolverMethod::BranchAndBound: return "bnb";
  case SolverMethod::GlpkNoGood: return "glpk-nogood";
  }
  return "?";
}

const char* toString(SolverStatus s) {
  switch (s) {
  case SolverStatus::Optimal: return "optimal";
  case SolverStatus::LimitReached: return "limit";
  case SolverStatus::Cancelled: return "cancelled";
  case SolverStatus::Infeasible: return "infeasible";
  }
  return "?";
}

namespace detail {

void validateInput(const LayoutProblem& problem, const SolverOptions& options) {
  const int n = int(problem.candidates.size());
  if (problem.numPorts < 0) throw InputError("problem: negative port count " + std::to_string(problem.numPorts));
  for (int i = 0; i < n; ++i) {
    const MatchingEdge& c = problem.candidates[i];
    for (int p : {c.a, c.b})
      if (p < 0 || p >= problem.numPorts)
        throw InputError("candidate " + std::to_string(i) + ": port " + std::to_string(p) + " out of range [0, " +
                         std::to_string(problem.numPorts) + ")");
    if (c.a == c.b) throw InputError("candidate " + std::to_string(i) + ": both ends are port " + std::to_string(c.a));
  }
  if (options.memoryLimitMB < -1 || options.memoryLimitMB > (int64_t(1) << 40))
    throw InputError("memoryLimitMB: " + std::to_string(options.memoryLimitMB) + " is not -1 (none) or in [0, 2^40]");
  checkCandidateIds(options.forceIn, n, "forceIn");
  checkCandidateIds(options.forceOut, n, "forceOut");
  checkCutIds(options.initialCuts, n, "initial cut");
  checkCandidateIds(options.incumbent, n, "incumbent");
  if (!options.incumbent.empty() && !isPerfect(problem, options.incumbent))
    throw InputError("incumbent: not a perfect matching of the " + std::to_string(problem.numPorts) + " ports");
  if (options.maxTies < 1) throw InputError("maxTies: " + std::to_string(options.maxTies) + " is below 1");
  if (options.searchEscalations < -1 || options.searchEscalations > kMaxSearchEscalations)
    throw InputError("searchEscalations: " + std::to_string(options.searchEscalations) +
                     " is not -1 (the family's choice) or in [0, " + std::to_string(kMaxSearchEscalations) + "]");
}

bool normalizeCut(SelectionCut& cut) {
  for (auto* v : {&cut.S, &cut.C}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  for (int s : cut.S)
    if (std::binary_search(cut.C.begin(), cut.C.end(), s)) return false;
  return true;
}

std::string secondsText(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", seconds);
  return buf;
}

std::string idList(const std::vector<int>& ids) {
  std::string s = "{";
  for (size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  return s + "}";
}

std::string fixingsText(const SolverOptions& options) {
  return "forceIn " + idList(options.forceIn) + " and forceOut " + idList(options.forceOut);
}

bool respectsFixings(const std::vector<int>& selection, const SolverOptions& options) {
  std::vector<int> sorted = selection;
  std::sort(sorted.begin(), sorted.end());
  for (int id : options.forceIn)
    if (!std::binary_search(sorted.begin(), sorted.end(), id)) return false;
  for (int id : options.forceOut)
    if (std::binary_search(sorted.begin(), sorted.end(), id)) return false;
  return true;
}

int CutPool::add(SelectionCut cut) {
  if (!normalizeCut(cut)) return -1;
  const uint32_t hash = CutIndex::hashOf(cut);
  return addNormalized(std::move(cut), hash);
}

int CutPool::addNormalized(SelectionCut&& cut, uint32_t hash) {
  if (index_.find(cut, hash, cuts_) >= 0) return -1;
  const int k = int(cuts_.size());
  if (cut.S.empty())
    emptyS_.push_back(k);
  else
    bySFirst_[cut.S.front()].push_back({cut.S.size() > 1 ? cut.S[1] : -1, k});
  for (int id : cut.S) inS_[id].push_back(k);
  for (int id : cut.C) inC_[id].push_back(k);
  if (cut.S.size() + cut.C.size() <= 1) tiny_.push_back(k);
  cuts_.push_back(std::move(cut));
  index_.insert(k, hash, cuts_);
  return k;
}

namespace {

// Room for `count` entries in all, at least doubling the capacity when it grows (so that many small calls stay
// linear in all).
template <class T>
void reserveFor(std::vector<T>& list, size_t count) {
  if (count > list.capacity()) list.reserve(std::max(count, 2 * list.capacity()));
}

} // namespace

void CutPool::addAll(std::vector<SelectionCut> cuts) {
  // The cuts that can be violated, normalized, in order.
  size_t kept = 0;
  for (size_t i = 0; i < cuts.size(); ++i)
    if (normalizeCut(cuts[i])) {
      if (kept != i) cuts[kept] = std::move(cuts[i]);
      ++kept;
    }
  cuts.resize(kept);
  if (cuts.empty()) return;
  // Room first, so that the table does not grow during the look-ups, and the lists do not grow by steps.
  reserveFor(cuts_, cuts_.size() + cuts.size());
  index_.reserve(cuts_.size() + cuts.size());
  std::vector<int> countS(inS_.size(), 0), countC(inC_.size(), 0);
  for (const SelectionCut& cut : cuts) {
    for (int id : cut.S) ++countS[size_t(id)];
    for (int id : cut.C) ++countC[size_t(id)];
  }
  for (size_t id = 0; id < countS.size(); ++id) {
    if (countS[id] > 0) reserveFor(inS_[id], inS_[id].size() + size_t(countS[id]));
    if (countC[id] > 0) reserveFor(inC_[id], inC_[id].size() + size_t(countC[id]));
  }
  index_.forEachHashed(
      cuts.size(), [&](size_t k) -> const SelectionCut& { return cuts[k]; },
      [&](size_t k, uint32_t hash) { addNormalized(std::move(cuts[k]), hash); });
}

std::vector<SelectionCut> CutPool::release() {
  std::vector<SelectionCut> out = std::move(cuts_);
  *this = CutPool(int(inS_.size()));
  return out;
}

bool violates(const SelectionCut& cut, const std::vector<char>& member) {
  for (int s : cut.S)
    if (!member[s]) return false;
  for (int c : cut.C)
    if (member[c]) return false;
  return true;
}

std::vector<int> CutPool::violated(const std::vector<int>& selection, const std::vector<char>& member) const {
  std::vector<int> out;
  for (int k : emptyS_)
    if (violates(cuts_[k], member)) out.push_back(k);
  for (int id : selection)
    for (const Probe& p : bySFirst_[id])
      if ((p.second < 0 || member[p.second]) && violates(cuts_[p.cut], member)) out.push_back(p.cut);
  std::sort(out.begin(), out.end());
  return out;
}

SolveControl::SolveControl(const SolverOptions& options) : options_(options), start_(Clock::now()) {}

bool SolveControl::cancelled() const { return options_.cancel && options_.cancel->load(std::memory_order_relaxed); }

bool SolveControl::timeUp() const { return options_.timeLimitSeconds >= 0 && remainingMs() <= 0; }

double SolveControl::remainingMs() const {
  if (options_.timeLimitSeconds < 0) return 1e18;
  double used = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  return options_.timeLimitSeconds * 1000.0 - used;
}

void SolveControl::progress(const SolverProgress& p, bool force) {
  if (!options_.progress) return;
  auto now = Clock::now();
  if (!force && progressed_ && now - lastProgress_ < std::chrono::milliseconds(20)) return;
  progressed_ = true;
  lastProgress_ = now;
  options_.progress(p);
}

void recordStep(const SolverOptions& options, SolverResult& result, SolverStep step) {
  if (!options.recordSteps || int64_t(result.steps.size()) >= options.maxRecordedSteps) return;
  result.steps.push_back(std::move(step));
}

void finishResult(const SolverOptions& options, const SolveEnd& end, SolverResult& result) {
  if (end.optimal) {
    result.status = SolverStatus::Optimal;
    // Ties in ascending order of their candidate ids: the same layouts come out in the same order whichever
    // equal-weight matchings the relaxations happened to return on the way.
    std::sort(result.ties.begin(), result.ties.end());
    result.best = result.ties.front();
    result.energy = end.optimum;
    result.gap = 0;
  } else if (end.stopped) {
    result.status = end.cancelled ? SolverStatus::Cancelled : SolverStatus::LimitReached;
    std::string why = end.stopWhy + " after " + end.searched + ", " + end.boundName + " " + milliText(end.bound);
    if (end.incumbent) {
      result.best = *end.incumbent;
      result.energy = end.incumbentEnergy;
      result.ties = {*end.incumbent};
      result.gap = end.incumbentEnergy - end.bound;
      why += ", incumbent " + milliText(end.incumbentEnergy);
    } else {
      why += ", no valid selection found";
    }
    result.failure = why;
  } else if (end.incumbent) {
    // Every open bound exceeds the incumbent (or nothing is left open): the incumbent is optimal.
    result.status = SolverStatus::Optimal;
    result.best = *end.incumbent;
    result.energy = end.incumbentEnergy;
    result.ties = {*end.incumbent};
    result.gap = 0;
  } else {
    result.status = SolverStatus::Infeasible;
    result.failure = "no selection with " + fixingsText(options) + " is valid (" + end.searched + ", " +
                     std::to_string(result.validityChecks) + " validity checks)";
  }
}

} // namespace detail

SolverResult solveLayout(const LayoutProblem& problem, const SelectionOracle& oracle, const SolverOptions& options) {
  detail::validateInput(problem, options);
  if (!oracle) throw InputError("solveLayout: no selection oracle given");
  switch (options.method) {
  case SolverMethod::BranchAndBound: return detail::solveBranchAndBound(problem, oracle, options);
  case SolverMethod::GlpkNoGood: return detail::solveGlpkNoGood(problem, oracle, options);
  }
  throw InputError("solveLayout: unknown solver method");
}

} // namespace ql
