#include "oneshot_calib/odometry/odometry_front_end.h"

#include <algorithm>
#include <ctime>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/feature_detector.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/odometry/stereo_matcher.h"
#include "oneshot_calib/odometry/temporal_tracker.h"

namespace oneshot_calib::core {
namespace {

/// Adds the CPU time since *start to *total (when given) [ms]; resets *start to now.
void lap(std::clock_t* start, double* total) {
  const std::clock_t now = std::clock();
  if (total != nullptr) *total += 1e3 * static_cast<double>(now - *start) / CLOCKS_PER_SEC;
  *start = now;
}

}  // namespace

OdometryFrontEnd::OdometryFrontEnd(const OdometryFrontEndOptions& options) : options_(options) {
  checkOptions(options);
  if (options.patch_size_px % 2 == 0) throw InvalidInputError("option patch_size_px must be odd");
}

TrackedFrame OdometryFrontEnd::process(const cv::Mat& left_rect, const cv::Mat& right_rect,
                                       OdometryFrontEndTimings* timings) {
  if (left_rect.type() != CV_8UC1 || right_rect.type() != CV_8UC1 || left_rect.size() != right_rect.size() ||
      left_rect.empty()) {
    throw InvalidInputError("odometry front end: both images must be 8-bit grey of one size");
  }
  if (!previous_pyramid_.empty() && left_rect.size() != size_px_) {
    throw InvalidInputError("odometry front end: frame of " + std::to_string(left_rect.cols) + "x" +
                            std::to_string(left_rect.rows) + " px after frames of " + std::to_string(size_px_.width) +
                            "x" + std::to_string(size_px_.height) + " px");
  }
  size_px_ = left_rect.size();
  std::clock_t clock = std::clock();
  const TemporalTracker tracker(options_);
  std::vector<cv::Mat> pyramid = tracker.pyramid(left_rect);
  std::vector<cv::Point2f> positions;
  if (!previous_pyramid_.empty()) {
    std::vector<cv::Point2f> previous;
    for (const Track& track : tracks_) previous.push_back(track.left_px);
    std::vector<bool> found;
    tracker.track(previous_pyramid_, pyramid, previous, &positions, &found);
    std::vector<Track> kept;
    for (size_t i = 0; i < tracks_.size(); ++i) {
      if (found[i]) kept.push_back({tracks_[i].id, positions[i], tracks_[i].row_offset_px});
    }
    tracks_ = std::move(kept);
  }
  lap(&clock, timings ? &timings->tracking_ms : nullptr);
  positions.clear();
  for (const Track& track : tracks_) positions.push_back(track.left_px);
  for (const cv::Point2f& corner : FeatureDetector(options_).detect(left_rect, positions)) {
    tracks_.push_back({next_id_++, corner, std::nullopt});
  }
  lap(&clock, timings ? &timings->detection_ms : nullptr);
  const StereoMatcher matcher(options_);
  // Where new features' rows are searched from: the tracks' median row offset; when no
  // track has one (the first frame), the median of every feature's match over all
  // offsets (a search that wide finds more false matches than a local one: it only
  // places the local searches).
  std::vector<float> offsets;
  for (const Track& track : tracks_) {
    if (track.row_offset_px) offsets.push_back(*track.row_offset_px);
  }
  if (offsets.empty()) {
    for (const Track& track : tracks_) {
      const std::optional<StereoMatch> match = matcher.match(left_rect, right_rect, track.left_px, std::nullopt);
      if (match) offsets.push_back(match->v_right_px - track.left_px.y);
    }
  }
  std::optional<float> median_offset;
  if (!offsets.empty()) {
    std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
    median_offset = offsets[offsets.size() / 2];
  }
  TrackedFrame frame;
  std::vector<Track> matched;
  for (Track& track : tracks_) {
    const std::optional<StereoMatch> match =
        matcher.match(left_rect, right_rect, track.left_px, track.row_offset_px ? track.row_offset_px : median_offset);
    if (!match) continue;
    track.row_offset_px = match->v_right_px - track.left_px.y;
    matched.push_back(track);
    frame.push_back({track.id, track.left_px.x, track.left_px.y, match->u_right_px, match->v_right_px});
  }
  tracks_ = std::move(matched);
  previous_pyramid_ = std::move(pyramid);
  lap(&clock, timings ? &timings->matching_ms : nullptr);
  return frame;
}

}  // namespace oneshot_calib::core
