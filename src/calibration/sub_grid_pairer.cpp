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
  int turns = 0;
  GridOffset offset;
  double rms_squares = std::numeric_limits<double>::infinity();
};

/// Best and second-best placements of sub-grid s on the predicted corners of f.
void placeOn(const std::vector<CalibrationTarget>& targets, int s, int f, const std::vector<cv::Point2d>& predicted,
             Placement* best, double* second_rms) {
  const CalibrationTarget& full = targets[f];
  const Board& sub = targets[s].observation(soleCamera(targets[s]));
  const double step_px = smallestGridStep(sub);
  for (int turns : fittingTurns(sub, full.rows, full.cols)) {
    const Board turned = rotateGrid(sub, turns);
    for (int dr = 0; dr + turned.rows <= full.rows; ++dr) {
      for (int dc = 0; dc + turned.cols <= full.cols; ++dc) {
        double sum = 0.0;
        for (int r = 0; r < turned.rows; ++r)
          for (int c = 0; c < turned.cols; ++c) {
            const cv::Point2d d = turned.corner(r, c) - predicted[(r + dr) * full.cols + c + dc];
            sum += d.dot(d);
          }
        const double rms = std::sqrt(sum / turned.corners_px.size()) / step_px;
        if (rms < best->rms_squares) {
          *second_rms = best->rms_squares;
          *best = {s, f, turns, {dr, dc}, rms};
        } else {
          *second_rms = std::min(*second_rms, rms);
        }
      }
    }
  }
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
  std::vector<Placement> accepted;
  for (int s = 0; s < n; ++s) {
    Placement best;
    double second_rms = std::numeric_limits<double>::infinity();
    for (int f = 0; f < n; ++f) {
      if (!candidate((*targets)[s], (*targets)[f])) continue;
      const CalibrationTarget& full = (*targets)[f];
      std::vector<cv::Point2d> predicted;
      if (!projectBoardPoints(*parameters, parameters->board_poses[f], soleCamera((*targets)[s]),
                              observationPoints(full, soleCamera(full)), &predicted))
        continue;
      placeOn(*targets, s, f, predicted, &best, &second_rms);
    }
    if (best.rms_squares <= kMaxPlacementRmsSquares && second_rms >= kMinOtherPlacementRmsSquares)
      accepted.push_back(best);
  }
  std::sort(accepted.begin(), accepted.end(),
            [](const Placement& a, const Placement& b) { return a.rms_squares < b.rms_squares; });
  std::vector<bool> used(n, false), removed(n, false);
  for (const Placement& p : accepted) {
    if (used[p.sub] || used[p.full]) continue;
    used[p.sub] = used[p.full] = true;
    removed[p.sub] = true;
    const CalibrationTarget& sub = (*targets)[p.sub];
    CalibrationTarget& full = (*targets)[p.full];
    const CameraId camera = soleCamera(sub);
    const Board turned = rotateGrid(sub.observation(camera), p.turns);
    if (camera == CameraId::kLeft) {
      full.left_index = sub.left_index;
      full.left = turned;
      full.left_offset = p.offset;
    } else {
      full.right_index = sub.right_index;
      full.right = turned;
      full.right_offset = p.offset;
    }
  }
  std::vector<CalibrationTarget> kept;
  std::vector<PoseBlock> poses;
  for (int i = 0; i < n; ++i) {
    if (removed[i]) continue;
    kept.push_back(std::move((*targets)[i]));
    poses.push_back(parameters->board_poses[i]);
  }
  *targets = std::move(kept);
  parameters->board_poses = std::move(poses);
  return static_cast<int>(std::count(removed.begin(), removed.end(), true));
}

}  // namespace oneshot_calib::core
