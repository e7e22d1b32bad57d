// The stereo matcher (odometry/stereo_matcher.h) on a random texture whose right image
// is the left one shifted by a known disparity and a known row offset, as images
// rectified with a mis-set calibration are: the match found on the right row, both
// coordinates to sub-pixel, from an expected offset and with none.
#include "oneshot_calib/odometry/stereo_matcher.h"

#include <gtest/gtest.h>

#include "oneshot_calib/odometry/feature_detector.h"
#include "support/textured_images.h"

namespace oneshot_calib::core {
namespace {

using test::shifted;
using test::texture;

struct Errors {
  int matched = 0, right = 0;  ///< matches; those within 0.2 px (u) and 0.25 px (v) of the truth
  double worst_u_px = 0.0, worst_v_px = 0.0, sum_v_px = 0.0;  ///< over the right ones
  std::vector<float> offsets_px;                              ///< every match's v_right - v_left
};

/// Every corner of a texture matched into its copy shifted by (-disparity, row offset).
Errors matchShifted(double disparity_px, double row_offset_px, std::optional<float> expected_offset_px,
                    const OdometryFrontEndOptions& options, size_t* corner_count = nullptr) {
  const cv::Mat world = texture(cv::Size(720, 300), 11);
  const cv::Rect view(40, 30, 640, 240);
  const cv::Mat left = world(view).clone();
  const cv::Mat right = shifted(world, -disparity_px, row_offset_px)(view).clone();
  const std::vector<cv::Point2f> corners = FeatureDetector(options).detect(left, {});
  if (corner_count != nullptr) *corner_count = corners.size();
  const StereoMatcher matcher(options);
  Errors errors;
  for (const cv::Point2f& p : corners) {
    const std::optional<StereoMatch> match = matcher.match(left, right, p, expected_offset_px);
    if (!match) continue;
    ++errors.matched;
    errors.offsets_px.push_back(match->v_right_px - p.y);
    const double u_error = std::abs(p.x - match->u_right_px - disparity_px);
    const double v_error = std::abs(match->v_right_px - p.y - row_offset_px);
    if (u_error > 0.2 || v_error > 0.25) continue;
    ++errors.right;
    errors.worst_u_px = std::max(errors.worst_u_px, u_error);
    errors.worst_v_px = std::max(errors.worst_v_px, v_error);
    errors.sum_v_px += v_error;
  }
  return errors;
}

float median(std::vector<float> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

TEST(StereoMatcher, FindsTheRowOfARightImageOffsetVerticallyToSubPixel) {
  const OdometryFrontEndOptions options;
  for (const double row_offset_px : {0.0, 3.3, -6.7}) {
    // Every row offset searched: most matches right, their median on the true offset.
    size_t corners = 0;
    const Errors searched = matchShifted(31.6, row_offset_px, std::nullopt, options, &corners);
    ASSERT_GT(corners, 100u);
    EXPECT_GT(searched.right, static_cast<int>(0.8 * corners)) << row_offset_px;
    EXPECT_NEAR(median(searched.offsets_px), row_offset_px, 0.1);
    // From an expected offset a row off (a track's previous one), uphill to the true
    // rows: nearly every match right (a blob's corner may pass for another's), v to
    // sub-pixel.
    const Errors climbed = matchShifted(31.6, row_offset_px, static_cast<float>(row_offset_px + 1.0), options);
    EXPECT_GT(climbed.right, static_cast<int>(0.8 * corners)) << row_offset_px;
    EXPECT_GT(climbed.right, static_cast<int>(0.95 * climbed.matched)) << row_offset_px;
    EXPECT_LT(climbed.sum_v_px / climbed.right, 0.1) << row_offset_px;
  }
}

TEST(StereoMatcher, FindsNothingBeyondTheVerticalReach) {
  OdometryFrontEndOptions options;
  options.max_vertical_offset_px = 3;
  EXPECT_EQ(matchShifted(31.6, 5.0, 5.0f, options).right, 0);
  EXPECT_GT(matchShifted(31.6, 1.5, 1.5f, options).right, 100);
}

}  // namespace
}  // namespace oneshot_calib::core
