#include "image_sources.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/core/errors.h"
#include "oneshot_calib/ros/grey_image.h"

namespace fs = std::filesystem;

namespace oneshot_calib::tools {
namespace {

/// A bag topic's images by stamp.
std::map<ros::Time, cv::Mat> topicImages(rosbag::Bag& bag, const std::string& path, const std::string& topic) {
  std::map<ros::Time, cv::Mat> images;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  if (view.size() == 0) throw core::IoError(path + ": no messages on topic " + topic);
  for (const rosbag::MessageInstance& message : view) {
    const sensor_msgs::ImageConstPtr image = message.instantiate<sensor_msgs::Image>();
    if (!image) throw core::IoError(path + ": topic " + topic + " holds " + message.getDataType() + ", not images");
    // toGrey may share the message's data: clone to own it.
    images[image->header.stamp] = toGrey(image).clone();
  }
  return images;
}

}  // namespace

cv::Mat readImageFile(const std::string& path) {
  if (!fs::is_regular_file(path)) throw core::IoError(path + ": no such file");
  cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw core::IoError(path + ": cannot read image");
  return image;
}

std::vector<std::string> pngNames(const std::string& dir) {
  if (!fs::is_directory(dir)) throw core::IoError(dir + ": no such directory");
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".png") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw core::IoError(dir + ": no .png images");
  return names;
}

std::vector<ImagePairPaths> kittiRawPairs(const std::string& drive_dir) {
  const fs::path left_dir = fs::path(drive_dir) / "image_00" / "data";
  const fs::path right_dir = fs::path(drive_dir) / "image_01" / "data";
  const std::vector<std::string> left = pngNames(left_dir.string());
  const std::vector<std::string> right = pngNames(right_dir.string());
  if (left.size() != right.size()) {
    throw core::IoError(drive_dir + ": image_00/data holds " + std::to_string(left.size()) + " images, image_01/data " +
                        std::to_string(right.size()));
  }
  std::vector<ImagePairPaths> pairs;
  for (size_t i = 0; i < left.size(); ++i)
    pairs.push_back({(left_dir / left[i]).string(), (right_dir / right[i]).string()});
  return pairs;
}

BagImages readBagImages(const std::string& path, const std::string& left_topic, const std::string& right_topic) {
  if (!fs::is_regular_file(path)) throw core::IoError(path + ": no such file");
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw core::IoError(path + ": cannot read bag: " + e.what());
  }
  BagImages result;
  const std::map<ros::Time, cv::Mat> left = topicImages(bag, path, left_topic);
  if (right_topic.empty()) {
    for (const auto& [stamp, image] : left) result.left.push_back(image);
    return result;
  }
  const std::map<ros::Time, cv::Mat> right = topicImages(bag, path, right_topic);
  for (const auto& [stamp, image] : left) {
    const auto partner = right.find(stamp);
    if (partner == right.end()) continue;
    result.left.push_back(image);
    result.right.push_back(partner->second);
  }
  result.unpaired = static_cast<int>(left.size() + right.size() - 2 * result.left.size());
  if (result.left.empty()) {
    throw core::IoError(path + ": no image of " + left_topic + " has the stamp of an image of " + right_topic);
  }
  return result;
}

}  // namespace oneshot_calib::tools
