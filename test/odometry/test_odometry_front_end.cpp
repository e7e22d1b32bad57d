// The odometry front end on textured images with a known motion: a random texture as
// the left image, the right image the same shifted by a known disparity, the next
// frame shifted by a known image motion.
#include "oneshot_calib/odometry/odometry_front_end.h"

#include <gtest/gtest.h>

#include <map>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/feature_detector.h"
#include "support/textured_images.h"

namespace oneshot_calib::core {
namespace {

using test::shifted;
using test::texture;

TEST(OdometryFrontEnd, MatchesStereoToSubPixelAndTracksAKnownMotion) {
  const cv::Size size(640, 240);
  const cv::Mat world = texture(cv::Size(800, 300), 7);
  const cv::Rect view(80, 30, size.width, size.height);
  const double disparity_px = 23.4, motion_u_px = 4.3, motion_v_px = -1.6;
  const cv::Mat left0 = world(view).clone();
  const cv::Mat right0 = shifted(world, -disparity_px, 0.0)(view).clone();
  const cv::Mat left1 = shifted(world, motion_u_px, motion_v_px)(view).clone();
  const cv::Mat right1 = shifted(world, motion_u_px - disparity_px, motion_v_px)(view).clone();

  OdometryFrontEnd front_end;
  const TrackedFrame first = front_end.process(left0, right0);
  const TrackedFrame second = front_end.process(left1, right1);
  ASSERT_GT(first.size(), 150u);
  // The matcher searches the rows around a feature's too (stereo_matcher.h): a blob's
  // corner may pass for another's there now and then (the back end's RANSAC drops it).
  size_t right = 0;  // disparity within 0.15 px, v_right within 0.25 px of v_left (rows aligned)
  for (const StereoObservation& o : first) {
    if (std::abs(o.u_left_px - o.u_right_px - disparity_px) < 0.15f && std::abs(o.v_right_px - o.v_left_px) < 0.25f) {
      ++right;
    }
  }
  EXPECT_GT(right, 97 * first.size() / 100);
  std::map<std::uint32_t, StereoObservation> before;
  for (const StereoObservation& o : first) before[o.track_id] = o;
  int followed = 0;
  double worst_motion = 0.0, sum_motion = 0.0;
  for (size_t i = 0; i < second.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(second[i - 1].track_id, second[i].track_id);
    }
    const auto it = before.find(second[i].track_id);
    if (it == before.end()) continue;
    ++followed;
    const double error = std::hypot(second[i].u_left_px - it->second.u_left_px - motion_u_px,
                                    second[i].v_left_px - it->second.v_left_px - motion_v_px);
    worst_motion = std::max(worst_motion, error);
    sum_motion += error;
  }
  EXPECT_GT(followed, static_cast<int>(0.8 * first.size()));
  EXPECT_LT(sum_motion / followed, 0.1);  // measured 0.059 px (worst 0.16 px)
  EXPECT_LT(worst_motion, 0.25);
}

TEST(OdometryFrontEnd, SpreadsCornersOverTheGrid) {
  OdometryFrontEndOptions options;
  const cv::Mat image = texture(cv::Size(640, 256), 3);
  const std::vector<cv::Point2f> corners = FeatureDetector(options).detect(image, {});
  std::map<int, int> per_cell;
  for (const cv::Point2f& p : corners) {
    ++per_cell[static_cast<int>(p.y) / options.cell_size_px * 100 + static_cast<int>(p.x) / options.cell_size_px];
  }
  EXPECT_EQ(per_cell.size(), 40u);  // 10 x 4 cells, every one used
  for (const auto& [cell, count] : per_cell) EXPECT_LE(count, options.features_per_cell) << cell;
  for (size_t i = 0; i < corners.size(); ++i) {
    for (size_t j = i + 1; j < corners.size(); ++j) {
      EXPECT_GE(cv::norm(corners[i] - corners[j]), options.min_distance_px);
    }
  }
}

TEST(OdometryFrontEnd, RejectsImagesItCannotUse) {
  OdometryFrontEnd front_end;
  const cv::Mat grey = texture(cv::Size(320, 120), 1);
  EXPECT_THROW(front_end.process(grey, cv::Mat(120, 320, CV_8UC3)), InvalidInputError);
  EXPECT_THROW(front_end.process(grey, grey(cv::Rect(0, 0, 300, 120)).clone()), InvalidInputError);
  front_end.process(grey, grey);
  const cv::Mat smaller = texture(cv::Size(300, 120), 1);
  EXPECT_THROW(front_end.process(smaller, smaller), InvalidInputError);
  OdometryFrontEndOptions even;
  even.patch_size_px = 8;
  EXPECT_THROW(OdometryFrontEnd{even}, InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
