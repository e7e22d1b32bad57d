#pragma once
/// Checks the calibration readers apply to what they read, once, at the boundary: so
/// that no NaN, no impossible camera and no absurd size reaches the maps or the solver.
/// Each throws IoError "`where`: ..." (where names the file and the key).
#include <Eigen/Core>
#include <string>

#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/io/image_limits.h"

namespace oneshot_calib::core {

/// Largest magnitude of a plumb_bob distortion coefficient the readers accept.
constexpr double kMaxDistortionCoefficient = 1000.0;

/// Width and height whole numbers >= 1, their product at most kMaxImagePixels.
void checkImageSize(double width_px, double height_px, const std::string& where);
/// The same for a size that comes from a message, not a file: InvalidInputError.
void checkMessageImageSize(double width_px, double height_px, const std::string& where);
/// fx, fy finite and > 0, cx, cy finite (K as a pinhole matrix).
void checkCameraMatrix(const CameraModel& camera, const std::string& where);
/// k1 k2 p1 p2 k3 finite, each of magnitude at most kMaxDistortionCoefficient.
void checkDistortion(const CameraModel& camera, const std::string& where);
/// Finite, orthonormal within `tolerance` (largest entry of R^T R - I), determinant > 0.
void checkRotation(const Eigen::Matrix3d& R, const std::string& where, double tolerance = 1e-3);
/// A rectified projection [K_rect | K_rect t]: finite, K_rect's focal lengths > 0.
void checkProjection(const Eigen::Matrix<double, 3, 4>& P, const std::string& where);

}  // namespace oneshot_calib::core
