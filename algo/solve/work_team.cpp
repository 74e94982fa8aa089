#include "algo/solve/work_team.h"

namespace ql {
namespace detail {
namespace {
constexpr int kSpins = 200000;   // checks of a flag before a thread goes to sleep on it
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
  errors_.assign(count, nullptr);
  job_ = &job;
  count_ = count;
  next_.store(0);
  finished_.store(0);
  {
    std::lock_guard<std::mutex> lock(mutex_); // a helper between its last check and its sleep sees the raise
    generation_.fetch_add(1);
  }
  if (sleepers_.load() > 0) wake_.notify_all();
  work(0);
  for (int spin = 0; finished_.load(std::memory_order_acquire) < count_; ++spin) {
    if (spin < kSpins) {
      relax(spin);
      continue;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return finished_.load() >= count_; });
  }
  for (std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

void WorkTeam::help(int thread) {
  long seen = 0;
  for (;;) {
    for (int spin = 0; generation_.load(std::memory_order_acquire) == seen && !stop_.load(); ++spin) {
      if (spin < kSpins) {
        relax(spin);
        continue;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleepers_;
      wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
      --sleepers_;
    }
    if (stop_.load()) return;
    seen = generation_.load(std::memory_order_acquire);
    work(thread);
  }
}

void WorkTeam::work(int thread) {
  for (;;) {
    const int item = next_.fetch_add(1);
    if (item >= count_) return;
    try {
      (*job_)(item, thread);
    } catch (...) {
      errors_[item] = std::current_exception();
    }
    if (finished_.fetch_add(1, std::memory_order_acq_rel) + 1 == count_) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_all();
    }
  }
}

} // namespace detail
} // namespace ql
