// Finds a cut among many by its members: an open-addressing hash table of indices into a list that its owner
// keeps. The cuts are not copied, so a pool of millions of cuts (overlap pairs) costs a few bytes per cut here.
#pragma once
#include <cstdint>
#include <vector>

#include "algo/arrangement/selection_cut.h"

namespace ql {

class CutIndex {
public:
  // The index k of a cut equal to `cut` (the same S and C) in `cuts`, the list indexed so far; -1 when none.
  int find(const SelectionCut& cut, const std::vector<SelectionCut>& cuts) const;
  // Indexes cuts[k], the list's newest entry (k = the number of cuts indexed so far).
  void insert(int k, const std::vector<SelectionCut>& cuts);
  int size() const { return size_; }

private:
  static uint32_t hashOf(const SelectionCut& cut);
  void place(uint64_t slot);

  // Per slot: the cut's hash in the high 32 bits and its index + 1 in the low ones (0: empty). The hash picks the
  // slot and rules out most unequal cuts without reading them. The size is a power of two, at most half full.
  std::vector<uint64_t> slots_;
  int size_ = 0;
};

} // namespace ql
