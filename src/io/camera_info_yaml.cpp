#include "oneshot_calib/io/camera_info_yaml.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <opencv2/core/eigen.hpp>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/io/calibration_validation.h"
#include "oneshot_calib/io/structured_text.h"

namespace oneshot_calib::core {
namespace {

void writeMatrix(std::FILE* out, const char* key, const double* row_major, int rows, int cols) {
  std::fprintf(out, "%s:\n  rows: %d\n  cols: %d\n  data: [", key, rows, cols);
  for (int i = 0; i < rows * cols; ++i) std::fprintf(out, "%s%.12g", i == 0 ? "" : ", ", row_major[i]);
  std::fprintf(out, "]\n");
}

template <int Rows, int Cols>
void writeEigen(std::FILE* out, const char* key, const Eigen::Matrix<double, Rows, Cols>& m) {
  const Eigen::Matrix<double, Rows, Cols, Eigen::RowMajor> row_major = m;
  writeMatrix(out, key, row_major.data(), Rows, Cols);
}

class YamlReader {
 public:
  /// camera_calibration_parsers writes no %YAML directive; openStructuredFile adds one.
  explicit YamlReader(const std::string& path)
      : path_(path), storage_(openStructuredFile(path, StructuredFormat::kYaml)) {}

  std::string where(const std::string& key) const { return path_ + ": key " + key; }

  cv::FileNode node(const std::string& key) const {
    cv::FileNode n = storage_[key];
    if (n.empty()) throw IoError(path_ + ": missing key " + key);
    return n;
  }

  int integer(const std::string& key) const {
    const cv::FileNode n = node(key);
    if (!n.isInt()) throw IoError(path_ + ": key " + key + " is not an integer");
    return static_cast<int>(n);
  }

  std::string text(const std::string& key) const {
    const cv::FileNode n = node(key);
    if (!n.isString()) throw IoError(path_ + ": key " + key + " is not a string");
    return static_cast<std::string>(n);
  }

  /// A {rows, cols, data} matrix with the expected shape, row-major.
  std::vector<double> matrix(const std::string& key, int rows, int cols) const {
    const cv::FileNode n = node(key);
    const cv::FileNode data = n["data"];
    const bool shaped = n["rows"].isInt() && n["cols"].isInt() && static_cast<int>(n["rows"]) == rows &&
                        static_cast<int>(n["cols"]) == cols;
    if (!shaped || !data.isSeq() || static_cast<int>(data.size()) != rows * cols) {
      throw IoError(path_ + ": key " + key + " must be a " + std::to_string(rows) + "x" + std::to_string(cols) +
                    " matrix");
    }
    std::vector<double> values;
    for (const cv::FileNode& value : data) {
      if (!value.isReal() && !value.isInt()) throw IoError(path_ + ": key " + key + " has a non-number");
      values.push_back(static_cast<double>(value));
      if (!std::isfinite(values.back())) throw IoError(path_ + ": key " + key + " has a number that is not finite");
    }
    return values;
  }

 private:
  std::string path_;
  cv::FileStorage storage_;
};

/// The camera_info of an opened file, every number checked.
CameraInfoCalibration cameraInfo(const YamlReader& yaml, const std::string& path) {
  CameraInfoCalibration info;
  info.model.width_px = yaml.integer("image_width");
  info.model.height_px = yaml.integer("image_height");
  checkImageSize(info.model.width_px, info.model.height_px, yaml.where("image_width/image_height"));
  info.camera_name = yaml.text("camera_name");
  const std::vector<double> K = yaml.matrix("camera_matrix", 3, 3);
  info.model.setK(cv::Matx33d(K.data()));
  checkCameraMatrix(info.model, yaml.where("camera_matrix"));
  if (yaml.text("distortion_model") != "plumb_bob") throw IoError(path + ": key distortion_model must be plumb_bob");
  const std::vector<double> D = yaml.matrix("distortion_coefficients", 1, 5);
  info.model.setD(cv::Matx<double, 1, 5>(D.data()));
  checkDistortion(info.model, yaml.where("distortion_coefficients"));
  const std::vector<double> R = yaml.matrix("rectification_matrix", 3, 3);
  const std::vector<double> P = yaml.matrix("projection_matrix", 3, 4);
  info.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data());
  info.P = Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(P.data());
  checkRotation(info.R, yaml.where("rectification_matrix"));
  checkProjection(info.P, yaml.where("projection_matrix"));
  return info;
}

Eigen::Vector3d offsetInRectifiedFrame(const Eigen::Matrix<double, 3, 4>& P) {
  return P.leftCols<3>().fullPivLu().solve(P.col(3));
}

}  // namespace

void writeCameraInfoYaml(const std::string& path, const CameraInfoCalibration& info) {
  writeTextFile(path, [&](std::FILE* out) {
    std::fprintf(out, "image_width: %d\nimage_height: %d\ncamera_name: %s\n", info.model.width_px,
                 info.model.height_px, info.camera_name.c_str());
    writeMatrix(out, "camera_matrix", info.model.K().val, 3, 3);
    std::fprintf(out, "distortion_model: plumb_bob\n");
    writeMatrix(out, "distortion_coefficients", info.model.D().val, 1, 5);
    writeEigen(out, "rectification_matrix", info.R);
    writeEigen(out, "projection_matrix", info.P);
  });
}

CameraInfoCalibration readCameraInfoYaml(const std::string& path) {
  const YamlReader yaml(path);
  return readNodes(path, [&] { return cameraInfo(yaml, path); });
}

CameraInfoCalibration cameraInfoFromStereo(const StereoCalibration& calibration, CameraId side,
                                           const std::string& camera_name) {
  const bool left = side == CameraId::kLeft;
  const StereoRectification& rect = calibration.rectification;
  CameraInfoCalibration info;
  info.camera_name = camera_name;
  info.model = left ? calibration.rig.left : calibration.rig.right;
  info.R = left ? rect.R_rect_00 : rect.R_rect_01;
  info.P = left ? rect.P_rect_00 : rect.P_rect_01;
  return info;
}

CameraInfoCalibration rectifiedCameraInfo(const RectifiedCamera& camera, const std::string& camera_name) {
  CameraInfoCalibration info;
  info.camera_name = camera_name;
  info.model.width_px = camera.rectifiedSize().width;
  info.model.height_px = camera.rectifiedSize().height;
  cv::Matx33d K;
  const Eigen::Matrix3d K_rect = camera.P_rect().leftCols<3>();
  cv::eigen2cv(K_rect, K);
  info.model.setK(K);
  info.P = camera.P_rect();
  return info;
}

CameraInfoCalibration rectifiedCameraInfo(const StereoCalibration& calibration, CameraId side,
                                          const std::string& camera_name) {
  return rectifiedCameraInfo(RectifiedCamera::fromCalibration(calibration, side), camera_name);
}

RectifiedCamera rectifiedCamera(const CameraInfoCalibration& info) {
  return RectifiedCamera(info.model, info.R, info.P, {info.model.width_px, info.model.height_px});
}

StereoCalibration stereoFromCameraInfos(const CameraInfoCalibration& left, const CameraInfoCalibration& right) {
  const cv::Size size(left.model.width_px, left.model.height_px);
  if (size != cv::Size(right.model.width_px, right.model.height_px)) {
    throw InvalidInputError("camera_info pair: the left and right image sizes differ");
  }
  StereoCalibration calibration;
  calibration.rig.left = left.model;
  calibration.rig.right = right.model;
  calibration.rig.R_right_left = right.R.transpose() * left.R;
  calibration.rig.t_right_left_m =
      right.R.transpose() * (offsetInRectifiedFrame(right.P) - offsetInRectifiedFrame(left.P));
  StereoRectification& rect = calibration.rectification;
  rect.size_rect_px = size;
  rect.R_rect_00 = left.R;
  rect.R_rect_01 = right.R;
  rect.P_rect_00 = left.P;
  rect.P_rect_01 = right.P;
  return calibration;
}

}  // namespace oneshot_calib::core
