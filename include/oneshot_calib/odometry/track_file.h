#pragma once
/// The odometry's track cache: every frame's stereo features, matched once by the front
/// end in images rectified with a reference calibration, so that the back end can run
/// again under any other calibration without touching the images (docs/odometry.md,
/// "Track files", describes the binary format).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace oneshot_calib::core {

/// One feature of one frame: its track and its position in the left and right image,
/// rectified pixel coordinates (docs/conventions.md), float as stored.
struct StereoObservation {
  std::uint32_t track_id = 0;
  float u_left_px = 0.0f, v_left_px = 0.0f;
  float u_right_px = 0.0f, v_right_px = 0.0f;
};

/// A frame's observations, sorted by strictly increasing track id.
using TrackedFrame = std::vector<StereoObservation>;

/// A sequence's tracks and the rectified cameras their coordinates are in.
struct TrackSet {
  cv::Size size_rect_px;  ///< rectified image size [px]
  Eigen::Matrix<double, 3, 4> P_rect_00 = Eigen::Matrix<double, 3, 4>::Zero();  ///< left projection
  Eigen::Matrix<double, 3, 4> P_rect_01 = Eigen::Matrix<double, 3, 4>::Zero();  ///< right projection
  std::vector<TrackedFrame> frames;
};

/// The version this build writes and reads.
constexpr std::uint32_t kTrackFileVersion = 1;

/// Throws IoError naming the file when it cannot be written, InvalidInputError when a
/// frame's ids are not strictly increasing.
void writeTrackFile(const std::string& path, const TrackSet& tracks);
/// Throws IoError naming the file and what is wrong: missing, not a track file, another
/// version, truncated, checksum mismatch (corrupt), unsorted ids or non-finite numbers.
TrackSet readTrackFile(const std::string& path);

}  // namespace oneshot_calib::core
