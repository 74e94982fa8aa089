// IncumbentSearches: the cycle-exchange and neighbourhood searches, one slice at a time on a helper thread.
#include "algo/solve/search_slices.h"

#include <algorithm>
#include <utility>

#include "algo/core/error.h"

namespace ql {
namespace detail {
namespace {
constexpr int kCycleChecks = 32; // oracle calls of the cycle-exchange search per slice
} // namespace

IncumbentSearches::IncumbentSearches(const LayoutProblem& problem, const SolverOptions& options,
                                     const SelectionOracle& oracle, const SolveControl& control,
                                     std::vector<int> incumbent)
    : problem_(problem), options_(options), oracle_(oracle), control_(control), incumbent_(std::move(incumbent)),
      pool_(int(problem.candidates.size())), neighbourhoods_(problem, options) {
  std::sort(incumbent_.begin(), incumbent_.end());
  energy_ = selectionEnergy(problem_, incumbent_);
  cycles_ = std::make_unique<CycleExchangeSearch>(problem_, options_, incumbent_);
}

IncumbentSearches::~IncumbentSearches() {
  if (job_.valid()) job_.wait();
}

void IncumbentSearches::start(std::vector<SelectionCut> newCuts, int64_t nodeBudget, int64_t checkBudget) {
  QL_ASSERT(!job_.valid(), "a slice of the searches is still running");
  job_ = std::async(std::launch::async, [this, cuts = std::move(newCuts), nodeBudget, checkBudget]() mutable {
    return slice(std::move(cuts), nodeBudget, checkBudget);
  });
}

SliceReport IncumbentSearches::take() {
  if (!job_.valid()) return SliceReport();
  return job_.get();
}

void IncumbentSearches::abandon() {
  if (!job_.valid()) return;
  abandoned_ = true;
  try {
    job_.get();
  } catch (...) {
    // the report is dropped, and with it what the slice threw
  }
}

SliceReport IncumbentSearches::slice(std::vector<SelectionCut> newCuts, int64_t nodeBudget, int64_t checkBudget) {
  SliceReport report;
  pool_.addAll(std::move(newCuts));
  auto keepNewCuts = [&](size_t from) {
    for (size_t k = from; k < pool_.cuts().size(); ++k) report.cuts.push_back(pool_.cuts()[k]);
  };
  // A slice may take many oracle calls.
  auto stop = [this] { return abandoned_.load() || control_.cancelled() || control_.timeUp(); };
  if (cycles_) {
    int64_t checks = 0;
    const size_t before = pool_.cuts().size();
    if (cycles_->run(oracle_, pool_, kCycleChecks, checks, stop) && cycles_->energy() < energy_) {
      incumbent_ = cycles_->selection();
      energy_ = cycles_->energy();
      report.improvements.push_back({incumbent_, energy_, false});
    }
    keepNewCuts(before);
    report.validityChecks += checks;
    if (cycles_->exhausted()) cycles_.reset();
  }
  while (!neighbourhoods_.exhausted() && nodeBudget > 0 && checkBudget > 0 && !stop()) {
    const double seconds = options_.timeLimitSeconds >= 0 ? control_.remainingMs() / 1000.0 : -1.0;
    NeighbourhoodResult r = neighbourhoods_.run(incumbent_, oracle_, pool_, seconds);
    const size_t before = pool_.cuts().size();
    for (SelectionCut& cut : r.cuts) pool_.add(std::move(cut));
    keepNewCuts(before);
    report.validityChecks += r.validityChecks;
    nodeBudget -= std::max<int64_t>(1, r.nodes);
    checkBudget -= r.validityChecks;
    if (r.improved) {
      incumbent_ = std::move(r.selection);
      energy_ = r.energy;
      report.improvements.push_back({incumbent_, energy_, true});
      // Exchanges of short cycles may pay again from the new incumbent.
      cycles_ = std::make_unique<CycleExchangeSearch>(problem_, options_, incumbent_);
    }
  }
  report.exhausted = !cycles_ && neighbourhoods_.exhausted();
  return report;
}

} // namespace detail
} // namespace ql
