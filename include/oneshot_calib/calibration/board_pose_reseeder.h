#pragma once
/// Re-initialisation of board poses from the current intrinsics.
///
/// A small, distant or strongly tilted board has two planar poses that explain its
/// corners almost equally well (the IPPE ambiguity); a start from the homographies
/// with zero distortion can pick the wrong one and the joint solve then keeps it in
/// a local minimum. With the intrinsics of a first solve, both IPPE solutions of
/// each board are refined and the one with the lower reprojection error replaces
/// the current pose when it is clearly better.
///
/// The joint solve itself can also end with a board in its mirror pose: a board seen
/// by one camera only, whose pose the intrinsics of the start do not yet decide, falls
/// to either side, and the intrinsics then settle in a second minimum around it
/// (the rostest scene with the junction model: the weighted solve put the left-only
/// 5x7 board 11 in its mirror pose, 30 % of the cost, and after the sub-grid pairing
/// left cx ended at 675 px against 690). solveWithReseededPoses reseeds after the
/// solve, from the solved intrinsics, and keeps the lower cost.
#include <vector>

#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

/// Returns the number of poses replaced. Targets seen by the left camera use it;
/// targets seen only by the right camera are reseeded through R_right_left, t_right_left.
int reseedBoardPoses(const std::vector<CalibrationTarget>& targets, CalibrationParameters* parameters);

/// Solves `adjustment` (built over `targets` on *parameters), then reseeds the board
/// poses from the solved intrinsics; when a pose is replaced, solves again from there
/// and keeps that solution if its cost (sum of squared whitened residuals) is lower,
/// else restores the first. Returns the summary of the solve that gave *parameters
/// (iterations of both solves when the second is kept). Throws as
/// BundleAdjustment::solve.
CalibrationSolveSummary solveWithReseededPoses(BundleAdjustment* adjustment,
                                               const std::vector<CalibrationTarget>& targets,
                                               CalibrationParameters* parameters);

}  // namespace oneshot_calib::core
