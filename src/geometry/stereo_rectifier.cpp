#include "oneshot_calib/geometry/stereo_rectifier.h"

#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

StereoRectifier::StereoRectifier(const StereoCalibration& calibration, const RectifierOptions& options)
    : StereoRectifier(RectifiedCamera::fromCalibration(calibration, CameraId::kLeft),
                      RectifiedCamera::fromCalibration(calibration, CameraId::kRight), options) {}

StereoRectifier::StereoRectifier(const StereoCalibration& input, const StereoCalibration& target,
                                 const RectifierOptions& options)
    : left_(RectifiedCamera::fromCalibration(input, CameraId::kLeft),
            RectifiedCamera::fromCalibration(target, CameraId::kLeft), options),
      right_(RectifiedCamera::fromCalibration(input, CameraId::kRight),
             RectifiedCamera::fromCalibration(target, CameraId::kRight), options) {}

StereoRectifier::StereoRectifier(const RectifiedCamera& left, const RectifiedCamera& right,
                                 const RectifierOptions& options)
    : left_(left, options), right_(right, options) {}

void StereoRectifier::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat* left_rect,
                              cv::Mat* right_rect) const {
  try {
    left_.rectify(left, left_rect);
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(std::string("left ") + e.what());
  }
  try {
    right_.rectify(right, right_rect);
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(std::string("right ") + e.what());
  }
}

}  // namespace oneshot_calib::core
