// Finds a cut among many by its members: an open-addressing hash table of indices into a list that its owner
// keeps. The cuts are not copied, so a pool of millions of cuts (overlap pairs) costs a few bytes per cut here.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "algo/arrangement/selection_cut.h"

namespace ql {

class CutIndex {
public:
  // The index k of a cut equal to `cut` (the same S and C) in `cuts`, the list indexed so far; -1 when none.
  int find(const SelectionCut& cut, const std::vector<SelectionCut>& cuts) const { return find(cut, hashOf(cut), cuts); }
  // Indexes cuts[k], the list's newest entry (k = the number of cuts indexed so far).
  void insert(int k, const std::vector<SelectionCut>& cuts) { insert(k, hashOf(cuts[size_t(k)]), cuts); }
  int size() const { return size_; }

  // The same with the cut's hash given (hashOf), for callers that look up many cuts in a row: they reserve room,
  // ask for the slots of the next few cuts to be fetched, then look them up.
  static uint32_t hashOf(const SelectionCut& cut);
  int find(const SelectionCut& cut, uint32_t hash, const std::vector<SelectionCut>& cuts) const;
  void insert(int k, uint32_t hash, const std::vector<SelectionCut>& cuts);
  // Grows the table now so that `count` cuts in all fit without growing it again.
  void reserve(size_t count);
  // Starts loading the first slot that a cut with this hash probes (a hint to the processor, no effect otherwise).
  void prefetch(uint32_t hash) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[hash & (slots_.size() - 1)]);
  }

private:
  void place(uint64_t slot);
  void grow(size_t slots);

  // Per slot: the cut's hash in the high 32 bits and its index + 1 in the low ones (0: empty). The hash picks the
  // slot and rules out most unequal cuts without reading them. The size is a power of two, at most half full.
  std::vector<uint64_t> slots_;
  int size_ = 0;
};

} // namespace ql
