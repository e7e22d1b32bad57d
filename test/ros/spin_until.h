#pragma once
/// Test-node helper: spins until a condition holds.
#include <ros/ros.h>

namespace oneshot_calib::testing_support {

/// Calls ros::spinOnce() every 50 ms until done() holds; false on timeout.
template <typename F>
bool spinUntil(F done, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (done()) return true;
    ros::WallDuration(0.05).sleep();
  }
  return false;
}

}  // namespace oneshot_calib::testing_support
