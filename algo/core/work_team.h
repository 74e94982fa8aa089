// A fixed team of threads that runs the items of one batch at a time, the calling thread included (the
// branch-and-bound's batches of nodes, the zig-zag search's ports). Between batches the helpers wait a little while
// awake (batches follow each other closely), then asleep.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ql {

class WorkTeam {
public:
  // `threads` >= 1 threads in all: the caller of run() and threads - 1 helpers.
  explicit WorkTeam(int threads);
  ~WorkTeam();
  WorkTeam(const WorkTeam&) = delete;
  WorkTeam& operator=(const WorkTeam&) = delete;

  int size() const { return int(helpers_.size()) + 1; }
  // Calls job(item, thread) for every item in [0, count), each once, on the team's threads (thread in
  // [0, size()); 0 is the caller), and returns when all are done. Rethrows the exception of the lowest item
  // that threw. One run at a time.
  void run(int count, const std::function<void(int item, int thread)>& job);

private:
  static constexpr int kMaxItems = 0xffff; // items of one batch (run() splits larger counts)

  // One batch of at most kMaxItems items.
  void runBatch(int first, int count, const std::function<void(int, int)>& job);
  void help(int thread);
  // Takes and runs items of the current batch until none is left.
  void work(int thread);

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The batch as one word, so that a thread takes an item and learns its batch in one step: generation (32 bits),
  // item count (16 bits), next item (16 bits). job_, first_ and errors_ are written before it is raised.
  std::atomic<uint64_t> ticket_{0};
  const std::function<void(int, int)>* job_ = nullptr;
  int first_ = 0;
  uint32_t generation_ = 0;
  std::atomic<int> finished_{0};
  std::atomic<int> sleepers_{0}; // helpers waiting on wake_
  std::atomic<bool> stop_{false};
  std::vector<std::exception_ptr> errors_;
};

} // namespace ql
