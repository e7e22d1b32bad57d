#pragma once
/// Conversion of sensor_msgs/Image to the grey image the detector takes.
#include <opencv2/core.hpp>
#include <sensor_msgs/Image.h>

namespace oneshot_calib {

/// The image as grey: CV_8UC1 for mono8, bgr8, rgb8, bgra8, rgba8 and bayer_*8;
/// CV_16UC1 for mono16 and bayer_*16. mono8 and mono16 share the message's data
/// (keep `msg` alive while using the result). Throws core::InvalidInputError naming
/// the problem for an empty image, an unsupported encoding or inconsistent sizes.
cv::Mat toGrey(const sensor_msgs::ImageConstPtr& msg);

}  // namespace oneshot_calib
