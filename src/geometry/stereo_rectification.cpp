#include "oneshot_calib/geometry/stereo_rectification.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

StereoRectification computeRectification(const StereoRig& rig, const RectificationOptions& options) {
  const cv::Size raw_size(rig.left.width_px, rig.left.height_px);
  if (raw_size.area() <= 0 || raw_size != cv::Size(rig.right.width_px, rig.right.height_px)) {
    throw InvalidInputError("rectification: both cameras need the same, non-empty image size");
  }
  if (options.size_rect_px.area() <= 0) throw InvalidInputError("rectification: empty rectified size");
  if (!(rig.t_right_left_m.x() < 0.0) || std::abs(rig.t_right_left_m.x()) < std::abs(rig.t_right_left_m.y())) {
    throw InvalidInputError(
        "rectification: camera 01 must sit to the right of camera 00 (t_right_left x < 0, horizontal rig)");
  }
  cv::Mat R_right_left, t_right_left_m, R_rect_00, R_rect_01, P_rect_00, P_rect_01, Q;
  cv::eigen2cv(rig.R_right_left, R_right_left);
  cv::eigen2cv(rig.t_right_left_m, t_right_left_m);
  cv::stereoRectify(rig.left.K(), rig.left.D(), rig.right.K(), rig.right.D(), raw_size, R_right_left, t_right_left_m,
                    R_rect_00, R_rect_01, P_rect_00, P_rect_01, Q, cv::CALIB_ZERO_DISPARITY, options.alpha,
                    options.size_rect_px);
  StereoRectification rectification;
  rectification.size_rect_px = options.size_rect_px;
  cv::cv2eigen(R_rect_00, rectification.R_rect_00);
  cv::cv2eigen(R_rect_01, rectification.R_rect_01);
  cv::cv2eigen(P_rect_00, rectification.P_rect_00);
  cv::cv2eigen(P_rect_01, rectification.P_rect_01);
  return rectification;
}

}  // namespace oneshot_calib::core
