#pragma once
/// The disparity model of BoardMatcher: for a rectified-like rig the disparity of a
/// board is d = slope * q + offset_px with q its apparent square size divided by its
/// square [px/m] (proportional to 1 / depth, so the slope is about the baseline [m]
/// and boards of several square sizes share one model), offset_px from the rotation
/// between the cameras.
#include <vector>

namespace oneshot_calib::core {

/// A candidate pair of a left and a right board, as the model sees it.
struct DisparityCandidate {
  int left = 0;               ///< index of the left board
  double disparity_px = 0.0;  ///< u_left - u_right of the centroids [px]
  double square_px = 0.0;     ///< mean apparent square size of the two boards [px]
  double scale_px_per_m = 0.0;  ///< square_px / the board's square [px/m]
};

struct DisparityModel {
  double slope = 0.0;  ///< disparity per scale [m]
  double offset_px = 0.0;
  /// Distance of a candidate from the model, in apparent squares of its board.
  double errorSquares(const DisparityCandidate& c) const;
};

/// Robust fit over the candidates, maximising the number of left boards with an
/// inlier (error <= tolerance_squares), ties broken by the smaller summed error.
/// Each anchor (a candidate) gives the lines through it; a sweep over their slopes,
/// in which every other candidate is an inlier on one interval of slopes, finds the
/// best line through the anchor in O(C log C) for C candidates. The anchors are the
/// candidates of at most kMaxAnchorBoards left boards spread evenly over the left
/// boards in the order of their indices (all of them in a scene of that many
/// boards or fewer), so the fit is O(A C log C) with A anchors.
DisparityModel fitDisparityModel(const std::vector<DisparityCandidate>& candidates, int left_count,
                                 double tolerance_squares);

/// Left boards whose candidates are anchors of fitDisparityModel at most.
constexpr int kMaxAnchorBoards = 24;

}  // namespace oneshot_calib::core
