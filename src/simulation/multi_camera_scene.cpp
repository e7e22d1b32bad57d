#include "oneshot_calib/simulation/multi_camera_scene.h"

#include <string>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {

MultiCameraScene makeKittiLikeMultiCameraScene(const MultiCameraRig& rig, LayoutOptions options) {
  options.rig = rig.pair(1);
  MultiCameraScene scene;
  scene.rig = rig;
  scene.boards = makeKittiLikeScene(options).boards;
  return scene;
}

cv::Mat renderCamera(const MultiCameraScene& scene, int camera, const RenderOptions& options) {
  if (camera < 0 || camera >= scene.rig.size())
    throw InvalidInputError("renderCamera: camera " + std::to_string(camera) + " is not in a rig of " +
                            std::to_string(scene.rig.size()) + " cameras");
  if (camera <= 1) return renderView(scene.pairScene(1), camera == 0 ? CameraId::kLeft : CameraId::kRight, options);
  RenderOptions own = options;
  own.seed = DeterministicRng::deriveSeed(options.seed, 100 + static_cast<std::uint64_t>(camera));
  const cv::Mat grey = renderView(scene.pairScene(camera), CameraId::kRight, own);
  if (!isKittiColourCamera(camera)) return grey;
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  return colour;
}

}  // namespace oneshot_calib::core
