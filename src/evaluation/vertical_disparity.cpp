#include "oneshot_calib/evaluation/vertical_disparity.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

void checkRawSize(const CameraModel& truth, const RectifiedCamera& camera, const char* name) {
  if (camera.rawSize() != cv::Size(truth.width_px, truth.height_px)) {
    throw InvalidInputError(std::string("the ") + name + " calibration is for " +
                            std::to_string(camera.rawSize().width) + "x" + std::to_string(camera.rawSize().height) +
                            " px images, the scene's camera is " + std::to_string(truth.width_px) + "x" +
                            std::to_string(truth.height_px) + " px");
  }
}

}  // namespace

VerticalDisparity measureVerticalDisparity(const GroundTruth& truth, const RectifiedCamera& left,
                                           const RectifiedCamera& right) {
  checkRawSize(truth.scene.rig.left, left, "left");
  checkRawSize(truth.scene.rig.right, right, "right");
  VerticalDisparity result;
  double sum_px = 0.0, sum_sq_px2 = 0.0;
  for (const auto& board : truth.corners) {
    const std::vector<ProjectedCorner>& in_left = board[cameraIndex(CameraId::kLeft)];
    const std::vector<ProjectedCorner>& in_right = board[cameraIndex(CameraId::kRight)];
    for (std::size_t i = 0; i < in_left.size() && i < in_right.size(); ++i) {
      if (!in_left[i].in_image || !in_right[i].in_image) continue;
      Eigen::Vector2d left_rect_px, right_rect_px;
      if (!left.rawToRectified(in_left[i].uv_px, &left_rect_px) ||
          !right.rawToRectified(in_right[i].uv_px, &right_rect_px)) {
        continue;
      }
      const double dv_px = left_rect_px.y() - right_rect_px.y();
      sum_px += dv_px;
      sum_sq_px2 += dv_px * dv_px;
      result.max_abs_px = std::max(result.max_abs_px, std::abs(dv_px));
      ++result.corners;
    }
  }
  if (result.corners == 0) throw InvalidInputError("no true corner lies in both images");
  result.mean_px = sum_px / result.corners;
  result.rms_px = std::sqrt(sum_sq_px2 / result.corners);
  return result;
}

}  // namespace oneshot_calib::core
