#include "oneshot_calib/simulation/synthetic_tracks.h"

#include <cmath>

#include <Eigen/Geometry>

#include "oneshot_calib/odometry/rectified_stereo_camera.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {
namespace {

constexpr double kCameraHeight_m = 1.65;  // KITTI's camera height above the road

/// Camera poses T_0_k: heading along a sine, a gentle up-and-down, `step_m` a frame.
std::vector<Eigen::Isometry3d> trajectory(int frames, const SyntheticTrackOptions& options) {
  std::vector<Eigen::Isometry3d> poses;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int k = 0; k < frames; ++k) {
    poses.push_back(T);
    const double yaw = options.yaw_rate_rad * std::sin(2.0 * M_PI * k / options.yaw_period_frames);
    const double pitch = 0.002 * std::sin(2.0 * M_PI * k / 70.0);
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX())).toRotationMatrix();
    step.translation() = Eigen::Vector3d(0.0, 0.0, options.step_m);
    T = T * step;
  }
  return poses;
}

}  // namespace

SyntheticTracks makeSyntheticTracks(const StereoCalibration& calibration, const SyntheticTrackOptions& options) {
  const StereoRectification& rect = calibration.rectification;
  const RectifiedStereoCamera camera = RectifiedStereoCamera::fromProjections(rect.P_rect_00, rect.P_rect_01);
  // The street runs on past the last frame so that its last frames see points ahead.
  const int ahead_frames = static_cast<int>(std::ceil(options.max_depth_m / options.step_m)) + 1;
  const std::vector<Eigen::Isometry3d> path = trajectory(options.frames + ahead_frames, options);
  DeterministicRng layout(DeterministicRng::deriveSeed(options.seed, 0));
  DeterministicRng noise(DeterministicRng::deriveSeed(options.seed, 1));
  std::vector<Eigen::Vector3d> points_0;
  std::vector<int> near_frame;
  for (size_t k = 0; k < path.size(); ++k) {
    const int count = static_cast<int>(std::lround(options.points_per_m * options.step_m));
    for (int i = 0; i < count; ++i) {
      Eigen::Vector3d local;
      const double along = layout.uniform(0.0, options.step_m);
      if (layout.bernoulli(0.3)) {
        local = Eigen::Vector3d(layout.uniform(-7.0, 7.0), kCameraHeight_m, along);
      } else {
        const double side = layout.bernoulli(0.5) ? 1.0 : -1.0;
        local = Eigen::Vector3d(side * layout.uniform(4.0, 12.0), layout.uniform(-5.0, kCameraHeight_m), along);
      }
      points_0.push_back(path[k] * local);
      near_frame.push_back(static_cast<int>(k));
    }
  }
  SyntheticTracks out;
  out.tracks.size_rect_px = rect.size_rect_px;
  out.tracks.P_rect_00 = rect.P_rect_00;
  out.tracks.P_rect_01 = rect.P_rect_01;
  const double max_u = rect.size_rect_px.width - 3.0, max_v = rect.size_rect_px.height - 3.0;
  for (int k = 0; k < options.frames; ++k) {
    out.truth.push_back(path[k].matrix());
    const Eigen::Isometry3d T_k_0 = path[k].inverse();
    TrackedFrame frame;
    for (size_t id = 0; id < points_0.size(); ++id) {
      if (near_frame[id] < k - 2 || near_frame[id] > k + ahead_frames) continue;
      const Eigen::Vector3d X = T_k_0 * points_0[id];
      if (X.z() < 2.0 || X.z() > options.max_depth_m) continue;
      double u_left, u_right, v;
      camera.project(X.data(), &u_left, &u_right, &v);
      if (u_right < 2.0 || u_left > max_u || v < 2.0 || v > max_v) continue;
      double du = 0.0, dv = 0.0;
      if (noise.bernoulli(options.outlier_fraction)) {
        const double angle = noise.uniform(0.0, 2.0 * M_PI), length = noise.uniform(3.0, 20.0);
        du = length * std::cos(angle);
        dv = length * std::sin(angle);
      }
      const double sigma = options.noise_px;
      frame.push_back({static_cast<std::uint32_t>(id), static_cast<float>(u_left + du + sigma * noise.normal()),
                       static_cast<float>(v + dv + sigma * noise.normal()),
                       static_cast<float>(u_right + du + sigma * noise.normal()),
                       static_cast<float>(v + dv + sigma * noise.normal())});
    }
    out.tracks.frames.push_back(std::move(frame));
  }
  return out;
}

}  // namespace oneshot_calib::core
