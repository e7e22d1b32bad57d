// The odometry back end on synthetic tracks (simulation/synthetic_tracks.h): close to the
// truth under the true calibration, clearly worse under a mis-set one, and the same
// under a track conversion to the calibration the tracks were made with.
#include "oneshot_calib/odometry/odometry_back_end.h"

#include <gtest/gtest.h>

#include <random>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/odometry_metric.h"
#include "oneshot_calib/odometry/track_converter.h"
#include "oneshot_calib/simulation/synthetic_tracks.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

MeanError errorOf(const PoseSequence& truth, const OdometryResult& result) {
  return meanError(sequenceErrors(truth, result.poses));
}

/// The true calibration with the left camera's cx moved; its own rectification.
StereoCalibration withLeftCx(const StereoCalibration& truth, double delta_px) {
  StereoCalibration candidate = truth;
  candidate.rig.left.cx += delta_px;
  candidate.rectification = computeRectification(candidate.rig);
  return candidate;
}

TEST(OdometryBackEnd, FollowsTheTruthUnderTheTrueCalibration) {
  const StereoCalibration truth = test::kittiRigCalibration();
  const SyntheticTracks drive = makeSyntheticTracks(truth);
  const OdometryResult result = OdometryBackEnd().run(drive.tracks);
  ASSERT_EQ(result.poses.size(), drive.truth.size());
  EXPECT_EQ(result.failed_frames, 0);
  const MeanError error = errorOf(drive.truth, result);
  ASSERT_GT(error.segments, 0);
  EXPECT_LT(error.t_err_percent(), 0.5);
  EXPECT_LT(error.r_err_deg_per_100m(), 0.15);
  for (const int inliers : result.inliers) EXPECT_GT(inliers, 100);
}

TEST(OdometryBackEnd, DegradesUnderAMisSetPrincipalPoint) {
  const StereoCalibration truth = test::kittiRigCalibration();
  const SyntheticTracks drive = makeSyntheticTracks(truth);
  const MeanError good = errorOf(drive.truth, OdometryBackEnd().run(drive.tracks));
  const TrackSet wrong = TrackConverter(truth, withLeftCx(truth, -6.0)).convert(drive.tracks);
  const MeanError bad = errorOf(drive.truth, OdometryBackEnd().run(wrong));
  EXPECT_GT(bad.t_err_percent(), 3.0 * good.t_err_percent());
  EXPECT_GT(bad.t_err_percent(), 0.5);
}

TEST(OdometryBackEnd, KeepsItsInliersUnderAMisSetVerticalPrincipalPoint) {
  // Left cy +4 px leaves the converted rows ~4 px apart: a vertical disparity no motion
  // explains. The points are kept (rows compared with their mean) and the error grows.
  const StereoCalibration truth = test::kittiRigCalibration();
  const SyntheticTracks drive = makeSyntheticTracks(truth);
  StereoCalibration candidate = truth;
  candidate.rig.left.cy += 4.0;
  candidate.rectification = computeRectification(candidate.rig);
  const TrackSet converted = TrackConverter(truth, candidate).convert(drive.tracks);
  double vertical_disparity_px = 0.0;
  for (const StereoObservation& o : converted.frames[0]) vertical_disparity_px += o.v_left_px - o.v_right_px;
  EXPECT_LT(vertical_disparity_px / converted.frames[0].size(), -3.0);
  const OdometryResult result = OdometryBackEnd().run(converted);
  EXPECT_EQ(result.failed_frames, 0);
  for (const int inliers : result.inliers) EXPECT_GT(inliers, 100);
  const MeanError good = errorOf(drive.truth, OdometryBackEnd().run(drive.tracks));
  const MeanError bad = errorOf(drive.truth, result);
  EXPECT_GT(bad.t_err_percent(), 3.0 * good.t_err_percent());
  EXPECT_GT(bad.r_err_deg_per_100m(), 3.0 * good.r_err_deg_per_100m());
}

TEST(OdometryBackEnd, MovesLittleUnderATinyChangeOfItsInput) {
  // Every coordinate moved by up to 2e-3 px (a conversion's rounding): the errors stay
  // within 2 % of the unchanged run's (a refinement on a thresholded inlier set moved
  // r_err by ~20 % on a rendered drive).
  const StereoCalibration truth = test::kittiRigCalibration();
  const SyntheticTracks drive = makeSyntheticTracks(truth);
  TrackSet nudged = drive.tracks;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> nudge(-2e-3f, 2e-3f);
  for (TrackedFrame& frame : nudged.frames) {
    for (StereoObservation& o : frame) {
      o.u_left_px += nudge(rng);
      o.v_left_px += nudge(rng);
      o.u_right_px += nudge(rng);
      o.v_right_px += nudge(rng);
    }
  }
  const MeanError before = errorOf(drive.truth, OdometryBackEnd().run(drive.tracks));
  const MeanError after = errorOf(drive.truth, OdometryBackEnd().run(nudged));
  EXPECT_NEAR(after.t_err_percent(), before.t_err_percent(), 0.02 * before.t_err_percent());
  EXPECT_NEAR(after.r_err_deg_per_100m(), before.r_err_deg_per_100m(), 0.02 * before.r_err_deg_per_100m());
}

TEST(OdometryBackEnd, ConversionToTheReferenceItselfChangesNothing) {
  const StereoCalibration truth = test::kittiRigCalibration();
  SyntheticTrackOptions options;
  options.frames = 60;
  const SyntheticTracks drive = makeSyntheticTracks(truth, options);
  const TrackSet same = TrackConverter(truth, truth).convert(drive.tracks);
  ASSERT_EQ(same.frames.size(), drive.tracks.frames.size());
  for (size_t k = 0; k < same.frames.size(); ++k) {
    ASSERT_EQ(same.frames[k].size(), drive.tracks.frames[k].size());
    for (size_t i = 0; i < same.frames[k].size(); ++i) {
      EXPECT_NEAR(same.frames[k][i].u_left_px, drive.tracks.frames[k][i].u_left_px, 1e-3);
      EXPECT_NEAR(same.frames[k][i].v_right_px, drive.tracks.frames[k][i].v_right_px, 1e-3);
    }
  }
  const PoseSequence direct = OdometryBackEnd().run(drive.tracks).poses;
  const PoseSequence converted = OdometryBackEnd().run(same).poses;
  EXPECT_LT((direct.back().block<3, 1>(0, 3) - converted.back().block<3, 1>(0, 3)).norm(), 1e-3);
}

TEST(OdometryBackEnd, IsRepeatableAndKeepsThePreviousMotionWithoutFeatures) {
  const StereoCalibration truth = test::kittiRigCalibration();
  SyntheticTrackOptions options;
  options.frames = 40;
  SyntheticTracks drive = makeSyntheticTracks(truth, options);
  EXPECT_EQ(OdometryBackEnd().run(drive.tracks).poses, OdometryBackEnd().run(drive.tracks).poses);
  drive.tracks.frames[20].clear();
  const OdometryResult result = OdometryBackEnd().run(drive.tracks);
  EXPECT_EQ(result.failed_frames, 2);  // 19 -> 20 and 20 -> 21
  EXPECT_EQ(result.inliers[19], 0);
  const Eigen::Vector3d step_19 = result.poses[19].block<3, 1>(0, 3) - result.poses[18].block<3, 1>(0, 3);
  const Eigen::Vector3d step_20 = result.poses[20].block<3, 1>(0, 3) - result.poses[19].block<3, 1>(0, 3);
  EXPECT_LT((step_19 - step_20).norm(), 0.05);
}

TEST(OdometryBackEnd, RejectsTracksOfAnotherReferenceAndBadOptions) {
  const StereoCalibration truth = test::kittiRigCalibration();
  SyntheticTrackOptions options;
  options.frames = 3;
  const SyntheticTracks drive = makeSyntheticTracks(truth, options);
  const StereoCalibration other = withLeftCx(truth, 5.0);
  EXPECT_THROW(TrackConverter(other, truth).convert(drive.tracks), InvalidInputError);
  OdometryBackEndOptions bad;
  bad.inlier_threshold_px = 0.0;
  EXPECT_THROW(OdometryBackEnd{bad}, InvalidInputError);
  TrackSet no_camera = drive.tracks;
  no_camera.P_rect_01 = no_camera.P_rect_00;
  EXPECT_THROW(OdometryBackEnd().run(no_camera), InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
