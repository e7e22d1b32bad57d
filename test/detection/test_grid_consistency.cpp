// Stage 7 of the detector on hand-made boards whose corners follow quadratic curves
// along rows and columns (which the grid's predictions reproduce exactly): a clean
// grid is left as it is, a displaced corner is found and put back, weak corners are
// fused with their prediction, and the limits of the options hold.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "oneshot_calib/detection/grid_consistency.h"

namespace oneshot_calib::core {
namespace {

constexpr double kSigmaPx = 0.03;  ///< corner sigma of a good detection [px]

/// A rows x cols grid of 18 px squares, gently bent (quadratic along each row and
/// column, as a lens bends them), every corner with sigma kSigmaPx.
Board bentGrid(int rows = 6, int cols = 8) {
  Board b;
  b.rows = rows;
  b.cols = cols;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      b.corners_px.emplace_back(50.0 + 18.0 * c + 1.5 * r + 0.05 * c * c + 0.02 * r * c,
                                40.0 + 18.0 * r - 1.0 * c + 0.04 * r * r);
      b.covariances_px2.emplace_back(kSigmaPx * kSigmaPx, 0.0, kSigmaPx * kSigmaPx);
    }
  return b;
}

void expectSameBoard(const Board& a, const Board& b) {
  for (size_t i = 0; i < a.corners_px.size(); ++i) {
    EXPECT_EQ(a.corners_px[i], b.corners_px[i]) << "corner " << i;
    EXPECT_EQ(a.covariances_px2[i], b.covariances_px2[i]) << "corner " << i;
  }
}

TEST(GridConsistency, CleanGridIsLeftUnchanged) {
  const Board clean = bentGrid();
  Board board = clean;
  EXPECT_EQ(repairGridOutliers(&board, GridConsistencyOptions()), 0);
  expectSameBoard(board, clean);
}

TEST(GridConsistency, CornerDisplacedByOnePixelIsReplacedByItsPrediction) {
  const Board clean = bentGrid();
  // Interior, on the border and at the grid's corner: predictions from both sides,
  // from one side, extrapolated along both lines.
  for (const auto& [r, c] : {std::pair{2, 3}, std::pair{0, 4}, std::pair{5, 7}}) {
    Board board = clean;
    const int i = r * board.cols + c;
    board.corners_px[i] += cv::Point2d(0.6, -0.8);
    ASSERT_EQ(repairGridOutliers(&board, GridConsistencyOptions()), 1) << "corner " << r << ", " << c;
    EXPECT_LT(cv::norm(board.corners_px[i] - clean.corners_px[i]), 1e-9) << "corner " << r << ", " << c;
    // The prediction's covariance: isotropic, and tighter than a corner's own where
    // both its row and its column predict it.
    const cv::Vec3d& cov = board.covariances_px2[i];
    EXPECT_EQ(cov[1], 0.0);
    EXPECT_EQ(cov[0], cov[2]);
    EXPECT_GT(cov[0], 0.0);
    if (r == 2) {
      EXPECT_LT(cov[0], kSigmaPx * kSigmaPx);
    }
    for (size_t k = 0; k < board.corners_px.size(); ++k) {
      if (static_cast<int>(k) != i) {
        EXPECT_EQ(board.corners_px[k], clean.corners_px[k]) << "corner " << k;
      }
    }
  }
}

TEST(GridConsistency, DisplacementsWithinTheNoiseAreKept) {
  Board board = bentGrid();
  board.corners_px[2 * board.cols + 3] += cv::Point2d(0.08, 0.0);  // below min_outlier_px
  board.corners_px[3 * board.cols + 5] += cv::Point2d(0.0, 0.12);  // above it, but within outlier_sigma
  const Board measured = board;
  EXPECT_EQ(repairGridOutliers(&board, GridConsistencyOptions()), 0);
  expectSameBoard(board, measured);
}

TEST(GridConsistency, GrossErrorIsReplacedWhateverTheCornersOwnVariance) {
  Board board = bentGrid();
  const int i = 3 * board.cols + 4;
  board.corners_px[i] += cv::Point2d(0.7, 0.0);
  board.covariances_px2[i] = {1.0, 0.0, 1.0};  // a sigma of 1 px would hide 0.7 px from the joint test
  const Board clean = bentGrid();
  EXPECT_EQ(repairGridOutliers(&board, GridConsistencyOptions()), 1);
  EXPECT_LT(cv::norm(board.corners_px[i] - clean.corners_px[i]), 1e-9);
}

TEST(GridConsistency, NoMoreThanTheAllowedShareIsReplaced) {
  Board board = bentGrid();  // 48 corners: a share of 0.05 allows 2
  for (const int i : {9, 20, 38}) board.corners_px[i] += cv::Point2d(1.0, 1.0);
  GridConsistencyOptions options;
  options.max_replaced_fraction = 0.05;
  EXPECT_EQ(repairGridOutliers(&board, options), 2);
}

TEST(GridConsistency, WeakCornerIsFusedWithItsPrediction) {
  Board board = bentGrid();
  const Board clean = bentGrid();
  const int i = 2 * board.cols + 3;
  const double weak_sigma_px = 0.3;
  board.corners_px[i] += cv::Point2d(0.2, 0.0);  // within 1 sigma: not an outlier
  board.covariances_px2[i] = {weak_sigma_px * weak_sigma_px, 0.0, weak_sigma_px * weak_sigma_px};
  EXPECT_EQ(repairGridOutliers(&board, GridConsistencyOptions()), 0);
  // Moved most of the way to the prediction, with the fused (smaller) variance.
  const double moved_px = board.corners_px[i].x - clean.corners_px[i].x;
  EXPECT_GT(moved_px, 0.0);
  EXPECT_LT(moved_px, 0.02);
  EXPECT_LT(board.covariances_px2[i][0], kSigmaPx * kSigmaPx);
}

}  // namespace
}  // namespace oneshot_calib::core
