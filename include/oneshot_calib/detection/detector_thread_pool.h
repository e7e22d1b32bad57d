#pragma once
/// The detector's helper threads, started once and kept between calls.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace oneshot_calib::core {

/// Runs one task on several threads at once: the calling thread is thread 0, helper
/// threads (started on first need, kept until the pool is destroyed) are 1 .. n-1.
/// The task decides from its thread number which part of the work it does, so a
/// caller that splits work by index gets a result that does not depend on timing.
class DetectorThreadPool {
 public:
  DetectorThreadPool() = default;
  DetectorThreadPool(const DetectorThreadPool&) = delete;
  DetectorThreadPool& operator=(const DetectorThreadPool&) = delete;
  ~DetectorThreadPool();

  /// Calls task(k) for k = 0 .. threads - 1, k = 0 on the calling thread, and returns
  /// when all calls have returned. No heap allocation once the helpers exist.
  template <typename Task>
  void run(int threads, const Task& task) {
    runErased(threads, [](const void* t, int k) { (*static_cast<const Task*>(t))(k); }, &task);
  }
  /// Calls task(i, k) for every item i = 0 .. count - 1, on `threads` threads that each
  /// take the next item in turn (k: the thread): for items of unequal cost. The caller's
  /// result must not depend on which thread did which item.
  template <typename Task>
  void runEach(int threads, size_t count, const Task& task) {
    std::atomic<size_t> next{0};
    run(threads, [&](int k) {
      for (size_t i = next++; i < count; i = next++) task(i, k);
    });
  }

 private:
  using Call = void (*)(const void* task, int thread);
  void runErased(int threads, Call call, const void* task);
  void helperLoop(int thread);

  std::mutex mutex_;
  std::condition_variable start_, done_;
  std::vector<std::thread> helpers_;
  Call call_ = nullptr;
  const void* task_ = nullptr;
  int active_ = 0;          ///< helpers taking part in the current run (threads 1 .. active_)
  int pending_ = 0;         ///< helpers of the current run still working
  size_t generation_ = 0;   ///< counts runs, so a helper starts each run once
  bool stopping_ = false;
};

}  // namespace oneshot_calib::core
