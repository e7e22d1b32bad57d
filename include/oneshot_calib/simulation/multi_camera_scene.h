#pragma once
/// A synthetic scene of an N-camera rig (KITTI's four cameras: 00, 01 grey, 02, 03
/// colour) looking at planar checkerboards, with the exact truth of every camera: the
/// stereo scene (scene.h) of cameras 0 and k is pairScene(k).
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/multi_camera_calibration.h"
#include "oneshot_calib/simulation/scene.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"

namespace oneshot_calib::core {

struct MultiCameraScene {
  MultiCameraRig rig;
  std::vector<BoardTarget> boards;  ///< poses in camera 0's frame

  /// Cameras 0 and k with the boards, a stereo scene (camera k its right camera).
  Scene pairScene(int k) const { return {rig.pair(k), boards}; }
};

/// KITTI's colour cameras are 02 and 03.
constexpr bool isKittiColourCamera(int camera) { return camera == 2 || camera == 3; }

/// The boards of makeKittiLikeScene for cameras 0 and 1 of `rig` (options.rig is
/// replaced by that pair), seen by the other cameras wherever they stand: a board may
/// leave the image of camera 2 or 3 in part (it is then detected as a sub-grid or not
/// at all, as in a real rig). Throws as makeKittiLikeScene.
MultiCameraScene makeKittiLikeMultiCameraScene(const MultiCameraRig& rig, LayoutOptions options = LayoutOptions());

/// Camera k's view: renderView of pairScene(k) (the clutter and noise of cameras 2, 3
/// from their own seed streams of options.seed); the colour cameras of KITTI
/// (isKittiColourCamera) as a BGR image of the grey render (R = G = B), the others
/// CV_8UC1. Throws InvalidInputError for a camera outside the rig.
cv::Mat renderCamera(const MultiCameraScene& scene, int camera, const RenderOptions& options = RenderOptions());

}  // namespace oneshot_calib::core
