#include "oneshot_calib/ros/camera_info_conversions.h"

#include <sensor_msgs/distortion_models.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_validation.h"

namespace oneshot_calib {

sensor_msgs::CameraInfo toMsg(const core::CameraInfoCalibration& info) {
  sensor_msgs::CameraInfo msg;
  msg.width = static_cast<uint32_t>(info.model.width_px);
  msg.height = static_cast<uint32_t>(info.model.height_px);
  msg.distortion_model = sensor_msgs::distortion_models::PLUMB_BOB;
  const cv::Matx33d K = info.model.K();
  const cv::Matx<double, 1, 5> D = info.model.D();
  msg.D.assign(D.val, D.val + 5);
  for (int i = 0; i < 9; ++i) {
    msg.K[i] = K.val[i];
    msg.R[i] = info.R(i / 3, i % 3);
  }
  for (int i = 0; i < 12; ++i) msg.P[i] = info.P(i / 4, i % 4);
  return msg;
}

core::CameraInfoCalibration fromMsg(const sensor_msgs::CameraInfo& msg) {
  if (msg.width == 0 || msg.height == 0) throw core::InvalidInputError("camera_info without an image size");
  core::checkMessageImageSize(msg.width, msg.height, "camera_info width x height");
  if (msg.binning_x > 1 || msg.binning_y > 1) {
    throw core::InvalidInputError("camera_info binning " + std::to_string(msg.binning_x) + "x" +
                                  std::to_string(msg.binning_y) +
                                  " is not supported: calibrate and rectify full-resolution images");
  }
  const sensor_msgs::RegionOfInterest& roi = msg.roi;
  const bool full_roi = roi.x_offset == 0 && roi.y_offset == 0 &&
                        ((roi.width == 0 && roi.height == 0) || (roi.width == msg.width && roi.height == msg.height));
  if (!full_roi) {
    throw core::InvalidInputError("camera_info ROI " + std::to_string(roi.width) + "x" + std::to_string(roi.height) +
                                  "+" + std::to_string(roi.x_offset) + "+" + std::to_string(roi.y_offset) +
                                  " is not supported: only full " + std::to_string(msg.width) + "x" +
                                  std::to_string(msg.height) + " images");
  }
  const bool plumb_bob = msg.distortion_model == sensor_msgs::distortion_models::PLUMB_BOB;
  if (!(plumb_bob && msg.D.size() == 5) && !msg.D.empty()) {
    throw core::InvalidInputError("camera_info distortion '" + msg.distortion_model + "' with " +
                                  std::to_string(msg.D.size()) + " coefficients: only plumb_bob with 5 is supported");
  }
  core::CameraInfoCalibration info;
  info.model.width_px = static_cast<int>(msg.width);
  info.model.height_px = static_cast<int>(msg.height);
  info.model.setK(cv::Matx33d(msg.K.data()));
  if (!msg.D.empty()) info.model.setD(cv::Matx<double, 1, 5>(msg.D.data()));
  for (int i = 0; i < 9; ++i) info.R(i / 3, i % 3) = msg.R[i];
  for (int i = 0; i < 12; ++i) info.P(i / 4, i % 4) = msg.P[i];
  return info;
}

}  // namespace oneshot_calib
