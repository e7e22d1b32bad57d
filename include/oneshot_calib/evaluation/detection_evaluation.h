#pragma once
/// Comparison of detected boards with the true boards of an image (synthetic scenes):
/// which true boards were found, which detections are false, and the corner errors.
#include <cstddef>
#include <vector>

#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

struct EvaluationOptions {
  /// A detection matches a true board with the same grid size when the RMS distance
  /// of their corners, in the best of the grid's symmetric orders, is at most this; a
  /// smaller detection is part of a board when each corner is at most this far from
  /// its true corner [px].
  double max_match_rms_px = 2.0;
};

/// Summary of a set of corner errors [px].
struct ErrorStats {
  size_t count = 0;
  double rms_px = 0.0;
  double p95_px = 0.0;  ///< 95th percentile (nearest rank)
  double max_px = 0.0;
};

ErrorStats errorStats(std::vector<double> errors_px);

/// One detection matched to one true board.
struct BoardMatch {
  int truth_index = -1;     ///< index into the true boards
  int detected_index = -1;  ///< index into the detections
  /// True if the detection's corners are in the true board's order; false if they
  /// matched only after flipping or transposing the grid (wrong corner order).
  bool same_order = true;
  /// Distance of each detected corner to its true position, in the true board's order [px].
  std::vector<double> corner_errors_px;
  /// For each true corner, the index of its detected corner in the detection's
  /// corners_px (full matches only; empty for partial ones).
  std::vector<int> detected_corners;
};

struct DetectionEvaluation {
  std::vector<BoardMatch> matches;   ///< sorted by truth_index
  std::vector<int> missed;           ///< true boards no detection matched
  /// Detections that are a consistent part of a missed true board (a sub-grid with
  /// fewer rows or columns, right topology); corner errors in the detection's order.
  std::vector<BoardMatch> partial;
  std::vector<int> false_boards;     ///< detections neither matched nor partial
  ErrorStats corners;                ///< over the corners of every match (not partial ones)
};

/// Matches detections to true boards one to one, closest pairs first; then finds
/// which unmatched detections are parts of missed boards. `truth` needs only rows,
/// cols and corners_px (in any of the grid's symmetric orders).
DetectionEvaluation evaluateDetections(const std::vector<Board>& truth, const std::vector<Board>& detected,
                                       const EvaluationOptions& options = EvaluationOptions());

}  // namespace oneshot_calib::core
