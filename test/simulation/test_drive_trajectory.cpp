// The synthetic drive: KITTI-like speeds, turns of 90 degrees and more, bounded
// accelerations, gentle pitch and roll, the road path's clearance from itself,
// determinism, and the KITTI ground-truth poses of the rectified left camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/drive_trajectory.h"

using namespace oneshot_calib::core;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct Drive {
  RoadPath path;
  Terrain terrain;
  std::vector<DriveFrame> frames;
};

Drive makeDrive(std::uint64_t seed, double length_m = 1000.0) {
  RoadPathOptions path_options;
  path_options.seed = seed;
  path_options.length_m = path_options.lead_in_m + length_m + 50.0;
  TerrainOptions terrain_options;
  terrain_options.seed = seed;
  DriveOptions drive;
  drive.seed = seed;
  drive.start_s_m = path_options.lead_in_m;
  drive.length_m = length_m;
  Drive d{makeRoadPath(path_options), Terrain(terrain_options), {}};
  d.frames = makeDriveTrajectory(d.path, d.terrain, drive);
  return d;
}

/// Heading of the camera's optical axis in the horizontal plane [rad].
double yaw(const DriveFrame& f) {
  const Eigen::Vector3d z = f.T_world_cam0.linear().col(2);
  return std::atan2(z.y(), z.x());
}

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

TEST(DriveTrajectory, SpeedsStayBetween8And14MetresPerSecondAndTheLengthIsDriven) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    const Drive d = makeDrive(seed);
    ASSERT_GT(d.frames.size(), 700u) << seed;
    for (size_t k = 1; k < d.frames.size(); ++k) {
      const double speed = (d.frames[k].T_world_cam0.translation() - d.frames[k - 1].T_world_cam0.translation()).norm() /
                           (d.frames[k].time_s - d.frames[k - 1].time_s);
      EXPECT_GT(speed, 7.8) << "seed " << seed << " frame " << k;
      EXPECT_LT(speed, 14.2) << "seed " << seed << " frame " << k;
      EXPECT_NEAR(d.frames[k].time_s, 0.1 * k, 1e-12);
    }
    EXPECT_NEAR(d.frames.back().s_m - d.frames.front().s_m, 1000.0, 15.0) << seed;
  }
}

TEST(DriveTrajectory, TurnsOf90DegreesAndMoreLeftAndRight) {
  int left = 0, right = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    const Drive d = makeDrive(seed);
    double total_deg = 0.0, largest_deg = 0.0;
    // Heading change over 8 s windows (the longest turn takes about 7 s).
    for (size_t k = 0; k + 80 < d.frames.size(); ++k) {
      double change = 0.0;
      for (size_t j = k; j < k + 80; ++j) change += wrapAngle(yaw(d.frames[j + 1]) - yaw(d.frames[j]));
      largest_deg = std::max(largest_deg, std::abs(change) * kRadToDeg);
      if (change * kRadToDeg > 85.0) ++left;
      if (change * kRadToDeg < -85.0) ++right;
    }
    for (size_t k = 1; k < d.frames.size(); ++k) total_deg += std::abs(wrapAngle(yaw(d.frames[k]) - yaw(d.frames[k - 1]))) * kRadToDeg;
    EXPECT_GT(largest_deg, 88.0) << seed;
    EXPECT_GT(total_deg, 270.0) << seed;  // several turns per kilometre
  }
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
}

TEST(DriveTrajectory, AccelerationsYawRatesPitchAndRollAreBounded) {
  const Drive d = makeDrive(1);
  for (size_t k = 1; k + 1 < d.frames.size(); ++k) {
    const Eigen::Vector3d a = (d.frames[k + 1].T_world_cam0.translation() - 2.0 * d.frames[k].T_world_cam0.translation() +
                               d.frames[k - 1].T_world_cam0.translation()) / 0.01;
    EXPECT_LT(a.norm(), 4.0) << "frame " << k;  // lateral 2.5 and longitudinal 1.5 m/s^2 at most, plus the bumps
    const double yaw_rate_deg = std::abs(wrapAngle(yaw(d.frames[k + 1]) - yaw(d.frames[k]))) * kRadToDeg / 0.1;
    EXPECT_LT(yaw_rate_deg, 35.0) << "frame " << k;
    // Camera x right, y down: pitch and roll from the axes' vertical components.
    const Eigen::Matrix3d R = d.frames[k].T_world_cam0.linear();
    EXPECT_LT(std::abs(std::asin(R(2, 2))) * kRadToDeg, 6.0) << "pitch at frame " << k;
    EXPECT_LT(std::abs(std::asin(R(2, 0))) * kRadToDeg, 5.0) << "roll at frame " << k;
    // Rotation between frames: smooth, below 4 degrees per frame.
    const Eigen::AngleAxisd step(d.frames[k].T_world_cam0.linear().transpose() * d.frames[k + 1].T_world_cam0.linear());
    EXPECT_LT(step.angle() * kRadToDeg, 4.0) << "frame " << k;
  }
}

TEST(DriveTrajectory, SlopesAndSuspensionMoveTheCameraUpDownPitchAndRoll) {
  const Drive d = makeDrive(1);
  double z_lo = 1e9, z_hi = -1e9, pitch_lo = 1e9, pitch_hi = -1e9, roll_lo = 1e9, roll_hi = -1e9;
  for (const DriveFrame& f : d.frames) {
    const Eigen::Matrix3d R = f.T_world_cam0.linear();
    z_lo = std::min(z_lo, f.T_world_cam0.translation().z());
    z_hi = std::max(z_hi, f.T_world_cam0.translation().z());
    pitch_lo = std::min(pitch_lo, std::asin(R(2, 2)) * kRadToDeg);
    pitch_hi = std::max(pitch_hi, std::asin(R(2, 2)) * kRadToDeg);
    roll_lo = std::min(roll_lo, std::asin(R(2, 0)) * kRadToDeg);
    roll_hi = std::max(roll_hi, std::asin(R(2, 0)) * kRadToDeg);
    const Eigen::Vector2d xy = f.T_world_cam0.translation().head<2>();
    EXPECT_NEAR(f.T_world_cam0.translation().z() - d.terrain.height_m(xy), 1.65, 0.05);
  }
  EXPECT_GT(z_hi - z_lo, 1.0);
  EXPECT_GT(pitch_hi - pitch_lo, 1.0);
  EXPECT_GT(roll_hi - roll_lo, 0.5);
}

TEST(DriveTrajectory, TheRoadKeepsItsDistanceFromItselfAndItsCurvatureIsContinuous) {
  for (const std::uint64_t seed : {1, 2, 3, 4}) {
    RoadPathOptions o;
    o.seed = seed;
    const RoadPath path = makeRoadPath(o);
    const std::vector<RoadSample>& s = path.samples();
    ASSERT_GE(path.length_m(), o.length_m);
    int close = 0;
    for (size_t i = 0; i < s.size(); i += 20)
      for (size_t j = 0; j < i; j += 20)
        if ((s[i].xy_m - s[j].xy_m).norm() < std::min(0.9 * o.min_self_distance_m, 0.45 * (s[i].s_m - s[j].s_m))) ++close;
    EXPECT_EQ(close, 0) << "seed " << seed;
    for (size_t i = 1; i < s.size(); ++i)
      EXPECT_LT(std::abs(s[i].curvature_per_m - s[i - 1].curvature_per_m), 0.005) << "seed " << seed << " sample " << i;
  }
}

TEST(DriveTrajectory, TheSameSeedGivesTheSameDriveAndAnotherSeedAnother) {
  const Drive a = makeDrive(5, 200.0), b = makeDrive(5, 200.0), c = makeDrive(6, 200.0);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t k = 0; k < a.frames.size(); ++k)
    EXPECT_EQ(a.frames[k].T_world_cam0.matrix(), b.frames[k].T_world_cam0.matrix());
  EXPECT_GT((a.frames.back().T_world_cam0.translation() - c.frames.back().T_world_cam0.translation()).norm(), 1.0);
}

TEST(DriveTrajectory, RectifiedPosesAreKittisGroundTruthOfTheRectifiedLeftCamera) {
  const Drive d = makeDrive(1, 100.0);
  const Eigen::Matrix3d R_rect = Eigen::AngleAxisd(0.01, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const PoseSequence poses = rectifiedCameraPoses(d.frames, R_rect);
  ASSERT_EQ(poses.size(), d.frames.size());
  EXPECT_EQ(poses.front(), Eigen::Matrix4d::Identity());
  // A world point in the rectified frames of frame 0 and frame k: X_r0 = T_0_k X_rk.
  const Eigen::Vector3d X_world(12.0, -3.0, 4.0);
  const Eigen::Vector3d X_r0 = R_rect * (d.frames[0].T_world_cam0.inverse() * X_world);
  for (size_t k = 0; k < d.frames.size(); k += 17) {
    const Eigen::Vector3d X_rk = R_rect * (d.frames[k].T_world_cam0.inverse() * X_world);
    EXPECT_LT((poses[k].topLeftCorner<3, 3>() * X_rk + poses[k].topRightCorner<3, 1>() - X_r0).norm(), 1e-9);
    EXPECT_LT((poses[k].topLeftCorner<3, 3>().transpose() * poses[k].topLeftCorner<3, 3>() -
               Eigen::Matrix3d::Identity()).norm(), 1e-12);
  }
  // The rectified camera moves forward along its own z axis.
  EXPECT_GT(poses.back()(2, 3), 50.0);
}

TEST(DriveTrajectory, RejectsBadOptionsAndTooShortPaths) {
  const Drive d = makeDrive(1, 100.0);
  DriveOptions o;
  o.length_m = 5000.0;
  EXPECT_THROW(makeDriveTrajectory(d.path, d.terrain, o), InvalidInputError);
  o.length_m = 50.0;
  o.min_speed_mps = 20.0;
  EXPECT_THROW(makeDriveTrajectory(d.path, d.terrain, o), InvalidInputError);
  RoadPathOptions p;
  p.min_radius_m = -1.0;
  EXPECT_THROW(makeRoadPath(p), InvalidInputError);
}

}  // namespace
