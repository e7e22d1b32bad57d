#include "oneshot_calib/evaluation/board_error_split.h"

#include <cmath>
#include <string>

#include <opencv2/calib3d.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {
namespace {

constexpr size_t kMinCorners = 5;

double meanSquare(const std::vector<cv::Point2d>& v) {
  double sum = 0.0;
  for (const cv::Point2d& p : v) sum += p.dot(p);
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

/// H(true_k) - true_k for the least-squares homography from truth to truth + errors,
/// fitted about the corners' centroid (findHomography works in float).
std::vector<cv::Point2d> warpPart(const std::vector<cv::Point2d>& truth, const std::vector<cv::Point2d>& errors) {
  cv::Point2d centre(0.0, 0.0);
  for (const cv::Point2d& p : truth) centre += p * (1.0 / static_cast<double>(truth.size()));
  std::vector<cv::Point2d> from(truth.size()), to(truth.size());
  for (size_t k = 0; k < truth.size(); ++k) {
    from[k] = truth[k] - centre;
    to[k] = from[k] + errors[k];
  }
  const cv::Mat H = cv::findHomography(from, to, 0);
  if (H.empty()) throw InvalidInputError("splitBoardError: no homography fits the board's corners (degenerate grid)");
  std::vector<cv::Point2d> predicted;
  cv::perspectiveTransform(from, predicted, H);
  for (size_t k = 0; k < truth.size(); ++k) predicted[k] -= from[k];
  return predicted;
}

/// A pixel of the camera in its pinhole image of the same K, and back.
cv::Point2d toPinhole(const CameraModel& camera, const cv::Point2d& p) {
  Eigen::Vector2d xy;
  if (!camera.undistortNormalized({(p.x - camera.cx) / camera.fx, (p.y - camera.cy) / camera.fy}, &xy))
    throw InvalidInputError("splitBoardErrorInPinhole: a corner cannot be undistorted");
  return {camera.fx * xy.x() + camera.cx, camera.fy * xy.y() + camera.cy};
}
cv::Point2d fromPinhole(const CameraModel& camera, const cv::Point2d& p) {
  const Eigen::Vector2d xy = camera.distortNormalized({(p.x - camera.cx) / camera.fx, (p.y - camera.cy) / camera.fy});
  return {camera.fx * xy.x() + camera.cx, camera.fy * xy.y() + camera.cy};
}

}  // namespace

void BoardErrorSplit::add(const BoardErrorSplit& other) {
  const double n = corners, m = other.corners;
  if (n + m == 0) return;
  const auto pool = [&](double a, double b) { return (n * a + m * b) / (n + m); };
  total_ms_px2 = pool(total_ms_px2, other.total_ms_px2);
  warp_ms_px2 = pool(warp_ms_px2, other.warp_ms_px2);
  shift_ms_px2 = pool(shift_ms_px2, other.shift_ms_px2);
  rest_ms_px2 = pool(rest_ms_px2, other.rest_ms_px2);
  white_warp_ms_px2 = pool(white_warp_ms_px2, other.white_warp_ms_px2);
  corners += other.corners;
  warp_px.clear();
}

BoardErrorSplit splitBoardError(const std::vector<cv::Point2d>& truth, const std::vector<cv::Point2d>& detected,
                                int draws, std::uint64_t seed) {
  if (truth.size() != detected.size() || truth.size() < kMinCorners || draws < 1)
    throw InvalidInputError("splitBoardError: needs the same corners in truth and detection, at least " +
                            std::to_string(kMinCorners) + " (got " + std::to_string(truth.size()) + " and " +
                            std::to_string(detected.size()) + "), and at least one draw");
  std::vector<cv::Point2d> errors(truth.size());
  for (size_t k = 0; k < truth.size(); ++k) errors[k] = detected[k] - truth[k];
  BoardErrorSplit split;
  split.corners = static_cast<int>(truth.size());
  split.total_ms_px2 = meanSquare(errors);
  cv::Point2d mean(0.0, 0.0);
  for (const cv::Point2d& e : errors) mean += e * (1.0 / static_cast<double>(errors.size()));
  split.shift_ms_px2 = mean.dot(mean);
  split.warp_px = warpPart(truth, errors);
  std::vector<cv::Point2d> rest(truth.size());
  for (size_t k = 0; k < truth.size(); ++k) rest[k] = errors[k] - split.warp_px[k];
  split.warp_ms_px2 = meanSquare(split.warp_px);
  split.rest_ms_px2 = meanSquare(rest);
  // White noise of the same RMS: isotropic, sigma per coordinate rms / sqrt(2).
  DeterministicRng rng(seed);
  const double sigma = std::sqrt(0.5 * split.total_ms_px2);
  std::vector<cv::Point2d> white(truth.size());
  double sum = 0.0;
  for (int s = 0; s < draws; ++s) {
    for (cv::Point2d& w : white) w = sigma * cv::Point2d(rng.normal(), rng.normal());
    sum += meanSquare(warpPart(truth, white));
  }
  split.white_warp_ms_px2 = sum / draws;
  return split;
}

BoardErrorSplit splitBoardErrorInPinhole(const CameraModel& camera, const std::vector<cv::Point2d>& truth,
                                         const std::vector<cv::Point2d>& detected, int draws, std::uint64_t seed) {
  if (truth.size() != detected.size())
    return splitBoardError(truth, detected, draws, seed);  // throws, naming the sizes
  std::vector<cv::Point2d> truth_pinhole, detected_pinhole;
  for (size_t k = 0; k < truth.size(); ++k) {
    truth_pinhole.push_back(toPinhole(camera, truth[k]));
    detected_pinhole.push_back(toPinhole(camera, detected[k]));
  }
  BoardErrorSplit split = splitBoardError(truth_pinhole, detected_pinhole, draws, seed);
  for (size_t k = 0; k < truth.size(); ++k)
    split.warp_px[k] = fromPinhole(camera, truth_pinhole[k] + split.warp_px[k]) - truth[k];
  return split;
}

}  // namespace oneshot_calib::core
