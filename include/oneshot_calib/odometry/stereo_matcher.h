#pragma once
/// Left-right matching of the odometry front end on rectified images: each left
/// feature's patch compared along the same row of the right image at every disparity
/// up to max_disparity_px (zero-mean normalised cross-correlation of 8-bit patches at
/// the feature's nearest pixel, integer arithmetic), the best disparity refined to
/// sub-pixel by a parabola through its neighbours' scores and applied at the feature's
/// sub-pixel position; kept when the right patch, matched back
/// along the row into the left image, lands within max_left_right_px of the feature.
#include <optional>

#include <opencv2/core.hpp>

#include "oneshot_calib/odometry/odometry_front_end.h"

namespace oneshot_calib::core {

class StereoMatcher {
 public:
  explicit StereoMatcher(const OdometryFrontEndOptions& options) : options_(options) {}

  /// The right image's u of the left feature at left_px, or none when a best score is
  /// below min_match_score, a best disparity is at the end of the searched range, the
  /// patch leaves an image or the match back disagrees.
  std::optional<float> match(const cv::Mat& left, const cv::Mat& right, const cv::Point2f& left_px) const;

 private:
  /// Best disparity of the patch of `from` at p along its row in `to`, searched towards
  /// smaller u (direction -1) or larger u (+1).
  std::optional<float> disparityAlongRow(const cv::Mat& from, const cv::Mat& to, const cv::Point2f& p,
                                         int direction) const;

  OdometryFrontEndOptions options_;
};

}  // namespace oneshot_calib::core
