#pragma once
/// Whether a board's corner errors are white or a whole-board warp (issue 8's
/// diagnostic): the errors e_k = detected_k - true_k of one board split into the part
/// a homography absorbs and the rest. The homography H is fitted from the true to the
/// detected corners (least squares, cv::findHomography method 0); its prediction minus
/// the truth, H(true_k) - true_k, is the "warp part", detected_k - H(true_k) the rest.
/// A calibration reads a board's pose and the intrinsics from its homography, so the
/// warp part is what biases them.
///
/// White noise of the same RMS would leave about 8 / (2 n) of its mean square in the
/// warp part (a homography has 8 degrees of freedom, n corners 2 n coordinates). The
/// reference here is measured, not assumed: isotropic Gaussian noise of the errors'
/// RMS drawn on the same corners, each draw fitted like the errors. A board's mean
/// error (a shift) counts as warp: white noise has none.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::core {

/// Mean squares [px^2] over one board's corners (or, summed with add(), many boards').
struct BoardErrorSplit {
  int corners = 0;
  double total_ms_px2 = 0.0;        ///< mean |e_k|^2
  double warp_ms_px2 = 0.0;         ///< mean |H(true_k) - true_k|^2
  double shift_ms_px2 = 0.0;        ///< |mean e_k|^2: the warp's translation alone
  double rest_ms_px2 = 0.0;         ///< mean |detected_k - H(true_k)|^2
  double white_warp_ms_px2 = 0.0;   ///< warp part's mean square of white noise of the same RMS (mean over draws)
  std::vector<cv::Point2d> warp_px; ///< warp part per corner (empty after add())

  /// Warp part against white noise of the same RMS: 1 for white errors, > 1 for a
  /// whole-board warp. 0 when there is no error at all.
  double warpRatio() const { return white_warp_ms_px2 > 0.0 ? warp_ms_px2 / white_warp_ms_px2 : 0.0; }
  /// Pools another split, weighting each by its corners; drops the per-corner parts.
  void add(const BoardErrorSplit& other);
};

/// Splits one board's errors. truth and detected: the same corners in the same order,
/// at least 5. draws >= 1 white-noise draws from DeterministicRng(seed). Throws
/// InvalidInputError on sizes that differ or fewer than 5 corners.
BoardErrorSplit splitBoardError(const std::vector<cv::Point2d>& truth, const std::vector<cv::Point2d>& detected,
                                int draws = 20, std::uint64_t seed = 1);

/// The same split made in the camera's pinhole image (its distortion removed, same K),
/// where a board's corners lie exactly on a homography of the board: the calibration's
/// model. Mean squares are in pinhole pixels; warp_px is given back in the camera's
/// pixels, as the offset from each true corner. Throws as splitBoardError.
BoardErrorSplit splitBoardErrorInPinhole(const CameraModel& camera, const std::vector<cv::Point2d>& truth,
                                         const std::vector<cv::Point2d>& detected, int draws = 20,
                                         std::uint64_t seed = 1);

}  // namespace oneshot_calib::core
