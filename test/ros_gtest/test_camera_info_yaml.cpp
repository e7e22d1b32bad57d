// Our left.yaml / right.yaml as ROS reads them: camera_calibration_parsers (the
// library behind camera_info_manager) must accept the files and find our numbers.
#include <gtest/gtest.h>

#include <camera_calibration_parsers/parse.h>
#include <sensor_msgs/CameraInfo.h>

#include <cstdio>
#include <unistd.h>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/geometry/stereo_rectification.h"

namespace oneshot_calib {
namespace {

TEST(CameraInfoYamlRos, CameraCalibrationParsersReadOurFiles) {
  core::StereoCalibration calibration;
  calibration.rig = core::StereoRig::kitti_2011_09_26();
  calibration.rectification = core::computeRectification(calibration.rig);
  for (const core::CameraId side : core::kStereoCameras) {
    const core::CameraInfoCalibration ours = core::cameraInfoFromStereo(calibration, side, core::cameraName(side));
    const std::string path =
        testing::TempDir() + "/" + std::to_string(getpid()) + "_" + core::cameraName(side) + ".yaml";
    core::writeCameraInfoYaml(path, ours);

    std::string camera_name;
    sensor_msgs::CameraInfo info;
    ASSERT_TRUE(camera_calibration_parsers::readCalibration(path, camera_name, info));
    EXPECT_EQ(camera_name, core::cameraName(side));
    EXPECT_EQ(info.width, 1392U);
    EXPECT_EQ(info.height, 512U);
    EXPECT_EQ(info.distortion_model, "plumb_bob");
    const cv::Matx33d K = ours.model.K();
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(info.K[i], K.val[i], 1e-9);
    ASSERT_EQ(info.D.size(), 5U);
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(info.D[i], ours.model.D().val[i], 1e-12);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(info.R[i], ours.R(i / 3, i % 3), 1e-12);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(info.P[i], ours.P(i / 4, i % 4), 1e-9);
    // ROS's stereo convention, like KITTI's: the right P carries Tx = -fx' * baseline.
    const double baseline_m = calibration.rectification.baseline_m();
    const double expected_Tx = side == core::CameraId::kLeft ? 0.0 : -info.P[0] * baseline_m;
    EXPECT_NEAR(info.P[3], expected_Tx, 1e-9);
    std::remove(path.c_str());
  }
}

}  // namespace
}  // namespace oneshot_calib
