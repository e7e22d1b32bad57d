#pragma once
/// The radial-tangential ("plumb_bob") distortion of camera_model.h and its Jacobian,
/// written once for doubles (CameraModel) and for Ceres' jets
/// (calibration/reprojection_error.h).
///
/// On normalised undistorted coordinates x = X/Z, y = Y/Z, with the coefficients in
/// KITTI's / OpenCV's order D = (k1, k2, p1, p2, k3), all unitless:
///   r2 = x^2 + y^2, radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
///   xd = x radial + 2 p1 x y + p2 (r2 + 2 x^2)
///   yd = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
#include <Eigen/Core>

namespace oneshot_calib::core {

/// The radial factor 1 + k1 r2 + k2 r2^2 + k3 r2^3 at r2 = x^2 + y^2; D points at
/// (k1, k2, p1, p2, k3).
template <typename T>
T radialDistortionFactor(const T& r2, const T* D) {
  return T(1) + r2 * (D[0] + r2 * (D[1] + r2 * D[4]));
}

/// Normalised undistorted (x, y) -> normalised distorted (xd, yd); D points at
/// (k1, k2, p1, p2, k3).
template <typename T>
void distortNormalized(const T& x, const T& y, const T* D, T* xd, T* yd) {
  const T& p1 = D[2];
  const T& p2 = D[3];
  const T r2 = x * x + y * y;
  const T radial = radialDistortionFactor(r2, D);
  *xd = x * radial + T(2) * p1 * x * y + p2 * (r2 + T(2) * x * x);
  *yd = y * radial + p1 * (r2 + T(2) * y * y) + T(2) * p2 * x * y;
}

/// d(xd, yd) / d(x, y) at (x, y): rows xd, yd, columns x, y; D points at
/// (k1, k2, p1, p2, k3).
template <typename T>
Eigen::Matrix<T, 2, 2> distortionJacobian(const T& x, const T& y, const T* D) {
  const T& k1 = D[0];
  const T& k2 = D[1];
  const T& p1 = D[2];
  const T& p2 = D[3];
  const T& k3 = D[4];
  const T r2 = x * x + y * y;
  const T radial = radialDistortionFactor(r2, D);
  const T dradial = k1 + r2 * (T(2) * k2 + T(3) * r2 * k3);  // d radial / d r2
  Eigen::Matrix<T, 2, 2> J;
  J(0, 0) = radial + T(2) * x * x * dradial + T(2) * p1 * y + T(6) * p2 * x;
  J(0, 1) = T(2) * x * y * dradial + T(2) * p1 * x + T(2) * p2 * y;
  J(1, 0) = J(0, 1);
  J(1, 1) = radial + T(2) * y * y * dradial + T(6) * p1 * y + T(2) * p2 * x;
  return J;
}

}  // namespace oneshot_calib::core
