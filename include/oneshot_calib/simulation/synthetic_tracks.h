#pragma once
/// Synthetic odometry input with exact truth: random 3D points along a street (two
/// walls and the road) and a known trajectory, projected through a rectified stereo
/// camera with Gaussian noise and a share of outliers, as the front end's track set.
/// For back-end tests and benchmarks without images.
#include <cstdint>

#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

struct SyntheticTrackOptions {
  int frames = 200;                      ///< frames of the drive
  double step_m = 1.0;                   ///< distance between frames [m] (10 m/s at 10 Hz)
  double yaw_rate_rad = 0.01;            ///< amplitude of the heading change per frame [rad]
  double yaw_period_frames = 120.0;      ///< period of the heading's sine [frames]
  double points_per_m = 6.0;             ///< points per metre of street
  double max_depth_m = 60.0;             ///< points further away are not seen [m]
  double noise_px = 0.2;                 ///< standard deviation of every coordinate [px]
  double outlier_fraction = 0.05;        ///< observations moved 3..20 px in both images
  std::uint64_t seed = 1;
};

struct SyntheticTracks {
  TrackSet tracks;          ///< in the rectification of the calibration given
  PoseSequence truth;       ///< T_0_k of that rectified left camera
};

/// Throws InvalidInputError when the calibration's rectification is no rectified pair.
SyntheticTracks makeSyntheticTracks(const StereoCalibration& calibration, const SyntheticTrackOptions& options = {});

}  // namespace oneshot_calib::core
