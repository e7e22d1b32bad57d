#include "opencv_corner_baselines.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace oneshot_calib::tools {

double meanCornerSpacingPx(const core::Board& board) {
  double sum = 0.0;
  int count = 0;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      if (c + 1 < board.cols) sum += cv::norm(board.corner(r, c + 1) - board.corner(r, c));
      if (r + 1 < board.rows) sum += cv::norm(board.corner(r + 1, c) - board.corner(r, c));
      count += (c + 1 < board.cols ? 1 : 0) + (r + 1 < board.rows ? 1 : 0);
    }
  }
  return count > 0 ? sum / count : 0.0;
}

cv::Rect paddedBoardRegion(const core::Board& board, double pad_squares, const cv::Size& image_size) {
  std::vector<cv::Point2f> points(board.corners_px.begin(), board.corners_px.end());
  const cv::Rect2f box = cv::boundingRect(points);
  const float pad = static_cast<float>(pad_squares * meanCornerSpacingPx(board));
  const cv::Rect padded(cv::Point(static_cast<int>(std::floor(box.x - pad)), static_cast<int>(std::floor(box.y - pad))),
                        cv::Point(static_cast<int>(std::ceil(box.x + box.width + pad)) + 1,
                                  static_cast<int>(std::ceil(box.y + box.height + pad)) + 1));
  return padded & cv::Rect(cv::Point(0, 0), image_size);
}

bool findChessboardSBInRegion(const cv::Mat& grey, int rows, int cols, const cv::Rect& region, int flags,
                              core::Board* found) {
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCornersSB(grey(region), cv::Size(cols, rows), corners, flags)) return false;
  if (corners.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols)) return false;
  found->rows = rows;
  found->cols = cols;
  found->corners_px.clear();
  for (const cv::Point2f& p : corners) found->corners_px.emplace_back(p.x + region.x, p.y + region.y);
  found->covariances_px2.clear();
  return true;
}

core::Board perturbCorners(const core::Board& board, double max_offset_px, core::DeterministicRng* rng) {
  core::Board moved = board;
  for (cv::Point2d& p : moved.corners_px) {
    const double radius = max_offset_px * std::sqrt(rng->uniform(0.0, 1.0));
    const double angle = rng->uniform(0.0, 2.0 * M_PI);
    p += cv::Point2d(radius * std::cos(angle), radius * std::sin(angle));
  }
  return moved;
}

core::Board refineWithCornerSubPix(const cv::Mat& grey, const core::Board& start, int half_window_px) {
  std::vector<cv::Point2f> corners(start.corners_px.begin(), start.corners_px.end());
  cv::cornerSubPix(grey, corners, cv::Size(half_window_px, half_window_px), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-4));
  core::Board refined = start;
  refined.corners_px.assign(corners.begin(), corners.end());
  return refined;
}

void gradientPass(const cv::Mat& grey, GradientPassImages* m) {
  grey.convertTo(m->image, CV_32F);
  cv::GaussianBlur(m->image, m->smoothed, cv::Size(5, 5), 0.8, 0.8, cv::BORDER_REPLICATE);
  cv::Sobel(m->smoothed, m->gx, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(m->smoothed, m->gy, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::magnitude(m->gx, m->gy, m->magnitude);
  cv::phase(m->gx, m->gy, m->direction);
}

}  // namespace oneshot_calib::tools
