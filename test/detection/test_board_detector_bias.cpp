// Issue 8: the detector's corner errors on rendered KITTI-like scenes (seed 31, used by
// no tuning): no whole-board warp beyond what their RMS gives white noise, and corner
// covariances that match the errors. Figures: benchmark_corner_bias, docs/benchmarks.md.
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

TEST(BoardDetectorBias, NoiseFreeCornersCarryLittleWholeBoardWarp) {
  const ViewErrors e = measure("noise-free, default detector", noiseFree(), DetectorOptions());
  EXPECT_GE(e.boards, 11);
  // Measured: warp 0.0072 px, 1.41x the variance white noise of the corners' RMS
  // (0.0207 px) would give; grid consistency smooths part of the rest.
  EXPECT_LT(std::sqrt(e.split.warp_ms_px2), 0.012);
  EXPECT_LT(e.split.warpRatio(), 2.0);
}

TEST(BoardDetectorBias, TheRefinersOwnErrorsAreNearlyWhite) {
  DetectorOptions options;
  options.repair_grid_outliers = false;
  const ViewErrors e = measure("noise-free, no grid consistency", noiseFree(), options);
  EXPECT_GE(e.boards, 11);
  // Measured: warp 0.0070 px, ratio 1.27.
  EXPECT_LT(std::sqrt(e.split.warp_ms_px2), 0.012);
  EXPECT_LT(e.split.warpRatio(), 1.6);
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
  // Measured: RMS 0.0199 against 0.0199 px, warp 0.0054 against 0.0072 px, ratio 0.83
  // against 1.56.
  EXPECT_LT(std::sqrt(with.split.total_ms_px2), 1.05 * std::sqrt(without.split.total_ms_px2));
  EXPECT_LT(std::sqrt(with.split.warp_ms_px2), 0.85 * std::sqrt(without.split.warp_ms_px2));
  EXPECT_LT(with.split.warpRatio(), 1.0);  // the target: no more warp than white noise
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
    // 2 when honest; without the covariance model 20 to 30.
    EXPECT_GT(e.mahalanobis2, 1.0) << c.name;
    EXPECT_LT(e.mahalanobis2, 4.0) << c.name;
  }
}

}  // namespace oneshot_calib::core::test
