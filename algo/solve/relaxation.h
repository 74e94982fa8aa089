// The matching relaxation with its dual certificate, for the branch-and-bound's cheap child bounds.
#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "algo/solve/matching.h"
#include "algo/solve/matching_warm.h"

namespace ql {

using WarmState = WarmFractionalMatching::Snapshot;

// The same relaxation solved again and again on one graph under changing fixings. Each solve first asks the warm
// fractional matching (matching_warm.h), started from the state of the last solve or of a remembered one (a
// branch-and-bound child from its parent's): a few augmenting paths instead of a solve from scratch. Only when the
// fractional optimum has an odd cycle does LEMON solve the integral problem; its graph and algorithm are built
// once and a fixing is applied as a weight (forced: a bonus, forbidden: a penalty, both larger than twice the
// total weight, so that a matching honouring the fixings wins whenever one exists). Keeps a reference to `edges`
// (they must outlive it). Not thread-safe.
class MatchingRelaxation {
public:
  MatchingRelaxation(int numNodes, const std::vector<MatchingEdge>& edges);
  ~MatchingRelaxation();
  MatchingRelaxation(const MatchingRelaxation&) = delete;
  MatchingRelaxation& operator=(const MatchingRelaxation&) = delete;

  // How far a solve goes: the integral optimum, found warm when the fractional one is integral (Warm); or the
  // fractional optimum when it is not integral (AllowFractional: a fractional MatchingResult, matching.h, with the
  // reduced costs of its dual: every perfect matching M' under the fixings has 4 weight(M') >= weight4 +
  // sum_{e in M'} reducedCost4[e]); or the integral optimum by LEMON without the warm solve (Integral).
  enum class Mode { Warm, AllowFractional, Integral };

  // Solves under fixState (per edge: 0 free, 1 forced, 2 forbidden); reducedCost4 as in
  // minWeightPerfectMatchingWithDuals (optional).
  MatchingResult solve(const std::vector<char>& fixState, std::vector<int64_t>* reducedCost4,
                       Mode mode = Mode::Warm);

  // The state of the last solve (the warm matching's), to start later solves from; startFrom makes the next
  // solve start from `state`. Only speed depends on it: the weight and feasibility of a solve do not (which
  // optimal matching comes out may). A solve is a function of the state it starts from and its fixings.
  std::shared_ptr<const WarmState> state() const;
  void startFrom(const WarmState& state);

  // How the solves were answered: by the warm fractional matching (integral, or no perfect matching at all), by
  // its fractional optimum (AllowFractional), or by LEMON's integral matching.
  struct Stats {
    int64_t warm = 0, integral = 0;
    int64_t fractional = 0;    // AllowFractional solves answered by the fractional optimum
    int64_t augmentations = 0; // shortest augmenting paths of the warm matching
  };
  Stats stats() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// States of solves kept under keys (a branch-and-bound node's order), up to about 64 MB of them, the oldest
// dropped first. keep() is for one thread; find() may be called from many while nothing is kept.
class WarmStateRing {
public:
  explicit WarmStateRing(int numNodes);
  void keep(int64_t key, std::shared_ptr<const WarmState> state);
  // The state kept under `key`; null when it was never kept or has been dropped.
  const WarmState* find(int64_t key) const;
  // Bytes of the kept states, counted from their sizes.
  int64_t bytes() const { return bytes_; }

private:
  size_t capacity_;
  std::vector<std::shared_ptr<const WarmState>> ring_;
  std::vector<int64_t> ringKey_;
  std::unordered_map<int64_t, int> slotOf_;
  size_t next_ = 0;
  int64_t bytes_ = 0;
};

} // namespace ql
