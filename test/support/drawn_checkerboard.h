#pragma once
/// A fronto-parallel checkerboard drawn with cv::rectangle, with its exact corners:
/// test input that needs neither the renderer nor data files.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::test {

struct DrawnCheckerboard {
  cv::Mat image;     ///< CV_8UC1
  core::Board truth; ///< exact inner corners, row-major from the top-left one, zero covariances
};

/// rows x cols inner corners ((rows+1) x (cols+1) squares of square_px pixels, the
/// top-left square black) whose top-left square starts at pixel `origin`, on a white
/// background, blurred with a Gaussian of blur_sigma_px. Square edges lie between
/// pixels, so the corners sit at half-integer coordinates (OpenCV convention).
inline DrawnCheckerboard drawCheckerboard(cv::Size image_size, cv::Point origin, int rows, int cols, int square_px,
                                          double blur_sigma_px) {
  constexpr int kBlack = 30, kWhite = 220;
  DrawnCheckerboard out;
  out.image = cv::Mat(image_size, CV_8UC1, cv::Scalar(kWhite));
  for (int i = 0; i <= rows; ++i) {
    for (int j = 0; j <= cols; ++j) {
      if ((i + j) % 2 != 0) continue;
      const cv::Point corner = origin + cv::Point(j * square_px, i * square_px);
      cv::rectangle(out.image, cv::Rect(corner, cv::Size(square_px, square_px)), cv::Scalar(kBlack), cv::FILLED);
    }
  }
  if (blur_sigma_px > 0.0) cv::GaussianBlur(out.image, out.image, cv::Size(), blur_sigma_px);
  out.truth.rows = rows;
  out.truth.cols = cols;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      out.truth.corners_px.emplace_back(origin.x + (c + 1) * square_px - 0.5, origin.y + (r + 1) * square_px - 0.5);
      out.truth.covariances_px2.emplace_back(0.0, 0.0, 0.0);
    }
  }
  return out;
}

}  // namespace oneshot_calib::test
