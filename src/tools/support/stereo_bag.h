#pragma once
/// Writes a stereo image pair to a rosbag on kitti2bag's grey-camera topics
/// (rosbag C++ API, no ROS master needed).
#include <string>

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

}  // namespace oneshot_calib::tools
