#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/drawn_checkerboard.h"
#include "oneshot_calib/detection/board_drawing.h"
#include "oneshot_calib/errors.h"

namespace core = oneshot_calib::core;
using oneshot_calib::test::drawCheckerboard;

namespace {

/// Pixels whose B, G and R differ: drawn in colour, not grey.
int colouredPixels(const cv::Mat& bgr, const cv::Rect& roi) {
  int n = 0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      if (p[0] != p[1] || p[1] != p[2]) ++n;
    }
  }
  return n;
}

cv::Rect around(const cv::Point2d& p, int half) {
  return cv::Rect(cvRound(p.x) - half, cvRound(p.y) - half, 2 * half + 1, 2 * half + 1);
}

}  // namespace

TEST(BoardDrawing, DrawsEveryCornerInColourAndLeavesTheInputAlone) {
  const auto board = drawCheckerboard(cv::Size(320, 240), cv::Point(60, 50), 5, 7, 20, 0.8);
  const cv::Mat before = board.image.clone();
  const cv::Mat drawn = core::drawBoards(board.image, {board.truth});
  ASSERT_EQ(drawn.type(), CV_8UC3);
  ASSERT_EQ(drawn.size(), board.image.size());
  EXPECT_EQ(cv::norm(board.image, before, cv::NORM_INF), 0.0);
  for (const cv::Point2d& c : board.truth.corners_px) EXPECT_GT(colouredPixels(drawn, around(c, 3)), 0) << c;
  // Far from the board, the image is its grey input.
  EXPECT_EQ(colouredPixels(drawn, cv::Rect(0, 200, 320, 40)), 0);
  cv::Mat grey;
  cv::cvtColor(drawn, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(grey(cv::Rect(0, 200, 320, 40)), board.image(cv::Rect(0, 200, 320, 40)), cv::NORM_INF), 0.0);
}

TEST(BoardDrawing, NoBoardsGivesTheImageInBgr) {
  const auto board = drawCheckerboard(cv::Size(100, 80), cv::Point(10, 10), 3, 3, 10, 0.0);
  const cv::Mat drawn = core::drawBoards(board.image, {});
  cv::Mat expected;
  cv::cvtColor(board.image, expected, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(cv::norm(drawn, expected, cv::NORM_INF), 0.0);
}

TEST(BoardDrawing, AcceptsSixteenBitFloatAndColourImages) {
  const auto board = drawCheckerboard(cv::Size(160, 120), cv::Point(20, 20), 3, 4, 15, 0.5);
  cv::Mat mono16, mono32, bgra;
  board.image.convertTo(mono16, CV_16U, 256.0);
  board.image.convertTo(mono32, CV_32F);
  cv::cvtColor(board.image, bgra, cv::COLOR_GRAY2BGRA);
  const cv::Mat reference = core::drawBoards(board.image, {board.truth});
  for (const cv::Mat& input : {mono16, mono32, bgra}) {
    const cv::Mat drawn = core::drawBoards(input, {board.truth});
    ASSERT_EQ(drawn.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(drawn, reference, cv::NORM_INF), 0.0) << cv::typeToString(input.type());
  }
}

TEST(BoardDrawing, RejectsBadInput) {
  const auto board = drawCheckerboard(cv::Size(100, 80), cv::Point(10, 10), 3, 3, 10, 0.0);
  EXPECT_THROW(core::drawBoards(cv::Mat(), {}), core::InvalidInputError);
  EXPECT_THROW(core::drawBoards(cv::Mat(10, 10, CV_64FC1, cv::Scalar(0)), {}), core::InvalidInputError);
  core::Board broken = board.truth;
  broken.corners_px.pop_back();
  EXPECT_THROW(core::drawBoards(board.image, {broken}), core::InvalidInputError);
}
