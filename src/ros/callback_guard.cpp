#include "oneshot_calib/ros/callback_guard.h"

#include <utility>

namespace oneshot_calib {

CallbackGuard::CallbackGuard(std::string node, double period_s) : node_(std::move(node)), period_s_(period_s) {}

void CallbackGuard::report(const char* callback, const char* problem) noexcept {
  try {
    const std::lock_guard<std::mutex> lock(mutex_);
    const ros::WallTime now = ros::WallTime::now();
    if (!last_report_.isZero() && (now - last_report_).toSec() < period_s_) return;
    last_report_ = now;
    ROS_ERROR("%s: %s: message dropped: %s", node_.c_str(), callback, problem);
  } catch (...) {
    // Logging itself failed (out of memory): nothing left to report with.
  }
}

}  // namespace oneshot_calib
