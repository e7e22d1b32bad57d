// stereo_calibrator_node: see include/oneshot_calib/ros/stereo_calibrator_node.h.
#include <ros/ros.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/stereo_calibrator_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "stereo_calibrator");
  try {
    oneshot_calib::StereoCalibratorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const oneshot_calib::core::Error& e) {
    ROS_FATAL("stereo_calibrator: %s", e.what());
    return 2;
  }
  return 0;
}
