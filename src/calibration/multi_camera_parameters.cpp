#include "oneshot_calib/calibration/multi_camera_parameters.h"

namespace oneshot_calib::core {

CalibrationParameters MultiCameraParameters::pair(int k, const std::vector<PairTargetLink>& links) const {
  CalibrationParameters parameters;
  parameters.left = intrinsics[0];
  parameters.right = intrinsics[k];
  parameters.rotation_right_left = rotation[k];
  parameters.direction_right_left = direction[k];
  parameters.baseline_m = baseline_m[k];
  for (const PairTargetLink& link : links)
    parameters.board_poses.push_back(pairTargetPose(board_poses[link.target], link));
  return parameters;
}

MultiCameraRig MultiCameraParameters::rig(const std::vector<cv::Size>& sizes_px) const {
  MultiCameraRig rig;
  rig.addCamera(cameraFromBlock(intrinsics[0], sizes_px[0]), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  for (int k = 1; k < cameras(); ++k) {
    const StereoRig pair_rig = pair(k, {}).rig(sizes_px[0], sizes_px[k]);
    rig.addCamera(pair_rig.right, pair_rig.R_right_left, pair_rig.t_right_left_m);
  }
  return rig;
}

MultiCameraParameters mergePairParameters(const std::vector<CalibrationParameters>& pair_parameters,
                                          const MultiCameraTargets& targets) {
  MultiCameraParameters parameters;
  parameters.intrinsics.push_back(pair_parameters.front().left);
  parameters.rotation.push_back({});
  parameters.direction.push_back({});
  parameters.baseline_m.push_back({});
  for (const CalibrationParameters& pair : pair_parameters) {
    parameters.intrinsics.push_back(pair.right);
    parameters.rotation.push_back(pair.rotation_right_left);
    parameters.direction.push_back(pair.direction_right_left);
    parameters.baseline_m.push_back(pair.baseline_m);
  }
  parameters.board_poses = targets.poses;
  return parameters;
}

}  // namespace oneshot_calib::core
