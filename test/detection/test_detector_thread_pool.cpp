// The detector's kept helper threads: every run calls the task once per thread number,
// thread 0 on the caller, and runs of different sizes follow one another on one pool;
// runEach calls every item once.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "oneshot_calib/detection/detector_thread_pool.h"

namespace oneshot_calib::core {
namespace {

TEST(DetectorThreadPool, EachThreadNumberRunsOncePerRunAndZeroIsTheCaller) {
  DetectorThreadPool pool;
  const std::thread::id caller = std::this_thread::get_id();
  for (const int threads : {1, 3, 2, 4, 1, 4}) {
    std::vector<std::atomic<int>> calls(static_cast<size_t>(threads));
    std::atomic<bool> zero_on_caller{false}, others_elsewhere{true};
    pool.run(threads, [&](int k) {
      ++calls[static_cast<size_t>(k)];
      if (k == 0) zero_on_caller = std::this_thread::get_id() == caller;
      else if (std::this_thread::get_id() == caller) others_elsewhere = false;
    });
    for (int k = 0; k < threads; ++k) EXPECT_EQ(calls[static_cast<size_t>(k)].load(), 1) << threads << " threads, thread " << k;
    EXPECT_TRUE(zero_on_caller) << threads << " threads";
    EXPECT_TRUE(others_elsewhere) << threads << " threads";
  }
}

TEST(DetectorThreadPool, ARunReturnsOnlyWhenEveryThreadIsDone) {
  DetectorThreadPool pool;
  for (int run = 0; run < 50; ++run) {
    std::vector<long> sums(3, 0);
    pool.run(3, [&](int k) {
      for (long i = 0; i < 20000; ++i) sums[static_cast<size_t>(k)] += i % (k + 2);
    });
    EXPECT_EQ(sums[0], 10000) << run;  // i % 2 summed over 0 .. 19999
    EXPECT_EQ(sums[2], 30000) << run;  // i % 4: 6 per 4 numbers, 5000 groups
  }
}

TEST(DetectorThreadPool, RunEachCallsEveryItemOnceOnTheRunsThreads) {
  DetectorThreadPool pool;
  for (const int threads : {1, 2, 3}) {
    for (const size_t count : {size_t{0}, size_t{1}, size_t{5}, size_t{200}}) {
      std::vector<std::atomic<int>> calls(count);
      std::atomic<bool> threads_in_range{true};
      pool.runEach(threads, count, [&](size_t i, int k) {
        ++calls[i];
        if (k < 0 || k >= threads) threads_in_range = false;
        for (volatile size_t spin = 0; spin < (i % 7) * 1000; ++spin) {}  // items of unequal cost
      });
      for (size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i].load(), 1) << threads << " threads, item " << i;
      EXPECT_TRUE(threads_in_range) << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace oneshot_calib::core
