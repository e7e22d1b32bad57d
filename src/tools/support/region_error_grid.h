#pragma once
/// Corner errors split by image region (a 3 x 3 grid: centre and borders, where a
/// lens like KITTI's bends square sides most), to show whether border corners are
/// biased: RMS and mean error vector per region.
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"

namespace oneshot_calib::tools {

/// A true corner and the error of the detected corner matched to it.
struct CornerError {
  cv::Point2d truth_px;
  cv::Point2d error_px;  ///< detected - true [px]
};

/// The error vectors of every matched board's corners, each true corner with its
/// detected corner (BoardMatch::detected_corners).
std::vector<CornerError> matchedCornerErrors(const std::vector<core::Board>& truth,
                                             const std::vector<core::Board>& detected,
                                             const core::DetectionEvaluation& evaluation);

class RegionErrorGrid {
 public:
  static constexpr int kSize = 3;  ///< regions per image axis

  struct Cell {
    size_t count = 0;
    double rms_px = 0.0;
    cv::Point2d mean_px;          ///< mean error vector [px]
    double mean_radial_px = 0.0;  ///< mean error along the outward direction from `centre_px`
  };

  /// Regions are thirds of the image in u and v; radial directions point away from centre_px.
  RegionErrorGrid(const cv::Size& image_size, const cv::Point2d& centre_px);

  void add(const CornerError& error);
  void add(const std::vector<CornerError>& errors);
  /// Region (row, col), row 0 at the top, col 0 at the left.
  Cell cell(int row, int col) const;

 private:
  struct Sums {
    size_t count = 0;
    double squared = 0.0;
    cv::Point2d vector;
    double radial = 0.0;
  };
  cv::Size image_size_;
  cv::Point2d centre_px_;
  std::array<Sums, kSize * kSize> sums_{};
};

}  // namespace oneshot_calib::tools
