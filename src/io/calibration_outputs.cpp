#include "oneshot_calib/io/calibration_outputs.h"

#include <cmath>
#include <ctime>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_report.h"
#include "oneshot_calib/io/calibration_validation.h"
#include "oneshot_calib/geometry/stereo_rectification.h"

namespace oneshot_calib::core {
namespace {

/// left.yaml of a mono calibration: R = I, P = [K' | 0].
CameraInfoCalibration monoCameraInfo(const CameraModel& camera, double alpha, const std::string& name) {
  CameraInfoCalibration info;
  info.camera_name = name;
  info.model = camera;
  const cv::Size size(camera.width_px, camera.height_px);
  const cv::Mat K_new = cv::getOptimalNewCameraMatrix(cv::Mat(camera.K()), cv::Mat(camera.D()), size, alpha, size);
  Eigen::Matrix3d K;
  cv::cv2eigen(K_new, K);
  info.P.leftCols<3>() = K;
  return info;
}

/// The checks of calibration_validation.h on one camera's raw model.
void checkCamera(const CameraModel& camera, const std::string& where) {
  checkImageSize(camera.width_px, camera.height_px, where + " image size");
  checkCameraMatrix(camera, where);
  checkDistortion(camera, where);
}

void checkCameraInfo(const CameraInfoCalibration& info, const std::string& where) {
  checkCamera(info.model, where);
  checkRotation(info.R, where + " rectification_matrix");
  checkProjection(info.P, where + " projection_matrix");
}

}  // namespace

std::string kittiCalibTimeNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  static const char* const kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                        "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  char text[32];
  std::snprintf(text, sizeof(text), "%02d-%s-%04d %02d:%02d:%02d", utc.tm_mday, kMonths[utc.tm_mon],
                utc.tm_year + 1900, utc.tm_hour, utc.tm_min, utc.tm_sec);
  return text;
}

CalibrationOutputs makeCalibrationOutputs(const CalibrationResult& result, const CalibrationOutputOptions& options) {
  CalibrationOutputs outputs;
  if (!result.stereo) {
    outputs.left = monoCameraInfo(result.rig.left, options.alpha, options.left_camera_name);
    checkCalibrationOutputs(outputs);
    return outputs;
  }
  if (options.size_rect_px.width <= 0 || options.size_rect_px.height <= 0) {
    throw InvalidInputError("rectified image size must be positive");
  }
  KittiCalibration kitti;
  kitti.calib_time = options.calib_time.empty() ? kittiCalibTimeNow() : options.calib_time;
  kitti.corner_dist_m = result.square_m;
  kitti.stereo.rig = result.rig;
  RectificationOptions rectification;
  rectification.size_rect_px = options.size_rect_px;
  rectification.alpha = options.alpha;
  kitti.stereo.rectification = computeRectification(result.rig, rectification);
  outputs.left = cameraInfoFromStereo(kitti.stereo, CameraId::kLeft, options.left_camera_name);
  outputs.right = cameraInfoFromStereo(kitti.stereo, CameraId::kRight, options.right_camera_name);
  outputs.kitti = kitti;
  checkCalibrationOutputs(outputs);
  return outputs;
}

void checkCalibrationOutputs(const CalibrationOutputs& outputs) {
  try {
    if (outputs.kitti) {
      const StereoCalibration& stereo = outputs.kitti->stereo;
      if (!(std::isfinite(outputs.kitti->corner_dist_m) && outputs.kitti->corner_dist_m > 0.0)) {
        throw IoError("corner_dist not a positive number");
      }
      checkCamera(stereo.rig.left, "left camera");
      checkCamera(stereo.rig.right, "right camera");
      checkRotation(stereo.rig.R_right_left, "R_01");
      if (!stereo.rig.t_right_left_m.allFinite()) throw IoError("T_01 not finite");
      const cv::Size& rect = stereo.rectification.size_rect_px;
      checkImageSize(rect.width, rect.height, "rectified image size");
      checkRotation(stereo.rectification.R_rect_00, "R_rect_00");
      checkRotation(stereo.rectification.R_rect_01, "R_rect_01");
      checkProjection(stereo.rectification.P_rect_00, "P_rect_00");
      checkProjection(stereo.rectification.P_rect_01, "P_rect_01");
    }
    checkCameraInfo(outputs.left, "left camera");
    if (outputs.right) checkCameraInfo(*outputs.right, "right camera");
  } catch (const IoError& e) {
    throw CalibrationError(std::string("calibration rejected, nothing written: ") + e.what());
  }
}

PublishedCalibration writeCalibrationOutputs(const std::string& dir, const CalibrationResult& result,
                                             const CalibrationOutputOptions& options,
                                             const CalibrationWriteHook& hook) {
  const CalibrationOutputs outputs = makeCalibrationOutputs(result, options);
  // Every name of a stereo set, those without content (mono) too: their fixed links
  // then show that the latest calibration has no such file.
  std::vector<CalibrationFile> files = {{"calib_cam_to_cam.txt", nullptr},
                                        {"left.yaml", [&](const std::string& path) {
                                           writeCameraInfoYaml(path, outputs.left);
                                         }},
                                        {"right.yaml", nullptr},
                                        {"report.yaml", [&](const std::string& path) {
                                           writeCalibrationReport(path, result);
                                         }}};
  if (outputs.kitti) {
    files[0].write = [&](const std::string& path) { writeKittiCalibration(path, *outputs.kitti); };
  }
  if (outputs.right) {
    files[2].write = [&](const std::string& path) { writeCameraInfoYaml(path, *outputs.right); };
  }
  return publishCalibration(dir, files, hook);
}

}  // namespace oneshot_calib::core
