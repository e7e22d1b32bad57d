#pragma once
/// Pairs the boards of a left and a right image of the same scene.
///
/// The paper's rule (boards sorted by centroid u, each left board takes the first
/// free right board of the same size), made robust by gates that every pair must
/// pass: the same rows and cols; centroids at nearly the same v; a disparity
/// (u_left - u_right) within a range; nearly the same apparent square size; grid
/// directions that agree (after re-indexing by a half turn, or a quarter turn for a
/// square grid, when the two detections started the grid at different corners);
/// and, with three or more candidate pairs, a disparity that fits the scene's
/// disparity model d = a q + c (q = apparent square size / square size [px/m], so
/// a = the baseline; disparity_model.h), fitted robustly over all candidate pairs. A
/// board seen in one image only then stays unpaired instead of taking another board's
/// partner and shifting every later pair.
///
/// Cost: O(n log n + C) to find the C candidate pairs (right boards sorted by v, each
/// left board looking only at those within the vertical gate), O(A C log C) for the
/// model (disparity_model.h, A <= kMaxAnchorBoards * the candidates per left board)
/// and O(C log C) for the assignment. Boards do not overlap in an image, so the
/// right boards within a left board's vertical and disparity gates are bounded, C
/// grows like n, and the matcher like n log n (1,000 boards: docs/benchmarks.md).
#include <vector>

#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// Gates of BoardMatcher; units in the names.
struct BoardMatcherOptions {
  /// Largest difference of the centroids' v between the two images [px].
  double max_vertical_offset_px = 40.0;
  /// Allowed disparity u_left - u_right of the centroids [px] (the right camera sits
  /// to the right, so a distant board has a disparity near 0 and a near one a large
  /// positive disparity).
  double min_disparity_px = -20.0;
  double max_disparity_px = 700.0;
  /// Largest ratio between the apparent square sizes in the two images.
  double max_scale_ratio = 1.5;
  /// Largest angle between the grid directions of the two boards [deg].
  double max_direction_angle_deg = 30.0;
  /// Largest distance of a pair's disparity from the disparity model, in apparent
  /// squares of the board.
  double max_disparity_model_error_squares = 1.5;
};

/// A left and a right board showing the same physical board.
struct BoardPair {
  int left = -1;   ///< index into the left boards given to match()
  int right = -1;  ///< index into the right boards given to match()
  /// Quarter turns (counter-clockwise in the image) that rotateGrid() applies to the
  /// right board so that its corners correspond one to one to the left board's.
  int quarter_turns = 0;
};

struct BoardMatching {
  std::vector<BoardPair> pairs;     ///< in the order of the left boards' u
  std::vector<int> unpaired_left;   ///< indices of left boards without a partner
  std::vector<int> unpaired_right;  ///< indices of right boards without a partner
};

class BoardMatcher {
 public:
  explicit BoardMatcher(const BoardMatcherOptions& options = BoardMatcherOptions());

  /// Pairs the boards; the inputs need not be sorted. left_square_m: the square size
  /// of each left board [m] (a right board pairs only with a left board of the same
  /// grid, so of the same square), for the disparity model; empty: every board has
  /// the same square.
  BoardMatching match(const std::vector<Board>& left, const std::vector<Board>& right,
                      const std::vector<double>& left_square_m = {}) const;

  const BoardMatcherOptions& options() const { return options_; }

 private:
  BoardMatcherOptions options_;
};

/// The board with its corner grid re-indexed by quarter_turns counter-clockwise
/// quarter turns: the corner that was top-right becomes top-left after one turn,
/// the bottom-right one after two: new(r, c) = old(c, cols - 1 - r) per turn. Odd
/// turns swap rows and cols; negative turns are taken modulo 4.
Board rotateGrid(const Board& board, int quarter_turns);

/// Mean distance between neighbouring corners of a board [px].
double apparentSquareSize(const Board& board);

/// The shorter of the board's mean steps along its columns and along its rows [px]:
/// what a shift of the grid by one corner moves a corner at least.
double smallestGridStep(const Board& board);

}  // namespace oneshot_calib::core
