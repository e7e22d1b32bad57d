#include "oneshot_calib/simulation/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Projects X and checks that the pixel back-projects to X's ray, i.e. that X is
/// in front of the camera and not beyond the fold of the polynomial distortion.
bool projectUnfolded(const CameraModel& camera, const Eigen::Vector3d& X_cam_m, Eigen::Vector2d* uv_px) {
  Eigen::Vector3d ray;
  return camera.project(X_cam_m, uv_px) && camera.backProject(*uv_px, &ray) &&
         (ray.head<2>() - X_cam_m.head<2>() / X_cam_m.z()).norm() < 1e-9;
}

}  // namespace

std::vector<Eigen::Vector3d> BoardTarget::cornersBoard() const {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(static_cast<size_t>(cornerCount()));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) corners.emplace_back(c * square_m, r * square_m, 0.0);
  return corners;
}

std::vector<Eigen::Vector3d> BoardTarget::outlineBoard(int points_per_side) const {
  const double x0 = -(1.0 + margin_squares) * square_m, x1 = (cols + margin_squares) * square_m;
  const double y0 = -(1.0 + margin_squares) * square_m, y1 = (rows + margin_squares) * square_m;
  const Eigen::Vector3d vertices[4] = {{x0, y0, 0.0}, {x1, y0, 0.0}, {x1, y1, 0.0}, {x0, y1, 0.0}};
  std::vector<Eigen::Vector3d> outline;
  outline.reserve(static_cast<size_t>(4 * points_per_side));
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector3d& a = vertices[side];
    const Eigen::Vector3d& b = vertices[(side + 1) % 4];
    for (int i = 0; i < points_per_side; ++i)
      outline.push_back(a + (b - a) * (static_cast<double>(i) / points_per_side));
  }
  return outline;
}

const CameraModel& rigCamera(const StereoRig& rig, CameraId camera) {
  if (camera == CameraId::kLeft) return rig.left;
  if (camera == CameraId::kRight) return rig.right;
  throw InvalidInputError(std::string("a stereo rig has no camera ") + std::to_string(static_cast<int>(camera)));
}

Eigen::Isometry3d T_cam_cam0(const StereoRig& rig, CameraId camera) {
  rigCamera(rig, camera);  // validates the index
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (camera == CameraId::kRight) {
    T.linear() = rig.R_right_left;
    T.translation() = rig.t_right_left_m;
  }
  return T;
}

Eigen::Isometry3d T_cam_board(const StereoRig& rig, const BoardTarget& board, CameraId camera) {
  return T_cam_cam0(rig, camera) * board.T_cam0_board;
}

ProjectedCorner projectPoint(const CameraModel& camera, const Eigen::Vector3d& X_cam_m) {
  ProjectedCorner p;
  if (X_cam_m.z() <= 0.0) {
    p.uv_px.setConstant(std::numeric_limits<double>::quiet_NaN());
    return p;
  }
  p.in_image = projectUnfolded(camera, X_cam_m, &p.uv_px) && camera.inImage(p.uv_px);
  return p;
}

std::vector<ProjectedCorner> projectCorners(const StereoRig& rig, const BoardTarget& board,
                                            CameraId camera) {
  const CameraModel& model = rigCamera(rig, camera);
  const Eigen::Isometry3d T = T_cam_board(rig, board, camera);
  std::vector<ProjectedCorner> projected;
  projected.reserve(static_cast<size_t>(board.cornerCount()));
  for (const Eigen::Vector3d& X : board.cornersBoard()) projected.push_back(projectPoint(model, T * X));
  return projected;
}

bool projectedOutlineBox(const StereoRig& rig, const BoardTarget& board, CameraId camera,
                         cv::Rect2d* box_px) {
  const CameraModel& model = rigCamera(rig, camera);
  const Eigen::Isometry3d T = T_cam_board(rig, board, camera);
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  for (const Eigen::Vector3d& X : board.outlineBoard(32)) {
    Eigen::Vector2d uv;
    if (!projectUnfolded(model, T * X, &uv)) return false;
    u0 = std::min(u0, uv.x());
    v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x());
    v1 = std::max(v1, uv.y());
  }
  *box_px = cv::Rect2d(u0, v0, u1 - u0, v1 - v0);
  return true;
}

double meanSquareSizePx(const StereoRig& rig, const BoardTarget& board, CameraId camera) {
  const std::vector<ProjectedCorner> corners = projectCorners(rig, board, camera);
  double sum = 0.0;
  int count = 0;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const Eigen::Vector2d& p = corners[static_cast<size_t>(r * board.cols + c)].uv_px;
      if (c + 1 < board.cols) {
        sum += (corners[static_cast<size_t>(r * board.cols + c + 1)].uv_px - p).norm();
        ++count;
      }
      if (r + 1 < board.rows) {
        sum += (corners[static_cast<size_t>((r + 1) * board.cols + c)].uv_px - p).norm();
        ++count;
      }
    }
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace oneshot_calib::core
