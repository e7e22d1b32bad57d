// stereo_rectifier_node: see include/oneshot_calib/ros/stereo_rectifier_node.h.
#include <ros/ros.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/stereo_rectifier_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "stereo_rectifier");
  try {
    const oneshot_calib::StereoRectifierNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const oneshot_calib::core::Error& e) {
    ROS_FATAL("stereo_rectifier: %s", e.what());
    return 2;
  }
  return 0;
}
