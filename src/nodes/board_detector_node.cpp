// board_detector_node: the BoardDetectorNode as a standalone node
// (include/oneshot_calib/ros/board_detector_node.h; the nodelet oneshot_calib/BoardDetector runs the same class).
#include "oneshot_calib/ros/node_main.h"
#include "oneshot_calib/ros/board_detector_node.h"

int main(int argc, char** argv) {
  return oneshot_calib::runNode<oneshot_calib::BoardDetectorNode>(argc, argv, "board_detector");
}
