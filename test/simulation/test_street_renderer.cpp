// The street renderer: exact geometry through the lens model and the rig (a small
// plate at a known world point appears where the camera model, and KITTI's rectified
// pose of the drive, say), determinism, the same output for 1 and 2 threads, textures
// that stay on the world (the ground looks the same from two frames).
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/geometry/stereo_rectification.h"
#include "oneshot_calib/simulation/drive_trajectory.h"
#include "oneshot_calib/simulation/street_renderer.h"

using namespace oneshot_calib::core;

namespace {

struct DriveFixture {
  StreetWorld world;
  StreetWorld bare;  ///< the same terrain and road without objects
  std::vector<DriveFrame> frames;
};

const DriveFixture& drive() {
  static const DriveFixture fixture = [] {
    StreetWorldOptions o;
    o.path.length_m = 400.0;
    StreetWorld world = makeStreetWorld(o);
    DriveOptions d;
    d.start_s_m = o.path.lead_in_m;
    d.length_m = 300.0;
    std::vector<DriveFrame> frames = makeDriveTrajectory(world.path, world.terrain, d);
    StreetWorld bare(world.terrain, world.path, world.layout, {}, world.texture_seed);
    return DriveFixture{std::move(world), std::move(bare), std::move(frames)};
  }();
  return fixture;
}

/// The camera restricted to a window of the image whose top-left pixel is (u0, v0).
CameraModel crop(const CameraModel& camera, int u0, int v0, int width, int height) {
  CameraModel c = camera;
  c.width_px = width;
  c.height_px = height;
  c.cx -= u0;
  c.cy -= v0;
  return c;
}

StreetRenderOptions exact(int supersampling) {
  StreetRenderOptions o;
  o.supersampling = supersampling;
  o.blur_sigma_px = 0.0;
  o.noise_sigma = 0.0;
  return o;
}

/// A thin plain plate facing the point `viewer`, centred at X_world, about 23 px wide
/// (2.4 % of its distance square), of the given grey.
StreetObject plate(const Eigen::Vector3d& X_world, const Eigen::Vector3d& viewer, double grey) {
  StreetObject o;
  o.shape = StreetShape::kBox;
  o.material = StreetMaterial::kPlain;
  o.grey = grey;
  o.centre_m = X_world;
  const Eigen::Vector3d to_viewer = viewer - X_world;
  const double half_m = 0.012 * to_viewer.norm();
  o.half_size_m = {0.02 * half_m, half_m, half_m};
  o.yaw_rad = std::atan2(to_viewer.y(), to_viewer.x());
  return o;
}

/// Centroid [px, full-image coordinates] of the plate's image in a 64 x 64 crop around
/// its projection, each pixel weighted by its exact coverage: a plain face adds
/// coverage * shading * grey to a pixel, so the difference between a white and a black
/// plate, divided by that of a fully covered pixel, is the coverage.
Eigen::Vector2d plateCentroid(const StreetWorld& world, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                              const Eigen::Vector3d& X_world) {
  Eigen::Vector2d uv;
  EXPECT_TRUE(camera.project(T_world_camera.inverse() * X_world, &uv));
  const int u0 = static_cast<int>(std::lround(uv.x())) - 32, v0 = static_cast<int>(std::lround(uv.y())) - 32;
  const StreetRenderer renderer(crop(camera, u0, v0, 64, 64), exact(4));
  const auto withPlate = [&](double grey) {
    return StreetWorld(world.terrain, world.path, world.layout, {plate(X_world, T_world_camera.translation(), grey)},
                       world.texture_seed);
  };
  const cv::Mat1f difference = renderer.radiance(withPlate(250.0), T_world_camera) -
                               renderer.radiance(withPlate(0.0), T_world_camera);
  const float full = difference(32, 32);
  EXPECT_GT(full, 100.0f) << "the plate is visible at its centre";
  double sum = 0.0, su = 0.0, sv = 0.0;
  for (int v = 0; v < 64; ++v)
    for (int u = 0; u < 64; ++u) {
      const double coverage = difference(v, u) / full;
      sum += coverage;
      su += coverage * (u0 + u);
      sv += coverage * (v0 + v);
    }
  EXPECT_GT(sum, 300.0) << "the plate covers about 23 x 23 px";
  return {su / sum, sv / sum};
}

TEST(StreetRenderer, AWorldPointAppearsWhereTheLensModelAndTheRigSayInBothCameras) {
  const DriveFixture& d = drive();
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  const Eigen::Isometry3d T_world_cam0 = d.frames[40].T_world_cam0;
  // Near the image corners the lens moves points by tens of pixels.
  for (const Eigen::Vector2d& target : {Eigen::Vector2d(180.3, 420.6), Eigen::Vector2d(1250.8, 90.2),
                                       Eigen::Vector2d(700.0, 300.0)}) {
    Eigen::Vector3d ray;
    ASSERT_TRUE(rig.left.backProject(target, &ray));
    const Eigen::Vector3d X_world = T_world_cam0 * (6.0 * ray);
    const Eigen::Vector2d left = plateCentroid(d.bare, rig.left, T_world_cam0, X_world);
    EXPECT_LT((left - target).norm(), 0.1) << left.transpose() << " vs " << target.transpose();
    Eigen::Vector2d expected_right;
    ASSERT_TRUE(rig.right.project(rig.R_right_left * (6.0 * ray) + rig.t_right_left_m, &expected_right));
    const Eigen::Vector2d right = plateCentroid(d.bare, rig.right, T_world_cam1(T_world_cam0, rig), X_world);
    EXPECT_LT((right - expected_right).norm(), 0.1) << right.transpose() << " vs " << expected_right.transpose();
  }
}

TEST(StreetRenderer, KittiPosesOfTheRectifiedLeftCameraProjectWorldPointsWhereTheyAreRendered) {
  const DriveFixture& d = drive();
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  const StereoRectification rect = computeRectification(rig);
  const PoseSequence poses = rectifiedCameraPoses(d.frames, rect.R_rect_00);
  // A world point known only through frame 0: 25 m ahead of the first rectified camera.
  const Eigen::Vector3d X_rect0(-2.5, 0.6, 25.0);
  const Eigen::Vector3d X_world = d.frames[0].T_world_cam0 * (rect.R_rect_00.transpose() * X_rect0);
  for (const size_t k : {size_t(0), size_t(6), size_t(12)}) {
    // KITTI's ground truth: X_rect0 = T_0_k X_rectk; the raw camera sees R_rect_00^T X_rectk.
    const Eigen::Vector3d X_rectk =
        poses[k].topLeftCorner<3, 3>().transpose() * (X_rect0 - poses[k].topRightCorner<3, 1>());
    Eigen::Vector2d expected;
    ASSERT_TRUE(rig.left.project(rect.R_rect_00.transpose() * X_rectk, &expected));
    const Eigen::Vector2d rendered = plateCentroid(d.bare, rig.left, d.frames[k].T_world_cam0, X_world);
    EXPECT_LT((rendered - expected).norm(), 0.1) << "frame " << k << ": " << rendered.transpose() << " vs "
                                                 << expected.transpose();
    // The same in the rectified image, through P_rect_00.
    Eigen::Vector3d ray;
    ASSERT_TRUE(rig.left.backProject(rendered, &ray));
    const Eigen::Vector3d rendered_rect = rect.P_rect_00.leftCols<3>() * (rect.R_rect_00 * ray);
    const Eigen::Vector3d expected_rect = rect.P_rect_00 * X_rectk.homogeneous();
    EXPECT_LT((rendered_rect.hnormalized() - expected_rect.hnormalized()).norm(), 0.1) << "frame " << k;
  }
}

TEST(StreetRenderer, OutputIsDeterministicAndTheSameFor1And2Threads) {
  const DriveFixture& d = drive();
  const CameraModel camera = crop(StereoRig::kitti_2011_09_26().left, 500, 200, 300, 150);
  const StreetRenderer renderer(camera, StreetRenderOptions());
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const cv::Mat one = renderer.render(d.world, d.frames[3].T_world_cam0, 7);
  cv::setNumThreads(2);
  const cv::Mat two = renderer.render(d.world, d.frames[3].T_world_cam0, 7);
  cv::setNumThreads(threads);
  const cv::Mat again = renderer.render(d.world, d.frames[3].T_world_cam0, 7);
  EXPECT_EQ(cv::countNonZero(one != two), 0);
  EXPECT_EQ(cv::countNonZero(one != again), 0);
  const cv::Mat other_noise = renderer.render(d.world, d.frames[3].T_world_cam0, 8);
  EXPECT_GT(cv::countNonZero(one != other_noise), 1000);
  cv::Mat1f grey;
  one.convertTo(grey, CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 20.0) << "a textured street, not a flat image";
}

TEST(StreetRenderer, TheGroundLooksTheSameFromTwoFrames) {
  // Each ground pixel of frame k+2 mapped through its ground point into frame k: the
  // texture is a function of the world, so the values agree up to sampling.
  const DriveFixture& d = drive();
  const CameraModel full = StereoRig::kitti_2011_09_26().left;
  const CameraModel camera = crop(full, 0, 300, full.width_px, full.height_px - 300);
  const size_t k = 20;
  const StreetRenderer renderer(camera, exact(2));
  const cv::Mat1f a = renderer.radiance(d.bare, d.frames[k].T_world_cam0);
  const cv::Mat1f b = renderer.radiance(d.bare, d.frames[k + 2].T_world_cam0);
  const Terrain::RayOrigin origin = d.world.terrain.rayOrigin(d.frames[k + 2].T_world_cam0.translation());
  std::vector<double> aligned, unaligned;
  for (int v = 80; v < camera.height_px; v += 3)
    for (int u = 300; u < 1100; u += 3) {
      Eigen::Vector3d ray;
      ASSERT_TRUE(camera.backProject({double(u), double(v)}, &ray));
      double t;
      Eigen::Vector2d g;
      if (!d.world.terrain.intersect(origin, d.frames[k + 2].T_world_cam0.linear() * ray, 150.0, &t, &g)) continue;
      const Eigen::Vector3d X = origin.origin_m + t * (d.frames[k + 2].T_world_cam0.linear() * ray);
      Eigen::Vector2d uv;
      if (!camera.project(d.frames[k].T_world_cam0.inverse() * X, &uv) || !camera.inImage(uv, 2.0)) continue;
      cv::Mat1f patch;
      cv::getRectSubPix(a, cv::Size(1, 1), cv::Point2f(float(uv.x()), float(uv.y())), patch);
      aligned.push_back(std::abs(patch(0, 0) - b(v, u)));
      unaligned.push_back(std::abs(a(v, u) - b(v, u)));
    }
  ASSERT_GT(aligned.size(), 5000u);
  const auto median = [](std::vector<double> x) {
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    return x[x.size() / 2];
  };
  EXPECT_LT(median(aligned), 4.0);
  EXPECT_GT(median(unaligned), 3.0 * median(aligned));
}

}  // namespace
