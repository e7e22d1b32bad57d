#include "oneshot_calib/calibration/calibration_target.h"

#include <string>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/frame_combiner.h"

namespace oneshot_calib::core {
namespace {

CalibrationTarget makeTarget(const CombinedFrame& combined, int frame, int left_index, int right_index) {
  CalibrationTarget target;
  target.frame = frame;
  target.source_frames = combined.source_frames;
  target.left_index = left_index;
  target.right_index = right_index;
  const Board& reference = left_index >= 0 ? combined.frame.left[left_index] : combined.frame.right[right_index];
  target.rows = reference.rows;
  target.cols = reference.cols;
  if (left_index >= 0) target.left = combined.frame.left[left_index];
  return target;
}

/// The pairs of a frame: given, or computed by the matcher; checked for range,
/// uniqueness and corresponding sizes.
std::vector<BoardPair> framePairs(const CalibrationFrame& frame, int frame_index, const BoardMatcher& matcher) {
  const std::vector<BoardPair> pairs = frame.matching ? frame.matching->pairs : matcher.match(frame.left, frame.right).pairs;
  std::vector<bool> left_used(frame.left.size(), false), right_used(frame.right.size(), false);
  for (const BoardPair& pair : pairs) {
    const std::string where = "frame " + std::to_string(frame_index) + ": pair (" + std::to_string(pair.left) + ", " +
                              std::to_string(pair.right) + ")";
    if (pair.left < 0 || pair.left >= static_cast<int>(frame.left.size()) || pair.right < 0 ||
        pair.right >= static_cast<int>(frame.right.size()))
      throw InvalidInputError(where + " refers to a board that does not exist");
    if (left_used[pair.left] || right_used[pair.right])
      throw InvalidInputError(where + " uses a board that is already paired");
    left_used[pair.left] = right_used[pair.right] = true;
    const Board turned = rotateGrid(frame.right[pair.right], pair.quarter_turns);
    if (turned.rows != frame.left[pair.left].rows || turned.cols != frame.left[pair.left].cols)
      throw InvalidInputError(where + " pairs boards of different sizes");
  }
  return pairs;
}

}  // namespace

std::vector<CalibrationTarget> buildCalibrationTargets(const CalibrationProblem& problem) {
  const std::vector<CombinedFrame> combined =
      combineStaticFrames(problem.frames, problem.options.static_scene_threshold_px);
  const BoardMatcher matcher(problem.options.matching);
  std::vector<CalibrationTarget> targets;
  for (int f = 0; f < static_cast<int>(combined.size()); ++f) {
    const CalibrationFrame& frame = combined[f].frame;
    std::vector<bool> left_paired(frame.left.size(), false), right_paired(frame.right.size(), false);
    if (problem.stereo) {
      for (const BoardPair& pair : framePairs(frame, f, matcher)) {
        CalibrationTarget target = makeTarget(combined[f], f, pair.left, pair.right);
        target.right = rotateGrid(frame.right[pair.right], pair.quarter_turns);
        targets.push_back(std::move(target));
        left_paired[pair.left] = right_paired[pair.right] = true;
      }
    }
    for (int l = 0; l < static_cast<int>(frame.left.size()); ++l)
      if (!left_paired[l]) targets.push_back(makeTarget(combined[f], f, l, -1));
    if (!problem.stereo) continue;
    for (int r = 0; r < static_cast<int>(frame.right.size()); ++r) {
      if (right_paired[r]) continue;
      CalibrationTarget target = makeTarget(combined[f], f, -1, r);
      target.right = frame.right[r];
      targets.push_back(std::move(target));
    }
  }
  return targets;
}

}  // namespace oneshot_calib::core
