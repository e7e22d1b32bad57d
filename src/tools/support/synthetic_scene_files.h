#pragma once
/// The files of a synthetic board scene (synth_scene, and synth_drive's calibration
/// scene): both rendered views, the ground truth and the true rig as a KITTI calibration.
#include <string>

#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/simulation/multi_camera_scene.h"
#include "oneshot_calib/simulation/scene_renderer.h"

namespace oneshot_calib::tools {

/// The rig and its rectification at KITTI's rectified size (computeRectification's
/// defaults) as a calib_cam_to_cam.txt, calib_time "synthetic scene (true rig)".
void writeTrueCalibration(const std::string& path, const core::StereoRig& rig);
/// The same for every camera of a rig (rectified to one plane, computeMultiCameraRectification).
void writeTrueCalibration(const std::string& path, const core::MultiCameraRig& rig);

/// The scene's views and truth, written into dir (created if missing).
struct SceneFiles {
  cv::Mat left, right;       ///< the rendered views
  std::vector<cv::Mat> colour;  ///< cameras 02, 03 (BGR) of a scene of more cameras
  core::GroundTruth truth;
  double render_s = 0.0;     ///< time spent rendering both views [s]
};
/// Renders and writes dir/left.png, dir/right.png, dir/ground_truth.yaml and
/// dir/true_calib_cam_to_cam.txt. Throws core::IoError when a file cannot be written.
SceneFiles writeSceneFiles(const std::string& dir, const core::Scene& scene, const core::RenderOptions& render);

/// The files of a scene of more than two cameras: writeSceneFiles' of cameras 00 and 01
/// (left.png, right.png, ground_truth.yaml), for each further camera k camera_0k.png
/// (renderCamera: colour cameras as BGR) and ground_truth_0k.yaml (the truth of the
/// stereo scene of cameras 00 and 0k, camera 0k its right camera), and
/// true_calib_cam_to_cam.txt with every camera. Returns cameras 00 and 01's files, the
/// further cameras' images in `colour` (render_s: all views).
SceneFiles writeMultiCameraSceneFiles(const std::string& dir, const core::MultiCameraScene& scene,
                                      const core::RenderOptions& render);

}  // namespace oneshot_calib::tools
