#include "oneshot_calib/calibration/calibration_target.h"

#include <string>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/frame_combiner.h"

namespace oneshot_calib::core {
namespace {

/// A frame's boards that have a square, with their squares and original indices.
struct KeptBoards {
  std::vector<Board> boards;
  std::vector<double> squares_m;
  std::vector<int> original;         ///< index in the frame per kept board
  std::vector<int> kept;             ///< index among the kept boards per frame board, -1 if left out
  std::vector<bool> sub_grid;        ///< per kept board: its square is a sub-grid's guess
};

std::string leftOutReason(const BoardCatalogue& catalogue, const BoardAssignment& assignment) {
  if (assignment.containing.empty()) return "fits no catalogue entry";
  std::string reason = "a sub-grid of entries of different squares:";
  for (int i : assignment.containing) reason += " " + entryText(catalogue.entries()[i]);
  return reason;
}

KeptBoards keepBoards(const std::vector<Board>& boards, const CalibrationProblem& problem, int frame, CameraId camera,
                      std::vector<LeftOutBoard>* left_out) {
  KeptBoards kept;
  for (size_t i = 0; i < boards.size(); ++i) {
    const Board& board = boards[i];
    double square_m = problem.options.square_m;
    bool sub_grid = false;
    if (!problem.boards.empty()) {
      const BoardAssignment assignment = problem.boards.assign(board.rows, board.cols);
      square_m = assignment.square_m;
      sub_grid = assignment.kind == BoardAssignment::Kind::kSubGrid;
      if (assignment.kind == BoardAssignment::Kind::kNone) {
        if (left_out)
          left_out->push_back({frame, camera, board.id, board.rows, board.cols, leftOutReason(problem.boards, assignment)});
        kept.kept.push_back(-1);
        continue;
      }
    }
    kept.kept.push_back(static_cast<int>(kept.boards.size()));
    kept.boards.push_back(board);
    kept.squares_m.push_back(square_m);
    kept.sub_grid.push_back(sub_grid);
    kept.original.push_back(static_cast<int>(i));
  }
  return kept;
}

std::string pairText(int frame_index, const BoardPair& pair) {
  return "frame " + std::to_string(frame_index) + ": pair (" + std::to_string(pair.left) + ", " +
         std::to_string(pair.right) + ")";
}

/// The given pairs between kept boards, renumbered among them.
BoardMatching keptMatching(const BoardMatching& given, const KeptBoards& left, const KeptBoards& right,
                           int frame_index) {
  BoardMatching matching;
  for (const BoardPair& pair : given.pairs) {
    if (pair.left < 0 || pair.left >= static_cast<int>(left.kept.size()) || pair.right < 0 ||
        pair.right >= static_cast<int>(right.kept.size()))
      throw InvalidInputError(pairText(frame_index, pair) + " refers to a board that does not exist");
    if (left.kept[pair.left] >= 0 && right.kept[pair.right] >= 0)
      matching.pairs.push_back({left.kept[pair.left], right.kept[pair.right], pair.quarter_turns});
  }
  return matching;
}

/// The pairs of a frame: given, or computed by the matcher; checked for range,
/// uniqueness and corresponding sizes.
std::vector<BoardPair> framePairs(const CalibrationFrame& frame, const std::vector<double>& left_squares_m,
                                  int frame_index, const BoardMatcher& matcher) {
  const std::vector<BoardPair> pairs =
      frame.matching ? frame.matching->pairs : matcher.match(frame.left, frame.right, left_squares_m).pairs;
  std::vector<bool> left_used(frame.left.size(), false), right_used(frame.right.size(), false);
  for (const BoardPair& pair : pairs) {
    const std::string where = pairText(frame_index, pair);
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

CalibrationTarget makeTarget(const CombinedFrame& combined, int frame, const KeptBoards& left, const KeptBoards& right,
                             int l, int r) {
  CalibrationTarget target;
  target.frame = frame;
  target.source_frames = combined.source_frames;
  target.left_index = l >= 0 ? left.original[l] : -1;
  target.right_index = r >= 0 ? right.original[r] : -1;
  const Board& reference = l >= 0 ? left.boards[l] : right.boards[r];
  target.rows = reference.rows;
  target.cols = reference.cols;
  target.square_m = l >= 0 ? left.squares_m[l] : right.squares_m[r];
  target.square_guessed = l >= 0 ? left.sub_grid[l] : right.sub_grid[r];
  if (l >= 0) target.left = left.boards[l];
  if (r >= 0) target.right = right.boards[r];
  return target;
}

}  // namespace

std::vector<cv::Point3d> observationPoints(const CalibrationTarget& target, CameraId camera) {
  const Board& board = target.observation(camera);
  const GridOffset& offset = target.offset(camera);
  std::vector<cv::Point3d> points;
  points.reserve(board.corners_px.size());
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c)
      points.emplace_back((c + offset.cols) * target.square_m, (r + offset.rows) * target.square_m, 0.0);
  return points;
}

std::vector<CalibrationTarget> buildCalibrationTargets(const CalibrationProblem& problem,
                                                       std::vector<LeftOutBoard>* left_out) {
  const std::vector<CombinedFrame> combined =
      combineStaticFrames(problem.frames, problem.options.static_scene_threshold_px);
  const BoardMatcher matcher(problem.options.matching);
  std::vector<CalibrationTarget> targets;
  for (int f = 0; f < static_cast<int>(combined.size()); ++f) {
    const KeptBoards left = keepBoards(combined[f].frame.left, problem, f, CameraId::kLeft, left_out);
    const KeptBoards right = keepBoards(combined[f].frame.right, problem, f, CameraId::kRight, left_out);
    std::vector<bool> left_paired(left.boards.size(), false), right_paired(right.boards.size(), false);
    if (problem.stereo) {
      CalibrationFrame frame;
      frame.left = left.boards;
      frame.right = right.boards;
      if (combined[f].frame.matching) frame.matching = keptMatching(*combined[f].frame.matching, left, right, f);
      for (const BoardPair& pair : framePairs(frame, left.squares_m, f, matcher)) {
        // A sub-grid's square is a guess from its size: seen by one camera it only
        // scales its pose, paired with a same-size view it would set the rig's scale.
        if (left.sub_grid[pair.left]) continue;
        CalibrationTarget target = makeTarget(combined[f], f, left, right, pair.left, -1);
        target.right_index = right.original[pair.right];
        target.right = rotateGrid(right.boards[pair.right], pair.quarter_turns);
        targets.push_back(std::move(target));
        left_paired[pair.left] = right_paired[pair.right] = true;
      }
    }
    for (int l = 0; l < static_cast<int>(left.boards.size()); ++l)
      if (!left_paired[l]) targets.push_back(makeTarget(combined[f], f, left, right, l, -1));
    if (!problem.stereo) continue;
    for (int r = 0; r < static_cast<int>(right.boards.size()); ++r)
      if (!right_paired[r]) targets.push_back(makeTarget(combined[f], f, left, right, -1, r));
  }
  return targets;
}

}  // namespace oneshot_calib::core
