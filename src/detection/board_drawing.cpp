#include "oneshot_calib/detection/board_drawing.h"

#include <algorithm>
#include <array>
#include <string>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

cv::Mat toBgr8(const cv::Mat& image) {
  if (image.empty()) throw InvalidInputError("drawBoards: empty image");
  cv::Mat grey8;
  switch (image.type()) {
    case CV_8UC3:
      return image.clone();
    case CV_8UC4: {
      cv::Mat bgr;
      cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
      return bgr;
    }
    case CV_8UC1:
      grey8 = image;
      break;
    case CV_16UC1:
      image.convertTo(grey8, CV_8U, 1.0 / 256.0);
      break;
    case CV_32FC1:
      image.convertTo(grey8, CV_8U);
      break;
    default:
      throw InvalidInputError("drawBoards: unsupported image type " + cv::typeToString(image.type()) +
                              " (need CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1 or CV_32FC1)");
  }
  cv::Mat bgr;
  cv::cvtColor(grey8, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

/// Distinct, saturated colours that stand out on grey images (BGR).
const std::array<cv::Scalar, 6> kPalette = {cv::Scalar(0, 200, 0),   cv::Scalar(0, 128, 255),
                                            cv::Scalar(255, 64, 0),  cv::Scalar(220, 0, 220),
                                            cv::Scalar(0, 220, 220), cv::Scalar(64, 64, 255)};

/// Drawing uses fixed-point coordinates with this many fractional bits, so that
/// sub-pixel corners are drawn where they are (OpenCV pixel convention).
constexpr int kShiftBits = 4;

cv::Point fixedPoint(const cv::Point2d& p) {
  constexpr double scale = 1 << kShiftBits;
  return cv::Point(cvRound(p.x * scale), cvRound(p.y * scale));
}

void drawBoard(cv::Mat& canvas, const Board& board, const cv::Scalar& colour) {
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const cv::Point p = fixedPoint(board.corner(r, c));
      if (c + 1 < board.cols) cv::line(canvas, p, fixedPoint(board.corner(r, c + 1)), colour, 1, cv::LINE_AA, kShiftBits);
      if (r + 1 < board.rows) cv::line(canvas, p, fixedPoint(board.corner(r + 1, c)), colour, 1, cv::LINE_AA, kShiftBits);
      cv::circle(canvas, p, 2 << kShiftBits, colour, 1, cv::LINE_AA, kShiftBits);
    }
  }
  const cv::Point2d first = board.corner(0, 0);
  constexpr double half_px = 4.0;
  cv::rectangle(canvas, fixedPoint(first - cv::Point2d(half_px, half_px)),
                fixedPoint(first + cv::Point2d(half_px, half_px)), colour, 2, cv::LINE_AA, kShiftBits);
  const std::string label = std::to_string(board.id) + ": " + std::to_string(board.rows) + "x" + std::to_string(board.cols);
  constexpr double kFontScale = 0.45;
  int baseline = 0;
  const cv::Size text = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 3, &baseline);
  // Above and right of the first corner, moved inside the image where it would leave it.
  const cv::Point anchor(std::clamp(cvRound(first.x) + 6, 0, std::max(0, canvas.cols - text.width)),
                         std::clamp(cvRound(first.y) - 6, text.height, std::max(text.height, canvas.rows - baseline)));
  cv::putText(canvas, label, anchor, cv::FONT_HERSHEY_SIMPLEX, kFontScale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(canvas, label, anchor, cv::FONT_HERSHEY_SIMPLEX, kFontScale, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat drawBoards(const cv::Mat& image, const std::vector<Board>& boards) {
  cv::Mat canvas = toBgr8(image);
  for (size_t i = 0; i < boards.size(); ++i) {
    const Board& board = boards[i];
    if (board.rows <= 0 || board.cols <= 0 ||
        board.corners_px.size() != static_cast<size_t>(board.rows) * static_cast<size_t>(board.cols)) {
      throw InvalidInputError("drawBoards: board " + std::to_string(board.id) + " is " + std::to_string(board.rows) +
                              "x" + std::to_string(board.cols) + " but has " +
                              std::to_string(board.corners_px.size()) + " corners");
    }
    drawBoard(canvas, board, kPalette[i % kPalette.size()]);
  }
  return canvas;
}

}  // namespace oneshot_calib::core
