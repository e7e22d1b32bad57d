#include "oneshot_calib/ros/grey_image.h"

#include <map>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/grey_image.h"

namespace oneshot_calib {
namespace {

namespace enc = sensor_msgs::image_encodings;

/// The pixel order of each supported encoding (mono images: bgr, which leaves them as they are).
const std::map<std::string, core::PixelOrder>& pixelOrders() {
  static const std::map<std::string, core::PixelOrder> orders = {
      {enc::MONO8, core::PixelOrder::bgr},
      {enc::MONO16, core::PixelOrder::bgr},
      {enc::BGR8, core::PixelOrder::bgr},
      {enc::RGB8, core::PixelOrder::rgb},
      {enc::BGRA8, core::PixelOrder::bgr},
      {enc::RGBA8, core::PixelOrder::rgb},
      {enc::BAYER_RGGB8, core::PixelOrder::bayer_rggb},
      {enc::BAYER_BGGR8, core::PixelOrder::bayer_bggr},
      {enc::BAYER_GBRG8, core::PixelOrder::bayer_gbrg},
      {enc::BAYER_GRBG8, core::PixelOrder::bayer_grbg},
      {enc::BAYER_RGGB16, core::PixelOrder::bayer_rggb},
      {enc::BAYER_BGGR16, core::PixelOrder::bayer_bggr},
      {enc::BAYER_GBRG16, core::PixelOrder::bayer_gbrg},
      {enc::BAYER_GRBG16, core::PixelOrder::bayer_grbg},
  };
  return orders;
}

std::string supportedList() {
  std::string list;
  for (const auto& entry : pixelOrders()) list += (list.empty() ? "" : ", ") + entry.first;
  return list;
}

}  // namespace

cv::Mat toGrey(const sensor_msgs::ImageConstPtr& msg) {
  if (msg->width == 0 || msg->height == 0) {
    throw core::InvalidInputError("empty image (" + std::to_string(msg->width) + "x" + std::to_string(msg->height) +
                                  ")");
  }
  const auto order = pixelOrders().find(msg->encoding);
  if (order == pixelOrders().end()) {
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
  return core::toGrey(cv_bridge::toCvShare(msg)->image, order->second);
}

}  // namespace oneshot_calib
