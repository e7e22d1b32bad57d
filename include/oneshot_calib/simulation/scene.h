#pragma once
/// A synthetic stereo scene: a stereo rig looking at planar checkerboards, with the
/// exact forward projection of every inner corner (the ground truth).
///
/// Board frame: origin at the top-left inner corner, x along the columns, y along
/// the rows, z into the board (away from a camera that sees its front), board plane
/// z = 0. Inner corner (row r, col c) sits at (c * square_m, r * square_m, 0). The
/// checker area spans (cols + 1) x (rows + 1) squares, from -square_m to
/// cols * square_m in x and -square_m to rows * square_m in y; its top-left outer
/// square is black. A white margin of margin_squares squares surrounds it.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "oneshot_calib/geometry/camera_id.h"
#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::core {

/// One planar checkerboard in the scene.
struct BoardTarget {
  int rows = 7;                 ///< inner corners along the board's y axis
  int cols = 5;                 ///< inner corners along the board's x axis
  double square_m = 0.06;       ///< side of one square [m]
  double margin_squares = 1.0;  ///< white margin around the checker area [squares], 0 = none
  Eigen::Isometry3d T_cam0_board = Eigen::Isometry3d::Identity();  ///< board -> left camera

  int cornerCount() const { return rows * cols; }
  /// Inner corners in the board frame [m], row-major (index r * cols + c).
  std::vector<Eigen::Vector3d> cornersBoard() const;
  /// The board's outer outline including the margin, in the board frame [m]:
  /// points_per_side points on each of the four sides, clockwise from top-left.
  std::vector<Eigen::Vector3d> outlineBoard(int points_per_side) const;
};

/// A stereo rig and the boards it sees.
struct Scene {
  StereoRig rig;
  std::vector<BoardTarget> boards;
};

/// One inner corner projected into one camera.
struct ProjectedCorner {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  ///< exact projection [px]
  bool in_image = false;  ///< in front of the camera, in the valid field and inside the image
};

/// The camera of the rig (CameraId::kLeft or CameraId::kRight); throws
/// InvalidInputError for any other value.
const CameraModel& rigCamera(const StereoRig& rig, CameraId camera);
/// Maps left-camera coordinates to the given camera's: identity for the left camera,
/// X_right = R_right_left X_left + t_right_left for the right.
Eigen::Isometry3d T_cam_cam0(const StereoRig& rig, CameraId camera);
/// Board frame -> the given camera's frame.
Eigen::Isometry3d T_cam_board(const StereoRig& rig, const BoardTarget& board, CameraId camera);

/// Exact projection of a point given in a camera's frame [m]; in_image also
/// requires that the pixel back-projects to the same ray (a point far outside the
/// field of view whose polynomial distortion folds back into the image is not
/// visible).
ProjectedCorner projectPoint(const CameraModel& camera, const Eigen::Vector3d& X_cam_m);
/// Every inner corner of a board projected into a camera, row-major.
std::vector<ProjectedCorner> projectCorners(const StereoRig& rig, const BoardTarget& board,
                                            CameraId camera);

/// Pixel bounding box of the board's full outline (margin included) in a camera,
/// from 32 points per side. False if part of the outline is not in front of the
/// camera or folds back through the distortion (the box is then meaningless).
bool projectedOutlineBox(const StereoRig& rig, const BoardTarget& board, CameraId camera,
                         cv::Rect2d* box_px);
/// Mean distance between neighbouring inner corners in a camera [px].
double meanSquareSizePx(const StereoRig& rig, const BoardTarget& board, CameraId camera);

}  // namespace oneshot_calib::core
