#pragma once
/// New corners for the odometry front end: FAST corners, strongest first, at most
/// features_per_cell per cell of a bucketing grid (counting the features already
/// tracked there), none nearer than min_distance_px to another feature, none where
/// the stereo patch would leave the image; so that features cover the whole image.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/odometry/odometry_front_end.h"

namespace oneshot_calib::core {

class FeatureDetector {
 public:
  explicit FeatureDetector(const OdometryFrontEndOptions& options) : options_(options) {}

  /// New corners of `image` (CV_8UC1) beside the `tracked` features.
  std::vector<cv::Point2f> detect(const cv::Mat& image, const std::vector<cv::Point2f>& tracked) const;

 private:
  OdometryFrontEndOptions options_;
};

}  // namespace oneshot_calib::core
