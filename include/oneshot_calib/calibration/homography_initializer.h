#pragma once
/// Initial values for the calibration, after Zhang: a homography per board, the focal
/// length seeded or estimated from the homographies' orthogonality constraints (with
/// square pixels and the principal point at the image centre), zero distortion,
/// board poses from the homographies (planar PnP), and the right camera's pose as the
/// most central of the poses T_1b T_0b^-1 of the boards both cameras see.
/// Fixed parameters enter at their fixed values.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_target.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

/// Board points (col * square_m, row * square_m, 0) of a rows x cols grid [m].
std::vector<cv::Point3d> boardPoints(int rows, int cols, double square_m);

/// Focal length [px] from homographies (board plane -> pixels) of a camera whose
/// principal point is at principal_px, with square pixels; throws CalibrationError
/// when the boards are too close to fronto-parallel for an estimate.
double estimateFocalFromHomographies(const std::vector<cv::Matx33d>& homographies,
                                     const cv::Point2d& principal_px);

class HomographyInitializer {
 public:
  explicit HomographyInitializer(const CalibrationOptions& options);

  /// Initial parameters for the targets (one board pose each). Throws
  /// CalibrationError when a camera has no usable board or the focal length cannot
  /// be estimated.
  CalibrationParameters initialize(const std::vector<CalibrationTarget>& targets, const cv::Size& left_size_px,
                                   const cv::Size& right_size_px, bool stereo) const;

 private:
  /// From the observations of `camera` of the targets.
  IntrinsicBlock initialIntrinsics(const std::vector<CalibrationTarget>& targets, const cv::Size& size_px,
                                   const CameraFixes& fixes, CameraId camera) const;

  CalibrationOptions options_;
};

}  // namespace oneshot_calib::core
