// A fixed pool of worker threads for data-parallel loops whose result must
// not depend on the thread count: each index's work writes only its own
// outputs, and the slices are fixed by the count alone.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hairl {

class ThreadPool {
 public:
  // `threads` - 1 workers; the calling thread does the first slice.
  // Throws std::invalid_argument for fewer than 1 thread.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls work(i) for every i in [0, count), in contiguous slices, one per
  // thread, and returns when all are done. A slice stops at its first
  // exception; the lowest slice's is rethrown here, after every slice has
  // finished (what the indices after it did then depends on the thread
  // count: callers treat their outputs as undefined after a throw).
  void parallel_for(int count, const std::function<void(int)>& work);

 private:
  void worker_loop(int slice);
  void run_slice(int slice);
  void stop();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, finished_;
  uint64_t generation_ = 0;  // one per parallel_for
  int pending_ = 0;          // workers still in the current generation
  bool stopping_ = false;
  int count_ = 0;
  const std::function<void(int)>* work_ = nullptr;
  std::vector<std::exception_ptr> errors_;  // one per slice
};

// The number of cores this process may use (at least 1).
int available_cores();

}  // namespace hairl
