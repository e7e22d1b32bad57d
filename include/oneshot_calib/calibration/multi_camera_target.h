#pragma once
/// The board placements of an N-camera calibration, merged from the targets of the
/// camera pairs (0, k): a board seen by camera 0 is one placement (one pose) with the
/// views of every camera paired with it; a board camera 0 does not see is a placement
/// of the one camera that sees it (a board seen by 2 and 3 but not 0 is not matched
/// between them: two placements).
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_target.h"
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// One camera's view of a placement: its corners and their board-frame points [m].
struct MultiCameraObservation {
  int camera = 0;
  Board board;                       ///< corners in the order of points_m
  std::vector<cv::Point3d> points_m;  ///< board-frame point of each corner
};

struct MultiCameraTarget {
  int frame = 0;  ///< combined frame
  std::vector<MultiCameraObservation> observations;
};

/// Where a target of pair (0, k) went: the placement and the map of the pair target's
/// board frame into the placement's (a quarter turn about z and a shift in the board
/// plane: the pairs may give a sub-grid other board coordinates).
struct PairTargetLink {
  int target = 0;
  Eigen::Isometry3d T_target_pair = Eigen::Isometry3d::Identity();
};

struct MultiCameraTargets {
  std::vector<MultiCameraTarget> targets;
  std::vector<PoseBlock> poses;                   ///< initial pose of each placement
  std::vector<std::vector<PairTargetLink>> links;  ///< links[k - 1][i]: target i of pair (0, k)
};

/// Merges the targets of the pairs (0, 1), ..., (0, N-1), pair_targets[k - 1] solved
/// as pair_parameters[k - 1]; a placement's initial pose is that of the first pair that
/// has it. Camera 0's views are recognised across pairs by their corners (a pair may
/// have turned or shifted a sub-grid's board coordinates); throws CalibrationError when
/// a pair's camera-0 view is none of the others' (frames combined differently).
MultiCameraTargets mergePairTargets(const std::vector<std::vector<CalibrationTarget>>& pair_targets,
                                    const std::vector<CalibrationParameters>& pair_parameters);

/// The pose of a pair target's board frame from its placement's pose.
PoseBlock pairTargetPose(const PoseBlock& placement_pose, const PairTargetLink& link);

}  // namespace oneshot_calib::core
