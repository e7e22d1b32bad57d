#pragma once
/// The main of a standalone node (src/nodes): ros::init, the node class on the
/// global and private NodeHandles, ros::spin. A node that cannot start logs
/// ROS_FATAL with the reason and main returns failure_exit_code.
#include <exception>

#include <ros/ros.h>

namespace oneshot_calib {

template <typename Node>
int runNode(int argc, char** argv, const char* name, int failure_exit_code) {
  ros::init(argc, argv, name);
  // Outlives the node: when the last NodeHandle goes, roscpp shuts down, rosconsole
  // with it, and the ROS_FATAL below would print nothing.
  const ros::NodeHandle nh;
  try {
    Node node(nh, ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return failure_exit_code;
  }
  return 0;
}

}  // namespace oneshot_calib
