#include "algo/solve/cut_index.h"

#include "algo/core/error.h"
#include "algo/core/hash_mix.h"

namespace ql {

uint32_t CutIndex::hashOf(const SelectionCut& cut) {
  uint64_t h = mixHash(0, cut.S.size());
  for (int id : cut.S) h = mixHash(h, uint64_t(uint32_t(id)));
  h = mixHash(h, cut.C.size() + 0x100000000ull);
  for (int id : cut.C) h = mixHash(h, uint64_t(uint32_t(id)));
  return uint32_t(h >> 32);
}

int CutIndex::find(const SelectionCut& cut, uint32_t h, const std::vector<SelectionCut>& cuts) const {
  if (slots_.empty()) return -1;
  const size_t mask = slots_.size() - 1;
  for (size_t i = h & mask;; i = (i + 1) & mask) {
    const uint64_t slot = slots_[i];
    if (slot == 0) return -1;
    const int k = int(uint32_t(slot)) - 1;
    if (uint32_t(slot >> 32) == h && cuts[size_t(k)] == cut) return k;
  }
}

void CutIndex::place(uint64_t slot) {
  const size_t mask = slots_.size() - 1;
  size_t i = size_t(slot >> 32) & mask;
  while (slots_[i] != 0) i = (i + 1) & mask;
  slots_[i] = slot;
}

void CutIndex::grow(size_t slots) {
  std::vector<uint64_t> old;
  old.swap(slots_);
  slots_.assign(slots, 0);
  for (uint64_t slot : old)
    if (slot != 0) place(slot);
}

void CutIndex::reserve(size_t count) {
  size_t slots = slots_.empty() ? 64 : slots_.size();
  while (2 * count > slots) slots *= 2;
  if (slots != slots_.size()) grow(slots);
}

void CutIndex::insert(int k, uint32_t hash, const std::vector<SelectionCut>& cuts) {
  QL_ASSERT(k == size_ && size_t(k) < cuts.size(), "cut index: cut " + std::to_string(k) + " is not the next one");
  ++size_;
  if (2 * size_t(size_) > slots_.size()) grow(slots_.empty() ? 64 : 2 * slots_.size());
  place(uint64_t(hash) << 32 | uint64_t(uint32_t(k + 1)));
}

} // namespace ql
