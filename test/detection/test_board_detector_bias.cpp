// Issue 8: the detector's corner errors on rendered scenes: big squares exact to the
// renderer's own floor (the deterministic per-corner error of the former renderer gone),
// on KITTI-like scenes (seed 31, used by no tuning) a small whole-board warp, and corner
// covariances within bounds. Figures: benchmark_line_corners, benchmark_corner_bias,
// docs/benchmarks.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/evaluation/board_error_split.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "support/detector_fixtures.h"

namespace oneshot_calib::core::test {
namespace {

constexpr std::uint64_t kSeed = 31;

/// What the detector's matched corners of one view show against the truth.
struct ViewErrors {
  int boards = 0;
  BoardErrorSplit split;       ///< pooled over the matched boards, in the pinhole image
  double mahalanobis2 = 0.0;   ///< mean e^T S^-1 e over the matched corners
};

ViewErrors measure(const std::string& name, const RenderOptions& render, const DetectorOptions& options) {
  LayoutOptions layout;
  layout.seed = kSeed;
  const Scene scene = makeKittiLikeScene(layout);
  const RenderedView view = renderLeft(scene, render);
  const std::vector<Board> detected = BoardDetector(options).detect(view.image);
  const DetectionEvaluation evaluation = evaluateDetections(view.truth, detected);
  ViewErrors out;
  double sum = 0.0;
  int corners = 0;
  for (const BoardMatch& m : evaluation.matches) {
    const Board& truth = view.truth[static_cast<size_t>(m.truth_index)];
    const Board& found = detected[static_cast<size_t>(m.detected_index)];
    std::vector<cv::Point2d> ordered;
    for (size_t k = 0; k < truth.corners_px.size(); ++k) {
      const size_t d = static_cast<size_t>(m.detected_corners[k]);
      ordered.push_back(found.corners_px[d]);
      const cv::Vec3d& s = found.covariances_px2[d];
      const cv::Point2d e = found.corners_px[d] - truth.corners_px[k];
      sum += (s[2] * e.x * e.x - 2.0 * s[1] * e.x * e.y + s[0] * e.y * e.y) / (s[0] * s[2] - s[1] * s[1]);
      ++corners;
    }
    out.split.add(splitBoardErrorInPinhole(scene.rig.left, truth.corners_px, ordered, 20,
                                           static_cast<std::uint64_t>(m.truth_index)));
    ++out.boards;
  }
  out.mahalanobis2 = corners > 0 ? sum / corners : 0.0;
  std::printf("[ measured ] %s: %d boards, RMS %.4f px, warp %.4f px, white warp %.4f px, ratio %.2f, "
              "mean Mahalanobis^2 %.2f\n",
              name.c_str(), out.boards, std::sqrt(out.split.total_ms_px2), std::sqrt(out.split.warp_ms_px2),
              std::sqrt(out.split.white_warp_ms_px2), out.split.warpRatio(), out.mahalanobis2);
  return out;
}

RenderOptions noiseFree() {
  RenderOptions render = kittiRender(kSeed, 8);
  render.noise_sigma = 0.0;
  return render;
}

}  // namespace

TEST(BoardDetectorBias, BigSquaresOfAnUnrolledBoardAreExact) {
  // The controlled experiment of benchmark_line_corners: one fronto-parallel board of
  // 20 px squares, noise-free, distortion-free, at 3 x 3 sub-pixel shifts, unrolled and
  // rolled by atan(1/8). With the former renderer (its blur a Gaussian on the pixel
  // values, its samples in rows of slope 1/8) the edge points carried a 0.02-0.03 px
  // phase error that does not average out along such edges (docs/benchmarks.md,
  // "Session 7 (branch detbias)").
  const StereoRig rig = smallPinholeRig(360, 280);
  const double depth_m = 3.0, square_m = 20.0 * depth_m / rig.left.fx;
  for (const double roll_deg : {0.0, std::atan(1.0 / 8.0) * 180.0 / M_PI}) {
    double sum2 = 0.0;
    int corners = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double du_px = (i + 0.5) / 3.0 - 0.5 + 0.013, dv_px = (j + 0.5) / 3.0 - 0.5 + 0.029;
        Scene scene;
        scene.rig = rig;
        const Eigen::Vector3d centre(du_px * depth_m / rig.left.fx, dv_px * depth_m / rig.left.fy, depth_m);
        scene.boards.push_back(facingBoard(5, 7, centre, roll_deg, 1.0, square_m));
        RenderOptions render = noiseFree();
        render.background.clutter = false;
        const RenderedView view = renderLeft(scene, render);
        const std::vector<Board> detected = BoardDetector().detect(view.image);
        ASSERT_EQ(detected.size(), 1u);
        const DetectionEvaluation evaluation = evaluateDetections(view.truth, detected);
        ASSERT_EQ(evaluation.matches.size(), 1u);
        for (const double e : evaluation.matches[0].corner_errors_px) {
          sum2 += 0.5 * e * e;
          ++corners;
        }
      }
    const double rms = std::sqrt(sum2 / corners);
    std::printf("[ measured ] roll %.3f deg: %d corners, RMS per axis %.4f px\n", roll_deg, corners, rms);
    EXPECT_EQ(corners, 9 * 35);
    // Measured: 0.0081 px unrolled (what is left is the renderer's own: its 1/64 px
    // coverage steps on edges along the pixel grid), 0.0022 px rolled; with the former
    // renderer 0.0232 and 0.0238 px.
    EXPECT_LT(rms, roll_deg == 0.0 ? 0.012 : 0.006) << "roll " << roll_deg << " deg";
  }
}

TEST(BoardDetectorBias, NoiseFreeCornersCarryLittleWholeBoardWarp) {
  const ViewErrors e = measure("noise-free, default detector", noiseFree(), DetectorOptions());
  EXPECT_GE(e.boards, 11);
  // Measured: RMS 0.0063 px, warp 0.0037 px (the former renderer: 0.0206 and 0.0073 px,
  // ratio 1.45). The ratio to white noise of the corners' RMS is now 3.5: that RMS fell
  // more than the warp part (what is left is smooth along the grid lines: the renderer's
  // 1/64 px coverage steps on edges along the pixel grid are common to a whole line).
  EXPECT_LT(std::sqrt(e.split.total_ms_px2), 0.01);
  EXPECT_LT(std::sqrt(e.split.warp_ms_px2), 0.006);
}

TEST(BoardDetectorBias, TheRefinersOwnErrorsAreSmall) {
  DetectorOptions options;
  options.repair_grid_outliers = false;
  const ViewErrors e = measure("noise-free, no grid consistency", noiseFree(), options);
  EXPECT_GE(e.boards, 11);
  // Measured: RMS 0.0071 px, warp 0.0037 px, ratio 2.84 (the former renderer: 0.0210,
  // 0.0070 px, ratio 1.30): not white any more, see above.
  EXPECT_LT(std::sqrt(e.split.total_ms_px2), 0.011);
  EXPECT_LT(std::sqrt(e.split.warp_ms_px2), 0.006);
}

TEST(BoardDetectorBias, TheJunctionModelRemovesTheBlurredCornersWarp) {
  RenderOptions render = noiseFree();
  render.blur_sigma_px = 1.3;
  DetectorOptions lines;
  lines.junction_model.junction_max_square_px = 0.0;
  const ViewErrors without = measure("blurred, noise-free, line intersections only", render, lines);
  DetectorOptions model;  // the junction model is off by default (docs/benchmarks.md, session 6)
  model.junction_model.junction_max_square_px = 9.0;
  const ViewErrors with = measure("blurred, noise-free, junction model under 9 px", render, model);
  EXPECT_GE(with.boards, without.boards);
  // Measured: RMS 0.0066 against 0.0153 px, warp 0.0026 against 0.0059 px, ratio 1.66
  // against 1.86 (the former renderer: RMS 0.0199 both, warp 0.0054 against 0.0072 px,
  // ratio 0.83 against 1.56).
  EXPECT_LT(std::sqrt(with.split.total_ms_px2), 0.6 * std::sqrt(without.split.total_ms_px2));
  EXPECT_LT(std::sqrt(with.split.warp_ms_px2), 0.6 * std::sqrt(without.split.warp_ms_px2));
}

TEST(BoardDetectorBias, CovariancesMatchTheErrorsAcrossConditions) {
  struct Condition {
    const char* name;
    double blur_px, noise, gain;
  };
  for (const Condition& c : {Condition{"nominal", 0.7, 1.5, 1.0}, Condition{"blurred", 1.3, 3.0, 1.0},
                             Condition{"over-exposed", 0.7, 1.5, 1.6}}) {
    RenderOptions render = kittiRender(kSeed, 8);
    render.blur_sigma_px = c.blur_px;
    render.noise_sigma = c.noise;
    render.gain = c.gain;
    const ViewErrors e = measure(c.name, render, DetectorOptions());
    // 2 when honest; without the covariance model 20 to 30. Measured 0.53 / 2.87 / 0.71
    // (nominal / blurred / over-exposed): the model's floor (edge_model_error_px) was
    // tuned on the former renderer's corner errors (then 1.68 / 3.11 / 1.83) and is
    // pessimistic now where the image noise is low (docs/benchmarks.md, "Session 7").
    EXPECT_GT(e.mahalanobis2, 0.4) << c.name;
    EXPECT_LT(e.mahalanobis2, 4.0) << c.name;
  }
}

}  // namespace oneshot_calib::core::test
