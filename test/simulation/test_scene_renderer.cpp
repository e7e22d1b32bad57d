// Rendered views: square intensities, edge positions to a fraction of a pixel,
// over-exposure, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"

using namespace oneshot_calib::core;

namespace {

/// A small distortion-free rig and one fronto-parallel 3x3 board with 12.5 px
/// squares whose top-left inner corner is at pixel (u0, v0).
Scene frontoParallelScene(double u0, double v0) {
  Scene scene;
  CameraModel& cam = scene.rig.left;
  cam.width_px = 160;
  cam.height_px = 120;
  cam.fx = cam.fy = 500.0;
  cam.cx = 80.0;
  cam.cy = 60.0;
  scene.rig.right = cam;
  BoardTarget board;
  board.rows = board.cols = 3;
  board.square_m = 0.05;
  const double depth_m = 2.0;
  board.T_cam0_board.translation() =
      Eigen::Vector3d((u0 - cam.cx) * depth_m / cam.fx, (v0 - cam.cy) * depth_m / cam.fy, depth_m);
  scene.boards.push_back(board);
  return scene;
}

RenderOptions exactOptions() {
  RenderOptions o;
  o.blur_sigma_px = 0.0;
  o.noise_sigma = 0.0;
  o.background.clutter = false;
  return o;
}

/// Edge position along a row or column from the white area of the profile across
/// it: pixels first..last, black before the edge, white after it.
double edgeFromProfile(const cv::Mat& image, bool along_u, int fixed, int first, int last,
                       const RenderOptions& o) {
  double white_px = 0.0;
  for (int k = first; k <= last; ++k) {
    const int value = along_u ? image.at<unsigned char>(fixed, k) : image.at<unsigned char>(k, fixed);
    white_px += (value - o.black_level) / (o.white_level - o.black_level);
  }
  return last + 0.5 - white_px;
}

/// Grey value at the image of a board point given in squares.
int greyAt(const cv::Mat& image, const Scene& scene, const BoardTarget& b, CameraId camera, double x_sq,
           double y_sq) {
  const ProjectedCorner p = projectPoint(rigCamera(scene.rig, camera),
                                         T_cam_board(scene.rig, b, camera) *
                                             Eigen::Vector3d(x_sq * b.square_m, y_sq * b.square_m, 0.0));
  EXPECT_TRUE(p.in_image);
  return image.at<unsigned char>(static_cast<int>(std::lround(p.uv_px.y())),
                                 static_cast<int>(std::lround(p.uv_px.x())));
}

}  // namespace

TEST(SceneRenderer, EdgesSitAtTheirExactPositionToAFractionOfAPixel) {
  // The vertical edge between the top-left outer square (black) and its right
  // neighbour (white) at u0, and the horizontal one below it at v0. With 8x8
  // sheared sub-samples the coverage is exact to 1/128 px, rounding adds < 0.003 px.
  RenderOptions o = exactOptions();
  for (double fraction : {0.0, 0.03, 0.11, 0.37, 0.5, 0.74, 0.93}) {
    SCOPED_TRACE("fraction " + std::to_string(fraction));
    const double u0 = 60.0 + fraction, v0 = 50.0 + 0.5 * fraction;
    const Scene scene = frontoParallelScene(u0, v0);
    const cv::Mat image = renderView(scene, CameraId::kLeft, o);
    const int mid_row = static_cast<int>(std::lround(v0 - 6.25));  // middle of the top outer row
    EXPECT_NEAR(edgeFromProfile(image, true, mid_row, 55, 66, o), u0, 0.011);
    // Left of u0 + 12.5 the first inner column: white above v0, black below, so
    // measure the column of the white square (1, 0) -> black square (1, 1).
    const int mid_col = static_cast<int>(std::lround(u0 + 6.25));
    double black_px = 0.0;
    for (int v = 44; v <= 56; ++v)
      black_px += (o.white_level - image.at<unsigned char>(v, mid_col)) / (o.white_level - o.black_level);
    EXPECT_NEAR(56 + 0.5 - black_px, v0, 0.011);
  }
}

TEST(SceneRenderer, BlurKeepsEdgesInPlace) {
  RenderOptions o = exactOptions();
  o.blur_sigma_px = 1.0;
  const double u0 = 60.29;
  const Scene scene = frontoParallelScene(u0, 50.0);
  const cv::Mat image = renderView(scene, CameraId::kLeft, o);
  EXPECT_NEAR(edgeFromProfile(image, true, 44, 55, 66, o), u0, 0.03);
}

TEST(SceneRenderer, SquaresMarginsAndOverExposureOnAKittiLikeScene) {
  LayoutOptions layout;
  layout.seed = 5;
  const Scene scene = makeKittiLikeScene(layout);
  for (double gain : {1.0, 1.6}) {
    RenderOptions o;
    o.supersampling = 2;
    o.gain = gain;
    const double black = gain * o.black_level, white = std::min(255.0, gain * o.white_level);
    for (const CameraId cam : kStereoCameras) {
      SCOPED_TRACE("gain " + std::to_string(gain) + " camera " + cameraName(cam));
      const cv::Mat image = renderView(scene, cam, o);
      ASSERT_EQ(image.type(), CV_8UC1);
      ASSERT_EQ(image.cols, 1392);
      ASSERT_EQ(image.rows, 512);
      for (const BoardTarget& b : scene.boards) {
        // Square (i, j) spans [i - 1, i] x [j - 1, j] squares; (0, 0) is black.
        for (int j = 0; j <= b.rows; ++j) {
          for (int i = 0; i <= b.cols; ++i)
            EXPECT_NEAR(greyAt(image, scene, b, cam, i - 0.5, j - 0.5), (i + j) % 2 == 0 ? black : white, 10.0);
        }
        if (b.margin_squares > 0.0) {
          EXPECT_NEAR(greyAt(image, scene, b, cam, -1.0 - 0.5 * b.margin_squares, 0.5 * b.rows), white, 10.0);
        }
      }
    }
  }
}

TEST(SceneRenderer, OverExposedWhiteSquaresGrow) {
  // Clipping at 255 widens the white square: the profile's half-level crossing
  // moves towards the black side.
  RenderOptions o = exactOptions();
  o.blur_sigma_px = 1.3;
  const Scene scene = frontoParallelScene(60.5, 50.0);
  o.gain = 1.0;
  const cv::Mat normal = renderView(scene, CameraId::kLeft, o);
  o.gain = 2.0;
  const cv::Mat bright = renderView(scene, CameraId::kLeft, o);
  const auto crossing = [](const cv::Mat& image, double level) {
    for (int u = 55; u < 66; ++u) {
      const double a = image.at<unsigned char>(44, u), b = image.at<unsigned char>(44, u + 1);
      if (a <= level && b > level) return u + (level - a) / (b - a);
    }
    return std::nan("");
  };
  const double mid_normal = crossing(normal, 0.5 * (o.black_level + o.white_level));
  const double mid_bright = crossing(bright, 0.5 * (2.0 * o.black_level + 255.0));
  EXPECT_NEAR(mid_normal, 60.5, 0.05);
  EXPECT_LT(mid_bright, mid_normal - 0.2);
}

TEST(SceneRenderer, DeterministicGivenTheSeed) {
  const Scene scene = makeKittiLikeScene();
  RenderOptions o;
  o.supersampling = 2;
  const cv::Mat a = renderView(scene, CameraId::kLeft, o);
  const cv::Mat b = renderView(scene, CameraId::kLeft, o);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  o.seed = 2;
  const cv::Mat c = renderView(scene, CameraId::kLeft, o);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
}

TEST(SceneRenderer, ClutterIsOptionalAndTheBackgroundIsMidGrey) {
  const Scene scene;  // no boards
  Scene empty = scene;
  empty.rig = StereoRig::kitti_2011_09_26();
  RenderOptions o = exactOptions();
  const cv::Mat plain = renderView(empty, CameraId::kLeft, o);
  EXPECT_NEAR(cv::mean(plain)[0], o.background.level, 1.0);
  double lo, hi;
  cv::minMaxLoc(plain, &lo, &hi);
  EXPECT_GE(lo, o.background.level - 0.5 * o.background.gradient - 1.0);
  EXPECT_LE(hi, o.background.level + 0.5 * o.background.gradient + 1.0);
  o.background.clutter = true;
  const cv::Mat cluttered = renderView(empty, CameraId::kLeft, o);
  EXPECT_GT(cv::norm(plain, cluttered, cv::NORM_L1), 1e5);
}

TEST(SceneRenderer, RejectsBadOptions) {
  const Scene scene = makeKittiLikeScene();
  RenderOptions o;
  o.supersampling = 0;
  EXPECT_THROW(renderView(scene, CameraId::kLeft, o), InvalidInputError);
  o = RenderOptions();
  o.blur_sigma_px = -1.0;
  EXPECT_THROW(renderView(scene, CameraId::kLeft, o), InvalidInputError);
  EXPECT_THROW(renderView(scene, static_cast<CameraId>(2), RenderOptions()), InvalidInputError);
  Scene bad_board = scene;
  bad_board.boards[0].square_m = 0.0;
  EXPECT_THROW(renderView(bad_board, CameraId::kLeft, RenderOptions()), InvalidInputError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
