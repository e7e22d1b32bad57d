#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/board_error_split.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace core = oneshot_calib::core;

namespace {

/// A 7x5 grid of 12 px squares seen in perspective.
std::vector<cv::Point2d> perspectiveGrid() {
  const cv::Matx33d H(0.9, 0.1, 300.0, -0.05, 1.1, 200.0, 2e-4, -1e-4, 1.0);
  std::vector<cv::Point2d> corners;
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 5; ++c) {
      const cv::Vec3d p = H * cv::Vec3d(12.0 * c, 12.0 * r, 1.0);
      corners.emplace_back(p[0] / p[2], p[1] / p[2]);
    }
  return corners;
}

}  // namespace

TEST(BoardErrorSplit, AHomographyIsAllWarp) {
  const std::vector<cv::Point2d> truth = perspectiveGrid();
  // A small extra homography: a whole-board warp of a few hundredths of a pixel.
  const cv::Matx33d W(1.0 + 1e-4, 0.0, -0.03, 0.0, 1.0 - 1e-4, 0.02, 1e-6, -1e-6, 1.0);
  std::vector<cv::Point2d> detected;
  for (const cv::Point2d& p : truth) {
    const cv::Vec3d q = W * cv::Vec3d(p.x, p.y, 1.0);
    detected.emplace_back(q[0] / q[2], q[1] / q[2]);
  }
  const core::BoardErrorSplit split = core::splitBoardError(truth, detected);
  EXPECT_EQ(split.corners, 35);
  EXPECT_GT(split.total_ms_px2, 1e-4);
  EXPECT_NEAR(split.warp_ms_px2, split.total_ms_px2, 1e-3 * split.total_ms_px2);
  EXPECT_LT(split.rest_ms_px2, 1e-5 * split.total_ms_px2);
  ASSERT_EQ(split.warp_px.size(), truth.size());
  EXPECT_NEAR(split.warp_px[0].x, detected[0].x - truth[0].x, 1e-5);
  // White noise of that RMS leaves only about 8 / 70 of it in the warp part.
  EXPECT_GT(split.warpRatio(), 5.0);
}

TEST(BoardErrorSplit, WhiteNoiseGivesARatioNearOne) {
  const std::vector<cv::Point2d> truth = perspectiveGrid();
  core::DeterministicRng rng(7);
  core::BoardErrorSplit pooled;
  for (int board = 0; board < 200; ++board) {
    std::vector<cv::Point2d> detected = truth;
    for (cv::Point2d& p : detected) p += 0.02 * cv::Point2d(rng.normal(), rng.normal());
    pooled.add(core::splitBoardError(truth, detected, 5, static_cast<std::uint64_t>(board)));
  }
  EXPECT_EQ(pooled.corners, 200 * 35);
  EXPECT_TRUE(pooled.warp_px.empty());
  EXPECT_NEAR(std::sqrt(pooled.total_ms_px2), 0.02 * std::sqrt(2.0), 0.001);
  // A homography takes 8 of the 70 coordinates' degrees of freedom.
  EXPECT_NEAR(pooled.warp_ms_px2 / pooled.total_ms_px2, 8.0 / 70.0, 0.015);
  EXPECT_NEAR(pooled.white_warp_ms_px2 / pooled.total_ms_px2, 8.0 / 70.0, 0.015);
  EXPECT_NEAR(pooled.warpRatio(), 1.0, 0.12);
  // The homography is fitted by its geometric error, so the split is nearly orthogonal.
  EXPECT_NEAR(pooled.rest_ms_px2 + pooled.warp_ms_px2, pooled.total_ms_px2, 0.03 * pooled.total_ms_px2);
}

TEST(BoardErrorSplit, RejectsMismatchedOrTooFewCorners) {
  const std::vector<cv::Point2d> truth = perspectiveGrid();
  std::vector<cv::Point2d> shorter(truth.begin(), truth.end() - 1);
  EXPECT_THROW(core::splitBoardError(truth, shorter), core::InvalidInputError);
  const std::vector<cv::Point2d> four(truth.begin(), truth.begin() + 4);
  EXPECT_THROW(core::splitBoardError(four, four), core::InvalidInputError);
  EXPECT_THROW(core::splitBoardError(truth, truth, 0), core::InvalidInputError);
}
