#pragma once
/// Where the tools read images from: single files, KITTI raw drive folders
/// (image_00/data/*.png, image_01/data/*.png) and rosbags (rosbag C++ API, no master).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace oneshot_calib::tools {

/// The image at path as stored (cv::IMREAD_UNCHANGED); throws core::IoError naming
/// the file when it is missing or not an image.
cv::Mat readImageFile(const std::string& path);

/// The *.png file names (not paths) of a folder, sorted; throws core::IoError when the
/// folder is missing or holds none.
std::vector<std::string> pngNames(const std::string& dir);

/// Paths of the left and right image of each frame of a KITTI raw drive, paired by
/// index of the sorted names; throws core::IoError when a folder is missing or empty
/// or the two hold different numbers of images.
struct ImagePairPaths {
  std::string left;
  std::string right;
};
std::vector<ImagePairPaths> kittiRawPairs(const std::string& drive_dir);

/// Grey images of a bag's left topic and, if right_topic is not empty, right topic;
/// pairs are messages with the same header stamp, in stamp order.
struct BagImages {
  std::vector<cv::Mat> left;
  std::vector<cv::Mat> right;  ///< empty without a right topic
  int unpaired = 0;            ///< messages without a partner of the same stamp
};
/// Throws core::IoError when the bag cannot be read, a topic is absent or holds no
/// sensor_msgs/Image, or no pair has the same stamp; core::InvalidInputError for an
/// image that cannot be converted to grey.
BagImages readBagImages(const std::string& path, const std::string& left_topic, const std::string& right_topic);

}  // namespace oneshot_calib::tools
