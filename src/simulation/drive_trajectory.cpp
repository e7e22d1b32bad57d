#include "oneshot_calib/simulation/drive_trajectory.h"

#include <algorithm>
#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

void validate(const DriveOptions& o) {
  const bool ok = o.length_m > 0.0 && o.max_frames >= 0 && o.frame_period_s > 0.0 && o.min_speed_mps > 0.0 &&
                  o.max_speed_mps >= o.min_speed_mps && o.max_lateral_accel_mps2 > 0.0 && o.max_accel_mps2 > 0.0 &&
                  o.camera_height_m > 0.0 && o.start_s_m >= 0.0;
  if (!ok)
    throw InvalidInputError("DriveOptions: need length_m, frame_period_s, speeds and accelerations > 0, "
                            "min_speed_mps <= max_speed_mps, max_frames >= 0, start_s_m >= 0");
}

/// Speed at every path sample from start_s_m on [m/s]: the turn limit
/// sqrt(a_lat / |curvature|) clamped to the speed limits, then limited by the
/// acceleration both ways and smoothed by two passes of a 10 m moving average.
std::vector<double> speedProfile(const RoadPath& path, size_t first, const DriveOptions& o) {
  const std::vector<RoadSample>& samples = path.samples();
  const double ds = path.step_m();
  std::vector<double> v(samples.size() - first);
  for (size_t k = 0; k < v.size(); ++k) {
    const double kappa = std::abs(samples[first + k].curvature_per_m);
    v[k] = kappa > 0.0 ? std::clamp(std::sqrt(o.max_lateral_accel_mps2 / kappa), o.min_speed_mps, o.max_speed_mps)
                       : o.max_speed_mps;
  }
  for (size_t k = v.size() - 1; k-- > 0;) v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2.0 * o.max_accel_mps2 * ds));
  for (size_t k = 1; k < v.size(); ++k) v[k] = std::min(v[k], std::sqrt(v[k - 1] * v[k - 1] + 2.0 * o.max_accel_mps2 * ds));
  const int half = std::max(1, static_cast<int>(std::lround(5.0 / ds)));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> smoothed(v.size());
    for (size_t k = 0; k < v.size(); ++k) {
      const size_t lo = k >= static_cast<size_t>(half) ? k - half : 0, hi = std::min(v.size() - 1, k + half);
      double sum = 0.0;
      for (size_t j = lo; j <= hi; ++j) sum += v[j];
      smoothed[k] = sum / static_cast<double>(hi - lo + 1);
    }
    v = std::move(smoothed);
  }
  return v;
}

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

/// Camera axes (x right, y down, z forward) in the vehicle frame (x forward, y left, z up).
Eigen::Matrix3d R_vehicle_camera() {
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitY();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitX();
  return R;
}

}  // namespace

std::vector<DriveFrame> makeDriveTrajectory(const RoadPath& path, const Terrain& terrain, const DriveOptions& o) {
  validate(o);
  const double ds = path.step_m();
  const size_t first = static_cast<size_t>(std::lround(o.start_s_m / ds));
  const double end_s_m = o.start_s_m + o.length_m;
  if (end_s_m > path.length_m()) throw InvalidInputError("makeDriveTrajectory: the road path is shorter than the drive");
  const std::vector<double> v = speedProfile(path, first, o);
  // Time at each sample from the start [s]: v is the camera's speed, whose path runs
  // camera_left_m - lane_offset_m left of the centre line, shorter inside turns.
  const double left_m = o.camera_left_m - o.lane_offset_m;
  std::vector<double> t(v.size(), 0.0);
  for (size_t k = 1; k < v.size(); ++k) {
    const double scale = 1.0 - path.samples()[first + k].curvature_per_m * left_m;
    t[k] = t[k - 1] + 2.0 * ds * scale / (v[k - 1] + v[k]);
  }

  DeterministicRng rng(DeterministicRng::deriveSeed(o.seed, 22));
  double phases[6];
  for (double& phase : phases) phase = rng.uniform(0.0, 2.0 * M_PI);
  const auto bump = [&](double time_s, int i) {
    return 0.6 * std::sin(2.0 * M_PI * 1.3 * time_s + phases[i]) + 0.4 * std::sin(2.0 * M_PI * 2.9 * time_s + phases[i + 3]);
  };

  std::vector<DriveFrame> frames;
  for (int frame = 0; o.max_frames == 0 || frame < o.max_frames; ++frame) {
    const double time_s = frame * o.frame_period_s;
    const size_t k = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), time_s) - t.begin());
    if (k >= t.size()) break;
    const size_t k0 = k - 1;
    const double w = (time_s - t[k0]) / (t[k] - t[k0]);
    const double s_m = o.start_s_m + (static_cast<double>(k0) + w) * ds;
    if (s_m > end_s_m) break;
    const double speed = v[k0] + w * (v[k] - v[k0]);
    const double accel = speed * (v[k] - v[k0]) / ds;
    const RoadSample road = path.at(s_m);

    const Eigen::Vector2d forward(std::cos(road.heading_rad), std::sin(road.heading_rad));
    const Eigen::Vector2d right = rightNormal(road.heading_rad);
    const Eigen::Vector2d ground_xy = road.xy_m + o.lane_offset_m * right;
    const Eigen::Vector2d slope = terrain.gradient(ground_xy);
    const double pitch = std::atan(slope.dot(forward)) +
                         kDegToRad * (o.pitch_per_accel_deg * accel + o.bump_deg * bump(time_s, 0));
    const double roll = std::atan(-slope.dot(right)) +
                        kDegToRad * (o.roll_per_lateral_accel_deg * speed * speed * road.curvature_per_m +
                                     o.bump_deg * bump(time_s, 1));
    const Eigen::Matrix3d R_world_vehicle = rotationAbout(Eigen::Vector3d::UnitZ(), road.heading_rad) *
                                            rotationAbout(Eigen::Vector3d::UnitY(), -pitch) *
                                            rotationAbout(Eigen::Vector3d::UnitX(), roll);
    const Eigen::Vector3d ground(ground_xy.x(), ground_xy.y(), terrain.height_m(ground_xy));
    DriveFrame f;
    f.time_s = time_s;
    f.s_m = s_m;
    f.speed_mps = speed;
    f.T_world_cam0.linear() = R_world_vehicle * R_vehicle_camera();
    f.T_world_cam0.translation() =
        ground + R_world_vehicle * Eigen::Vector3d(0.0, o.camera_left_m,
                                                   o.camera_height_m + o.bump_height_m * bump(time_s, 2));
    frames.push_back(f);
  }
  return frames;
}

Eigen::Isometry3d T_world_cam1(const Eigen::Isometry3d& T_world_cam0, const StereoRig& rig) {
  const Eigen::Matrix3d R_left_right = rig.R_right_left.inverse();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = T_world_cam0.linear() * R_left_right;
  T.translation() = T_world_cam0 * (-R_left_right * rig.t_right_left_m);
  return T;
}

PoseSequence rectifiedCameraPoses(const std::vector<DriveFrame>& frames, const Eigen::Matrix3d& R_rect_00) {
  PoseSequence poses;
  if (frames.empty()) return poses;
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = R_rect_00;
  const Eigen::Isometry3d T_cam0_world = frames.front().T_world_cam0.inverse();
  for (const DriveFrame& f : frames) {
    Eigen::Matrix4d pose = (R * T_cam0_world * f.T_world_cam0 * R.inverse()).matrix();
    pose.row(3) << 0.0, 0.0, 0.0, 1.0;
    poses.push_back(pose);
  }
  poses.front() = Eigen::Matrix4d::Identity();
  return poses;
}

}  // namespace oneshot_calib::core
