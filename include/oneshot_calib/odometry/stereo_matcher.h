#pragma once
/// Left-right matching of the odometry front end on rectified images: each left
/// feature's patch compared with the right image's at every disparity up to
/// max_disparity_px (zero-mean normalised cross-correlation of 8-bit patches at the
/// feature's nearest pixel, integer arithmetic), on its own row and the rows around it
/// (a calibration other than the images' true one leaves the rows up to
/// max_vertical_offset_px apart). The best disparity and row offset are refined to
/// sub-pixel by parabolas through their neighbours' scores and applied at the feature's
/// sub-pixel position; a match is kept when the right patch, matched back along its row
/// into the left image, lands within max_left_right_px of the feature.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/odometry/odometry_front_end.h"

namespace oneshot_calib::core {

/// The right image's position of a left feature [px].
struct StereoMatch {
  float u_right_px = 0.0f;
  float v_right_px = 0.0f;
};

class StereoMatcher {
 public:
  explicit StereoMatcher(const OdometryFrontEndOptions& options) : options_(options) {}

  /// The match of the left feature at left_px. Rows searched: with `expected_offset_px`
  /// (v_right - v_left, e.g. the track's at the previous frame) from that row offset
  /// uphill to the best-scoring one; without, every offset within
  /// max_vertical_offset_px. None when the best score is below min_match_score, the
  /// best disparity or row offset is at the end of the searched range, the patch
  /// leaves an image or the match back disagrees.
  std::optional<StereoMatch> match(const cv::Mat& left, const cv::Mat& right, const cv::Point2f& left_px,
                                   std::optional<float> expected_offset_px) const;

 private:
  /// Scores of the patch of `from` at pixel p against the patches of `to` at row
  /// v + row_offset and disparities 0..max_disparity towards smaller u (direction -1)
  /// or larger u (+1); index j is the patch whose left edge is the j-th searched
  /// column (disparity max_disparity - j for direction -1, j for +1). All -1 where
  /// `to` has no such row.
  std::vector<float> rowScores(const cv::Mat& from, const cv::Mat& to, const cv::Point& p, int direction,
                               int row_offset, int max_disparity) const;

  OdometryFrontEndOptions options_;
};

}  // namespace oneshot_calib::core
