#pragma once
/// One worker thread that runs tasks one at a time, with a queue of one slot: a task
/// submitted while another runs waits in the slot, replacing the one waiting there.
/// So the submitter never blocks on a task, and a burst of requests costs one run
/// after the current one, not one run each.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace oneshot_calib {

class OneSlotWorker {
 public:
  enum class Submitted {
    kStarted,         ///< the worker was idle: the task runs now
    kQueued,          ///< a task runs: this one waits in the slot
    kReplacedQueued,  ///< a task runs and one waited: this one took its place
  };

  OneSlotWorker();
  /// Lets the running task finish, discards the waiting one, joins the thread.
  ~OneSlotWorker();
  OneSlotWorker(const OneSlotWorker&) = delete;
  OneSlotWorker& operator=(const OneSlotWorker&) = delete;

  /// Never blocks on a task. The task must not throw.
  Submitted submit(std::function<void()> task);
  /// True while a task runs or waits.
  bool busy() const;

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::function<void()> waiting_;
  bool running_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace oneshot_calib
