#include "oneshot_calib/io/kitti_calibration.h"

#include <Eigen/Dense>
#include <opencv2/core/eigen.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/io/calibration_validation.h"
#include "oneshot_calib/io/number_text.h"

namespace oneshot_calib::core {
namespace {

/// The "key: value" lines of a KITTI calibration file.
class KeyValueFile {
 public:
  explicit KeyValueFile(const std::string& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot open");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const size_t colon = line.find(':');
      if (colon == std::string::npos) continue;
      std::string value = line.substr(colon + 1);
      const size_t first = value.find_first_not_of(" \t");
      values_[line.substr(0, colon)] = first == std::string::npos ? "" : value.substr(first);
    }
  }

  bool has(const std::string& key) const { return values_.count(key) > 0; }

  const std::string& text(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) throw IoError(path_ + ": missing key " + key);
    return it->second;
  }

  std::vector<double> numbers(const std::string& key, size_t count) const {
    std::istringstream in(text(key));
    std::vector<double> result;
    std::string token;
    while (in >> token) {
      double value = 0.0;
      if (!parseDecimal(token, &value) || !std::isfinite(value)) {
        throw IoError(path_ + ": key " + key + ": '" + token + "' is not a number");
      }
      result.push_back(value);
    }
    if (result.size() != count) {
      throw IoError(path_ + ": key " + key + " needs " + std::to_string(count) + " numbers, has " +
                    std::to_string(result.size()));
    }
    return result;
  }

  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(const std::string& key) const {
    const std::vector<double> v = numbers(key, Rows * Cols);
    Eigen::Matrix<double, Rows, Cols> m;
    for (int i = 0; i < Rows * Cols; ++i) m(i / Cols, i % Cols) = v[i];
    return m;
  }

  cv::Size size(const std::string& key) const {
    const std::vector<double> v = numbers(key, 2);
    checkImageSize(v[0], v[1], where(key));
    return {static_cast<int>(v[0]), static_cast<int>(v[1])};
  }

  /// A rotation matrix (orthonormal within the file's 7 digits, a little more).
  Eigen::Matrix3d rotation(const std::string& key) const {
    const Eigen::Matrix3d R = matrix<3, 3>(key);
    checkRotation(R, where(key));
    return R;
  }

  Eigen::Matrix<double, 3, 4> projection(const std::string& key) const {
    const Eigen::Matrix<double, 3, 4> P = matrix<3, 4>(key);
    checkProjection(P, where(key));
    return P;
  }

  std::string where(const std::string& key) const { return path_ + ": key " + key; }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::string> values_;
};

CameraModel readCamera(const KeyValueFile& file, const std::string& id) {
  CameraModel camera;
  const cv::Size size = file.size("S_" + id);
  camera.width_px = size.width;
  camera.height_px = size.height;
  const Eigen::Matrix3d K = file.matrix<3, 3>("K_" + id);
  const bool pinhole = K(0, 1) == 0.0 && K(1, 0) == 0.0 && K(2, 0) == 0.0 && K(2, 1) == 0.0 && K(2, 2) == 1.0 &&
                       K(0, 0) > 0.0 && K(1, 1) > 0.0;
  if (!pinhole) throw IoError(file.path() + ": key K_" + id + " is not a pinhole camera matrix");
  camera.fx = K(0, 0);
  camera.fy = K(1, 1);
  camera.cx = K(0, 2);
  camera.cy = K(1, 2);
  const std::vector<double> D = file.numbers("D_" + id, 5);
  camera.setD({D[0], D[1], D[2], D[3], D[4]});
  checkDistortion(camera, file.where("D_" + id));
  return camera;
}

/// The file's 7 digits leave a rotation ~1e-7 from orthonormal; the rig gets the
/// nearest rotation (the one cv::stereoRectify uses, via Rodrigues).
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& R) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

void writeNumbers(std::FILE* out, const std::string& key, const double* values, int count) {
  std::fprintf(out, "%s:", key.c_str());
  for (int i = 0; i < count; ++i) std::fprintf(out, " %e", values[i]);
  std::fprintf(out, "\n");
}

template <int Rows, int Cols>
void writeMatrix(std::FILE* out, const std::string& key, const Eigen::Matrix<double, Rows, Cols>& m) {
  const Eigen::Matrix<double, Rows, Cols, Eigen::RowMajor> row_major = m;
  writeNumbers(out, key, row_major.data(), Rows * Cols);
}

void writeSize(std::FILE* out, const std::string& key, const cv::Size& size) {
  const double values[2] = {static_cast<double>(size.width), static_cast<double>(size.height)};
  writeNumbers(out, key, values, 2);
}

void writeCamera(std::FILE* out, const std::string& id, const CameraModel& camera, const Eigen::Matrix3d& R,
                 const Eigen::Vector3d& T, const cv::Size& size_rect, const Eigen::Matrix3d& R_rect,
                 const Eigen::Matrix<double, 3, 4>& P_rect) {
  writeSize(out, "S_" + id, {camera.width_px, camera.height_px});
  Eigen::Matrix3d K;
  cv::cv2eigen(camera.K(), K);
  writeMatrix(out, "K_" + id, K);
  const cv::Matx<double, 1, 5> D = camera.D();
  writeNumbers(out, "D_" + id, D.val, 5);
  writeMatrix(out, "R_" + id, R);
  writeNumbers(out, "T_" + id, T.data(), 3);
  writeSize(out, "S_rect_" + id, size_rect);
  writeMatrix(out, "R_rect_" + id, R_rect);
  writeMatrix(out, "P_rect_" + id, P_rect);
}

/// The first `count` cameras of the file (every camera whose S_xx is present when
/// count is 0, at least two).
KittiCameras readCameras(const std::string& path, int count) {
  const KeyValueFile file(path);
  KittiCameras calibration;
  calibration.calib_time = file.text("calib_time");
  calibration.corner_dist_m = file.numbers("corner_dist", 1)[0];
  if (count == 0)
    while (file.has("S_" + kittiCameraNumber(count))) ++count;
  count = std::max(count, 2);
  MultiCameraRig& rig = calibration.cameras.rig;
  MultiCameraRectification& rect = calibration.cameras.rectification;
  // R_xx, T_xx map camera 00 to camera xx (R_01, T_01 are our R_right_left,
  // t_right_left_m); KITTI's R_00, T_00 are the identity up to rounding, composing
  // keeps a file with another reference frame consistent.
  const Eigen::Matrix3d R_00 = file.rotation("R_00");
  const Eigen::Vector3d T_00 = file.matrix<3, 1>("T_00");
  rect.size_rect_px = file.size("S_rect_00");
  for (int k = 0; k < count; ++k) {
    const std::string id = kittiCameraNumber(k);
    const Eigen::Matrix3d R_0k = file.rotation("R_" + id);
    const Eigen::Vector3d T_0k = file.matrix<3, 1>("T_" + id);
    const Eigen::Matrix3d R = k == 0 ? Eigen::Matrix3d::Identity() : nearestRotation(R_0k * R_00.transpose());
    rig.addCamera(readCamera(file, id), R, k == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(T_0k - R * T_00));
    if (file.size("S_rect_" + id) != rect.size_rect_px) throw IoError(path + ": S_rect_00 and S_rect_" + id + " differ");
    rect.R_rect.push_back(file.rotation("R_rect_" + id));
    rect.P_rect.push_back(file.projection("P_rect_" + id));
  }
  return calibration;
}

}  // namespace

KittiCalibration readKittiCalibration(const std::string& path) {
  const KittiCameras cameras = readCameras(path, 2);
  KittiCalibration calibration;
  calibration.calib_time = cameras.calib_time;
  calibration.corner_dist_m = cameras.corner_dist_m;
  calibration.stereo = cameras.cameras.pair(1);
  return calibration;
}

KittiCameras readKittiCameras(const std::string& path) { return readCameras(path, 0); }

void writeKittiCalibration(const std::string& path, const KittiCalibration& calibration) {
  KittiCameras cameras;
  cameras.calib_time = calibration.calib_time;
  cameras.corner_dist_m = calibration.corner_dist_m;
  const StereoRectification& rect = calibration.stereo.rectification;
  cameras.cameras.rig = MultiCameraRig::fromStereo(calibration.stereo.rig);
  cameras.cameras.rectification = {rect.size_rect_px, {rect.R_rect_00, rect.R_rect_01}, {rect.P_rect_00, rect.P_rect_01}};
  writeKittiCameras(path, cameras);
}

void writeKittiCameras(const std::string& path, const KittiCameras& calibration) {
  const MultiCameraRig& rig = calibration.cameras.rig;
  const MultiCameraRectification& rect = calibration.cameras.rectification;
  if (rect.R_rect.size() != rig.cameras.size() || rect.P_rect.size() != rig.cameras.size())
    throw InvalidInputError("KITTI calibration: " + std::to_string(rig.cameras.size()) + " cameras but " +
                            std::to_string(rect.R_rect.size()) + " rectifications");
  writeTextFile(path, [&](std::FILE* out) {
    std::fprintf(out, "calib_time: %s\n", calibration.calib_time.c_str());
    writeNumbers(out, "corner_dist", &calibration.corner_dist_m, 1);
    for (int k = 0; k < rig.size(); ++k)
      writeCamera(out, kittiCameraNumber(k), rig.cameras[k], rig.R_cam_cam0[k], rig.t_cam_cam0_m[k], rect.size_rect_px,
                  rect.R_rect[k], rect.P_rect[k]);
  });
}

}  // namespace oneshot_calib::core
