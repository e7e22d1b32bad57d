#include "oneshot_calib/detection/board_detector.h"

#include <algorithm>

#include "oneshot_calib/detection/corner_graph.h"
#include "oneshot_calib/detection/corner_refiner.h"
#include "oneshot_calib/detection/edge_pixels.h"
#include "oneshot_calib/detection/edge_segments.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/detection/grid_assembler.h"
#include "oneshot_calib/detection/grid_consistency.h"
#include "oneshot_calib/detection/image_gradients.h"

namespace oneshot_calib::core {

BoardDetector::BoardDetector(const DetectorOptions& options) : options_(options) {
  if (options.min_rows < 2 || options.min_cols < 2) throw InvalidInputError("min_rows and min_cols must be at least 2");
  if (options.gaussian_sigma_px <= 0.0) throw InvalidInputError("gaussian_sigma_px must be positive");
  if (options.ransac_iterations < 1) throw InvalidInputError("ransac_iterations must be at least 1");
}

std::vector<Board> BoardDetector::detect(const cv::Mat& grey) const {
  const ImageGradients gradients = computeImageGradients(grey, options_.gaussian_sigma_px);
  const EdgePixels edges = extractEdgePixels(gradients, options_.min_gradient);
  const std::vector<EdgeSegment> segments = groupEdgeSegments(edges, options_.min_segment_length_px);
  std::vector<CornerCandidate> candidates = findCornerCandidates(segments, options_);

  const CornerRefiner refiner(gradients, edges, segments, options_);
  std::vector<RefinedCorner> refined(candidates.size());
  std::vector<bool> dropped(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) dropped[i] = !refiner.refine(candidates[i], &refined[i]);
  linkCornerCandidates(&candidates, dropped, segments.size());

  std::vector<Board> boards;
  for (const CornerGrid& grid : assembleGrids(candidates, options_.min_rows, options_.min_cols)) {
    Board board;
    board.rows = grid.rows;
    board.cols = grid.cols;
    for (int index : grid.corners) {
      board.corners_px.push_back(refined[index].position_px);
      board.covariances_px2.push_back(refined[index].covariance_px2);
    }
    if (options_.repair_grid_outliers) repairGridOutliers(&board, options_.grid_consistency);
    boards.push_back(std::move(board));
  }
  std::sort(boards.begin(), boards.end(), [](const Board& a, const Board& b) { return a.centroid().x < b.centroid().x; });
  for (size_t i = 0; i < boards.size(); ++i) boards[i].id = static_cast<int>(i);
  return boards;
}

}  // namespace oneshot_calib::core
