// Rendered views: square intensities, edge positions to a fraction of a pixel,
// over-exposure, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  // lattice sub-samples the coverage is exact to 1/128 px, rounding adds < 0.003 px.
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

TEST(SceneRenderer, BlurActsBeforePixelIntegration) {
  // A camera's pixel integrates the optically blurred scene: across a straight edge at
  // u0 each pixel is lo + (hi - lo) times the integral of Phi((u - u0) / sigma) over the
  // pixel. The edge lies between two sub-sample columns, where the samples' coverage is
  // exact. The former renderer blurred the pixel values instead (a sum of five shifted
  // pixel boxes at 0.7 px): 0.9 grey levels off here, and an edge profile whose shape
  // changes with the edge's phase (docs/detector.md, "Corner bias").
  RenderOptions o = exactOptions();
  o.quantise = false;
  for (const double sigma : {0.7, 1.3}) {
    o.blur_sigma_px = sigma;
    for (const double phase : {-0.5 + 21.0 / 64.0, -0.5 + 45.0 / 64.0}) {
      SCOPED_TRACE("sigma " + std::to_string(sigma) + ", phase " + std::to_string(phase));
      const double u0 = 60.0 + phase;
      const Scene scene = frontoParallelScene(u0, 50.0);
      const cv::Mat image = renderView(scene, CameraId::kLeft, o);
      ASSERT_EQ(image.type(), CV_32FC1);
      const int row = 44;  // the middle of the top outer row of squares
      const auto psi = [&](double x) {  // the antiderivative of Phi(x / sigma), times 1 / sigma
        const double t = x / sigma;
        return sigma * (t * 0.5 * std::erfc(-t / std::sqrt(2.0)) + std::exp(-0.5 * t * t) / std::sqrt(2.0 * M_PI));
      };
      double worst = 0.0;
      for (int u = 55; u <= 65; ++u) {
        const double fraction = psi(u + 0.5 - u0) - psi(u - 0.5 - u0);
        const double expected = o.black_level + (o.white_level - o.black_level) * fraction;
        worst = std::max(worst, std::fabs(image.at<float>(row, u) - expected));
      }
      EXPECT_LT(worst, 0.01);
    }
  }
}

TEST(SceneRenderer, SlightlyRolledEdgesSitAtTheirExactPosition) {
  // The horizontal edge below the top-left outer square, rolled about the inner corner
  // (u0, v0) by atan(1/8), 3 and 10 deg, at 7 sub-pixel positions: each column's white
  // coverage across it gives where the edge crosses the column (float image: 8-bit
  // rounding alone leaves about 0.006 px a column). What biases a fitted line is the
  // error common to the edge's columns: their mean, per edge. Measured: 0.008 px a
  // column, 0.0009-0.0015 px of the edges' means. The former sheared 8x8 grid had its
  // sample rows along slope 1/8: there 0.040 px a column and 0.026 px of the means
  // (0.017 / 0.0009 px at 3 deg, 0.022 / 0.0020 px at 10 deg).
  RenderOptions o = exactOptions();
  o.quantise = false;
  for (const double roll : {std::atan(1.0 / 8.0), 3.0 * M_PI / 180.0, 10.0 * M_PI / 180.0}) {
    double column_sum2 = 0.0, edge_sum2 = 0.0;
    int columns = 0, edges = 0;
    for (const double fraction : {0.0, 0.13, 0.29, 0.41, 0.58, 0.77, 0.9}) {
      const double u0 = 60.0 + fraction, v0 = 50.0 + 0.61 * fraction;
      Scene scene = frontoParallelScene(u0, v0);
      scene.boards[0].T_cam0_board.linear() = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const cv::Mat image = renderView(scene, CameraId::kLeft, o);
      double edge_sum = 0.0;
      int edge_columns = 0;
      for (int u = static_cast<int>(std::ceil(u0 - 10.0)); u <= static_cast<int>(std::floor(u0 - 3.0)); ++u) {
        const double crossing = v0 + (u - u0) * std::tan(roll);
        const int first = static_cast<int>(std::floor(crossing)) - 5, last = first + 10;
        double white_px = 0.0;
        for (int v = first; v <= last; ++v)
          white_px += (image.at<float>(v, u) - o.black_level) / (o.white_level - o.black_level);
        const double error = last + 0.5 - white_px - crossing;
        column_sum2 += error * error;
        edge_sum += error;
        ++columns;
        ++edge_columns;
      }
      edge_sum2 += (edge_sum / edge_columns) * (edge_sum / edge_columns);
      ++edges;
    }
    const double column_rms = std::sqrt(column_sum2 / columns), edge_rms = std::sqrt(edge_sum2 / edges);
    std::printf("[ measured ] roll %.3f deg: %d columns, crossing RMS %.4f px, of the edges' means %.4f px\n",
                roll * 180.0 / M_PI, columns, column_rms, edge_rms);
    EXPECT_LT(column_rms, 0.012) << "roll " << roll * 180.0 / M_PI << " deg";
    EXPECT_LT(edge_rms, 0.005) << "roll " << roll * 180.0 / M_PI << " deg";
  }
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
