#pragma once
/// Temporal matching of the odometry front end: features of the previous left image
/// followed into the next one by pyramidal Lucas-Kanade (cv::calcOpticalFlowPyrLK), then
/// back; a feature is kept when it comes back within max_forward_backward_px of where
/// it started and lands inside the image.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/odometry/odometry_front_end.h"

namespace oneshot_calib::core {

class TemporalTracker {
 public:
  explicit TemporalTracker(const OdometryFrontEndOptions& options) : options_(options) {}

  /// The image's KLT pyramid (built once per image, used in both directions).
  std::vector<cv::Mat> pyramid(const cv::Mat& image) const;
  /// Positions in `next` of the `previous` points; found[i] false where the track ends.
  void track(const std::vector<cv::Mat>& previous_pyramid, const std::vector<cv::Mat>& next_pyramid,
             const std::vector<cv::Point2f>& previous, std::vector<cv::Point2f>* next,
             std::vector<bool>* found) const;

 private:
  OdometryFrontEndOptions options_;
};

}  // namespace oneshot_calib::core
