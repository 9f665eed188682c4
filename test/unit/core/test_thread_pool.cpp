// The thread pool: every index once, fixed slices, errors passed on.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hairl/core/thread_pool.h"

namespace hairl {
namespace {

TEST(ThreadPool, CallsEveryIndexOnceInFixedSlices) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int count : {0, 1, 5, 100}) {
      std::vector<int> calls(count, 0);
      std::vector<std::thread::id> by(count);
      pool.parallel_for(count, [&](int i) {
        ++calls[i];
        by[i] = std::this_thread::get_id();
      });
      for (int i = 0; i < count; ++i) EXPECT_EQ(calls[i], 1);
      // Contiguous slices: an index runs on the thread of its neighbour or
      // starts a new slice; the first slice, never empty when there are
      // at least as many indices as threads, is the caller's.
      if (count >= threads) {
        EXPECT_EQ(by[0], std::this_thread::get_id());
      }
      int changes = 0;
      for (int i = 1; i < count; ++i) changes += by[i] != by[i - 1];
      EXPECT_LE(changes, threads - 1);
    }
  }
}

TEST(ThreadPool, RethrowsAnErrorAfterEverySliceFinished) {
  ThreadPool pool(3);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.parallel_for(30,
                                 [&](int i) {
                                   if (i == 25) throw std::runtime_error("x");
                                   ++done;
                                 }),
               std::runtime_error);
  // The slice with the error stops there; the others run whole.
  EXPECT_GE(done.load(), 20);
  // The pool goes on working.
  std::atomic<int> calls{0};
  pool.parallel_for(7, [&](int) { ++calls; });
  EXPECT_EQ(calls.load(), 7);
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
  EXPECT_GE(available_cores(), 1);
}

}  // namespace
}  // namespace hairl
