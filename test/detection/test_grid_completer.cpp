// Grid completion (grid_completer.h): boards of the benchmark's KITTI-like tuning scenes
// (benchmark_board_loss, seeds 1-10) that the detector without it found short of a row
// or a column, each for a different cause, found complete with it, their corners and
// the corners it added within bounds of the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "support/detector_fixtures.h"

namespace oneshot_calib::core::test {
namespace {

struct SceneBoard {
  const char* what;
  std::uint64_t seed;
  CameraId camera;
  double centroid_u_px;
  double blur_sigma_px, gain;
  double max_rms_px, max_error_px;  ///< bounds of the board's corners
  double max_added_rms_px;          ///< bound of the RMS of the corners completion added
};

/// Whether `p` is, to 1e-9 px, a corner of one of `boards`.
bool amongCorners(const cv::Point2d& p, const std::vector<Board>& boards) {
  for (const Board& b : boards)
    for (const cv::Point2d& q : b.corners_px)
      if (std::fabs(p.x - q.x) < 1e-9 && std::fabs(p.y - q.y) < 1e-9) return true;
  return false;
}

void PrintTo(const SceneBoard& c, std::ostream* os) { *os << c.what; }

class GridCompleterScenes : public ::testing::TestWithParam<SceneBoard> {};

TEST_P(GridCompleterScenes, BoardFoundShortOfALineWithoutItIsComplete) {
  const SceneBoard& c = GetParam();
  LayoutOptions layout;
  layout.seed = c.seed;
  layout.max_yaw_deg = 60.0;
  layout.min_square_px = 4.0;
  layout.max_roll_deg = 10.0;
  RenderOptions render = kittiRender(c.seed, 8);
  render.blur_sigma_px = c.blur_sigma_px;
  render.gain = c.gain;
  const Scene scene = makeKittiLikeScene(layout);
  const cv::Mat image = renderView(scene, c.camera, render);
  const std::vector<Board> all_truth = trueBoardsInImage(makeGroundTruth(scene, render), c.camera);
  std::vector<Board> truth;
  for (const Board& b : all_truth)
    if (std::fabs(b.centroid().x - c.centroid_u_px) < 2.0) truth.push_back(b);
  ASSERT_EQ(truth.size(), 1u);
  DetectorOptions without_completion;
  without_completion.complete_grids = false;
  const std::vector<Board> before = BoardDetector(without_completion).detect(image);
  const std::vector<Board> after = BoardDetector().detect(image);
  const DetectionEvaluation e_before = evaluateDetections(truth, before), e = evaluateDetections(truth, after);
  // Without grid completion the board is incomplete (a smaller sub-grid of it is found).
  EXPECT_TRUE(e_before.matches.empty());
  int sub_grids = 0;
  for (const Board& b : before)
    sub_grids += b.rows * b.cols < truth[0].rows * truth[0].cols && isSubGridOf(b, truth[0], 0.5);
  EXPECT_GT(sub_grids, 0);
  ASSERT_EQ(e.matches.size(), 1u);
  // No board of the image becomes a false one, none is lost.
  const DetectionEvaluation all_before = evaluateDetections(all_truth, before), all = evaluateDetections(all_truth, after);
  EXPECT_LE(all.false_boards.size(), all_before.false_boards.size());
  EXPECT_GE(all.matches.size(), all_before.matches.size() + 1);
  double added_sum = 0.0, added_max = 0.0;
  int added = 0;
  const BoardMatch& m = e.matches[0];
  for (size_t k = 0; k < m.detected_corners.size(); ++k) {
    if (amongCorners(after[m.detected_index].corners_px[m.detected_corners[k]], before)) continue;
    added_sum += m.corner_errors_px[k] * m.corner_errors_px[k];
    added_max = std::max(added_max, m.corner_errors_px[k]);
    ++added;
  }
  const double added_rms = added > 0 ? std::sqrt(added_sum / added) : 0.0;
  std::printf("[ measured ] %s: seed %lu %dx%d at u %.0f: corner RMS %.4f px, max %.4f px; %d corners added, RMS %.4f px, "
              "max %.4f px\n", c.what, static_cast<unsigned long>(c.seed), truth[0].rows, truth[0].cols, c.centroid_u_px,
              e.corners.rms_px, e.corners.max_px, added, added_rms, added_max);
  EXPECT_GT(added, 0);
  EXPECT_LT(e.corners.rms_px, c.max_rms_px);
  EXPECT_LT(e.corners.max_px, c.max_error_px);
  EXPECT_LT(added_rms, c.max_added_rms_px);
}

// Nominal, seed 6, left, a 7x5 board of 5.3 x 6.1 px squares, found 7x4: one corner
// dropped by the refiner (stage 6). (Until session 7 this case was seed 7's 7x5 board at
// u 1240, found 5x5: two corners whose long edge's two segments were not paired into a
// junction; on the renderer that blurs before pixel integration it is found complete
// without grid completion.)
// Over-exposed, seed 8, left, a 15x5 board of 4.8 x 6.3 px squares, found 8x4 and a second
// part: a row short of the next part, the two partial grids joined. Blur 1.0 px, seed 7,
// right, a 7x8 board of 4.7 x 7.2 px squares, found 7x5: a corner with one segment of its
// long edge, located along the line through its neighbours on that edge.
INSTANTIATE_TEST_SUITE_P(
    Causes, GridCompleterScenes,
    ::testing::Values(SceneBoard{"a corner dropped by the refiner, nominal", 6, CameraId::kLeft, 1297.0, 0.7, 1.0, 0.05, 0.15,
                                 0.05},
                      SceneBoard{"two partial grids, over-exposed", 8, CameraId::kLeft, 142.0, 0.7, 1.6, 0.05, 0.15, 0.05},
                      SceneBoard{"one long-edge segment, blur 1.0", 7, CameraId::kRight, 964.0, 1.0, 1.0, 0.06, 0.2, 0.06}));

}  // namespace
}  // namespace oneshot_calib::core::test
