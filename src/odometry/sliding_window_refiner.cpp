#include "oneshot_calib/odometry/sliding_window_refiner.h"

#include <array>
#include <unordered_map>

#include <ceres/ceres.h>

#include "oneshot_calib/odometry/refinement_solve.h"
#include "oneshot_calib/odometry/robust_reprojection_loss.h"
#include "oneshot_calib/odometry/stereo_reprojection_error.h"

namespace oneshot_calib::core {

SlidingWindowRefiner::SlidingWindowRefiner(const RectifiedStereoCamera& camera, const OdometryBackEndOptions& options)
    : camera_(camera), options_(options) {}

const std::deque<Eigen::Isometry3d>& SlidingWindowRefiner::add(const TrackedFrame& frame,
                                                                const Eigen::Isometry3d& T_0_k) {
  frames_.push_back(frame);
  T_0_.push_back(T_0_k);
  if (static_cast<int>(frames_.size()) > options_.window_frames) {
    frames_.pop_front();
    T_0_.pop_front();
  }
  if (frames_.size() >= 2) refine();
  return T_0_;
}

void SlidingWindowRefiner::refine() {
  const size_t n = frames_.size();
  // Poses: T_j_oldest (the oldest frame's camera into frame j's), the oldest the identity.
  const Eigen::Isometry3d T_0_oldest = T_0_.front();
  std::vector<std::array<double, 6>> motions(n);
  for (size_t j = 0; j < n; ++j) toMotionBlock(T_0_[j].inverse() * T_0_oldest, motions[j].data());
  std::unordered_map<std::uint32_t, int> seen;
  for (const TrackedFrame& frame : frames_) {
    for (const StereoObservation& o : frame) ++seen[o.track_id];
  }
  // Points in the oldest frame's camera [m], from each track's first observation that
  // triangulates.
  std::unordered_map<std::uint32_t, size_t> point_of;
  std::vector<std::array<double, 3>> points;
  RobustReprojectionLoss loss(options_.huber_px, options_.outlier_px);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.enable_fast_removal = false;
  ceres::Problem problem(problem_options);
  points.reserve(seen.size());
  for (size_t j = 0; j < n; ++j) {
    const Eigen::Isometry3d T_j_oldest = T_0_[j].inverse() * T_0_oldest;
    for (const StereoObservation& o : frames_[j]) {
      if (seen[o.track_id] < 2) continue;
      auto found = point_of.find(o.track_id);
      if (found == point_of.end()) {
        Eigen::Vector3d X_j;
        if (!camera_.triangulate(o, options_.min_disparity_px, &X_j)) continue;
        const Eigen::Vector3d X = T_j_oldest.inverse() * X_j;
        points.push_back({X.x(), X.y(), X.z()});
        found = point_of.emplace(o.track_id, points.size() - 1).first;
      }
      // A point behind the camera (a track that jumped) has no projection to compare.
      const std::array<double, 3>& X = points[found->second];
      if (!((T_j_oldest * Eigen::Vector3d(X[0], X[1], X[2])).z() > 0.0)) continue;
      problem.AddResidualBlock(StereoReprojectionError::CreateWithPoint(camera_, o), loss.get(), motions[j].data(),
                               points[found->second].data());
    }
  }
  if (!problem.HasParameterBlock(motions.front().data())) return;
  problem.SetParameterBlockConstant(motions.front().data());
  if (!solveRefinement(&problem, ceres::DENSE_SCHUR, options_.window_iterations).IsSolutionUsable()) return;
  for (size_t j = 1; j < n; ++j) {
    if (!problem.HasParameterBlock(motions[j].data())) continue;
    T_0_[j] = T_0_oldest * fromMotionBlock(motions[j].data()).inverse();
  }
}

}  // namespace oneshot_calib::core
