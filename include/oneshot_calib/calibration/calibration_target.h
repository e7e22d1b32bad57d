#pragma once
/// A physical board placement of the calibration: one pose in the model, seen by the
/// left camera, the right camera or both.
#include <vector>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/calibration/calibration_problem.h"

namespace oneshot_calib::core {

struct CalibrationTarget {
  int frame = 0;        ///< index of the combined frame
  std::vector<int> source_frames;  ///< input frames averaged into it
  int rows = 0;
  int cols = 0;
  int left_index = -1;   ///< index into the frame's left boards; -1 if unseen
  int right_index = -1;  ///< index into the frame's right boards; -1 if unseen
  Board left;   ///< left observation (no corners when unseen)
  Board right;  ///< right observation re-indexed to the left's corner order
  bool seenLeft() const { return left_index >= 0; }
  bool seenRight() const { return right_index >= 0; }
};

/// Combines static frames, matches (or takes the given matching of) each frame's left
/// and right boards and returns one target per physical board placement: the pairs
/// first, then the unpaired left boards, then the unpaired right boards, frame by
/// frame. In mono mode only the left boards are used.
std::vector<CalibrationTarget> buildCalibrationTargets(const CalibrationProblem& problem);

}  // namespace oneshot_calib::core
