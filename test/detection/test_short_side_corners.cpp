// Short-side corners (short_side_corners.h, symmetric_corner_locator.h): a strongly
// foreshortened board whose squares are 4-5 px along the short axis found complete
// with accurate corners, and no board on textured images without boards.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "support/detector_fixtures.h"
#include "support/textured_images.h"

namespace oneshot_calib::core::test {
namespace {

/// A board turned in its own plane by roll_deg, then about the camera's y axis by
/// yaw_deg, 3 m in front of the camera: the foreshortening along u shears the grid,
/// the rows slanting by atan(tan(roll) / cos(yaw)) against the near-vertical long edges.
BoardTarget shearedBoard(int rows, int cols, double square_m, double yaw_deg, double roll_deg) {
  BoardTarget b;
  b.rows = rows;
  b.cols = cols;
  b.square_m = square_m;
  b.margin_squares = 1.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const Eigen::Vector3d centre_board(0.5 * (b.cols - 1) * b.square_m, 0.5 * (b.rows - 1) * b.square_m, 0.0);
  b.T_cam0_board.linear() = R;
  b.T_cam0_board.translation() = Eigen::Vector3d(0.011, -0.006, 3.0) - R * centre_board;
  return b;
}

/// A 7x9 board 3 m in front of the camera, turned about the camera's y axis by yaw_deg:
/// squares of 14.4 px along v, 14.4 cos(yaw) px along u.
BoardTarget yawedBoard(double yaw_deg) { return shearedBoard(7, 9, 0.06, yaw_deg, 0.0); }

/// Mean distance between neighbouring corners along the board's columns (u) [px].
double meanColumnStepPx(const Board& b) {
  double sum = 0.0;
  for (int r = 0; r < b.rows; ++r)
    for (int c = 0; c + 1 < b.cols; ++c) sum += cv::norm(b.corner(r, c + 1) - b.corner(r, c));
  return sum / (b.rows * (b.cols - 1));
}

DetectionEvaluation detectForeshortened(double yaw_deg, bool short_side_corners, double* short_side_px) {
  Scene scene;
  scene.rig = smallPinholeRig(300, 240);
  scene.boards = {yawedBoard(yaw_deg)};
  const RenderedView view = renderLeft(scene, kittiRender(41, 8));
  *short_side_px = meanColumnStepPx(view.truth.at(0));
  DetectorOptions options;
  options.short_side_corners = short_side_corners;
  return evaluateDetections(view.truth, BoardDetector(options).detect(view.image));
}

TEST(ShortSideCorners, ForeshortenedBoardWithFourToFivePixelSquaresFoundComplete) {
  for (const double yaw_deg : {71.0, 73.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw_deg));
    double short_px = 0.0;
    const DetectionEvaluation with = detectForeshortened(yaw_deg, true, &short_px);
    std::printf("[ measured ] yaw %.0f deg, squares %.2f px along u: %zu complete, corner RMS %.4f px, "
                "%zu partial, %zu false boards\n", yaw_deg, short_px, with.matches.size(), with.corners.rms_px, with.partial.size(),
                with.false_boards.size());
    ASSERT_GE(short_px, 4.0);
    ASSERT_LT(short_px, 5.0);
    ASSERT_EQ(with.matches.size(), 1u);
    EXPECT_TRUE(with.false_boards.empty());
    EXPECT_LT(with.corners.rms_px, 0.08);
    // Without short-side corners the board is not found complete: the path is what finds it.
    const DetectionEvaluation without = detectForeshortened(yaw_deg, false, &short_px);
    EXPECT_TRUE(without.matches.empty());
  }
}

// A sheared grid (rows slanting by about 35 deg against the long edges here, the
// neighbours across the short side about 3 px apart along the edge): before neighbours
// across were accepted up to half a long side apart along the edge, integ's detector did
// not find this board complete with either seed (the only change between the two runs);
// now it is, with accurate corners.
TEST(ShortSideCorners, ShearedForeshortenedBoardFoundComplete) {
  Scene scene;
  scene.rig = smallPinholeRig(300, 240);
  scene.boards = {shearedBoard(11, 7, 0.045, 66.0, 16.0)};
  for (const unsigned seed : {41u, 42u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RenderedView view = renderLeft(scene, kittiRender(seed, 8));
    const double short_px = meanColumnStepPx(view.truth.at(0));
    const DetectionEvaluation e = evaluateDetections(view.truth, BoardDetector().detect(view.image));
    std::printf("[ measured ] seed %u, squares %.2f px along u: %zu complete, corner RMS %.4f px, max %.4f px, %zu false\n",
                seed, short_px, e.matches.size(), e.corners.rms_px, e.corners.max_px, e.false_boards.size());
    ASSERT_GE(short_px, 5.0);
    ASSERT_LT(short_px, 5.5);
    ASSERT_EQ(e.matches.size(), 1u);
    EXPECT_TRUE(e.false_boards.empty());
    EXPECT_LT(e.corners.rms_px, 0.06);
    EXPECT_LT(e.corners.max_px, 0.2);
  }
}

/// Boards of the benchmark's KITTI-like scenes (benchmark_board_loss, nominal imaging,
/// tuning seeds) each of which integ's detector found incomplete, for a different cause:
/// seed 1, left, an 11x7 board of 4.5 x 7.7 px squares (found 9x7: a sheared grid, its
/// neighbours across the short side too far apart along the edge); seed 6, left, a 7x5
/// board of 5.3 x 6.1 px squares (found 7x4: near-square squares, the neighbours across
/// more than one long side apart, three-segment corners whose fits fail had no
/// fallback); seed 9, right, a 7x5 board of 5.0 x 8.0 px squares (found 4x5: a corner
/// matched with a stray edge's junction, its fallback fitting the stray edge).
struct SceneBoard {
  std::uint64_t seed;
  CameraId camera;
  double centroid_u_px;
};

TEST(ShortSideCorners, BoardsOfTheKittiLikeScenesFoundComplete) {
  for (const SceneBoard& c : {SceneBoard{1, CameraId::kLeft, 1200.0}, SceneBoard{6, CameraId::kLeft, 1297.0},
                              SceneBoard{9, CameraId::kRight, 94.0}}) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    LayoutOptions layout;
    layout.seed = c.seed;
    layout.max_yaw_deg = 60.0;
    layout.min_square_px = 4.0;
    layout.max_roll_deg = 10.0;
    const RenderOptions render = kittiRender(c.seed, 8);
    const Scene scene = makeKittiLikeScene(layout);
    const cv::Mat image = renderView(scene, c.camera, render);
    std::vector<Board> truth;
    for (const Board& b : trueBoardsInImage(makeGroundTruth(scene, render), c.camera))
      if (std::fabs(b.centroid().x - c.centroid_u_px) < 2.0) truth.push_back(b);
    ASSERT_EQ(truth.size(), 1u);
    const DetectionEvaluation e = evaluateDetections(truth, BoardDetector().detect(image));
    std::printf("[ measured ] seed %lu: %dx%d board at u %.0f: %zu complete, corner RMS %.4f px, max %.4f px\n",
                static_cast<unsigned long>(c.seed), truth[0].rows, truth[0].cols, c.centroid_u_px, e.matches.size(),
                e.corners.rms_px, e.corners.max_px);
    EXPECT_EQ(e.matches.size(), 1u);
    if (e.matches.empty()) continue;
    EXPECT_LT(e.corners.rms_px, 0.07);
    EXPECT_LT(e.corners.max_px, 0.2);
  }
}

/// Random tall narrow bars (3-7 px wide, 8-20 px high) of random grey levels: parallel
/// vertical edges a few pixels apart, as on a foreshortened board, but no checkerboard.
cv::Mat bars(const cv::Size& size, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat image(size, CV_8UC1, cv::Scalar(128));
  for (int i = 0; i < size.area() / 60; ++i) {
    const cv::Point corner(static_cast<int>(rng() % size.width), static_cast<int>(rng() % size.height));
    const cv::Point extent(3 + static_cast<int>(rng() % 5), 8 + static_cast<int>(rng() % 13));
    cv::rectangle(image, corner, corner + extent, cv::Scalar(static_cast<double>(rng() % 256)), cv::FILLED);
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.9);
  return image;
}

TEST(ShortSideCorners, NoBoardOnTexturedImages) {
  const cv::Size size(1392, 512);
  const BoardDetector detector;
  for (const unsigned seed : {1u, 2u, 3u}) {
    for (const auto& [name, image] :
         {std::pair<std::string, cv::Mat>{"blobs", oneshot_calib::test::texture(size, seed)}, {"bars", bars(size, seed)}}) {
      const std::vector<Board> detected = detector.detect(image);
      std::printf("[ measured ] %s seed %u: %zu boards\n", name.c_str(), seed, detected.size());
      EXPECT_TRUE(detected.empty()) << name << " seed " << seed << ": " << detected.size() << " false boards, the first "
                                    << sizeText(detected.front());
    }
  }
}

}  // namespace
}  // namespace oneshot_calib::core::test
