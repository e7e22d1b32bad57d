#pragma once
/// Pinhole + radial-tangential ("plumb_bob") camera model, as used by KITTI and OpenCV.
///
/// Conventions (docs/conventions.md): camera frame x right, y down, z forward;
/// pixel centres at integer coordinates (OpenCV); distortion in KITTI's D order
/// (k1, k2, p1, p2, k3), applied to normalised coordinates x = X/Z, y = Y/Z:
///   r2 = x^2 + y^2, radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
///   xd = x radial + 2 p1 x y + p2 (r2 + 2 x^2)
///   yd = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
///   u = fx xd + cx, v = fy yd + cy
/// The distortion is implemented once, in geometry/distortion.h (also used by the
/// calibration's Ceres residuals).
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace oneshot_calib::core {

struct CameraModel {
  int width_px = 0;   ///< image width [px]
  int height_px = 0;  ///< image height [px]
  double fx = 0.0, fy = 0.0;  ///< focal lengths [px]
  double cx = 0.0, cy = 0.0;  ///< principal point [px]
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;  ///< distortion (unitless)

  cv::Matx33d K() const;
  /// Distortion coefficients in OpenCV / KITTI order (k1, k2, p1, p2, k3).
  cv::Matx<double, 1, 5> D() const;
  void setK(const cv::Matx33d& K);
  void setD(const cv::Matx<double, 1, 5>& D);

  /// Normalised undistorted -> normalised distorted coordinates (distortion.h).
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xy) const;
  /// Inverse of distortNormalized by Newton iteration; exact to ~1e-12 inside the image.
  /// Returns false if the iteration does not converge (far outside the valid field).
  bool undistortNormalized(const Eigen::Vector2d& xy_distorted, Eigen::Vector2d* xy) const;

  /// Projects a point in the camera frame [m] to a pixel; false if Z <= 0.
  bool project(const Eigen::Vector3d& X_cam_m, Eigen::Vector2d* uv_px) const;
  /// Ray through a pixel as (x, y, 1) in the camera frame; false if undistortion fails.
  bool backProject(const Eigen::Vector2d& uv_px, Eigen::Vector3d* ray) const;

  /// True if uv lies inside the image, at least margin_px from its border
  /// (the image spans [-0.5, width-0.5] x [-0.5, height-0.5]).
  bool inImage(const Eigen::Vector2d& uv_px, double margin_px = 0.0) const;
};

/// A stereo rig: a point X_left in the left (KITTI 00) camera frame is
/// X_right = R_right_left X_left + t_right_left_m in the right (01) camera frame
/// (docs/conventions.md; KITTI's R_01, T_01, converted in kitti_calibration.cpp).
struct StereoRig {
  CameraModel left;   ///< camera 00
  CameraModel right;  ///< camera 01
  Eigen::Matrix3d R_right_left = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_right_left_m = Eigen::Vector3d::Zero();  ///< [m]

  /// The grey cameras 00/01 of KITTI's 2011_09_26 calib_cam_to_cam.txt (built in,
  /// so a fresh machine needs no data files).
  static StereoRig kitti_2011_09_26();
};

}  // namespace oneshot_calib::core
