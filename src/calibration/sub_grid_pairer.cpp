#include "oneshot_calib/calibration/sub_grid_pairer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oneshot_calib/calibration/board_matcher.h"

namespace oneshot_calib::core {
namespace {

/// The camera a single-camera target is seen by.
CameraId soleCamera(const CalibrationTarget& t) { return t.seenLeft() ? CameraId::kLeft : CameraId::kRight; }

bool single(const CalibrationTarget& t) { return t.seenLeft() != t.seenRight(); }

/// Quarter turns of the sub-grid's board that fit its grid inside rows x cols.
std::vector<int> fittingTurns(const Board& sub, int rows, int cols) {
  std::vector<int> turns;
  for (int t = 0; t < 4; ++t) {
    const int r = t % 2 ? sub.cols : sub.rows, c = t % 2 ? sub.rows : sub.cols;
    if (r <= rows && c <= cols) turns.push_back(t);
  }
  return turns;
}

/// Could target s be a sub-grid of target f's board, or (same size, squares not
/// guessed) the same board the matcher left unpaired?
bool candidate(const CalibrationTarget& s, const CalibrationTarget& f) {
  if (!single(s) || !single(f) || soleCamera(s) == soleCamera(f) || s.frame != f.frame || s.square_m != f.square_m)
    return false;
  const Board& sub = s.observation(soleCamera(s));
  const bool smaller = sub.rows * sub.cols < f.rows * f.cols;
  const bool same_size = sub.rows * sub.cols == f.rows * f.cols && !s.square_guessed && !f.square_guessed;
  return (smaller || same_size) && !fittingTurns(sub, f.rows, f.cols).empty();
}

struct Placement {
  int sub = -1;   ///< target index of the sub-grid
  int full = -1;  ///< target index of the fuller view
  ViewPlacement where;
};

/// Best and second-best placements of the view of target s on the board of target f,
/// predicted in s's camera through `parameters`. Inside f's grid, or (`shifted`) at
/// every offset that shares at least kMinSharedGridLines rows and columns with it.
/// False when f's board does not project.
bool placeOn(const std::vector<CalibrationTarget>& targets, int s, int f, const CalibrationParameters& parameters,
             bool shifted, Placement* best, double* second_rms) {
  const CalibrationTarget& full = targets[f];
  const Board& sub = targets[s].observation(soleCamera(targets[s]));
  // The board's corners predicted on a grid extended by `reach` on every side.
  const int reach = shifted ? std::max(sub.rows, sub.cols) - kMinSharedGridLines : 0;
  const int grid_cols = full.cols + 2 * reach;
  std::vector<cv::Point3d> points;
  for (int r = -reach; r < full.rows + reach; ++r)
    for (int c = -reach; c < full.cols + reach; ++c) points.emplace_back(c * full.square_m, r * full.square_m, 0.0);
  std::vector<cv::Point2d> predicted;
  if (!projectBoardPoints(parameters, parameters.board_poses[f], soleCamera(targets[s]), points, &predicted))
    return false;
  const double step_px = smallestGridStep(sub);
  for (int turns : fittingTurns(sub, full.rows, full.cols)) {
    const Board turned = rotateGrid(sub, turns);
    const int min_dr = shifted ? kMinSharedGridLines - turned.rows : 0;
    const int min_dc = shifted ? kMinSharedGridLines - turned.cols : 0;
    const int max_dr = shifted ? full.rows - kMinSharedGridLines : full.rows - turned.rows;
    const int max_dc = shifted ? full.cols - kMinSharedGridLines : full.cols - turned.cols;
    for (int dr = min_dr; dr <= max_dr; ++dr) {
      for (int dc = min_dc; dc <= max_dc; ++dc) {
        double sum = 0.0;
        for (int r = 0; r < turned.rows; ++r)
          for (int c = 0; c < turned.cols; ++c) {
            const cv::Point2d d = turned.corner(r, c) - predicted[(r + dr + reach) * grid_cols + c + dc + reach];
            sum += d.dot(d);
          }
        const double rms = std::sqrt(sum / turned.corners_px.size()) / step_px;
        if (rms < best->where.rms_squares) {
          *second_rms = best->where.rms_squares;
          *best = {s, f, {turns, {dr, dc}, rms}};
        } else {
          *second_rms = std::min(*second_rms, rms);
        }
      }
    }
  }
  return true;
}

bool accepted(const ViewPlacement& p, double second_rms) {
  return p.rms_squares <= kMaxPlacementRmsSquares && second_rms >= kMinOtherPlacementRmsSquares;
}

/// Merges the view of target `sub` into target `full` at its placement; when the
/// placement starts before full's grid, every board coordinate of `full` and its
/// pose are shifted with it, so that they stay non-negative.
void mergeView(const CalibrationTarget& sub, const ViewPlacement& p, CalibrationTarget* full, PoseBlock* pose) {
  const CameraId camera = soleCamera(sub);
  const Board turned = rotateGrid(sub.observation(camera), p.turns);
  const GridOffset shift{std::max(0, -p.offset.rows), std::max(0, -p.offset.cols)};
  if (shift.rows > 0 || shift.cols > 0) {
    for (GridOffset* o : {&full->left_offset, &full->right_offset}) {
      o->rows += shift.rows;
      o->cols += shift.cols;
    }
    // X_0 = R X_b + t with X_b = X_b' - shift: t' = t - R shift.
    const Eigen::Vector3d shift_m(shift.cols * full->square_m, shift.rows * full->square_m, 0.0);
    *pose = poseBlock(poseRotation(*pose), poseTranslation(*pose) - poseRotation(*pose) * shift_m);
  }
  const GridOffset offset{p.offset.rows + shift.rows, p.offset.cols + shift.cols};
  full->rows = std::max(full->rows + shift.rows, offset.rows + turned.rows);
  full->cols = std::max(full->cols + shift.cols, offset.cols + turned.cols);
  if (camera == CameraId::kLeft) {
    full->left_index = sub.left_index;
    full->left = turned;
    full->left_offset = offset;
  } else {
    full->right_index = sub.right_index;
    full->right = turned;
    full->right_offset = offset;
  }
}

/// Removes the targets marked, with their poses.
void removeTargets(const std::vector<bool>& removed, std::vector<CalibrationTarget>* targets,
                   CalibrationParameters* parameters) {
  std::vector<CalibrationTarget> kept;
  std::vector<PoseBlock> poses;
  for (size_t i = 0; i < targets->size(); ++i) {
    if (removed[i]) continue;
    kept.push_back(std::move((*targets)[i]));
    poses.push_back(parameters->board_poses[i]);
  }
  *targets = std::move(kept);
  parameters->board_poses = std::move(poses);
}

}  // namespace

bool hasSubGridCandidates(const std::vector<CalibrationTarget>& targets) {
  for (const CalibrationTarget& s : targets)
    for (const CalibrationTarget& f : targets)
      if (candidate(s, f)) return true;
  return false;
}

int pairSubGrids(std::vector<CalibrationTarget>* targets, CalibrationParameters* parameters) {
  const int n = static_cast<int>(targets->size());
  std::vector<Placement> placements;
  for (int s = 0; s < n; ++s) {
    Placement best;
    double second_rms = std::numeric_limits<double>::infinity();
    for (int f = 0; f < n; ++f)
      if (candidate((*targets)[s], (*targets)[f])) placeOn(*targets, s, f, *parameters, false, &best, &second_rms);
    if (accepted(best.where, second_rms)) placements.push_back(best);
  }
  std::sort(placements.begin(), placements.end(),
            [](const Placement& a, const Placement& b) { return a.where.rms_squares < b.where.rms_squares; });
  std::vector<bool> used(n, false), removed(n, false);
  for (const Placement& p : placements) {
    if (used[p.sub] || used[p.full]) continue;
    used[p.sub] = used[p.full] = true;
    removed[p.sub] = true;
    mergeView((*targets)[p.sub], p.where, &(*targets)[p.full], &parameters->board_poses[p.full]);
  }
  removeTargets(removed, targets, parameters);
  return static_cast<int>(std::count(removed.begin(), removed.end(), true));
}

std::optional<ViewPlacement> pairShiftedView(std::vector<CalibrationTarget>* targets, CalibrationParameters* parameters,
                                             int view, int board) {
  const CalibrationTarget& s = (*targets)[view];
  const CalibrationTarget& f = (*targets)[board];
  if (!single(s) || !single(f) || soleCamera(s) == soleCamera(f) || s.frame != f.frame || s.square_m != f.square_m)
    return std::nullopt;
  Placement best;
  double second_rms = std::numeric_limits<double>::infinity();
  if (!placeOn(*targets, view, board, *parameters, true, &best, &second_rms) || !accepted(best.where, second_rms))
    return std::nullopt;
  mergeView(s, best.where, &(*targets)[board], &parameters->board_poses[board]);
  std::vector<bool> removed(targets->size(), false);
  removed[view] = true;
  removeTargets(removed, targets, parameters);
  return best.where;
}

}  // namespace oneshot_calib::core
