#pragma once
/// Conversions between the core's CameraInfoCalibration and sensor_msgs/CameraInfo.
#include <sensor_msgs/CameraInfo.h>

#include "oneshot_calib/io/camera_info_yaml.h"

namespace oneshot_calib {

/// Size, K, plumb_bob D, R, P; header, binning and ROI left at their defaults.
sensor_msgs::CameraInfo toMsg(const core::CameraInfoCalibration& info);
/// Throws core::InvalidInputError unless the model is plumb_bob with 5 (or no)
/// coefficients and the image size is set, and for binning above 1 or an ROI
/// smaller than the image (neither is supported).
core::CameraInfoCalibration fromMsg(const sensor_msgs::CameraInfo& msg);

}  // namespace oneshot_calib
