/// board_detector_node: every checkerboard in each image of `image`, on `boards`
/// (include/oneshot_calib/ros/board_detector_node.h, README).
#include <ros/ros.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/board_detector_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "board_detector");
  try {
    oneshot_calib::BoardDetectorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const oneshot_calib::core::Error& e) {
    ROS_FATAL("board_detector: %s", e.what());
    return 1;
  }
  return 0;
}
