#include <gtest/gtest.h>

#include "oneshot_calib/calibration/frame_combiner.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

CalibrationFrame frameWithNoise(unsigned noise_seed, double shift_px = 0.0) {
  synthetic::SyntheticSceneOptions options;
  options.seed = 3;
  options.noise_px = 0.05;
  const synthetic::SyntheticScene base = synthetic::makeKittiLikeScene(options);
  options.seed = noise_seed;
  CalibrationFrame frame = synthetic::renderScene(base.rig, base.boards, options).frame;
  for (cv::Point2d& c : frame.left[4].corners_px) c.x += shift_px;
  return frame;
}

}  // namespace

TEST(FrameCombiner, AveragesFramesOfAStaticScene) {
  const std::vector<CalibrationFrame> frames = {frameWithNoise(1), frameWithNoise(2), frameWithNoise(3)};
  const std::vector<CombinedFrame> combined = combineStaticFrames(frames, 0.5);
  ASSERT_EQ(combined.size(), 1u);
  EXPECT_EQ(combined[0].source_frames, (std::vector<int>{0, 1, 2}));
  const Board& board = combined[0].frame.left[7];
  for (size_t k = 0; k < board.corners_px.size(); ++k) {
    const cv::Point2d mean =
        (frames[0].left[7].corners_px[k] + frames[1].left[7].corners_px[k] + frames[2].left[7].corners_px[k]) / 3.0;
    EXPECT_NEAR(cv::norm(board.corners_px[k] - mean), 0.0, 1e-12);
    EXPECT_NEAR(board.covariances_px2[k][0], 0.05 * 0.05 / 3.0, 1e-12);
  }
  EXPECT_EQ(combined[0].frame.right.size(), frames[0].right.size());
}

TEST(FrameCombiner, KeepsFramesOfAMovedSceneApart) {
  // Frame 1 has a board moved by 2 px, frame 2 is static with frame 0, frame 3 lacks a board.
  std::vector<CalibrationFrame> frames = {frameWithNoise(1), frameWithNoise(2, 2.0), frameWithNoise(3),
                                          frameWithNoise(4)};
  frames[3].right.pop_back();
  const std::vector<CombinedFrame> combined = combineStaticFrames(frames, 0.5);
  ASSERT_EQ(combined.size(), 3u);
  EXPECT_EQ(combined[0].source_frames, (std::vector<int>{0, 2}));
  EXPECT_EQ(combined[1].source_frames, std::vector<int>{1});
  EXPECT_EQ(combined[2].source_frames, std::vector<int>{3});
  EXPECT_EQ(combineStaticFrames(frames, 0.0).size(), 4u);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
