#pragma once
/// Re-initialisation of board poses from the current intrinsics.
///
/// A small, distant or strongly tilted board has two planar poses that explain its
/// corners almost equally well (the IPPE ambiguity); a start from the homographies
/// with zero distortion can pick the wrong one and the joint solve then keeps it in
/// a local minimum. With the intrinsics of a first solve, both IPPE solutions of
/// each board are refined and the one with the lower reprojection error replaces
/// the current pose when it is clearly better.
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

/// Returns the number of poses replaced. Targets seen by the left camera use it;
/// targets seen only by the right camera are reseeded through R_right_left, t_right_left.
int reseedBoardPoses(const std::vector<CalibrationTarget>& targets, CalibrationParameters* parameters);

}  // namespace oneshot_calib::core
