#pragma once
/// The calibrator node's rviz markers (board_markers, visualization_msgs/MarkerArray):
/// the estimated board poses in camera 0's frame and, for every camera in its own tf
/// frame (the frames of the node's static tf), its frustum, its name and its lines of
/// sight to the boards it sees. Stereo, mono and N-camera results alike.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <geometry_msgs/Quaternion.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/calibration/multi_camera_result.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"

namespace oneshot_calib {

/// A rotation matrix as a message quaternion (the markers' and the node's tf).
geometry_msgs::Quaternion toQuaternion(const Eigen::Matrix3d& R);

/// Depth of the frusta's far rectangle [m].
constexpr double kFrustumDepthM = 0.5;

/// The board placements of a result and, per camera, the placements it sees.
struct MarkedBoards {
  std::vector<core::BoardPoseEstimate> poses;  ///< in camera 0's frame
  std::vector<std::vector<int>> seen_by;       ///< seen_by[k]: indices into poses
};

/// A stereo result's placements (cameras left and right); a mono result's (left alone).
MarkedBoards markedBoards(const core::CalibrationResult& result);

/// An N-camera result's placements: pair (00, 01)'s board poses (every board camera 00
/// sees, and 01's own), then each pair (00, 0k)'s boards that camera 00 does not see;
/// camera k sees the placements its pair's poses give it a view of.
MarkedBoards markedBoards(const core::MultiCameraResult& result);

/// The markers: a DELETEALL first; per placement i, in frame_ids[0], a flat cube (its
/// outer size including one square of margin each side; namespace "boards", id i) and
/// its label ("labels", id i); per camera k, in frame_ids[k], namespace names[k]: id 0
/// its frustum (LINE_LIST: the centre to the image corners' pinhole rays at
/// kFrustumDepthM and the rectangle there), id 1 its name (TEXT_VIEW_FACING, above it,
/// camera k one line higher than k - 1), id 2 its lines of sight to the centres of the
/// boards it sees (LINE_LIST, absent when it sees none). rig.cameras[k] gives the frustum, rig's poses the boards in camera k's frame.
/// names, frame_ids: one per camera of the rig.
visualization_msgs::MarkerArray calibrationMarkers(const MarkedBoards& boards, const core::MultiCameraRig& rig,
                                                   const std::vector<std::string>& names,
                                                   const std::vector<std::string>& frame_ids, const ros::Time& stamp);

}  // namespace oneshot_calib
