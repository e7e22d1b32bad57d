#pragma once
/// The one conversion of images to the grey image the detector takes, for every image
/// consumer: image files (tools), rosbag and sensor_msgs/Image messages (ROS layer).
#include <opencv2/core.hpp>

namespace oneshot_calib::core {

/// How the channels of an image are ordered: colour images (3 channels, or 4 with
/// alpha last) in BGR or RGB order; one-channel images grey or a Bayer mosaic, named
/// by its first row as ROS does (bayer_rggb: R G on even rows, G B on odd ones).
enum class PixelOrder { bgr, rgb, bayer_rggb, bayer_bggr, bayer_gbrg, bayer_grbg };

/// The image as grey, CV_8UC1 or CV_16UC1 like its depth: one-channel images are
/// returned as they are (sharing data) unless the order is a Bayer pattern, which is
/// demosaiced; colour images are converted in the given order (PixelOrder::bgr is
/// OpenCV's, the order cv::imread gives). Throws InvalidInputError for an empty image,
/// a depth other than 8 or 16 bit unsigned, or another number of channels.
cv::Mat toGrey(const cv::Mat& image, PixelOrder order = PixelOrder::bgr);

}  // namespace oneshot_calib::core
