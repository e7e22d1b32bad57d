// The back end's sliding-window refinement (odometry/sliding_window_refiner.h) on
// synthetic tracks (simulation/synthetic_tracks.h, fixed seeds): closer to the truth
// than frame-to-frame alone on noisy tracks, repeatable, and the oldest pose of the
// window held where the frame-to-frame motion put it.
#include "oneshot_calib/odometry/sliding_window_refiner.h"

#include <gtest/gtest.h>

#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/odometry_metric.h"
#include "oneshot_calib/simulation/synthetic_tracks.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

OdometryBackEndOptions withWindow(int frames) {
  OdometryBackEndOptions options;
  options.window_frames = frames;
  return options;
}

/// A noisy drive: 0.5 px on every coordinate, 5 % outliers; 120 m (segments of 100 m).
SyntheticTracks noisyDrive(std::uint64_t seed, int frames = 120) {
  SyntheticTrackOptions options;
  options.frames = frames;
  options.noise_px = 0.5;
  options.seed = seed;
  return makeSyntheticTracks(test::kittiRigCalibration(), options);
}

TEST(SlidingWindowRefiner, ReducesTheErrorOfNoisyTracks) {
  for (const std::uint64_t seed : {3u, 4u}) {
    const SyntheticTracks drive = noisyDrive(seed);
    const MeanError frame_to_frame = meanError(sequenceErrors(drive.truth, OdometryBackEnd().run(drive.tracks).poses));
    const OdometryResult windowed = OdometryBackEnd(withWindow(5)).run(drive.tracks);
    ASSERT_EQ(windowed.poses.size(), drive.truth.size());
    EXPECT_EQ(windowed.failed_frames, 0);
    const MeanError window = meanError(sequenceErrors(drive.truth, windowed.poses));
    ASSERT_GT(window.segments, 0);
    EXPECT_LT(window.t_err_percent(), 0.8 * frame_to_frame.t_err_percent()) << "seed " << seed;
    EXPECT_LT(window.r_err_deg_per_100m(), frame_to_frame.r_err_deg_per_100m()) << "seed " << seed;
  }
}

TEST(SlidingWindowRefiner, IsRepeatable) {
  const SyntheticTracks drive = noisyDrive(3, 30);
  const OdometryBackEnd back_end(withWindow(4));
  EXPECT_EQ(back_end.run(drive.tracks).poses, back_end.run(drive.tracks).poses);
}

TEST(SlidingWindowRefiner, HoldsTheOldestPoseAndMovesTheOthers) {
  const SyntheticTracks drive = noisyDrive(3, 5);
  const RectifiedStereoCamera camera = RectifiedStereoCamera::fromTracks(drive.tracks);
  SlidingWindowRefiner window(camera, withWindow(3));
  // Poses off the truth by 0.2 m (frames 1, 2): the window pulls them back; frame 0 stays.
  Eigen::Isometry3d off = Eigen::Isometry3d::Identity();
  off.translation() = Eigen::Vector3d(0.2, 0.0, 0.0);
  const Eigen::Isometry3d T_0_0(drive.truth[0]);
  window.add(drive.tracks.frames[0], T_0_0);
  window.add(drive.tracks.frames[1], Eigen::Isometry3d(drive.truth[1]) * off);
  const std::deque<Eigen::Isometry3d>& poses =
      window.add(drive.tracks.frames[2], Eigen::Isometry3d(drive.truth[2]) * off);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_TRUE(poses[0].isApprox(T_0_0));
  for (size_t j = 1; j < 3; ++j) {
    const double error_m = (poses[j].translation() - drive.truth[j].block<3, 1>(0, 3)).norm();
    EXPECT_LT(error_m, 0.02) << "frame " << j;
  }
  // The window is full: the next frame pushes frame 0 out and frame 1 is held.
  const Eigen::Isometry3d T_0_1 = poses[1];
  const std::deque<Eigen::Isometry3d>& next = window.add(drive.tracks.frames[3], Eigen::Isometry3d(drive.truth[3]));
  ASSERT_EQ(next.size(), 3u);
  EXPECT_TRUE(next[0].isApprox(T_0_1));
}

}  // namespace
}  // namespace oneshot_calib::core
