// The built-in odometry, front end and back end, on a short drive rendered through the
// street world (simulation/street_renderer.h, as synth_drive renders it but in memory and
// with one sample a pixel): under the drive's true calibration the end point stays
// close to the truth; with the left camera's cx mis-set (the raw images rectified and
// the motion estimated under that calibration) it drifts clearly more. 60 frames are
// too short for the KITTI metric's 100 m segments, so the error is the end point's:
// translation error of T_0_end over the path length, and its rotation angle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/odometry_front_end.h"
#include "oneshot_calib/simulation/drive_trajectory.h"
#include "oneshot_calib/simulation/street_renderer.h"
#include "oneshot_calib/simulation/street_world.h"

namespace oneshot_calib::core {
namespace {

/// The bounds were set on seeds 1 and 2 (end point 0.098 % and 0.136 %, 0.052 and 0.075 deg);
/// this seed is the reported one (0.199 %, 0.078 deg; seed 4: 0.110 %, 0.044 deg).
constexpr std::uint64_t kSeed = 3;
constexpr int kFrames = 40;
constexpr double kCxErrorPx = -6.0;  // the mis-set left cx
constexpr double kMaxTranslationPercent = 0.5, kMaxRotationDeg = 0.2;  // the bounds under the true calibration

/// The raw views of a short drive of the KITTI 2011_09_26 rig, and its truth.
struct RenderedDrive {
  StereoCalibration calibration;  ///< the true rig and its rectification
  std::vector<cv::Mat> left, right;
  PoseSequence truth;  ///< T_0_k of the left camera rectified with `calibration`
  double length_m = 0.0;
};

RenderedDrive renderDrive() {
  RenderedDrive drive;
  drive.calibration.rig = StereoRig::kitti_2011_09_26();
  drive.calibration.rectification = computeRectification(drive.calibration.rig);
  StreetWorldOptions world_options;
  world_options.seed = kSeed;
  DriveOptions drive_options;
  drive_options.seed = kSeed;
  drive_options.max_frames = kFrames;
  drive_options.length_m = 14.0 * 0.1 * kFrames;  // at most 14 m/s
  drive_options.start_s_m = world_options.path.lead_in_m;
  // The world ends 150 m (the renderer's max_distance_m) after the last frame.
  world_options.path.length_m = world_options.path.lead_in_m + drive_options.length_m + 150.0;
  const StreetWorld world = makeStreetWorld(world_options);
  const std::vector<DriveFrame> frames = makeDriveTrajectory(world.path, world.terrain, drive_options);
  StreetRenderOptions render;
  render.seed = kSeed;
  render.supersampling = 1;
  const StreetRenderer left(drive.calibration.rig.left, render), right(drive.calibration.rig.right, render);
  for (size_t k = 0; k < frames.size(); ++k) {
    drive.left.push_back(left.render(world, frames[k].T_world_cam0, 2 * k));
    drive.right.push_back(right.render(world, T_world_cam1(frames[k].T_world_cam0, drive.calibration.rig), 2 * k + 1));
  }
  drive.truth = rectifiedCameraPoses(frames, drive.calibration.rectification.R_rect_00);
  drive.length_m = frames.back().s_m - frames.front().s_m;
  return drive;
}

const RenderedDrive& drive() {
  static const RenderedDrive rendered = renderDrive();
  return rendered;
}

/// A full run under `calibration`: the raw images rectified with it, the front end, the
/// back end.
OdometryResult runOdometry(const RenderedDrive& drive, const StereoCalibration& calibration) {
  const StereoRectifier rectifier(calibration);
  OdometryFrontEnd front_end;
  TrackSet tracks;
  tracks.size_rect_px = calibration.rectification.size_rect_px;
  tracks.P_rect_00 = calibration.rectification.P_rect_00;
  tracks.P_rect_01 = calibration.rectification.P_rect_01;
  cv::Mat left_rect, right_rect;
  for (size_t k = 0; k < drive.left.size(); ++k) {
    rectifier.rectify(drive.left[k], drive.right[k], &left_rect, &right_rect);
    tracks.frames.push_back(front_end.process(left_rect, right_rect));
  }
  return OdometryBackEnd().run(tracks);
}

/// The end point's error against the truth.
struct EndPointError {
  double translation_percent = 0.0;  ///< |t of inv(P_end) G_end| / path length [%]
  double rotation_deg = 0.0;         ///< rotation angle of inv(P_end) G_end [deg]
};

EndPointError endPointError(const RenderedDrive& drive, const OdometryResult& result) {
  const Eigen::Matrix4d error = result.poses.back().inverse() * drive.truth.back();
  const Eigen::AngleAxisd rotation(Eigen::Matrix3d(error.block<3, 3>(0, 0)));
  return {100.0 * error.block<3, 1>(0, 3).norm() / drive.length_m, rotation.angle() * 180.0 / M_PI};
}

/// The run under the true calibration (both tests use it).
const OdometryResult& trueRun() {
  static const OdometryResult result = runOdometry(drive(), drive().calibration);
  return result;
}

TEST(OdometryOnRenderedDrive, StaysCloseToTheTruthUnderTheTrueCalibration) {
  ASSERT_EQ(drive().truth.size(), static_cast<size_t>(kFrames));
  ASSERT_GT(drive().length_m, 30.0);
  const OdometryResult& result = trueRun();
  ASSERT_EQ(result.poses.size(), drive().truth.size());
  EXPECT_EQ(result.failed_frames, 0);
  for (size_t k = 1; k < result.inliers.size(); ++k) EXPECT_GT(result.inliers[k], 50) << "frame " << k;
  const EndPointError error = endPointError(drive(), result);
  // Bounds about 3x the tuning seeds' worst: a margin for changes to the odometry's
  // accuracy (set on the code of December 2026).
  EXPECT_LT(error.translation_percent, kMaxTranslationPercent);
  EXPECT_LT(error.rotation_deg, kMaxRotationDeg);
  std::printf("true calibration: end point %.3f %% of %.1f m, %.3f deg\n", error.translation_percent,
              drive().length_m, error.rotation_deg);
}

TEST(OdometryOnRenderedDrive, DriftsClearlyMoreUnderAMisSetPrincipalPoint) {
  const EndPointError good = endPointError(drive(), trueRun());
  StereoCalibration wrong = drive().calibration;
  wrong.rig.left.cx += kCxErrorPx;
  wrong.rectification = computeRectification(wrong.rig);
  const EndPointError bad = endPointError(drive(), runOdometry(drive(), wrong));
  std::printf("left cx %+.0f px: end point %.3f %%, %.3f deg (true calibration %.3f %%, %.3f deg)\n", kCxErrorPx,
              bad.translation_percent, bad.rotation_deg, good.translation_percent, good.rotation_deg);
  // The mis-set run fails the bound the true calibration meets, by far: 6 px of
  // disparity bias scale the depths (seeds 1 to 4: 23.6 to 24.4 %, 1.9 to 2.4 deg).
  EXPECT_GT(bad.translation_percent, 10.0 * kMaxTranslationPercent);
  EXPECT_GT(bad.translation_percent, 10.0 * good.translation_percent);
  EXPECT_GT(bad.rotation_deg, kMaxRotationDeg);
}

}  // namespace
}  // namespace oneshot_calib::core
