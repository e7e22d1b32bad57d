#include "oneshot_calib/calibration/focal_scaled_matching.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "oneshot_calib/geometry/multi_camera_calibration.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

namespace oneshot_calib::core {
namespace {

/// Whether the pair joins two views of one board.
bool correct(const synthetic::SyntheticScene& scene, const BoardPair& pair) {
  for (size_t b = 0; b < scene.boards.size(); ++b)
    if (scene.left_of_board[b] == pair.left && scene.right_of_board[b] == pair.right) return true;
  return false;
}

TEST(FocalScaledMatching, PairsCameraZeroWithTheColourCamerasCorrectly) {
  const MultiCameraRig rig = MultiCameraRig::kitti_2011_09_26();
  int pairs = 0, seen_by_both = 0, plain_correct = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    synthetic::SyntheticSceneOptions options;
    options.seed = seed;
    const std::vector<synthetic::SyntheticBoard> boards =
        synthetic::placeBoards(rig.pair(1), synthetic::kittiLikeLayout(), options);
    for (int k = 2; k < 4; ++k) {
      const synthetic::SyntheticScene scene = synthetic::renderScene(rig.pair(k), boards, options);
      CalibrationProblem problem;
      problem.options.square_m = options.square_m;
      const BoardMatching matching = matchAcrossFocalLengths(scene.frame.left, scene.frame.left_size_px,
                                                             scene.frame.right, scene.frame.right_size_px, problem);
      for (const BoardPair& pair : matching.pairs)
        EXPECT_TRUE(correct(scene, pair)) << "seed " << seed << " camera " << k << ": " << pair.left << ", " << pair.right;
      pairs += static_cast<int>(matching.pairs.size());
      for (const BoardPair& pair : BoardMatcher().match(scene.frame.left, scene.frame.right).pairs)
        plain_correct += correct(scene, pair);
      for (size_t b = 0; b < scene.boards.size(); ++b)
        seen_by_both += scene.left_of_board[b] >= 0 && scene.right_of_board[b] >= 0;
    }
  }
  std::printf("paired %d of %d boards seen by both cameras (the plain matcher: %d correct pairs)\n", pairs,
              seen_by_both, plain_correct);
  // Nearly every board both cameras see is paired, at least as many as the plain matcher pairs correctly.
  EXPECT_GE(pairs, 0.9 * seen_by_both);
  EXPECT_GE(pairs, plain_correct);
}

}  // namespace
}  // namespace oneshot_calib::core
