// stereo_calibrator_node: the StereoCalibratorNode as a standalone node
// (include/oneshot_calib/ros/stereo_calibrator_node.h; the nodelet oneshot_calib/StereoCalibrator runs the same class).
#include "oneshot_calib/ros/node_main.h"
#include "oneshot_calib/ros/stereo_calibrator_node.h"

int main(int argc, char** argv) {
  return oneshot_calib::runNode<oneshot_calib::StereoCalibratorNode>(argc, argv, "stereo_calibrator");
}
