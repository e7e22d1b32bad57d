#include "oneshot_calib/detection/detector_thread_pool.h"

namespace oneshot_calib::core {

DetectorThreadPool::~DetectorThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& helper : helpers_) helper.join();
}

void DetectorThreadPool::runErased(int threads, Call call, const void* task) {
  const int helpers = threads - 1;
  if (helpers <= 0) {
    call(task, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    while (static_cast<int>(helpers_.size()) < helpers) {
      const int thread = static_cast<int>(helpers_.size()) + 1;
      helpers_.emplace_back(&DetectorThreadPool::helperLoop, this, thread);
    }
    call_ = call;
    task_ = task;
    active_ = helpers;
    pending_ = helpers;
    ++generation_;
  }
  start_.notify_all();
  call(task, 0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
}

void DetectorThreadPool::helperLoop(int thread) {
  size_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    start_.wait(lock, [&] { return stopping_ || (generation_ != seen && thread <= active_); });
    if (stopping_) return;
    seen = generation_;
    const Call call = call_;
    const void* task = task_;
    lock.unlock();
    call(task, thread);
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace oneshot_calib::core
