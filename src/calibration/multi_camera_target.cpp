#include "oneshot_calib/calibration/multi_camera_target.h"

#include <map>
#include <utility>

#include <Eigen/Geometry>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Two copies of one detected corner are equal to the last bit; this only absorbs
/// nothing but rounding.
constexpr double kSameCornerPx = 1e-9;

MultiCameraObservation observation(const CalibrationTarget& target, CameraId side, int camera) {
  return {camera, target.observation(side), observationPoints(target, side)};
}

/// The map of the pair's board frame into the placement's, from the pair's view of
/// camera 0 and the placement's (the same corners, perhaps in another order and with
/// other board coordinates).
Eigen::Isometry3d pairToTarget(const MultiCameraObservation& pair_view, const MultiCameraObservation& target_view,
                               int pair) {
  const int n = static_cast<int>(pair_view.points_m.size());
  Eigen::Matrix3Xd from(3, n), to(3, n);
  for (int i = 0; i < n; ++i) {
    const cv::Point2d& corner = pair_view.board.corners_px[i];
    int match = -1;
    for (size_t j = 0; j < target_view.board.corners_px.size() && match < 0; ++j)
      if (cv::norm(target_view.board.corners_px[j] - corner) <= kSameCornerPx) match = static_cast<int>(j);
    if (match < 0 || pair_view.board.corners_px.size() != target_view.board.corners_px.size())
      throw CalibrationError("camera pair (00, " + std::to_string(pair) + ") sees camera 00's board " +
                             std::to_string(pair_view.board.id) +
                             " with other corners than pair (00, 01): the pairs combined the frames differently "
                             "(give one frame per camera, or static_scene_threshold_px 0)");
    const cv::Point3d& p = pair_view.points_m[i];
    const cv::Point3d& q = target_view.points_m[match];
    from.col(i) << p.x, p.y, p.z;
    to.col(i) << q.x, q.y, q.z;
  }
  Eigen::Isometry3d T;
  T.matrix() = Eigen::umeyama(from, to, false);
  return T;
}

}  // namespace

MultiCameraTargets mergePairTargets(const std::vector<std::vector<CalibrationTarget>>& pair_targets,
                                    const std::vector<CalibrationParameters>& pair_parameters) {
  MultiCameraTargets merged;
  std::map<std::pair<int, int>, int> by_camera0_board;  // (frame, camera-0 board index) -> placement
  for (size_t p = 0; p < pair_targets.size(); ++p) {
    const int camera = static_cast<int>(p) + 1;
    std::vector<PairTargetLink>& links = merged.links.emplace_back();
    for (size_t i = 0; i < pair_targets[p].size(); ++i) {
      const CalibrationTarget& t = pair_targets[p][i];
      PairTargetLink link;
      const auto known = t.seenLeft() ? by_camera0_board.find({t.frame, t.left_index}) : by_camera0_board.end();
      if (known == by_camera0_board.end()) {
        link.target = static_cast<int>(merged.targets.size());
        MultiCameraTarget& target = merged.targets.emplace_back();
        target.frame = t.frame;
        if (t.seenLeft()) {
          target.observations.push_back(observation(t, CameraId::kLeft, 0));
          by_camera0_board[{t.frame, t.left_index}] = link.target;
        }
        merged.poses.push_back(pair_parameters[p].board_poses[i]);
      } else {
        link.target = known->second;
        link.T_target_pair = pairToTarget(observation(t, CameraId::kLeft, 0),
                                          merged.targets[link.target].observations.front(), camera);
      }
      if (t.seenRight()) {
        MultiCameraObservation view = observation(t, CameraId::kRight, camera);
        for (cv::Point3d& point : view.points_m) {
          const Eigen::Vector3d q = link.T_target_pair * Eigen::Vector3d(point.x, point.y, point.z);
          point = {q.x(), q.y(), q.z()};
        }
        merged.targets[link.target].observations.push_back(std::move(view));
      }
      links.push_back(link);
    }
  }
  return merged;
}

PoseBlock pairTargetPose(const PoseBlock& placement_pose, const PairTargetLink& link) {
  Eigen::Isometry3d T_0_target = Eigen::Isometry3d::Identity();
  T_0_target.linear() = poseRotation(placement_pose);
  T_0_target.translation() = poseTranslation(placement_pose);
  const Eigen::Isometry3d T_0_pair = T_0_target * link.T_target_pair;
  return poseBlock(T_0_pair.linear(), T_0_pair.translation());
}

}  // namespace oneshot_calib::core
