#include "oneshot_calib/io/calibration_outputs.h"

#include <ctime>
#include <filesystem>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "oneshot_calib/io/calibration_report.h"
#include "oneshot_calib/errors.h"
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
  return outputs;
}

std::vector<std::string> writeCalibrationOutputs(const std::string& dir, const CalibrationResult& result,
                                                 const CalibrationOutputOptions& options) {
  const CalibrationOutputs outputs = makeCalibrationOutputs(result, options);
  const std::filesystem::path folder(dir);
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder)) throw IoError(dir + ": cannot create directory");
  std::vector<std::string> written;
  const auto path = [&](const char* name) {
    written.push_back((folder / name).string());
    return written.back();
  };
  if (outputs.kitti) writeKittiCalibration(path("calib_cam_to_cam.txt"), *outputs.kitti);
  writeCameraInfoYaml(path("left.yaml"), outputs.left);
  if (outputs.right) writeCameraInfoYaml(path("right.yaml"), *outputs.right);
  writeCalibrationReport(path("report.yaml"), result);
  return written;
}

}  // namespace oneshot_calib::core
