#pragma once
/// The odometry front end, run once per sequence and reference calibration: rectified
/// stereo pairs in, every frame's stereo features (track_file.h) out. Per frame:
/// the tracks of the previous left image followed into this one (temporal_tracker.h),
/// new corners where the bucketing grid has room (feature_detector.h), each left
/// feature matched in the right image (stereo_matcher.h) from its track's row offset at
/// the previous frame (new features: from the median offset of the tracks; on the
/// first frame every offset is searched); tracks that find no stereo match end.
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

/// Options of the front end (schema: odometry_options_schema.h).
struct OdometryFrontEndOptions {
  int fast_threshold = 15;                 ///< FAST corner threshold [grey levels]
  int cell_size_px = 64;                   ///< side of a bucketing grid cell [px]
  int features_per_cell = 4;               ///< most features per cell
  double min_distance_px = 10.0;           ///< new corners at least this far from tracked features [px]
  int patch_size_px = 9;                   ///< side of the stereo matching patch (odd) [px]
  int max_disparity_px = 160;              ///< largest disparity searched [px]
  int max_vertical_offset_px = 12;         ///< rows searched above and below a feature's in the right image [px]
  double min_match_score = 0.9;            ///< least zero-mean normalised cross-correlation of a stereo match
  double max_left_right_px = 1.0;          ///< most disagreement of the match back, right to left [px]
  int klt_window_px = 21;                  ///< side of the KLT window [px]
  int klt_levels = 3;                      ///< KLT pyramid levels above the image
  double max_forward_backward_px = 0.5;    ///< forward-backward KLT disagreement that ends a track [px]
};

/// CPU time of the front end's stages, added up over process() calls [ms]: std::clock,
/// the process's CPU time, so a stage's own cost when the caller runs one thread.
struct OdometryFrontEndTimings {
  double tracking_ms = 0.0;   ///< image pyramid and KLT forward and backward (temporal_tracker.h)
  double detection_ms = 0.0;  ///< new corners (feature_detector.h)
  double matching_ms = 0.0;   ///< stereo matches (stereo_matcher.h)
};

class OdometryFrontEnd {
 public:
  /// Throws InvalidInputError for options out of range.
  explicit OdometryFrontEnd(const OdometryFrontEndOptions& options = {});

  /// The next frame: both images rectified, CV_8UC1, the size of the first frame's.
  /// Returns its features, sorted by track id. Throws InvalidInputError otherwise.
  /// With `timings`, each stage's CPU time is added to it.
  TrackedFrame process(const cv::Mat& left_rect, const cv::Mat& right_rect,
                       OdometryFrontEndTimings* timings = nullptr);

 private:
  struct Track {
    std::uint32_t id;
    cv::Point2f left_px;
    std::optional<float> row_offset_px;  ///< v_right - v_left at the last stereo match
  };

  OdometryFrontEndOptions options_;
  std::vector<cv::Mat> previous_pyramid_;
  cv::Size size_px_;
  std::vector<Track> tracks_;
  std::uint32_t next_id_ = 0;
};

}  // namespace oneshot_calib::core
