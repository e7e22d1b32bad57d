// A node whose construction fails logs ROS_FATAL naming the reason and exits with a
// non-zero code (1 for a bad parameter, 2 for a file it cannot read), rather than
// spinning uselessly.
#include <gtest/gtest.h>

#include <ros/ros.h>

#include <string>

#include "tools/tool_run.h"

namespace oneshot_calib {
namespace {

using NodeStartupTest = testing_support::ToolTest;

TEST_F(NodeStartupTest, UnusableParametersEndTheNodeWithAFatalMessage) {
  struct Case {
    const char* node;
    const char* args;
    int exit_code;
    const char* reason;
  };
  // A name each: the parameters stay on the parameter server after the node ends.
  const Case cases[] = {
      {"board_detector_node", "__name:=bad_detector _gaussian_sigma_px:=-1.0", 1, "gaussian_sigma_px"},
      {"stereo_calibrator_node", "__name:=bad_calibrator _square_m:=-1.0", 1, "option square_m = -1 is out of its range"},
      {"stereo_calibrator_node", "__name:=bad_calibrator_queue _queue_size:=0", 1, "option queue_size = 0 is out of its range [1, 10000]"},
      {"stereo_calibrator_node", "__name:=bad_calibrator_boards _boards:=/nonexistent_boards.yaml", 2,
       "/nonexistent_boards.yaml"},
      {"stereo_calibrator_node", "__name:=bad_calibrator_both _boards:=/nonexistent_boards.yaml _square_m:=0.05", 1,
       "give ~boards (a board catalogue) or ~square_m, not both"},
      {"stereo_rectifier_node", "__name:=bad_rectifier _interpolation:=bogus", 1,
       "option interpolation: 'bogus' is not nearest|linear|cubic|lanczos"},
      {"stereo_rectifier_node", "__name:=bad_rectifier_size _size_rect_px:=1242x0", 1,
       "~size_rect_px: 1242x0 must be positive on both sides, or 0x0"},
      {"stereo_rectifier_node", "__name:=bad_rectifier_file _calibration_file:=/nonexistent.txt", 2,
       "/nonexistent.txt"},
      {"stereo_odometry_node", "__name:=bad_odometry _min_inliers:=1", 1, "option min_inliers = 1 is out of its range"},
      {"stereo_odometry_node", "__name:=bad_odometry_queue _queue_size:=0", 1, "option queue_size = 0 is out of its range [1, 10000]"},
  };
  for (const Case& c : cases) {
    const testing_support::ToolRun run = this->run(c.node, c.args);
    const std::string output = run.out + run.err;  // rosconsole's stream depends on its configuration
    EXPECT_EQ(run.exit_code, c.exit_code) << c.node << " " << c.args << "\n" << output;
    EXPECT_NE(output.find("FATAL"), std::string::npos) << c.node << " " << c.args << "\n" << output;
    EXPECT_NE(output.find(c.reason), std::string::npos) << c.node << " " << c.args << "\n" << output;
  }
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "node_startup_test");
  return RUN_ALL_TESTS();
}
