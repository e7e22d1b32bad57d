#pragma once
/// Leave-one-board-out of an N-camera calibration: the joint problem re-solved without
/// each board placement in turn, from the solution, and the shift of every camera
/// pair's reported parameters. The board-level sigmas of each pair (0, k) are the
/// jackknife over its shifts (board_jackknife.h), as for a stereo calibration.
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/calibration/multi_camera_parameters.h"
#include "oneshot_calib/calibration/multi_camera_target.h"

namespace oneshot_calib::core {

/// influences[k - 1][i]: the shift of pair (0, k)'s reported parameters
/// (reportedValues of MultiCameraParameters::pair) without placement i (its `target`). A removal
/// that leaves a camera fewer than two placements, or no placement shared with camera
/// 0, or whose solve fails, is not solved (its reason says why).
std::vector<std::vector<BoardInfluence>> multiCameraLeaveOneBoardOut(const MultiCameraTargets& targets,
                                                                     const MultiCameraParameters& solution,
                                                                     const CalibrationOptions& options,
                                                                     bool weighted);

/// Pair (0, k)'s leave-one-board-out as a stereo result reports it: one influence per
/// target of the pair (its `target` the pair's index, CalibrationResult::board_poses),
/// that of the placement it went to (links: MultiCameraTargets::links[k - 1]).
std::vector<BoardInfluence> pairLeaveOneBoardOut(const std::vector<BoardInfluence>& placement_influences,
                                                 const std::vector<PairTargetLink>& links);

}  // namespace oneshot_calib::core
