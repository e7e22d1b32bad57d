#include "oneshot_calib/geometry/rectified_camera.h"

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// True where the distortion is locally invertible and orientation-preserving.
/// Beyond the radius where a strong barrel distortion folds back (KITTI's lenses:
/// about 1.2 in normalised units), undistortion finds spurious roots on the far
/// side of the image and projection lands rays back inside it.
bool onMonotonicBranch(const CameraModel& camera, const Eigen::Vector2d& xy) {
  constexpr double kStep = 1e-6;
  const Eigen::Vector2d dx = camera.distortNormalized(xy + Eigen::Vector2d(kStep, 0.0)) -
                             camera.distortNormalized(xy - Eigen::Vector2d(kStep, 0.0));
  const Eigen::Vector2d dy = camera.distortNormalized(xy + Eigen::Vector2d(0.0, kStep)) -
                             camera.distortNormalized(xy - Eigen::Vector2d(0.0, kStep));
  return dx.x() > 0.0 && dy.y() > 0.0 && dx.x() * dy.y() - dx.y() * dy.x() > 0.0;
}

}  // namespace

RectifiedCamera::RectifiedCamera(const CameraModel& raw, const Eigen::Matrix3d& R_rect,
                                 const Eigen::Matrix<double, 3, 4>& P_rect, const cv::Size& size_rect_px)
    : raw_(raw), R_rect_(R_rect), P_rect_(P_rect), size_rect_px_(size_rect_px) {
  if (raw.width_px <= 0 || raw.height_px <= 0 || size_rect_px.width <= 0 || size_rect_px.height <= 0) {
    throw InvalidInputError("rectified camera: empty raw or rectified image size");
  }
  if (!(raw.fx > 0.0 && raw.fy > 0.0)) throw InvalidInputError("rectified camera: raw focal length not positive");
  const Eigen::Matrix3d K_rect = P_rect.leftCols<3>();
  Eigen::FullPivLU<Eigen::Matrix3d> lu(K_rect);
  if (!lu.isInvertible()) throw InvalidInputError("rectified camera: projection matrix is singular");
  // The true inverse, not the transpose: a rotation read from a file with 7
  // digits is 1e-7 off orthonormal, enough for 1e-4 px round-trip errors.
  ray_from_rect_ = R_rect.inverse() * lu.inverse();
}

RectifiedCamera RectifiedCamera::fromCalibration(const StereoCalibration& calibration, CameraId side) {
  const StereoRectification& rect = calibration.rectification;
  if (side == CameraId::kLeft) {
    return RectifiedCamera(calibration.rig.left, rect.R_rect_00, rect.P_rect_00, rect.size_rect_px);
  }
  return RectifiedCamera(calibration.rig.right, rect.R_rect_01, rect.P_rect_01, rect.size_rect_px);
}

bool RectifiedCamera::rawToRectified(const Eigen::Vector2d& uv_raw_px, Eigen::Vector2d* uv_rect_px) const {
  Eigen::Vector3d ray;
  if (!raw_.backProject(uv_raw_px, &ray) || !onMonotonicBranch(raw_, ray.head<2>())) return false;
  const Eigen::Vector3d p = P_rect_.leftCols<3>() * (R_rect_ * ray);
  if (p.z() <= 0.0) return false;
  *uv_rect_px = p.head<2>() / p.z();
  return true;
}

bool RectifiedCamera::rectifiedToRaw(const Eigen::Vector2d& uv_rect_px, Eigen::Vector2d* uv_raw_px) const {
  const Eigen::Vector3d ray = ray_from_rect_ * uv_rect_px.homogeneous();
  if (ray.z() <= 0.0 || !onMonotonicBranch(raw_, ray.head<2>() / ray.z())) return false;
  return raw_.project(ray, uv_raw_px);
}

void RectifiedCamera::rectifiedToRawMaps(cv::Mat* map_x, cv::Mat* map_y) const {
  cv::Mat R, K_rect;
  cv::eigen2cv(R_rect_, R);
  const Eigen::Matrix3d K = P_rect_.leftCols<3>();
  cv::eigen2cv(K, K_rect);
  cv::initUndistortRectifyMap(raw_.K(), raw_.D(), R, K_rect, size_rect_px_, CV_32FC1, *map_x, *map_y);
}

}  // namespace oneshot_calib::core
