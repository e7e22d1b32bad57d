#include "oneshot_calib/ros/one_slot_worker.h"

#include <utility>

namespace oneshot_calib {

OneSlotWorker::OneSlotWorker() : thread_([this] { run(); }) {}

OneSlotWorker::~OneSlotWorker() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    waiting_ = nullptr;
  }
  wake_.notify_all();
  thread_.join();
}

OneSlotWorker::Submitted OneSlotWorker::submit(std::function<void()> task) {
  Submitted submitted = Submitted::kStarted;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (waiting_) {
      submitted = Submitted::kReplacedQueued;
    } else if (running_) {
      submitted = Submitted::kQueued;
    }
    waiting_ = std::move(task);
  }
  wake_.notify_all();
  return submitted;
}

bool OneSlotWorker::busy() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return running_ || static_cast<bool>(waiting_);
}

void OneSlotWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || static_cast<bool>(waiting_); });
    if (stop_) return;
    std::function<void()> task = std::move(waiting_);
    waiting_ = nullptr;
    running_ = true;
    lock.unlock();
    task();
    lock.lock();
    running_ = false;
  }
}

}  // namespace oneshot_calib
