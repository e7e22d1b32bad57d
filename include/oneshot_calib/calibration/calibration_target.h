#pragma once
/// A physical board placement of the calibration: one pose in the model, seen by the
/// left camera, the right camera or both.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

/// Where an observation's grid lies in its board's grid: the observation's corner
/// (r, c) is the board's corner (r + rows, c + cols). Zero but for a sub-grid paired
/// with a fuller view of its board (sub_grid_pairer.h).
struct GridOffset {
  int rows = 0;
  int cols = 0;
};

struct CalibrationTarget {
  int frame = 0;        ///< index of the combined frame
  std::vector<int> source_frames;  ///< input frames averaged into it
  int rows = 0;  ///< the board's grid: that of its fullest observation, or of both views re-paired at a shift
  int cols = 0;
  double square_m = 0.0;  ///< its square: the catalogue's, or CalibrationOptions::square_m
  bool square_guessed = false;  ///< square_m from the entries its grid fits inside (a sub-grid's)
  int left_index = -1;   ///< index into the frame's left boards; -1 if unseen
  int right_index = -1;  ///< index into the frame's right boards; -1 if unseen
  Board left;   ///< left observation (no corners when unseen)
  Board right;  ///< right observation re-indexed to the board's corner order
  GridOffset left_offset;
  GridOffset right_offset;
  bool seenLeft() const { return left_index >= 0; }
  bool seenRight() const { return right_index >= 0; }
  bool seen(CameraId camera) const { return camera == CameraId::kLeft ? seenLeft() : seenRight(); }
  const Board& observation(CameraId camera) const { return camera == CameraId::kLeft ? left : right; }
  const GridOffset& offset(CameraId camera) const { return camera == CameraId::kLeft ? left_offset : right_offset; }
};

/// The board-frame points [m] of one camera's observation, in its corner order:
/// ((c + offset.cols) * square_m, (r + offset.rows) * square_m, 0).
std::vector<cv::Point3d> observationPoints(const CalibrationTarget& target, CameraId camera);

/// Combines static frames, gives every board its square (problem.boards, or
/// options.square_m for all when the catalogue is empty), matches (or takes the given
/// matching of) each frame's left and right boards and returns one target per
/// physical board placement: the pairs first, then the unpaired left boards, then
/// the unpaired right boards, frame by frame. A board the catalogue gives no square
/// is left out and listed in *left_out (when given). A board whose square comes
/// from the entries it fits inside (a sub-grid, not an entry's grid) is not paired
/// with a same-size view: it stays a board of each camera, where its square only
/// scales its pose (sub_grid_pairer.h may pair it with a fuller view). In mono mode
/// only the left boards are used.
std::vector<CalibrationTarget> buildCalibrationTargets(const CalibrationProblem& problem,
                                                       std::vector<LeftOutBoard>* left_out = nullptr);

}  // namespace oneshot_calib::core
