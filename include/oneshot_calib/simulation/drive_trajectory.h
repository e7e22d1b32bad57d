#pragma once
/// A KITTI-like drive along the street's road path: the left camera's pose at 10 Hz,
/// driving in the right lane with a smooth speed profile (slower in turns, bounded
/// acceleration), following the terrain's slopes, with body pitch and roll from the
/// suspension (braking, cornering, small bumps). World frame: x east, y north, z up.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/simulation/road_path.h"
#include "oneshot_calib/simulation/terrain.h"

namespace oneshot_calib::core {

struct DriveOptions {
  double start_s_m = 0.0;             ///< arc length of the road path at frame 0 [m]
  double length_m = 1000.0;           ///< distance driven [m]; the path must be longer
  int max_frames = 0;                 ///< > 0: stop after this many frames
  double frame_period_s = 0.1;        ///< KITTI's 10 Hz [s]
  double min_speed_mps = 8.0;         ///< speed limits [m/s]
  double max_speed_mps = 14.0;
  double max_lateral_accel_mps2 = 2.5;  ///< sets the speed in turns [m/s^2]
  double max_accel_mps2 = 1.5;        ///< braking before and accelerating after turns [m/s^2]
  double lane_offset_m = 1.75;        ///< vehicle centre right of the road's centre line [m]
  double camera_height_m = 1.65;      ///< left camera above the ground (KITTI: 1.65) [m]
  double camera_left_m = 0.27;        ///< left camera left of the vehicle centre (half the baseline) [m]
  double roll_per_lateral_accel_deg = 0.4;  ///< body roll outwards in turns [deg per m/s^2]
  double pitch_per_accel_deg = 0.5;   ///< nose up accelerating, down braking [deg per m/s^2]
  double bump_deg = 0.15;             ///< amplitude of the suspension's pitch and roll bumps [deg]
  double bump_height_m = 0.01;        ///< amplitude of the suspension's vertical bumps [m]
  std::uint64_t seed = 1;             ///< phases of the bumps
};

/// One frame of the drive.
struct DriveFrame {
  double time_s = 0.0;      ///< since frame 0 [s]
  double s_m = 0.0;         ///< arc length of the road path [m]
  double speed_mps = 0.0;   ///< [m/s]
  Eigen::Isometry3d T_world_cam0 = Eigen::Isometry3d::Identity();  ///< left camera -> world
};

/// The drive's frames, frame k at k * frame_period_s, until length_m is driven or
/// max_frames reached. Throws InvalidInputError on bad options or a path too short.
std::vector<DriveFrame> makeDriveTrajectory(const RoadPath& path, const Terrain& terrain, const DriveOptions& options);

/// The right camera's pose from the left camera's: the exact inverse of the rig's map
/// X_right = R_right_left X_left + t_right_left_m (KITTI's 7-digit R_01 is orthonormal
/// only to about 1e-7, so the linear part is R_world_cam0 R_right_left^-1, not a rotation).
Eigen::Isometry3d T_world_cam1(const Eigen::Isometry3d& T_world_cam0, const StereoRig& rig);

/// KITTI odometry ground truth: the pose of the rectified left camera of frame k in the
/// rectified left camera frame of frame 0, T_0_k = R T_cam0(0)_world T_world_cam0(k) R^T
/// with R = R_rect_00 (X_rect = R_rect_00 X_cam0); line 0 is the identity.
PoseSequence rectifiedCameraPoses(const std::vector<DriveFrame>& frames, const Eigen::Matrix3d& R_rect_00);

}  // namespace oneshot_calib::core
