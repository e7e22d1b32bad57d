#include "oneshot_calib/io/calibration_validation.h"

#include <Eigen/Dense>
#include <cmath>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

void checkImageSize(double width_px, double height_px, const std::string& where) {
  const auto whole = [](double v) { return std::isfinite(v) && v >= 1.0 && v == std::floor(v); };
  if (!whole(width_px) || !whole(height_px)) throw IoError(where + " is not an image size");
  if (width_px * height_px > kMaxImagePixels) {
    throw IoError(where + ": image of " + std::to_string(width_px * height_px) + " pixels, more than " +
                  std::to_string(static_cast<long long>(kMaxImagePixels)));
  }
}

void checkMessageImageSize(double width_px, double height_px, const std::string& where) {
  try {
    checkImageSize(width_px, height_px, where);
  } catch (const IoError& e) {
    throw InvalidInputError(e.what());
  }
}

void checkCameraMatrix(const CameraModel& camera, const std::string& where) {
  const bool finite = std::isfinite(camera.fx) && std::isfinite(camera.fy) && std::isfinite(camera.cx) &&
                      std::isfinite(camera.cy);
  if (!finite) throw IoError(where + ": camera matrix not finite");
  if (!(camera.fx > 0.0 && camera.fy > 0.0)) throw IoError(where + ": focal length not positive");
}

void checkDistortion(const CameraModel& camera, const std::string& where) {
  for (const double d : {camera.k1, camera.k2, camera.p1, camera.p2, camera.k3}) {
    if (!(std::abs(d) <= kMaxDistortionCoefficient)) {
      throw IoError(where + ": distortion coefficient " + std::to_string(d) + " not finite or larger than " +
                    std::to_string(kMaxDistortionCoefficient));
    }
  }
}

void checkRotation(const Eigen::Matrix3d& R, const std::string& where, double tolerance) {
  if (!R.allFinite()) throw IoError(where + ": rotation not finite");
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= tolerance) || !(R.determinant() > 0.0)) throw IoError(where + ": not a rotation matrix");
}

void checkProjection(const Eigen::Matrix<double, 3, 4>& P, const std::string& where) {
  if (!P.allFinite()) throw IoError(where + ": projection matrix not finite");
  if (!(P(0, 0) > 0.0 && P(1, 1) > 0.0)) throw IoError(where + ": projection focal length not positive");
}

}  // namespace oneshot_calib::core
