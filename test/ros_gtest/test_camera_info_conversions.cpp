// fromMsg(sensor_msgs::CameraInfo): binning and an ROI smaller than the image are
// rejected with an error naming them (the rectifier's camera_info input); an ROI of
// the whole image, or none, is accepted.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/stereo_rectification.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/ros/camera_info_conversions.h"

namespace oneshot_calib {
namespace {

sensor_msgs::CameraInfo kittiLeft() {
  core::StereoCalibration calibration;
  calibration.rig = core::StereoRig::kitti_2011_09_26();
  calibration.rectification = core::computeRectification(calibration.rig);
  return toMsg(core::cameraInfoFromStereo(calibration, core::CameraId::kLeft, "left"));
}

std::string errorOf(const sensor_msgs::CameraInfo& info) {
  try {
    fromMsg(info);
  } catch (const core::InvalidInputError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraInfoConversions, RejectsBinningAndPartialRoi) {
  sensor_msgs::CameraInfo binned = kittiLeft();
  binned.binning_x = 2;
  binned.binning_y = 2;
  EXPECT_NE(errorOf(binned).find("binning 2x2"), std::string::npos) << errorOf(binned);

  sensor_msgs::CameraInfo cropped = kittiLeft();
  cropped.roi.x_offset = 10;
  cropped.roi.width = 640;
  cropped.roi.height = 480;
  EXPECT_NE(errorOf(cropped).find("ROI 640x480+10+0"), std::string::npos) << errorOf(cropped);

  sensor_msgs::CameraInfo full = kittiLeft();
  full.binning_x = 1;
  full.roi.width = full.width;
  full.roi.height = full.height;
  EXPECT_EQ(errorOf(full), "");
  EXPECT_EQ(errorOf(kittiLeft()), "");
  EXPECT_EQ(fromMsg(full).model.width_px, 1392);
}

// 65535 x 65535 (4.3e9 pixels) would make the rectifier allocate maps of tens of GB; a
// side of 2^31 or more would be negative as int.
TEST(CameraInfoConversions, RejectsAbsurdImageSizes) {
  for (const auto& [width, height] : std::vector<std::pair<uint32_t, uint32_t>>{
           {65535, 65535}, {70000, 70000}, {2147483648u, 1}, {4294967295u, 4294967295u}}) {
    sensor_msgs::CameraInfo info = kittiLeft();
    info.width = width;
    info.height = height;
    EXPECT_NE(errorOf(info).find("camera_info width x height"), std::string::npos) << width << "x" << height;
  }
}

}  // namespace
}  // namespace oneshot_calib
