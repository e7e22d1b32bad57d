#pragma once
/// The benchmarks' OpenCV baseline of the odometry back end: on the same tracks, each
/// frame's motion by cv::solvePnPRansac (left image of frame t+1, points triangulated at
/// frame t), chained into T_0_k like the back end's.
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::tools {

/// solvePnPRansac with the back end's defaults: 200 iterations, 1.5 px, confidence
/// 0.999, then its iterative refinement on the inliers; a failed frame keeps the
/// previous motion.
core::PoseSequence opencvOdometry(const core::TrackSet& tracks, double min_disparity_px = 1.0);

}  // namespace oneshot_calib::tools
