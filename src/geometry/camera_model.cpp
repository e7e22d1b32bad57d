#include "oneshot_calib/geometry/camera_model.h"

#include "oneshot_calib/geometry/distortion.h"

#include <Eigen/Dense>
#include <cmath>

namespace oneshot_calib::core {

cv::Matx33d CameraModel::K() const { return cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1); }

cv::Matx<double, 1, 5> CameraModel::D() const { return cv::Matx<double, 1, 5>(k1, k2, p1, p2, k3); }

void CameraModel::setK(const cv::Matx33d& K) {
  fx = K(0, 0);
  fy = K(1, 1);
  cx = K(0, 2);
  cy = K(1, 2);
}

void CameraModel::setD(const cv::Matx<double, 1, 5>& D) {
  k1 = D(0);
  k2 = D(1);
  p1 = D(2);
  p2 = D(3);
  k3 = D(4);
}

Eigen::Vector2d CameraModel::distortNormalized(const Eigen::Vector2d& xy) const {
  Eigen::Vector2d distorted;
  core::distortNormalized(xy.x(), xy.y(), D().val, &distorted.x(), &distorted.y());
  return distorted;
}

bool CameraModel::undistortNormalized(const Eigen::Vector2d& xy_distorted, Eigen::Vector2d* xy) const {
  const cv::Matx<double, 1, 5> coefficients = D();
  Eigen::Vector2d p = xy_distorted;
  for (int iter = 0; iter < 50; ++iter) {
    const Eigen::Matrix2d J = distortionJacobian(p.x(), p.y(), coefficients.val);
    const Eigen::Vector2d residual = distortNormalized(p) - xy_distorted;
    if (residual.squaredNorm() < 1e-28) break;
    const Eigen::Vector2d step = J.partialPivLu().solve(residual);
    if (!step.allFinite()) return false;
    p -= step;
  }
  *xy = p;
  return (distortNormalized(p) - xy_distorted).norm() < 1e-10;
}

bool CameraModel::project(const Eigen::Vector3d& X_cam_m, Eigen::Vector2d* uv_px) const {
  if (X_cam_m.z() <= 0.0) return false;
  const Eigen::Vector2d d = distortNormalized(X_cam_m.head<2>() / X_cam_m.z());
  *uv_px = {fx * d.x() + cx, fy * d.y() + cy};
  return true;
}

bool CameraModel::backProject(const Eigen::Vector2d& uv_px, Eigen::Vector3d* ray) const {
  Eigen::Vector2d xy;
  if (!undistortNormalized({(uv_px.x() - cx) / fx, (uv_px.y() - cy) / fy}, &xy)) return false;
  *ray = {xy.x(), xy.y(), 1.0};
  return true;
}

bool CameraModel::inImage(const Eigen::Vector2d& uv_px, double margin_px) const {
  return uv_px.x() >= -0.5 + margin_px && uv_px.y() >= -0.5 + margin_px &&
         uv_px.x() <= width_px - 0.5 - margin_px && uv_px.y() <= height_px - 0.5 - margin_px;
}

StereoRig StereoRig::kitti_2011_09_26() {
  StereoRig rig;
  CameraModel& l = rig.left;
  l.width_px = 1392;
  l.height_px = 512;
  l.fx = 9.842439e+02;
  l.fy = 9.808141e+02;
  l.cx = 6.900000e+02;
  l.cy = 2.331966e+02;
  l.setD({-3.728755e-01, 2.037299e-01, 2.219027e-03, 1.383707e-03, -7.233722e-02});
  CameraModel& r = rig.right;
  r.width_px = 1392;
  r.height_px = 512;
  r.fx = 9.895267e+02;
  r.fy = 9.878386e+02;
  r.cx = 7.020000e+02;
  r.cy = 2.455590e+02;
  r.setD({-3.644661e-01, 1.790019e-01, 1.148107e-03, -6.298563e-04, -5.314062e-02});
  rig.R_right_left << 9.993513e-01, 1.860866e-02, -3.083487e-02, -1.887662e-02, 9.997863e-01, -8.421873e-03,
      3.067156e-02, 8.998467e-03, 9.994890e-01;
  rig.t_right_left_m << -5.370000e-01, 4.822061e-03, -1.252488e-02;
  return rig;
}

}  // namespace oneshot_calib::core
