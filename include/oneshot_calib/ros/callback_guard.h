#pragma once
/// The last line of defence of a callback: runs it, and anything it throws
/// (std::bad_alloc, cv::Exception, any std::exception, anything else) is logged as
/// one throttled ROS error naming the node, the callback and the problem; the
/// message is dropped and the node keeps running. Each guard throttles on its own,
/// so nodelets in one manager do not silence each other.
#include <mutex>
#include <string>

#include <ros/ros.h>

namespace oneshot_calib {

class CallbackGuard {
 public:
  /// node: prefix of the messages (e.g. "stereo_rectifier"); period_s: at most one
  /// error per period [s] (default 5).
  explicit CallbackGuard(std::string node, double period_s = 5.0);

  /// Calls f(); false if it threw (the error is logged, throttled).
  template <typename F>
  bool run(const char* callback, F&& f) noexcept {
    try {
      f();
      return true;
    } catch (const std::bad_alloc&) {
      report(callback, "out of memory");
    } catch (const std::exception& e) {
      report(callback, e.what());
    } catch (...) {
      report(callback, "unknown exception");
    }
    return false;
  }

 private:
  void report(const char* callback, const char* problem) noexcept;

  std::string node_;
  double period_s_;
  std::mutex mutex_;
  ros::WallTime last_report_;
};

}  // namespace oneshot_calib
