// stereo_odometry_node: the StereoOdometryNode as a standalone node
// (include/oneshot_calib/ros/stereo_odometry_node.h; the nodelet oneshot_calib/StereoOdometry runs the same class).
#include "oneshot_calib/ros/node_main.h"
#include "oneshot_calib/ros/stereo_odometry_node.h"

int main(int argc, char** argv) {
  return oneshot_calib::runNode<oneshot_calib::StereoOdometryNode>(argc, argv, "stereo_odometry");
}
