#pragma once
/// A detected checkerboard: its inner-corner grid as seen in one image.
#include <opencv2/core.hpp>
#include <vector>

namespace oneshot_calib::core {

/// Inner corners of one checkerboard in one image.
///
/// Corners are row-major, starting at the corner that is top-left in the image,
/// rows going down the image and columns going right (docs/conventions.md).
/// Pixel convention: OpenCV, the centre of pixel (0,0) is at (0.0, 0.0).
struct Board {
  int id = 0;    ///< index in the detection, boards sorted by centroid u
  int rows = 0;  ///< inner corners along the image's v direction
  int cols = 0;  ///< inner corners along the image's u direction
  std::vector<cv::Point2d> corners_px;  ///< rows*cols positions [px]
  /// Per-corner 2x2 covariance as (sxx, sxy, syy) [px^2], same order as corners_px.
  std::vector<cv::Vec3d> covariances_px2;

  const cv::Point2d& corner(int row, int col) const { return corners_px[row * cols + col]; }
  cv::Point2d centroid() const;
};

}  // namespace oneshot_calib::core
