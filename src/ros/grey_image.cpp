#include "oneshot_calib/ros/grey_image.h"

#include <map>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <opencv2/imgproc.hpp>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/errors.h"

namespace oneshot_calib {
namespace {

namespace enc = sensor_msgs::image_encodings;

/// cvtColor codes to grey; -1: already grey. ROS names Bayer patterns by their first
/// row, OpenCV by the second, hence rggb -> BayerBG and so on.
const std::map<std::string, int>& greyConversions() {
  static const std::map<std::string, int> codes = {
      {enc::MONO8, -1},
      {enc::MONO16, -1},
      {enc::BGR8, cv::COLOR_BGR2GRAY},
      {enc::RGB8, cv::COLOR_RGB2GRAY},
      {enc::BGRA8, cv::COLOR_BGRA2GRAY},
      {enc::RGBA8, cv::COLOR_RGBA2GRAY},
      {enc::BAYER_RGGB8, cv::COLOR_BayerBG2GRAY},
      {enc::BAYER_BGGR8, cv::COLOR_BayerRG2GRAY},
      {enc::BAYER_GBRG8, cv::COLOR_BayerGR2GRAY},
      {enc::BAYER_GRBG8, cv::COLOR_BayerGB2GRAY},
      {enc::BAYER_RGGB16, cv::COLOR_BayerBG2GRAY},
      {enc::BAYER_BGGR16, cv::COLOR_BayerRG2GRAY},
      {enc::BAYER_GBRG16, cv::COLOR_BayerGR2GRAY},
      {enc::BAYER_GRBG16, cv::COLOR_BayerGB2GRAY},
  };
  return codes;
}

std::string supportedList() {
  std::string list;
  for (const auto& entry : greyConversions()) list += (list.empty() ? "" : ", ") + entry.first;
  return list;
}

}  // namespace

cv::Mat toGrey(const sensor_msgs::ImageConstPtr& msg) {
  if (msg->width == 0 || msg->height == 0) {
    throw core::InvalidInputError("empty image (" + std::to_string(msg->width) + "x" + std::to_string(msg->height) +
                                  ")");
  }
  const auto code = greyConversions().find(msg->encoding);
  if (code == greyConversions().end()) {
    throw core::InvalidInputError("unsupported encoding '" + msg->encoding + "' (supported: " + supportedList() + ")");
  }
  const size_t row_bytes =
      static_cast<size_t>(msg->width) * enc::numChannels(msg->encoding) * (enc::bitDepth(msg->encoding) / 8);
  if (msg->step < row_bytes || msg->data.size() < static_cast<size_t>(msg->step) * msg->height) {
    throw core::InvalidInputError("inconsistent image: " + std::to_string(msg->width) + "x" +
                                  std::to_string(msg->height) + " " + msg->encoding + " with step " +
                                  std::to_string(msg->step) + " and " + std::to_string(msg->data.size()) +
                                  " data bytes");
  }
  const cv::Mat image = cv_bridge::toCvShare(msg)->image;
  if (code->second < 0) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, code->second);
  return grey;
}

}  // namespace oneshot_calib
