#include "algo/core/work_team.h"

#include <algorithm>

namespace ql {
namespace {
constexpr int kSpins = 200000;    // checks of a flag before a thread goes to sleep on it
constexpr int kQuietSpins = 4096; // the first of them without giving the core away

// Between two checks of a flag: a pause, later a yield of the core.
void relax(int spin) {
  if (spin < kQuietSpins) {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  } else {
    std::this_thread::yield();
  }
}

uint32_t generationOf(uint64_t ticket) { return uint32_t(ticket >> 32); }
int countOf(uint64_t ticket) { return int((ticket >> 16) & 0xffff); }
int nextOf(uint64_t ticket) { return int(ticket & 0xffff); }
} // namespace

WorkTeam::WorkTeam(int threads) {
  for (int t = 1; t < threads; ++t) helpers_.emplace_back([this, t] { help(t); });
}

WorkTeam::~WorkTeam() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void WorkTeam::run(int count, const std::function<void(int, int)>& job) {
  if (count <= 0) return;
  if (helpers_.empty()) {
    for (int i = 0; i < count; ++i) job(i, 0);
    return;
  }
  std::exception_ptr first;
  for (int from = 0; from < count; from += kMaxItems) {
    runBatch(from, std::min(kMaxItems, count - from), job);
    for (std::exception_ptr& e : errors_)
      if (e && !first) first = e;
  }
  if (first) std::rethrow_exception(first);
}

void WorkTeam::runBatch(int first, int count, const std::function<void(int, int)>& job) {
  // No helper runs an item now (all of the last batch finished), and none can take one before the raise below.
  errors_.assign(count, nullptr);
  job_ = &job;
  first_ = first;
  finished_.store(0);
  ++generation_;
  {
    std::lock_guard<std::mutex> lock(mutex_); // a helper between its last check and its sleep sees the raise
    ticket_.store((uint64_t(generation_) << 32) | (uint64_t(count) << 16), std::memory_order_release);
  }
  if (sleepers_.load() > 0) wake_.notify_all();
  work(0);
  for (int spin = 0; finished_.load(std::memory_order_acquire) < count; ++spin) {
    if (spin < kSpins) {
      relax(spin);
      continue;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_.load(std::memory_order_acquire) >= count; });
  }
}

void WorkTeam::help(int thread) {
  uint32_t seen = 0;
  for (;;) {
    for (int spin = 0; generationOf(ticket_.load(std::memory_order_acquire)) == seen && !stop_.load(); ++spin) {
      if (spin < kSpins) {
        relax(spin);
        continue;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleepers_;
      wake_.wait(lock, [&] { return stop_.load() || generationOf(ticket_.load()) != seen; });
      --sleepers_;
    }
    if (stop_.load()) return;
    seen = generationOf(ticket_.load(std::memory_order_acquire));
    work(thread);
  }
}

void WorkTeam::work(int thread) {
  for (;;) {
    uint64_t ticket = ticket_.load(std::memory_order_acquire);
    do
      if (nextOf(ticket) >= countOf(ticket)) return;
    while (!ticket_.compare_exchange_weak(ticket, ticket + 1, std::memory_order_acq_rel, std::memory_order_acquire));
    // The item is taken: its batch cannot end (and job_ cannot change) before it finishes.
    const int item = nextOf(ticket), count = countOf(ticket);
    try {
      (*job_)(first_ + item, thread);
    } catch (...) {
      errors_[item] = std::current_exception();
    }
    if (finished_.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_all();
    }
  }
}

} // namespace ql
