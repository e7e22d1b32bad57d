#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oneshot_calib/evaluation/detection_evaluation.h"

namespace core = oneshot_calib::core;

namespace {

core::Board grid(int rows, int cols, cv::Point2d origin, double step_px) {
  core::Board b;
  b.rows = rows;
  b.cols = cols;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) b.corners_px.push_back(origin + cv::Point2d(c * step_px, r * step_px));
  }
  return b;
}

/// The same corners listed as a cols x rows grid (columns become rows).
core::Board transposed(const core::Board& b) {
  core::Board t;
  t.rows = b.cols;
  t.cols = b.rows;
  for (int r = 0; r < t.rows; ++r) {
    for (int c = 0; c < t.cols; ++c) t.corners_px.push_back(b.corner(c, r));
  }
  return t;
}

}  // namespace

TEST(ErrorStats, RmsPercentileAndMax) {
  std::vector<double> errors;
  for (int i = 1; i <= 100; ++i) errors.push_back(0.01 * i);
  std::reverse(errors.begin(), errors.end());
  const core::ErrorStats s = core::errorStats(errors);
  EXPECT_EQ(s.count, 100u);
  EXPECT_NEAR(s.max_px, 1.0, 1e-12);
  EXPECT_NEAR(s.p95_px, 0.95, 1e-12);
  EXPECT_NEAR(s.rms_px, std::sqrt(338350.0 / 100.0) * 0.01, 1e-12);
  EXPECT_EQ(core::errorStats({}).count, 0u);
}

TEST(DetectionEvaluation, MatchesShiftedDetectionsAndMeasuresTheirError) {
  const std::vector<core::Board> truth = {grid(3, 4, {10, 10}, 10), grid(5, 7, {200, 50}, 12)};
  std::vector<core::Board> detected = {truth[1], truth[0]};
  for (cv::Point2d& p : detected[0].corners_px) p += cv::Point2d(0.03, -0.04);
  const core::DetectionEvaluation e = core::evaluateDetections(truth, detected);
  ASSERT_EQ(e.matches.size(), 2u);
  EXPECT_TRUE(e.missed.empty());
  EXPECT_TRUE(e.false_boards.empty());
  EXPECT_EQ(e.matches[0].truth_index, 0);
  EXPECT_EQ(e.matches[0].detected_index, 1);
  EXPECT_EQ(e.matches[1].detected_index, 0);
  EXPECT_TRUE(e.matches[0].same_order && e.matches[1].same_order);
  EXPECT_EQ(e.corners.count, 12u + 35u);
  EXPECT_NEAR(e.corners.max_px, 0.05, 1e-9);
  EXPECT_NEAR(e.corners.rms_px, 0.05 * std::sqrt(35.0 / 47.0), 1e-9);
}

TEST(DetectionEvaluation, ReorderedGridsMatchButAreFlagged) {
  const core::Board truth = grid(3, 5, {0, 0}, 10);
  core::Board reversed = truth;
  std::reverse(reversed.corners_px.begin(), reversed.corners_px.end());
  for (const core::Board& d : {reversed, transposed(truth)}) {
    const core::DetectionEvaluation e = core::evaluateDetections({truth}, {d});
    ASSERT_EQ(e.matches.size(), 1u);
    EXPECT_FALSE(e.matches[0].same_order);
    EXPECT_NEAR(e.corners.max_px, 0.0, 1e-12);
  }
}

TEST(DetectionEvaluation, CountsMissedPartialAndFalseBoards) {
  const std::vector<core::Board> truth = {grid(3, 3, {0, 0}, 10), grid(4, 6, {100, 0}, 10)};
  const std::vector<core::Board> detected = {
      grid(3, 3, {0.5, 0.2}, 10),   // matches truth 0
      grid(3, 5, {110, 10}, 10),    // rows 1-3, cols 1-5 of truth 1: partial
      grid(3, 3, {300, 300}, 10),   // nowhere near a true board: false
      grid(3, 3, {100, 0}, 20)};    // every other corner of truth 1: wrong topology, false
  const core::DetectionEvaluation e = core::evaluateDetections(truth, detected);
  ASSERT_EQ(e.matches.size(), 1u);
  EXPECT_EQ(e.matches[0].truth_index, 0);
  EXPECT_EQ(e.missed, std::vector<int>({1}));
  ASSERT_EQ(e.partial.size(), 1u);
  EXPECT_EQ(e.partial[0].truth_index, 1);
  EXPECT_EQ(e.partial[0].detected_index, 1);
  EXPECT_TRUE(e.partial[0].same_order);
  EXPECT_EQ(e.partial[0].corner_errors_px.size(), 15u);
  EXPECT_EQ(e.false_boards, std::vector<int>({2, 3}));
  EXPECT_EQ(e.corners.count, 9u);
}

TEST(DetectionEvaluation, PartialBoardsInAnotherOrderAreFlagged) {
  const core::Board truth = grid(4, 6, {0, 0}, 10);
  core::Board part = transposed(grid(3, 4, {20, 10}, 10));
  const core::DetectionEvaluation e = core::evaluateDetections({truth}, {part});
  ASSERT_EQ(e.partial.size(), 1u);
  EXPECT_FALSE(e.partial[0].same_order);
  // A part hanging over the board's edge is not a part of it.
  const core::DetectionEvaluation over = core::evaluateDetections({truth}, {grid(3, 4, {30, 10}, 10)});
  EXPECT_TRUE(over.partial.empty());
  EXPECT_EQ(over.false_boards, std::vector<int>({0}));
}

TEST(DetectionEvaluation, EachTrueBoardMatchesOneDetectionTheClosest) {
  const std::vector<core::Board> truth = {grid(3, 3, {0, 0}, 10)};
  const std::vector<core::Board> detected = {grid(3, 3, {1.0, 0}, 10), grid(3, 3, {0.1, 0}, 10)};
  const core::DetectionEvaluation e = core::evaluateDetections(truth, detected);
  ASSERT_EQ(e.matches.size(), 1u);
  EXPECT_EQ(e.matches[0].detected_index, 1);
  EXPECT_EQ(e.false_boards, std::vector<int>({0}));
  core::EvaluationOptions strict;
  strict.max_match_rms_px = 0.05;
  EXPECT_TRUE(core::evaluateDetections(truth, detected, strict).matches.empty());
}
