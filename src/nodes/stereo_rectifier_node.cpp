// stereo_rectifier_node: the StereoRectifierNode as a standalone node
// (include/oneshot_calib/ros/stereo_rectifier_node.h; the nodelet oneshot_calib/StereoRectifier runs the same class).
#include "oneshot_calib/ros/node_main.h"
#include "oneshot_calib/ros/stereo_rectifier_node.h"

int main(int argc, char** argv) {
  return oneshot_calib::runNode<oneshot_calib::StereoRectifierNode>(argc, argv, "stereo_rectifier");
}
