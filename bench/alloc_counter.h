// Counts heap bytes in use and their peak, by replacing the global operator new/delete of a benchmark binary.
// Include from exactly one .cpp file of the executable.
#pragma once
#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace qlbench {
inline std::atomic<long long> bytesInUse{0};
inline std::atomic<long long> peakBytes{0};
inline void resetPeak() { peakBytes.store(bytesInUse.load()); }
} // namespace qlbench

void* operator new(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  long long now = (qlbench::bytesInUse += (long long)malloc_usable_size(p));
  long long peak = qlbench::peakBytes.load();
  while (now > peak && !qlbench::peakBytes.compare_exchange_weak(peak, now)) {
  }
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  qlbench::bytesInUse -= (long long)malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { operator delete(p); }
