// Finds a cut among many by its members: an open-addressing hash table of indices into a list that its owner
// keeps. The cuts are not copied, so a pool of millions of cuts (overlap pairs) costs a few bytes per cut here.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "algo/arrangement/selection_cut.h"

namespace ql {

class CutIndex {
public:
  // The index k of a cut equal to `cut` (the same S and C) in `cuts`, the list indexed so far; -1 when none.
  int find(const SelectionCut& cut, const std::vector<SelectionCut>& cuts) const {
    return find(cut, hashOf(cut), cuts);
  }
  // Indexes cuts[k], the list's newest entry (k = the number of cuts indexed so far).
  void insert(int k, const std::vector<SelectionCut>& cuts) { insert(k, hashOf(cuts[size_t(k)]), cuts); }
  int size() const { return size_; }

  // The same with the cut's hash given (hashOf), for callers that look up many cuts in a row: they reserve room,
  // then look the cuts up in forEachHashed.
  static uint32_t hashOf(const SelectionCut& cut);
  int find(const SelectionCut& cut, uint32_t hash, const std::vector<SelectionCut>& cuts) const;
  void insert(int k, uint32_t hash, const std::vector<SelectionCut>& cuts);
  // Grows the table now so that `count` cuts in all fit without growing it again.
  void reserve(size_t count);
  // Calls visit(k, hashOf(cutAt(k))) for k = 0 .. count - 1 in order, with the hashes of a few cuts computed and
  // their first slots fetched ahead, so that the look-ups of many cuts in a row wait for memory together. The
  // table must not grow meanwhile (reserve first).
  template <class CutAt, class Visit>
  void forEachHashed(size_t count, CutAt cutAt, Visit visit) const {
    constexpr size_t kAhead = 16;
    uint32_t hashes[kAhead];
    for (size_t first = 0; first < count; first += kAhead) {
      const size_t n = std::min(kAhead, count - first);
      for (size_t i = 0; i < n; ++i) {
        hashes[i] = hashOf(cutAt(first + i));
        if (!slots_.empty()) __builtin_prefetch(&slots_[hashes[i] & (slots_.size() - 1)]);
      }
      for (size_t i = 0; i < n; ++i) visit(first + i, hashes[i]);
    }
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
