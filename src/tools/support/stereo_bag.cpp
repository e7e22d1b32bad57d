#include "stereo_bag.h"

#include <filesystem>
#include <map>
#include <stdexcept>

#include <cv_bridge/cv_bridge.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "oneshot_calib/ros/grey_image.h"

namespace oneshot_calib::tools {
namespace {

sensor_msgs::ImagePtr monoMessage(const cv::Mat& image, const char* frame_id, const ros::Time& stamp) {
  if (image.type() != CV_8UC1) throw std::runtime_error("stereo bag images must be CV_8UC1");
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = frame_id;
  return cv_bridge::CvImage(header, sensor_msgs::image_encodings::MONO8, image).toImageMsg();
}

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

struct StereoBagWriter::Bag {
  rosbag::Bag bag;
  std::optional<sensor_msgs::CameraInfo> left_info, right_info;
};

StereoBagWriter::StereoBagWriter(const std::string& path, const std::optional<core::StereoCalibration>& calibration)
    : path_(path), bag_(std::make_unique<Bag>()) {
  if (calibration) {
    bag_->left_info = toMsg(core::cameraInfoFromStereo(*calibration, core::CameraId::kLeft, kLeftFrameId));
    bag_->right_info = toMsg(core::cameraInfoFromStereo(*calibration, core::CameraId::kRight, kRightFrameId));
  }
  try {
    bag_->bag.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw core::IoError("cannot write bag " + path + ": " + e.what());
  }
}

StereoBagWriter::~StereoBagWriter() = default;

void StereoBagWriter::write(const cv::Mat& left, const cv::Mat& right, const ros::Time& stamp,
                            const std::vector<cv::Mat>& colour) {
  if (colour.size() > std::size(kColourImageTopics)) throw std::runtime_error("a stereo bag holds two colour cameras");
  try {
    const sensor_msgs::ImagePtr left_image = monoMessage(left, kLeftFrameId, stamp);
    const sensor_msgs::ImagePtr right_image = monoMessage(right, kRightFrameId, stamp);
    if (bag_->left_info) {
      bag_->left_info->header = left_image->header;
      bag_->right_info->header = right_image->header;
      bag_->bag.write(kLeftCameraInfoTopic, stamp, *bag_->left_info);
      bag_->bag.write(kRightCameraInfoTopic, stamp, *bag_->right_info);
    }
    bag_->bag.write(kLeftImageTopic, stamp, left_image);
    bag_->bag.write(kRightImageTopic, stamp, right_image);
    for (size_t c = 0; c < colour.size(); ++c) {
      if (colour[c].type() != CV_8UC3) throw std::runtime_error("stereo bag colour images must be CV_8UC3");
      std_msgs::Header header;
      header.stamp = stamp;
      header.frame_id = kColourFrameIds[c];
      bag_->bag.write(kColourImageTopics[c], stamp,
                      cv_bridge::CvImage(header, sensor_msgs::image_encodings::BGR8, colour[c]).toImageMsg());
    }
  } catch (const rosbag::BagException& e) {
    throw core::IoError("cannot write bag " + path_ + ": " + e.what());
  }
}

void StereoBagWriter::close() {
  try {
    bag_->bag.close();
  } catch (const rosbag::BagException& e) {
    throw core::IoError("cannot write bag " + path_ + ": " + e.what());
  }
}

void writeStereoBag(const std::string& path, const cv::Mat& left, const cv::Mat& right,
                    const ros::Time& first_stamp, int frames, double period_s, const std::vector<cv::Mat>& colour) {
  StereoBagWriter writer(path);
  for (int k = 0; k < frames; ++k) writer.write(left, right, first_stamp + ros::Duration(k * period_s), colour);
  writer.close();
}

BagImages readBagImages(const std::string& path, const std::string& left_topic, const std::string& right_topic) {
  if (!std::filesystem::is_regular_file(path)) throw core::IoError(path + ": no such file");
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
