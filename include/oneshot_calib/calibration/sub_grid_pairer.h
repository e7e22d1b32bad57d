#pragma once
/// Pairs a partial view of a board (a sub-grid: fewer rows or cols, e.g. cut by the
/// image border) with the other camera's fuller view of the same board, and a view the
/// matcher left unpaired with the other camera's view of the same size (the matcher's
/// disparity gate misses pairs between cameras of other focal lengths, KITTI's 00 and
/// 03; not for squares guessed from a sub-grid's size, calibration_target.h).
///
/// The matcher pairs only grids of the same size. After a first solve on the targets
/// as they are (each unpaired board with its own pose), the fuller view F, seen by
/// one camera only, has a pose from that camera's corners; through the solved rig
/// its corners are predicted in the other camera. A sub-grid S seen only by that
/// camera (same frame, same square, its grid inside F's or of F's size after 0-3
/// quarter turns) is compared with the predicted corners at every turn and index
/// offset; the best
/// placement must lie within kMaxPlacementRmsSquares of S's smallest grid step (RMS
/// over S's corners; the step along the more foreshortened direction) and every
/// other placement, on F or on any other fuller view, at least
/// kMinOtherPlacementRmsSquares away: a neighbouring board of the same size is
/// predicted where it is, not where S is, and a one-square shift along the grid
/// moves every corner by at least that step. Pairs are taken best first, each view
/// once; S's corners then get their board coordinates (GridOffset) and the two
/// targets one pose.
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

constexpr double kMaxPlacementRmsSquares = 0.3;
constexpr double kMinOtherPlacementRmsSquares = 0.7;

/// True when some single-camera target could be a sub-grid (or a same-size view) of a
/// single-camera target of the other camera (same frame and square, grid inside after
/// quarter turns).
bool hasSubGridCandidates(const std::vector<CalibrationTarget>& targets);

/// Merges every sub-grid placed as above into its fuller view's target (the
/// sub-grid's target and pose are removed from *targets and parameters->board_poses);
/// returns the number merged.
int pairSubGrids(std::vector<CalibrationTarget>* targets, CalibrationParameters* parameters);

}  // namespace oneshot_calib::core
