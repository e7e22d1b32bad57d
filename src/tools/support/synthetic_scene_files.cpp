#include "synthetic_scene_files.h"

#include <chrono>
#include <filesystem>

#include "image_sources.h"
#include "oneshot_calib/io/kitti_calibration.h"

namespace oneshot_calib::tools {

void writeTrueCalibration(const std::string& path, const core::StereoRig& rig) {
  writeTrueCalibration(path, core::MultiCameraRig::fromStereo(rig));
}

void writeTrueCalibration(const std::string& path, const core::MultiCameraRig& rig) {
  core::KittiCameras calibration;
  calibration.calib_time = "synthetic scene (true rig)";
  calibration.cameras.rig = rig;
  calibration.cameras.rectification = core::computeMultiCameraRectification(rig);
  core::writeKittiCameras(path, calibration);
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

SceneFiles writeMultiCameraSceneFiles(const std::string& dir, const core::MultiCameraScene& scene,
                                      const core::RenderOptions& render) {
  SceneFiles files = writeSceneFiles(dir, scene.pairScene(1), render);
  const std::filesystem::path folder(dir);
  for (int k = 2; k < scene.rig.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    const cv::Mat image = core::renderCamera(scene, k, render);
    files.render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string number = core::kittiCameraNumber(k);
    writeImageFile((folder / ("camera_" + number + ".png")).string(), image);
    files.colour.push_back(image);
    core::writeGroundTruth((folder / ("ground_truth_" + number + ".yaml")).string(),
                           core::makeGroundTruth(scene.pairScene(k), render));
  }
  writeTrueCalibration((folder / "true_calib_cam_to_cam.txt").string(), scene.rig);
  return files;
}

}  // namespace oneshot_calib::tools
