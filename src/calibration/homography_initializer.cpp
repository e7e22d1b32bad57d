#include "oneshot_calib/calibration/homography_initializer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

struct RigidPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// Pose of a target's board in a camera (planar PnP of its observation with the
/// initial intrinsics).
RigidPose boardPose(const CalibrationTarget& target, CameraId side, const IntrinsicBlock& intrinsics) {
  const Board& board = target.observation(side);
  const CameraModel camera = cameraFromBlock(intrinsics, cv::Size());
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(observationPoints(target, side), board.corners_px, camera.K(), camera.D(), rvec, tvec, false,
                    cv::SOLVEPNP_IPPE))
    throw CalibrationError("the pose of board " + std::to_string(board.id) + " cannot be initialised");
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  RigidPose pose;
  for (int r = 0; r < 3; ++r) {
    pose.t[r] = tvec[r];
    for (int c = 0; c < 3; ++c) pose.R(r, c) = R(r, c);
  }
  return pose;
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

/// The right pose R_right_left, t_right_left closest to all the boards' estimates: the rotation whose
/// summed angle to the others is smallest, the component-wise median translation.
RigidPose robustRightPose(const std::vector<RigidPose>& estimates) {
  if (estimates.empty())
    throw CalibrationError("no board is seen by both cameras: the right camera's pose cannot be found");
  RigidPose best;
  double best_sum = std::numeric_limits<double>::infinity();
  for (const RigidPose& a : estimates) {
    double sum = 0.0;
    for (const RigidPose& b : estimates) sum += Eigen::AngleAxisd(a.R.transpose() * b.R).angle();
    if (sum < best_sum) {
      best_sum = sum;
      best.R = a.R;
    }
  }
  for (int i = 0; i < 3; ++i) {
    std::vector<double> component;
    for (const RigidPose& e : estimates) component.push_back(e.t[i]);
    best.t[i] = median(component);
  }
  return best;
}

/// Summed squared reprojection error [px^2] of the targets' observations in `camera`,
/// each board posed by planar PnP with the intrinsics (no distortion).
double reprojectionCost(const std::vector<CalibrationTarget>& targets, CameraId camera,
                        const IntrinsicBlock& intrinsics) {
  const CameraModel model = cameraFromBlock(intrinsics, cv::Size());
  double cost = 0.0;
  for (const CalibrationTarget& target : targets) {
    if (!target.seen(camera)) continue;
    const RigidPose pose = boardPose(target, camera, intrinsics);
    cv::Matx33d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = pose.R(r, c);
    cv::Vec3d rvec;
    cv::Rodrigues(R, rvec);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(observationPoints(target, camera), rvec, cv::Vec3d(pose.t.x(), pose.t.y(), pose.t.z()),
                      model.K(), model.D(), projected);
    const std::vector<cv::Point2d>& observed = target.observation(camera).corners_px;
    for (size_t k = 0; k < projected.size(); ++k) {
      const cv::Point2d d = projected[k] - observed[k];
      cost += d.dot(d);
    }
  }
  return cost;
}

/// The range of plausible focal lengths [image widths] (a 157 to 11 deg horizontal
/// field of view).
constexpr double kMinFocalWidths = 0.2, kMaxFocalWidths = 5.0;

/// The focal length [px] whose board poses reproject the observations best (no
/// distortion), searched on a geometric grid over the plausible range and refined
/// by golden section: the fallback when the homographies' orthogonality constraints
/// give no positive 1/f^2 or a focal length outside the range (nearly fronto-parallel
/// boards whose few foreshortened ones carry the perspective, under strong lens
/// distortion: over-exposed seed 25 of benchmark_corner_bias, docs/benchmarks.md).
double focalByReprojection(const std::vector<CalibrationTarget>& targets, CameraId camera, IntrinsicBlock block,
                           double width_px) {
  const auto cost = [&](double log_focal) {
    block[0] = block[1] = std::exp(log_focal);
    return reprojectionCost(targets, camera, block);
  };
  constexpr int kSteps = 40;
  const double lo = std::log(kMinFocalWidths * width_px), hi = std::log(kMaxFocalWidths * width_px), step = (hi - lo) / kSteps;
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSteps; ++i) {
    const double c = cost(lo + i * step);
    if (c < best_cost) best_cost = c, best = i;
  }
  double a = lo + std::max(0, best - 1) * step, b = lo + std::min(kSteps, best + 1) * step;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a), c1 = cost(x1), c2 = cost(x2);
  while (b - a > 1e-4) {
    if (c1 < c2) {
      b = x2, x2 = x1, c2 = c1, x1 = b - ratio * (b - a), c1 = cost(x1);
    } else {
      a = x1, x1 = x2, c1 = c2, x2 = a + ratio * (b - a), c2 = cost(x2);
    }
  }
  return std::exp(0.5 * (a + b));
}

}  // namespace

std::vector<cv::Point3d> boardPoints(int rows, int cols, double square_m) {
  std::vector<cv::Point3d> points;
  points.reserve(rows * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) points.emplace_back(c * square_m, r * square_m, 0.0);
  return points;
}

double estimateFocalFromHomographies(const std::vector<cv::Matx33d>& homographies, const cv::Point2d& principal_px) {
  // With K = [f 0 cx; 0 f cy; 0 0 1] and H' = K0^-1 H (K0 shifting the principal point
  // to the origin), the columns h1, h2 of H' satisfy h1' W h2 = 0 and
  // h1' W h1 = h2' W h2 for W = diag(1/f^2, 1/f^2, 1): linear in w = 1/f^2.
  double sum_ab = 0.0, sum_aa = 0.0, sum_bb = 0.0;
  for (const cv::Matx33d& H : homographies) {
    cv::Matx33d Hs = cv::Matx33d(1, 0, -principal_px.x, 0, 1, -principal_px.y, 0, 0, 1) * H;
    Hs *= 1.0 / cv::norm(Hs);
    const double a[2] = {Hs(0, 0) * Hs(0, 1) + Hs(1, 0) * Hs(1, 1),
                         Hs(0, 0) * Hs(0, 0) + Hs(1, 0) * Hs(1, 0) - Hs(0, 1) * Hs(0, 1) - Hs(1, 1) * Hs(1, 1)};
    const double b[2] = {Hs(2, 0) * Hs(2, 1), Hs(2, 0) * Hs(2, 0) - Hs(2, 1) * Hs(2, 1)};
    for (int k = 0; k < 2; ++k) {
      sum_ab += a[k] * b[k];
      sum_aa += a[k] * a[k];
      sum_bb += b[k] * b[k];
    }
  }
  const double w = sum_aa > 0.0 ? -sum_ab / sum_aa : 0.0;
  if (!(w > 0.0) || sum_bb <= 0.0)
    throw CalibrationError(
        "the focal length cannot be estimated from the board homographies: the boards are too close to "
        "fronto-parallel (give an initial focal length)");
  return 1.0 / std::sqrt(w);
}

HomographyInitializer::HomographyInitializer(const CalibrationOptions& options) : options_(options) {}

IntrinsicBlock HomographyInitializer::initialIntrinsics(const std::vector<CalibrationTarget>& targets,
                                                        const cv::Size& size_px, const CameraFixes& fixes,
                                                        CameraId camera) const {
  IntrinsicBlock block{};
  block[2] = 0.5 * (size_px.width - 1);
  block[3] = 0.5 * (size_px.height - 1);
  for (int i = 0; i < kNumIntrinsics; ++i)
    if (fixes.values[i]) block[i] = *fixes.values[i];
  const bool fx_fixed = fixes.isFixed(Intrinsic::fx), fy_fixed = fixes.isFixed(Intrinsic::fy);
  if (fx_fixed && fy_fixed) return block;
  double focal = options_.initial_focal_px;
  if (focal <= 0.0 && (fx_fixed || fy_fixed)) focal = fx_fixed ? block[0] : block[1];
  if (focal <= 0.0) {
    std::vector<cv::Matx33d> homographies;
    for (const CalibrationTarget& target : targets) {
      if (!target.seen(camera)) continue;
      std::vector<cv::Point2d> plane;
      for (const cv::Point3d& p : observationPoints(target, camera)) plane.emplace_back(p.x, p.y);
      const cv::Mat H = cv::findHomography(plane, target.observation(camera).corners_px, 0);
      if (!H.empty()) homographies.push_back(cv::Matx33d(H));
    }
    try {
      focal = estimateFocalFromHomographies(homographies, {block[2], block[3]});
    } catch (const CalibrationError&) {
      focal = 0.0;
    }
    if (!(focal >= kMinFocalWidths * size_px.width && focal <= kMaxFocalWidths * size_px.width))
      focal = focalByReprojection(targets, camera, block, size_px.width);
  }
  if (!fx_fixed) block[0] = focal;
  if (!fy_fixed) block[1] = focal;
  return block;
}

CalibrationParameters HomographyInitializer::initialize(const std::vector<CalibrationTarget>& targets,
                                                        const cv::Size& left_size_px, const cv::Size& right_size_px,
                                                        bool stereo) const {
  CalibrationParameters parameters;
  parameters.left = initialIntrinsics(targets, left_size_px, options_.fixed.left, CameraId::kLeft);
  parameters.board_poses.resize(targets.size());
  std::vector<RigidPose> left_poses(targets.size()), right_poses(targets.size());
  for (size_t i = 0; i < targets.size(); ++i)
    if (targets[i].seenLeft()) left_poses[i] = boardPose(targets[i], CameraId::kLeft, parameters.left);
  if (stereo) {
    parameters.right = initialIntrinsics(targets, right_size_px, options_.fixed.right, CameraId::kRight);
    std::vector<RigidPose> estimates;
    for (size_t i = 0; i < targets.size(); ++i) {
      if (!targets[i].seenRight()) continue;
      right_poses[i] = boardPose(targets[i], CameraId::kRight, parameters.right);
      if (!targets[i].seenLeft()) continue;
      const Eigen::Matrix3d R_right_left = right_poses[i].R * left_poses[i].R.transpose();
      estimates.push_back({R_right_left, right_poses[i].t - R_right_left * left_poses[i].t});
    }
    RigidPose right_pose;
    if (options_.fixed.right_pose) {
      right_pose = {options_.fixed.right_pose->R_right_left, options_.fixed.right_pose->t_right_left_m};
    } else {
      right_pose = robustRightPose(estimates);
      if (options_.fixed.baseline_m) right_pose.t *= *options_.fixed.baseline_m / right_pose.t.norm();
    }
    parameters.setRightPose(right_pose.R, right_pose.t);
    for (size_t i = 0; i < targets.size(); ++i) {
      if (targets[i].seenLeft() || !targets[i].seenRight()) continue;
      left_poses[i].R = right_pose.R.transpose() * right_poses[i].R;
      left_poses[i].t = right_pose.R.transpose() * (right_poses[i].t - right_pose.t);
    }
  }
  for (size_t i = 0; i < targets.size(); ++i) parameters.board_poses[i] = poseBlock(left_poses[i].R, left_poses[i].t);
  return parameters;
}

}  // namespace oneshot_calib::core
