#pragma once
/// The KITTI odometry metric, exactly as the devkit's evaluate_odometry.cpp computes it
/// (docs/odometry.md): segments of 100, 200, ..., 800 m of ground-truth path starting
/// every 10 frames; per segment the rotation and translation error of the relative
/// motion, divided by the length. The devkit keeps these in float (and accumulates the
/// path in float); so does this code, so that its files equal the devkit's line for line.
#include <array>
#include <vector>

#include "oneshot_calib/odometry/pose_file.h"

namespace oneshot_calib::core {

/// One segment of one sequence (a line of the devkit's errors/NN.txt).
struct SegmentError {
  int first_frame = 0;
  float r_err_rad_per_m = 0.0f;  ///< rotation angle of the error pose / length [rad/m]
  float t_err = 0.0f;            ///< |translation of the error pose| / length (unitless)
  float length_m = 0.0f;         ///< segment length [m]
  float speed_m_per_s = 0.0f;    ///< length / (0.1 s * frames in the segment) [m/s]
  int last_frame = 0;            ///< the segment's end frame (not in the devkit's file)
};

/// The devkit's segment lengths [m] and start-frame step.
constexpr std::array<float, 8> kSegmentLengths_m = {100, 200, 300, 400, 500, 600, 700, 800};
constexpr int kSegmentStartStep = 10;

/// Path distance of every frame from frame 0 along the ground truth [m], accumulated as
/// the devkit's original build did (each step in double, the running sum in float).
std::vector<float> trajectoryDistances(const PoseSequence& ground_truth);

/// Every segment's error, in the devkit's order (start frame, then length).
/// Throws InvalidInputError if the sequences differ in length or are empty.
std::vector<SegmentError> sequenceErrors(const PoseSequence& ground_truth, const PoseSequence& estimate);

/// Mean error of the segments of one bin (a segment length or a speed).
struct BinnedError {
  float bin = 0.0f;  ///< the segment length [m] or speed [m/s]
  float t_err = 0.0f;
  float r_err_rad_per_m = 0.0f;
  int segments = 0;
};
/// The devkit's plot_error bins: by length (segments of that length) and by speed
/// (2, 4, ..., 24 m/s, segments within 2 m/s); a bin is kept with at least 3 segments.
std::vector<BinnedError> errorsByLength(const std::vector<SegmentError>& errors);
std::vector<BinnedError> errorsBySpeed(const std::vector<SegmentError>& errors);

/// Mean t_err and r_err over segments (the devkit's stats.txt: float sums).
struct MeanError {
  float t_err = 0.0f;
  float r_err_rad_per_m = 0.0f;
  int segments = 0;
  double t_err_percent() const { return 100.0 * t_err; }
  double r_err_deg_per_100m() const;
};
MeanError meanError(const std::vector<SegmentError>& errors);

}  // namespace oneshot_calib::core
