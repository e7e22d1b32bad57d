#include "oneshot_calib/odometry/odometry_metric.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// The devkit's lastFrameFromSegmentLength: the first frame whose distance exceeds the
/// start's plus the length, -1 if none.
int lastFrameOfSegment(const std::vector<float>& distances_m, int first_frame, float length_m) {
  for (size_t i = first_frame; i < distances_m.size(); ++i) {
    if (distances_m[i] > distances_m[first_frame] + length_m) return static_cast<int>(i);
  }
  return -1;
}

float rotationError(const Eigen::Matrix4d& error_pose) {
  const float a = static_cast<float>(error_pose(0, 0));
  const float b = static_cast<float>(error_pose(1, 1));
  const float c = static_cast<float>(error_pose(2, 2));
  const float d = 0.5 * (a + b + c - 1.0);  // the devkit's mixed float/double expression
  return std::acos(std::max(std::min(d, 1.0f), -1.0f));
}

float translationError(const Eigen::Matrix4d& error_pose) {
  const float dx = static_cast<float>(error_pose(0, 3));
  const float dy = static_cast<float>(error_pose(1, 3));
  const float dz = static_cast<float>(error_pose(2, 3));
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

BinnedError meanOf(float bin, const std::vector<SegmentError>& errors, float SegmentError::*key, float tolerance) {
  BinnedError mean;
  mean.bin = bin;
  float t_sum = 0.0f, r_sum = 0.0f;
  for (const SegmentError& error : errors) {
    if (std::fabs(error.*key - bin) < tolerance) {
      t_sum += error.t_err;
      r_sum += error.r_err_rad_per_m;
      ++mean.segments;
    }
  }
  if (mean.segments > 0) {
    mean.t_err = t_sum / static_cast<float>(mean.segments);
    mean.r_err_rad_per_m = r_sum / static_cast<float>(mean.segments);
  }
  return mean;
}

}  // namespace

std::vector<float> trajectoryDistances(const PoseSequence& ground_truth) {
  std::vector<float> distances_m;
  distances_m.reserve(ground_truth.size());
  if (ground_truth.empty()) return distances_m;
  distances_m.push_back(0.0f);
  for (size_t i = 1; i < ground_truth.size(); ++i) {
    const Eigen::Vector3d step = ground_truth[i - 1].block<3, 1>(0, 3) - ground_truth[i].block<3, 1>(0, 3);
    distances_m.push_back(static_cast<float>(distances_m.back() + step.norm()));
  }
  return distances_m;
}

std::vector<SegmentError> sequenceErrors(const PoseSequence& ground_truth, const PoseSequence& estimate) {
  if (ground_truth.empty()) throw InvalidInputError("odometry metric: empty ground truth");
  if (estimate.size() != ground_truth.size()) {
    throw InvalidInputError("odometry metric: " + std::to_string(estimate.size()) + " estimated poses for " +
                            std::to_string(ground_truth.size()) + " ground-truth poses");
  }
  const std::vector<float> distances_m = trajectoryDistances(ground_truth);
  std::vector<SegmentError> errors;
  for (int first = 0; first < static_cast<int>(ground_truth.size()); first += kSegmentStartStep) {
    for (const float length_m : kSegmentLengths_m) {
      const int last = lastFrameOfSegment(distances_m, first, length_m);
      if (last < 0) continue;
      const Eigen::Matrix4d delta_truth = ground_truth[first].inverse() * ground_truth[last];
      const Eigen::Matrix4d delta_estimate = estimate[first].inverse() * estimate[last];
      const Eigen::Matrix4d error_pose = delta_estimate.inverse() * delta_truth;
      SegmentError error;
      error.first_frame = first;
      error.last_frame = last;
      error.length_m = length_m;
      error.r_err_rad_per_m = rotationError(error_pose) / length_m;
      error.t_err = translationError(error_pose) / length_m;
      const float frames = static_cast<float>(last - first + 1);
      error.speed_m_per_s = static_cast<float>(length_m / (0.1 * frames));
      errors.push_back(error);
    }
  }
  return errors;
}

std::vector<BinnedError> errorsByLength(const std::vector<SegmentError>& errors) {
  std::vector<BinnedError> bins;
  for (const float length_m : kSegmentLengths_m) {
    const BinnedError bin = meanOf(length_m, errors, &SegmentError::length_m, 1.0f);
    if (bin.segments >= 3) bins.push_back(bin);
  }
  return bins;
}

std::vector<BinnedError> errorsBySpeed(const std::vector<SegmentError>& errors) {
  std::vector<BinnedError> bins;
  for (float speed_m_per_s = 2.0f; speed_m_per_s < 25.0f; speed_m_per_s += 2.0f) {
    const BinnedError bin = meanOf(speed_m_per_s, errors, &SegmentError::speed_m_per_s, 2.0f);
    if (bin.segments >= 3) bins.push_back(bin);
  }
  return bins;
}

MeanError meanError(const std::vector<SegmentError>& errors) {
  MeanError mean;
  float t_sum = 0.0f, r_sum = 0.0f;
  for (const SegmentError& error : errors) {
    t_sum += error.t_err;
    r_sum += error.r_err_rad_per_m;
  }
  mean.segments = static_cast<int>(errors.size());
  if (mean.segments > 0) {
    mean.t_err = t_sum / static_cast<float>(mean.segments);
    mean.r_err_rad_per_m = r_sum / static_cast<float>(mean.segments);
  }
  return mean;
}

double MeanError::r_err_deg_per_100m() const { return r_err_rad_per_m * 180.0 / M_PI * 100.0; }

}  // namespace oneshot_calib::core
