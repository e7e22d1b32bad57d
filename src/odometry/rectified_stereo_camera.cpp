#include "oneshot_calib/odometry/rectified_stereo_camera.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

RectifiedStereoCamera RectifiedStereoCamera::fromProjections(const Eigen::Matrix<double, 3, 4>& P_rect_00,
                                                             const Eigen::Matrix<double, 3, 4>& P_rect_01) {
  const double scale = P_rect_00.leftCols<3>().cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || (P_rect_00.leftCols<3>() - P_rect_01.leftCols<3>()).cwiseAbs().maxCoeff() > 1e-6 * scale ||
      P_rect_00.col(3).norm() > 1e-6 * scale || P_rect_00(1, 0) != 0.0 || P_rect_00(2, 0) != 0.0 ||
      P_rect_00(2, 1) != 0.0) {
    throw InvalidInputError("odometry needs a rectified pair: P_rect_00 = [K | 0], P_rect_01 = [K | (-fx b, 0, 0)]");
  }
  RectifiedStereoCamera camera;
  camera.fx_px = P_rect_00(0, 0);
  camera.fy_px = P_rect_00(1, 1);
  camera.cx_px = P_rect_00(0, 2);
  camera.cy_px = P_rect_00(1, 2);
  camera.baseline_m = -P_rect_01(0, 3) / P_rect_01(0, 0);
  if (!(camera.baseline_m > 0.0) || !(camera.fx_px > 0.0) || !(camera.fy_px > 0.0)) {
    throw InvalidInputError("odometry needs a rectified pair with positive focal lengths and baseline");
  }
  return camera;
}

bool RectifiedStereoCamera::triangulate(const StereoObservation& observation, double min_disparity_px,
                                        Eigen::Vector3d* X_m) const {
  const double disparity_px = static_cast<double>(observation.u_left_px) - observation.u_right_px;
  if (!(disparity_px >= min_disparity_px)) return false;
  const double Z = fx_px * baseline_m / disparity_px;
  const double v_px = observedRow(observation);
  *X_m = Eigen::Vector3d((observation.u_left_px - cx_px) * Z / fx_px, (v_px - cy_px) * Z / fy_px, Z);
  return true;
}

}  // namespace oneshot_calib::core
