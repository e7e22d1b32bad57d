#pragma once
/// Board matching between cameras of different focal lengths (KITTI's colour cameras,
/// fx about 960 and 904 px, against 984 px of camera 00). The matcher's disparity model
/// (disparity_model.h) holds for two cameras of one focal length: with focal lengths f0
/// and fk the disparity gains a term (f0 - fk) x that changes across the image by tens
/// of pixels and pushes correct pairs out of the model's gate. So camera k's corners
/// are first mapped to camera 0's scale, u' = c0 + (u - ck) f0 / fk (and v alike; c the
/// image centres, f0 / fk the ratio of the focal lengths estimated from each camera's
/// board homographies, estimateFocalFromHomographies), then matched.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/calibration/calibration_problem.h"

namespace oneshot_calib::core {

/// The pairs of camera 0's and camera k's boards of one frame. With a board catalogue
/// only boards whose grid is an entry's are paired (a sub-grid's square is a guess:
/// calibration_target.h). When a focal length cannot be estimated, the boards are
/// matched as they are.
BoardMatching matchAcrossFocalLengths(const std::vector<Board>& camera0, const cv::Size& size0_px,
                                      const std::vector<Board>& camera_k, const cv::Size& size_k_px,
                                      const CalibrationProblem& problem);

}  // namespace oneshot_calib::core
