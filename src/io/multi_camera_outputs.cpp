#include "oneshot_calib/io/multi_camera_outputs.h"

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_report.h"

namespace oneshot_calib::core {

std::string multiCameraName(int camera, const CalibrationOutputOptions& options) {
  switch (camera) {
    case 0:
      return options.left_camera_name;
    case 1:
      return options.right_camera_name;
    case 2:
      return "camera_color_left";
    case 3:
      return "camera_color_right";
    default:
      return "camera_" + kittiCameraNumber(camera);
  }
}

MultiCameraOutputs makeMultiCameraOutputs(const MultiCameraResult& result, const CalibrationOutputOptions& options) {
  if (options.size_rect_px.width <= 0 || options.size_rect_px.height <= 0)
    throw InvalidInputError("rectified image size must be positive");
  MultiCameraOutputs outputs;
  outputs.kitti.calib_time = options.calib_time.empty() ? kittiCalibTimeNow() : options.calib_time;
  outputs.kitti.corner_dist_m = result.square_m;
  MultiCameraCalibration& calibration = outputs.kitti.cameras;
  calibration.rig = result.rig;
  RectificationOptions rectification;
  rectification.size_rect_px = options.size_rect_px;
  rectification.alpha = options.alpha;
  calibration.rectification = computeMultiCameraRectification(result.rig, rectification);
  outputs.cameras.push_back(cameraInfoFromStereo(calibration.pair(1), CameraId::kLeft, multiCameraName(0, options)));
  for (int k = 1; k < result.rig.size(); ++k) {
    const StereoCalibration pair = calibration.pair(k);
    CalibrationOutputs checked;
    checked.kitti = KittiCalibration{outputs.kitti.calib_time, outputs.kitti.corner_dist_m, pair};
    checked.left = outputs.cameras.front();
    checked.right = cameraInfoFromStereo(pair, CameraId::kRight, multiCameraName(k, options));
    checkCalibrationOutputs(checked);
    outputs.cameras.push_back(*checked.right);
  }
  return outputs;
}

PublishedCalibration writeMultiCameraOutputs(const std::string& dir, const MultiCameraResult& result,
                                             const CalibrationOutputOptions& options,
                                             const CalibrationWriteHook& hook) {
  const MultiCameraOutputs outputs = makeMultiCameraOutputs(result, options);
  std::vector<CalibrationFile> files = {
      {"calib_cam_to_cam.txt", [&](const std::string& path) { writeKittiCameras(path, outputs.kitti); }}};
  for (size_t k = 0; k < outputs.cameras.size(); ++k)
    files.push_back({"camera_" + kittiCameraNumber(static_cast<int>(k)) + ".yaml",
                     [&outputs, k](const std::string& path) { writeCameraInfoYaml(path, outputs.cameras[k]); }});
  for (size_t k = 1; k < outputs.cameras.size(); ++k)
    files.push_back({"report_" + kittiCameraNumber(static_cast<int>(k)) + ".yaml",
                     [&result, k](const std::string& path) { writeCalibrationReport(path, result.pairs[k - 1]); }});
  return publishCalibration(dir, files, hook);
}

}  // namespace oneshot_calib::core
