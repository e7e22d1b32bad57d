#pragma once
/// The parameter blocks of an N-camera calibration: camera k's intrinsics, its pose
/// relative to camera 0 as the stereo model writes the right camera's (angle-axis of
/// R_k0, unit direction and length of t_k0: calibration_parameters.h), and one pose per
/// board placement in camera 0's frame.
#include <array>
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/multi_camera_target.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"

namespace oneshot_calib::core {

struct MultiCameraParameters {
  std::vector<IntrinsicBlock> intrinsics;             ///< camera k's
  std::vector<std::array<double, 3>> rotation;        ///< R_k0 as angle-axis [rad]; entry 0 unused
  std::vector<std::array<double, 3>> direction;       ///< t_k0 / |t_k0|; entry 0 unused
  std::vector<std::array<double, 1>> baseline_m;      ///< |t_k0| [m]; entry 0 unused
  std::vector<PoseBlock> board_poses;                 ///< one per MultiCameraTarget

  int cameras() const { return static_cast<int>(intrinsics.size()); }
  /// Cameras 0 and k as the stereo model's parameters, with the board poses of the
  /// pair's targets (placement poses mapped through `links`, mergePairTargets).
  CalibrationParameters pair(int k, const std::vector<PairTargetLink>& links) const;
  /// The rig with these parameters and the cameras' image sizes.
  MultiCameraRig rig(const std::vector<cv::Size>& sizes_px) const;
};

/// The start of the joint solve: camera 0 and the board poses as mergePairTargets
/// gives them, camera k and its pose from pair (0, k)'s solution.
MultiCameraParameters mergePairParameters(const std::vector<CalibrationParameters>& pair_parameters,
                                          const MultiCameraTargets& targets);

}  // namespace oneshot_calib::core
