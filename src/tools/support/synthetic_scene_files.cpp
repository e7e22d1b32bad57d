#include "synthetic_scene_files.h"

#include <chrono>
#include <filesystem>

#include "image_sources.h"
#include "oneshot_calib/io/kitti_calibration.h"

namespace oneshot_calib::tools {

void writeTrueCalibration(const std::string& path, const core::StereoRig& rig) {
  core::KittiCalibration calibration;
  calibration.calib_time = "synthetic scene (true rig)";
  calibration.stereo.rig = rig;
  calibration.stereo.rectification = core::computeRectification(rig);
  core::writeKittiCalibration(path, calibration);
}

SceneFiles writeSceneFiles(const std::string& dir, const core::Scene& scene, const core::RenderOptions& render) {
  SceneFiles files;
  const auto start = std::chrono::steady_clock::now();
  files.left = core::renderView(scene, core::CameraId::kLeft, render);
  files.right = core::renderView(scene, core::CameraId::kRight, render);
  files.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  files.truth = core::makeGroundTruth(scene, render);
  const std::filesystem::path folder(dir);
  makeDirectories(dir);
  writeImageFile((folder / "left.png").string(), files.left);
  writeImageFile((folder / "right.png").string(), files.right);
  core::writeGroundTruth((folder / "ground_truth.yaml").string(), files.truth);
  writeTrueCalibration((folder / "true_calib_cam_to_cam.txt").string(), scene.rig);
  return files;
}

}  // namespace oneshot_calib::tools
