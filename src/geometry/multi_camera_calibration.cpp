#include "oneshot_calib/geometry/multi_camera_calibration.h"

#include <cstdio>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

void checkPairIndex(int k, int size) {
  if (k < 1 || k >= size)
    throw InvalidInputError("camera " + std::to_string(k) + " is no partner of camera 0 in a rig of " +
                            std::to_string(size) + " cameras");
}

}  // namespace

StereoRig MultiCameraRig::pair(int k) const {
  checkPairIndex(k, size());
  StereoRig rig;
  rig.left = cameras[0];
  rig.right = cameras[k];
  rig.R_right_left = R_cam_cam0[k];
  rig.t_right_left_m = t_cam_cam0_m[k];
  return rig;
}

void MultiCameraRig::addCamera(const CameraModel& camera, const Eigen::Matrix3d& R, const Eigen::Vector3d& t_m) {
  cameras.push_back(camera);
  R_cam_cam0.push_back(R);
  t_cam_cam0_m.push_back(t_m);
}

MultiCameraRig MultiCameraRig::fromStereo(const StereoRig& stereo) {
  MultiCameraRig rig;
  rig.addCamera(stereo.left, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  rig.addCamera(stereo.right, stereo.R_right_left, stereo.t_right_left_m);
  return rig;
}

MultiCameraRig MultiCameraRig::kitti_2011_09_26() {
  MultiCameraRig rig = fromStereo(StereoRig::kitti_2011_09_26());
  const auto colour_camera = [](double fx, double fy, double cx, double cy, const cv::Matx<double, 1, 5>& D) {
    CameraModel camera;
    camera.width_px = 1392;
    camera.height_px = 512;
    camera.setK(cv::Matx33d(fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0));
    camera.setD(D);
    return camera;
  };
  Eigen::Matrix3d R_02, R_03;
  R_02 << 9.999758e-01, -5.267463e-03, -4.552439e-03, 5.251945e-03, 9.999804e-01, -3.413835e-03, 4.570332e-03,
      3.389843e-03, 9.999838e-01;
  R_03 << 9.995599e-01, 1.699522e-02, -2.431313e-02, -1.704422e-02, 9.998531e-01, -1.809756e-03, 2.427880e-02,
      2.223358e-03, 9.997028e-01;
  rig.addCamera(colour_camera(9.597910e+02, 9.569251e+02, 6.960217e+02, 2.241806e+02,
                              {-3.691481e-01, 1.968681e-01, 1.353473e-03, 5.677587e-04, -6.770705e-02}),
                R_02, Eigen::Vector3d(5.956621e-02, 2.900141e-04, 2.577209e-03));
  rig.addCamera(colour_camera(9.037596e+02, 9.019653e+02, 6.957519e+02, 2.242509e+02,
                              {-3.639558e-01, 1.788651e-01, 6.029694e-04, -3.922424e-04, -5.382460e-02}),
                R_03, Eigen::Vector3d(-4.731050e-01, 5.551470e-03, -5.250882e-03));
  return rig;
}

StereoRectification MultiCameraRectification::pair(int k) const {
  checkPairIndex(k, static_cast<int>(R_rect.size()));
  StereoRectification rectification;
  rectification.size_rect_px = size_rect_px;
  rectification.R_rect_00 = R_rect[0];
  rectification.R_rect_01 = R_rect[k];
  rectification.P_rect_00 = P_rect[0];
  rectification.P_rect_01 = P_rect[k];
  return rectification;
}

MultiCameraRectification computeMultiCameraRectification(const MultiCameraRig& rig,
                                                         const RectificationOptions& options) {
  if (rig.size() < 2) throw InvalidInputError("rectification: a rig needs at least two cameras");
  const StereoRectification stereo = computeRectification(rig.pair(1), options);
  MultiCameraRectification rectification;
  rectification.size_rect_px = stereo.size_rect_px;
  const Eigen::Matrix3d K_rect = stereo.P_rect_00.leftCols<3>();
  for (int k = 0; k < rig.size(); ++k) {
    if (k == 1) {
      rectification.R_rect.push_back(stereo.R_rect_01);
      rectification.P_rect.push_back(stereo.P_rect_01);
      continue;
    }
    rectification.R_rect.push_back(stereo.R_rect_00 * rig.R_cam_cam0[k].transpose());
    const Eigen::Vector3d centre_m = -rig.R_cam_cam0[k].transpose() * rig.t_cam_cam0_m[k];
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = K_rect;
    P.col(3) = K_rect * (-stereo.R_rect_00 * centre_m);
    rectification.P_rect.push_back(P);
  }
  return rectification;
}

std::string kittiCameraNumber(int camera) {
  char text[16];
  std::snprintf(text, sizeof(text), "%02d", camera);
  return text;
}

}  // namespace oneshot_calib::core
