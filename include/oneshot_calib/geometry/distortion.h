#pragma once
/// The radial-tangential ("plumb_bob") distortion of camera_model.h, written once for
/// doubles (CameraModel) and for Ceres' jets (calibration/reprojection_error.h).
///
/// On normalised undistorted coordinates x = X/Z, y = Y/Z, with the coefficients in
/// KITTI's / OpenCV's order D = (k1, k2, p1, p2, k3), all unitless:
///   r2 = x^2 + y^2, radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
///   xd = x radial + 2 p1 x y + p2 (r2 + 2 x^2)
///   yd = y radial + p1 (r2 + 2 y^2) + 2 p2 x y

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

}  // namespace oneshot_calib::core
