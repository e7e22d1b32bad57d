#pragma once
/// Test helper: KITTI's four cameras (or any N-camera rig) looking at the KITTI-like
/// layout of synthetic_stereo_scene.h, corners with seeded noise, as a one-frame
/// N-camera problem (the calibrator's core and ROS-layer tests).
#include <vector>

#include "oneshot_calib/calibration/multi_camera_problem.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

namespace oneshot_calib::test {

/// A four-camera problem and, per camera, the index of each layout board among that
/// camera's boards (-1 where the camera does not see it).
struct FourCameraScene {
  core::MultiCameraProblem problem;
  std::vector<std::vector<int>> of_board;
};

/// KITTI's four cameras looking at the KITTI-like layout (placed for the grey pair),
/// corners with seeded noise; the boards of each camera as synthetic_stereo_scene
/// projects them (a board leaving camera 2 or 3 is not seen by it). Camera 0's corners
/// are those of the pair (00, 01) scene; each other camera's noise has its own seed.
inline FourCameraScene fourCameraScene(const core::MultiCameraRig& rig, unsigned seed, double noise_px) {
  synthetic::SyntheticSceneOptions options;
  options.seed = seed;
  options.noise_px = noise_px;
  const std::vector<synthetic::SyntheticBoard> boards =
      synthetic::placeBoards(rig.pair(1), synthetic::kittiLikeLayout(), options);
  FourCameraScene four;
  four.problem.options.square_m = options.square_m;
  core::MultiCameraFrame frame;
  for (int k = 1; k < rig.size(); ++k) {
    synthetic::SyntheticSceneOptions pair_options = options;
    pair_options.seed = seed * 10 + k;
    const synthetic::SyntheticScene scene = synthetic::renderScene(rig.pair(k), boards, pair_options);
    if (k == 1) {
      frame.sizes_px.push_back(scene.frame.left_size_px);
      frame.boards.push_back(scene.frame.left);
      four.of_board.push_back(scene.left_of_board);
    }
    frame.sizes_px.push_back(scene.frame.right_size_px);
    frame.boards.push_back(scene.frame.right);
    four.of_board.push_back(scene.right_of_board);
  }
  four.problem.frames.push_back(frame);
  return four;
}

inline core::MultiCameraProblem fourCameraProblem(const core::MultiCameraRig& rig, unsigned seed, double noise_px) {
  return fourCameraScene(rig, seed, noise_px).problem;
}

}  // namespace oneshot_calib::test
