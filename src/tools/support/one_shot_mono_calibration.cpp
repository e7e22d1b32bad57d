#include "one_shot_mono_calibration.h"

#include <cmath>

#include <opencv2/calib3d.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::tools {

MonoCalibrationResult calibrateOneShotMono(const std::vector<core::Board>& boards, const cv::Size& image_size,
                                           const MonoCalibrationOptions& options) {
  if (boards.empty()) throw core::CalibrationError("one-shot mono calibration needs at least one board");
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (const core::Board& board : boards) {
    std::vector<cv::Point3f> object;
    for (int r = 0; r < board.rows; ++r) {
      for (int c = 0; c < board.cols; ++c) {
        object.emplace_back(static_cast<float>(c * options.square_m), static_cast<float>(r * options.square_m), 0.0f);
      }
    }
    object_points.push_back(std::move(object));
    image_points.emplace_back(board.corners_px.begin(), board.corners_px.end());
  }

  cv::Mat K(options.initial.K()), D(options.initial.D());
  std::vector<cv::Mat> rvecs, tvecs;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-12);
  try {
    if (options.start == MonoCalibrationStart::kStagedGuess) {
      D = cv::Mat::zeros(1, 5, CV_64F);
      D.at<double>(0) = options.initial.k1;
      cv::calibrateCamera(
          object_points, image_points, image_size, K, D, rvecs, tvecs,
          cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST, criteria);
    }
    const int flags = options.start == MonoCalibrationStart::kOpenCv ? 0 : cv::CALIB_USE_INTRINSIC_GUESS;
    cv::calibrateCamera(object_points, image_points, image_size, K, D, rvecs, tvecs, flags, criteria);
  } catch (const cv::Exception& e) {
    throw core::CalibrationError(std::string("cv::calibrateCamera failed: ") + e.what());
  }

  MonoCalibrationResult result;
  result.camera.width_px = image_size.width;
  result.camera.height_px = image_size.height;
  result.camera.setK(cv::Matx33d(K));
  result.camera.setD(cv::Matx<double, 1, 5>(D));
  double total_squared = 0.0;
  size_t total_count = 0;
  for (size_t b = 0; b < boards.size(); ++b) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object_points[b], rvecs[b], tvecs[b], K, D, projected);
    double squared = 0.0;
    for (size_t i = 0; i < projected.size(); ++i) {
      const cv::Point2f d = projected[i] - image_points[b][i];
      squared += static_cast<double>(d.dot(d));
    }
    total_squared += squared;
    total_count += projected.size();
    result.board_rms_px.push_back(std::sqrt(squared / static_cast<double>(projected.size())));
  }
  result.rms_px = std::sqrt(total_squared / static_cast<double>(total_count));
  return result;
}

}  // namespace oneshot_calib::tools
