#pragma once
/// The frames of a stereo sequence as the odometry reads them, one at a time, as 8-bit
/// grey: from pairs of image files or from images already in memory (a rosbag's).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "image_sources.h"

namespace oneshot_calib::tools {

class StereoFrameSource {
 public:
  explicit StereoFrameSource(std::vector<ImagePairPaths> files) : files_(std::move(files)) {}
  /// Throws core::InvalidInputError when the counts differ.
  StereoFrameSource(std::vector<cv::Mat> left, std::vector<cv::Mat> right);

  int size() const { return static_cast<int>(files_.empty() ? left_.size() : files_.size()); }
  /// Frame i as CV_8UC1 (16-bit images scaled by 1/256); throws core::IoError naming the
  /// file when it is missing, not an image, or not the size of frame 0.
  void frame(int i, cv::Mat* left, cv::Mat* right);

 private:
  std::vector<ImagePairPaths> files_;
  std::vector<cv::Mat> left_, right_;
  cv::Size size_px_;
};

}  // namespace oneshot_calib::tools
