#include "oneshot_calib/calibration/focal_scaled_matching.h"

#include <opencv2/calib3d.hpp>

#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

cv::Point2d imageCentre(const cv::Size& size_px) { return {0.5 * (size_px.width - 1), 0.5 * (size_px.height - 1)}; }

/// The focal length of a camera from its boards' homographies (square size 1: the
/// estimate does not depend on it); 0 when it cannot be estimated.
double focalFromBoards(const std::vector<Board>& boards, const cv::Size& size_px) {
  std::vector<cv::Matx33d> homographies;
  for (const Board& board : boards) {
    std::vector<cv::Point2d> plane;
    for (const cv::Point3d& p : boardPoints(board.rows, board.cols, 1.0)) plane.emplace_back(p.x, p.y);
    const cv::Mat H = cv::findHomography(plane, board.corners_px, 0);
    if (!H.empty()) homographies.push_back(cv::Matx33d(H));
  }
  try {
    return estimateFocalFromHomographies(homographies, imageCentre(size_px));
  } catch (const CalibrationError&) {
    return 0.0;
  }
}

}  // namespace

BoardMatching matchAcrossFocalLengths(const std::vector<Board>& camera0, const cv::Size& size0_px,
                                      const std::vector<Board>& camera_k, const cv::Size& size_k_px,
                                      const CalibrationProblem& problem) {
  const double f0 = focalFromBoards(camera0, size0_px);
  const double fk = focalFromBoards(camera_k, size_k_px);
  const double scale = f0 > 0.0 && fk > 0.0 ? f0 / fk : 1.0;
  const cv::Point2d c0 = imageCentre(size0_px), ck = imageCentre(size_k_px);
  std::vector<Board> scaled = camera_k;
  for (Board& board : scaled)
    for (cv::Point2d& corner : board.corners_px) corner = c0 + (corner - ck) * scale;
  std::vector<double> squares_m;
  std::vector<bool> entry;
  for (const std::vector<Board>* boards : {&camera0, &camera_k}) {
    for (const Board& board : *boards) {
      const BoardAssignment assignment = problem.boards.assign(board.rows, board.cols);
      entry.push_back(problem.boards.empty() || assignment.kind == BoardAssignment::Kind::kEntry);
      if (boards == &camera0)
        squares_m.push_back(problem.boards.empty() || assignment.kind == BoardAssignment::Kind::kNone
                                ? problem.options.square_m
                                : assignment.square_m);
    }
  }
  const BoardMatching all = BoardMatcher(problem.options.matching).match(camera0, scaled, squares_m);
  BoardMatching matching;
  for (const BoardPair& pair : all.pairs)
    if (entry[pair.left] && entry[camera0.size() + pair.right]) matching.pairs.push_back(pair);
  return matching;
}

}  // namespace oneshot_calib::core
