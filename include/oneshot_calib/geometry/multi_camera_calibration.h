#pragma once
/// A rig of N cameras (KITTI: 00, 01 grey, 02, 03 colour) and its rectification to one
/// common image plane, whatever it was read from (calib_cam_to_cam.txt with all four
/// cameras) or computed by (MultiCameraCalibrator). Camera k's index is its KITTI
/// number; camera 0 is the reference: a point X_0 of its frame is
/// X_k = R_cam_cam0[k] X_0 + t_cam_cam0_m[k] in camera k's (KITTI's R_0k, T_0k;
/// docs/conventions.md). The stereo rig (StereoRig) is the case N = 2.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/geometry/stereo_calibration.h"

namespace oneshot_calib::core {

struct MultiCameraRig {
  std::vector<CameraModel> cameras;             ///< camera k's raw model
  std::vector<Eigen::Matrix3d> R_cam_cam0;      ///< camera k from camera 0 (identity for k = 0)
  std::vector<Eigen::Vector3d> t_cam_cam0_m;    ///< [m] (zero for k = 0)

  int size() const { return static_cast<int>(cameras.size()); }
  /// Cameras 0 and k as a stereo rig (camera k its right camera); throws
  /// InvalidInputError for k outside [1, size()).
  StereoRig pair(int k) const;
  /// Appends a camera (the next KITTI number) at its pose relative to camera 0.
  void addCamera(const CameraModel& camera, const Eigen::Matrix3d& R_cam_cam0, const Eigen::Vector3d& t_cam_cam0_m);
  /// The rig of two cameras of a stereo rig.
  static MultiCameraRig fromStereo(const StereoRig& rig);
  /// The four cameras 00-03 of KITTI's 2011_09_26 calib_cam_to_cam.txt (built in, so
  /// a fresh machine needs no data files): the grey pair of StereoRig::kitti_2011_09_26()
  /// and the colour cameras 02 (about 0.06 m left of 00) and 03 (about 0.47 m right of 00).
  static MultiCameraRig kitti_2011_09_26();
};

/// KITTI's rectification of N cameras to one common image plane: R_rect[0] (R_rect_00)
/// and the 3x3 block K_rect of every P_rect are those of the stereo rectification of
/// cameras 0 and 1 (computeRectification); every rectified camera has the orientation
/// of rectified camera 0, so R_rect[k] = R_rect_00 R_cam_cam0[k]^T rotates camera k's raw
/// frame into it, and P_rect[k] = K_rect [I | -R_rect_00 C_k] projects a point of the
/// rectified camera-0 frame into rectified camera k (C_k camera k's centre in camera
/// 0's frame; for camera 1 the fourth column is (-fx * baseline, 0, 0), for the others,
/// as in KITTI's P_rect_02, P_rect_03, the whole offset).
struct MultiCameraRectification {
  cv::Size size_rect_px;
  std::vector<Eigen::Matrix3d> R_rect;
  std::vector<Eigen::Matrix<double, 3, 4>> P_rect;

  /// Cameras 0 and k as a stereo rectification.
  StereoRectification pair(int k) const;
};

/// Throws InvalidInputError when the rig has fewer than two cameras, or as
/// computeRectification for cameras 0 and 1.
MultiCameraRectification computeMultiCameraRectification(const MultiCameraRig& rig,
                                                         const RectificationOptions& options = {});

struct MultiCameraCalibration {
  MultiCameraRig rig;
  MultiCameraRectification rectification;

  /// Cameras 0 and k as a stereo calibration.
  StereoCalibration pair(int k) const { return {rig.pair(k), rectification.pair(k)}; }
};

/// KITTI's two-digit camera number: "00", "01", ...
std::string kittiCameraNumber(int camera);

}  // namespace oneshot_calib::core
