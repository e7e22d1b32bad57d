#include "oneshot_calib/io/grey_image.h"

#include <string>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// The cvtColor code from `channels` in `order` to grey; -1: already grey. OpenCV
/// names Bayer patterns by their second row, hence rggb -> BayerBG and so on.
int greyConversion(int channels, PixelOrder order) {
  const bool rgb = order == PixelOrder::rgb;
  switch (channels) {
    case 3:
      return rgb ? cv::COLOR_RGB2GRAY : cv::COLOR_BGR2GRAY;
    case 4:
      return rgb ? cv::COLOR_RGBA2GRAY : cv::COLOR_BGRA2GRAY;
    default:
      break;
  }
  switch (order) {
    case PixelOrder::bayer_rggb:
      return cv::COLOR_BayerBG2GRAY;
    case PixelOrder::bayer_bggr:
      return cv::COLOR_BayerRG2GRAY;
    case PixelOrder::bayer_gbrg:
      return cv::COLOR_BayerGR2GRAY;
    case PixelOrder::bayer_grbg:
      return cv::COLOR_BayerGB2GRAY;
    default:
      return -1;
  }
}

}  // namespace

cv::Mat toGrey(const cv::Mat& image, PixelOrder order) {
  if (image.empty()) throw InvalidInputError("empty image");
  if (image.depth() != CV_8U && image.depth() != CV_16U) {
    throw InvalidInputError("image depth " + std::to_string(image.depth()) + " is neither 8 nor 16 bit unsigned");
  }
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4) {
    throw InvalidInputError("image with " + std::to_string(channels) + " channels (expected 1, 3 or 4)");
  }
  const int code = greyConversion(channels, order);
  if (code < 0) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, code);
  return grey;
}

}  // namespace oneshot_calib::core
