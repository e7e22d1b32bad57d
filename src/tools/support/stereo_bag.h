#pragma once
/// Stereo image pairs in rosbags: written on kitti2bag's grey-camera topics, read
/// from any two topics (rosbag C++ API, no ROS master needed).
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <ros/time.h>

namespace oneshot_calib::tools {

constexpr const char* kLeftImageTopic = "/kitti/camera_gray_left/image_raw";
constexpr const char* kRightImageTopic = "/kitti/camera_gray_right/image_raw";
constexpr const char* kLeftFrameId = "camera_gray_left";
constexpr const char* kRightFrameId = "camera_gray_right";

/// Writes left and right (CV_8UC1) as sensor_msgs/Image mono8, frame ids
/// camera_gray_left / camera_gray_right, `frames` times (a static scene), frame k
/// with header stamp and bag time first_stamp + k * period_s, the same in both
/// images. Throws std::runtime_error naming the file on failure.
void writeStereoBag(const std::string& path, const cv::Mat& left, const cv::Mat& right,
                    const ros::Time& first_stamp, int frames = 1, double period_s = 0.1);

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
