#include "oneshot_calib/geometry/camera_rectifier.h"

#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

std::string sizeText(const cv::Size& size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

/// Map value of a pixel without a source: far enough outside for any interpolation kernel.
constexpr float kNoSource = -1000.0F;

/// Throws InvalidInputError if `size` has more pixels than options.max_image_pixels.
void checkPixels(const char* what, const cv::Size& size, const RectifierOptions& options) {
  if (static_cast<double>(size.width) * size.height > options.max_image_pixels) {
    throw InvalidInputError(std::string(what) + " image " + sizeText(size) + " has more than max_image_pixels = " +
                            std::to_string(static_cast<long long>(options.max_image_pixels)) + " pixels");
  }
}

}  // namespace

CameraRectifier::CameraRectifier(const RectifiedCamera& camera, const RectifierOptions& options)
    : options_(options), input_size_px_(camera.rawSize()) {
  checkPixels("raw", camera.rawSize(), options);
  checkPixels("rectified", camera.rectifiedSize(), options);
  cv::Mat map_x, map_y;
  camera.rectifiedToRawMaps(&map_x, &map_y);
  setMaps(map_x, map_y);
}

CameraRectifier::CameraRectifier(const RectifiedCamera& input, const RectifiedCamera& target,
                                 const RectifierOptions& options)
    : options_(options), input_size_px_(input.rectifiedSize()) {
  if (input.rawSize() != target.rawSize()) {
    throw InvalidInputError("re-rectification: raw sizes differ (" + sizeText(input.rawSize()) + " and " +
                            sizeText(target.rawSize()) + ")");
  }
  checkPixels("input", input.rectifiedSize(), options);
  checkPixels("rectified", target.rectifiedSize(), options);
  const cv::Size size = target.rectifiedSize();
  cv::Mat map_x(size, CV_32FC1), map_y(size, CV_32FC1);
  map_x.forEach<float>([&](float& x, const int* position) {
    const int row = position[0], col = position[1];
    Eigen::Vector2d uv_raw, uv_input;
    float y = kNoSource;
    x = kNoSource;
    if (target.rectifiedToRaw({col, row}, &uv_raw) && input.rawToRectified(uv_raw, &uv_input)) {
      x = static_cast<float>(uv_input.x());
      y = static_cast<float>(uv_input.y());
    }
    map_y.at<float>(row, col) = y;
  });
  setMaps(map_x, map_y);
}

void CameraRectifier::setMaps(const cv::Mat& map_x, const cv::Mat& map_y) {
  const bool nearest = options_.interpolation == cv::INTER_NEAREST;
  cv::convertMaps(map_x, map_y, map_xy_, map_fraction_, CV_16SC2, nearest);
}

void CameraRectifier::rectify(const cv::Mat& image, cv::Mat* rectified) const {
  if (image.size() != input_size_px_) {
    throw InvalidInputError("image is " + sizeText(image.size()) + ", the calibration expects " +
                            sizeText(input_size_px_));
  }
  cv::remap(image, *rectified, map_xy_, map_fraction_, options_.interpolation, cv::BORDER_CONSTANT,
            cv::Scalar::all(options_.border_value));
}

cv::Mat CameraRectifier::rectify(const cv::Mat& image) const {
  cv::Mat rectified;
  rectify(image, &rectified);
  return rectified;
}

}  // namespace oneshot_calib::core
