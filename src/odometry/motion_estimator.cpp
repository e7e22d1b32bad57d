#include "oneshot_calib/odometry/motion_estimator.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <ceres/ceres.h>
#include <opencv2/calib3d.hpp>

#include "oneshot_calib/odometry/refinement_solve.h"
#include "oneshot_calib/odometry/robust_reprojection_loss.h"
#include "oneshot_calib/odometry/stereo_reprojection_error.h"

namespace oneshot_calib::core {
namespace {

/// Samples RANSAC needs to draw a clean sample of 3 with the given confidence.
int samplesNeeded(double confidence, int inliers, int points) {
  const double clean = std::pow(static_cast<double>(inliers) / points, 3);
  if (clean >= 1.0) return 1;
  if (clean <= 0.0) return std::numeric_limits<int>::max();
  return static_cast<int>(std::ceil(std::log(1.0 - confidence) / std::log(1.0 - clean)));
}

}  // namespace

MotionEstimator::MotionEstimator(const RectifiedStereoCamera& camera, const OdometryBackEndOptions& options)
    : camera_(camera), options_(options) {}

std::vector<int> MotionEstimator::inliersOf(const Eigen::Isometry3d& T_next_prev,
                                            const std::vector<Eigen::Vector3d>& X_prev_m,
                                            const std::vector<StereoObservation>& next) const {
  const double threshold2 = options_.inlier_threshold_px * options_.inlier_threshold_px;
  std::vector<int> inliers;
  for (size_t i = 0; i < X_prev_m.size(); ++i) {
    const Eigen::Vector3d X = T_next_prev * X_prev_m[i];
    if (!(X.z() > 0.0)) continue;
    double u_left, u_right, v;
    camera_.project(X.data(), &u_left, &u_right, &v);
    const double dv = v - observedRow(next[i]);
    const double du_left = u_left - next[i].u_left_px, du_right = u_right - next[i].u_right_px;
    if (du_left * du_left + dv * dv < threshold2 && du_right * du_right + dv * dv < threshold2) {
      inliers.push_back(static_cast<int>(i));
    }
  }
  return inliers;
}

Eigen::Isometry3d MotionEstimator::refine(const Eigen::Isometry3d& initial,
                                          const std::vector<Eigen::Vector3d>& X_prev_m,
                                          const std::vector<StereoObservation>& next,
                                          const std::vector<int>& points) const {
  double motion[6];
  toMotionBlock(initial, motion);
  RobustReprojectionLoss loss(options_.huber_px, options_.outlier_px);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (const int i : points) {
    problem.AddResidualBlock(StereoReprojectionError::Create(camera_, X_prev_m[i], next[i]), loss.get(), motion);
  }
  solveRefinement(&problem, ceres::DENSE_QR, options_.refinement_iterations);
  return fromMotionBlock(motion);
}

MotionEstimate MotionEstimator::estimate(const std::vector<Eigen::Vector3d>& X_prev_m,
                                         const std::vector<StereoObservation>& next, unsigned seed) const {
  MotionEstimate best;
  const int points = static_cast<int>(X_prev_m.size());
  if (points < std::max(3, options_.min_inliers)) return best;
  const cv::Matx33d K(camera_.fx_px, 0.0, camera_.cx_px, 0.0, camera_.fy_px, camera_.cy_px, 0.0, 0.0, 1.0);
  std::mt19937 rng(seed);
  std::vector<int> best_inliers;
  int needed = options_.ransac_iterations;
  std::vector<cv::Point3d> object(3);
  std::vector<cv::Point2d> image(3);
  std::vector<cv::Mat> rvecs, tvecs;
  for (int iteration = 0; iteration < std::min(needed, options_.ransac_iterations); ++iteration) {
    int sample[3];
    for (int j = 0; j < 3; ++j) {
      do {
        sample[j] = static_cast<int>(rng() % static_cast<unsigned>(points));
      } while (std::find(sample, sample + j, sample[j]) != sample + j);
      const Eigen::Vector3d& X = X_prev_m[sample[j]];
      object[j] = cv::Point3d(X.x(), X.y(), X.z());
      image[j] = cv::Point2d(next[sample[j]].u_left_px, observedRow(next[sample[j]]));
    }
    if (cv::solveP3P(object, image, K, cv::noArray(), rvecs, tvecs, cv::SOLVEPNP_P3P) == 0) continue;
    for (size_t s = 0; s < rvecs.size(); ++s) {
      const double motion[6] = {rvecs[s].at<double>(0), rvecs[s].at<double>(1), rvecs[s].at<double>(2),
                                tvecs[s].at<double>(0), tvecs[s].at<double>(1), tvecs[s].at<double>(2)};
      const Eigen::Isometry3d T = fromMotionBlock(motion);
      std::vector<int> inliers = inliersOf(T, X_prev_m, next);
      if (inliers.size() > best_inliers.size()) {
        best_inliers = std::move(inliers);
        best.T_next_prev = T;
        needed = samplesNeeded(options_.ransac_confidence, static_cast<int>(best_inliers.size()), points);
      }
    }
  }
  if (static_cast<int>(best_inliers.size()) < std::max(3, options_.min_inliers)) return best;
  // Refined on every point in front of the camera, outliers weighted out smoothly: a
  // small change of the input (another calibration's rounding) moves the motion a
  // little instead of moving a point across the inlier threshold.
  std::vector<int> in_front;
  for (size_t i = 0; i < X_prev_m.size(); ++i) {
    if ((best.T_next_prev * X_prev_m[i]).z() > 0.0) in_front.push_back(static_cast<int>(i));
  }
  best.T_next_prev = refine(best.T_next_prev, X_prev_m, next, in_front);
  best_inliers = inliersOf(best.T_next_prev, X_prev_m, next);
  best.inliers = static_cast<int>(best_inliers.size());
  best.valid = best.inliers >= options_.min_inliers;
  return best;
}

}  // namespace oneshot_calib::core
