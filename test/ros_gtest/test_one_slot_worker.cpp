// OneSlotWorker: tasks run in the worker thread one at a time; while one runs, the
// next waits in the single slot and a newer one replaces it; submit never blocks.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "oneshot_calib/ros/one_slot_worker.h"

namespace oneshot_calib {
namespace {

/// A gate the first task waits at, so that the test controls when it ends.
class Gate {
 public:
  void open() {
    const std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    opened_.notify_all();
  }
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    opened_.wait(lock, [this] { return open_; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable opened_;
  bool open_ = false;
};

bool waitUntil(const std::function<bool()>& done) {
  for (int i = 0; i < 500; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(OneSlotWorker, RunsTheRunningAndTheNewestWaitingTaskOnly) {
  Gate gate;  // outlives the worker, whose first task waits at it
  std::mutex mutex;
  std::vector<int> ran;
  std::atomic<bool> first_started{false};
  const std::thread::id test_thread = std::this_thread::get_id();
  std::atomic<bool> in_worker_thread{true};
  const auto record = [&](int id) {
    if (std::this_thread::get_id() == test_thread) in_worker_thread = false;
    const std::lock_guard<std::mutex> lock(mutex);
    ran.push_back(id);
  };
  OneSlotWorker worker;

  EXPECT_EQ(worker.submit([&] {
    first_started = true;
    gate.wait();
    record(1);
  }),
            OneSlotWorker::Submitted::kStarted);
  const bool started = waitUntil([&] { return first_started.load(); });
  if (!started) gate.open();
  ASSERT_TRUE(started);
  EXPECT_TRUE(worker.busy());
  EXPECT_EQ(worker.submit([&] { record(2); }), OneSlotWorker::Submitted::kQueued);
  EXPECT_EQ(worker.submit([&] { record(3); }), OneSlotWorker::Submitted::kReplacedQueued);
  gate.open();
  ASSERT_TRUE(waitUntil([&] { return !worker.busy(); }));
  const std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(ran, (std::vector<int>{1, 3}));
  EXPECT_TRUE(in_worker_thread);
}

TEST(OneSlotWorker, DestructionDiscardsTheWaitingTask) {
  std::atomic<int> runs{0};
  Gate gate;
  std::thread opener;
  {
    OneSlotWorker worker;
    std::atomic<bool> started{false};
    worker.submit([&] {
      started = true;
      gate.wait();
      ++runs;
    });
    if (!waitUntil([&] { return started.load(); })) {
      gate.open();
      FAIL() << "the first task never started";
    }
    worker.submit([&] { runs += 10; });
    // Opened while the destructor waits for the running task.
    opener = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      gate.open();
    });
  }
  opener.join();
  EXPECT_EQ(runs.load(), 1);
}

}  // namespace
}  // namespace oneshot_calib
