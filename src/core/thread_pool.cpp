#include "hairl/core/thread_pool.h"

#include <sched.h>

#include <stdexcept>
#include <string>

namespace hairl {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("a thread pool needs at least 1 thread, got " +
                                std::to_string(threads));
  }
  errors_.resize(threads);
  try {
    for (int slice = 1; slice < threads; ++slice) {
      workers_.emplace_back([this, slice] { worker_loop(slice); });
    }
  } catch (...) {
    stop();  // the workers already started must not outlive the pool
    throw;
  }
}

ThreadPool::~ThreadPool() { stop(); }

void ThreadPool::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& worker : workers_) worker.join();
  workers_.clear();
}

void ThreadPool::run_slice(int slice) {
  // Slice s of T covers [s * count / T, (s + 1) * count / T).
  const int64_t total = threads();
  const int begin = static_cast<int>(slice * count_ / total);
  const int end = static_cast<int>((slice + 1) * count_ / total);
  try {
    for (int i = begin; i < end; ++i) (*work_)(i);
  } catch (...) {
    errors_[slice] = std::current_exception();  // this slice's own slot
  }
}

void ThreadPool::worker_loop(int slice) {
  uint64_t seen = 0;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    run_slice(slice);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) finished_.notify_one();
    }
  }
}

void ThreadPool::parallel_for(int count, const std::function<void(int)>& work) {
  if (workers_.empty()) {
    for (int i = 0; i < count; ++i) work(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    count_ = count;
    work_ = &work;
    for (std::exception_ptr& error : errors_) error = nullptr;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  run_slice(0);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return pending_ == 0; });
    work_ = nullptr;
  }
  // The first slice's error: the one a single thread would have met first.
  for (const std::exception_ptr& error : errors_) {
    if (error) std::rethrow_exception(error);
  }
}

int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int cores = CPU_COUNT(&set);
    if (cores > 0) return cores;
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

}  // namespace hairl
