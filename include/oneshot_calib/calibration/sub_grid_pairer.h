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
///
/// The same test re-pairs two views of one board that the matcher paired with the
/// wrong corners (pairShiftedView, pair_repairer.h): there S may also lie partly
/// outside F's grid (two same-size views of different parts of the board).
#include <limits>
#include <optional>
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

constexpr double kMaxPlacementRmsSquares = 0.3;
constexpr double kMinOtherPlacementRmsSquares = 0.7;
/// A view placed partly outside the other view's grid shares at least this many rows
/// and columns of corners with it.
constexpr int kMinSharedGridLines = 2;

/// Where a view goes on the other camera's view of its board: turned by `turns`
/// quarter turns (rotateGrid), its corner (r, c) the board's corner
/// (r + offset.rows, c + offset.cols) in the other view's board coordinates (negative
/// when it starts before that grid), and the RMS of the placement in grid steps.
struct ViewPlacement {
  int turns = 0;
  GridOffset offset;
  double rms_squares = std::numeric_limits<double>::infinity();
};

/// True when some single-camera target could be a sub-grid (or a same-size view) of a
/// single-camera target of the other camera (same frame and square, grid inside after
/// quarter turns).
bool hasSubGridCandidates(const std::vector<CalibrationTarget>& targets);

/// Merges every sub-grid placed as above into its fuller view's target (the
/// sub-grid's target and pose are removed from *targets and parameters->board_poses);
/// returns the number merged.
int pairSubGrids(std::vector<CalibrationTarget>* targets, CalibrationParameters* parameters);

/// Places the view of single-camera target `view` on the board of the other camera's
/// single-camera target `board` (same frame and square) as above, at every turn that
/// fits and every offset sharing kMinSharedGridLines rows and columns with `board`'s
/// grid, its corners predicted through the solved `parameters`. When the placement
/// passes the test above, `view` is merged into `board`'s target as pairSubGrids
/// merges a sub-grid, the grid grown to hold both views (board coordinates shifted,
/// with the pose, to stay non-negative), and its target and pose removed; returns the
/// placement. Else nullopt and nothing changed.
std::optional<ViewPlacement> pairShiftedView(std::vector<CalibrationTarget>* targets, CalibrationParameters* parameters,
                                             int view, int board);

}  // namespace oneshot_calib::core
