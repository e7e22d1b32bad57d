#pragma once
/// Stereo image pairs in rosbags: written on kitti2bag's grey-camera topics, read
/// from any two topics (rosbag C++ API, no ROS master needed).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <ros/time.h>

#include "oneshot_calib/geometry/stereo_calibration.h"

namespace oneshot_calib::tools {

constexpr const char* kLeftImageTopic = "/kitti/camera_gray_left/image_raw";
constexpr const char* kRightImageTopic = "/kitti/camera_gray_right/image_raw";
constexpr const char* kLeftCameraInfoTopic = "/kitti/camera_gray_left/camera_info";
constexpr const char* kRightCameraInfoTopic = "/kitti/camera_gray_right/camera_info";
constexpr const char* kLeftFrameId = "camera_gray_left";
constexpr const char* kRightFrameId = "camera_gray_right";
/// KITTI's colour cameras 02, 03 (kitti2bag's topics and frames).
constexpr const char* kColourImageTopics[] = {"/kitti/camera_color_left/image_raw",
                                              "/kitti/camera_color_right/image_raw"};
constexpr const char* kColourFrameIds[] = {"camera_color_left", "camera_color_right"};
/// Header stamp and bag time of the first frame of the synthetic bags (synth_scene,
/// synth_drive): 2011-09-26 00:00:00 UTC, KITTI's recording day, fixed so that the same
/// seed gives the same bag.
constexpr std::uint32_t kSyntheticFirstStampSec = 1316995200;

/// Writes stereo pairs one at a time, as writeStereoBag does (a drive's frames).
class StereoBagWriter {
 public:
  /// Opens path for writing; throws core::IoError naming the file on failure. With a
  /// calibration, every pair also gets each camera's camera_info on kitti2bag's
  /// topics (kLeftCameraInfoTopic, kRightCameraInfoTopic): raw size, K, D, R = R_rect,
  /// P = P_rect (core::cameraInfoFromStereo), the image's header.
  explicit StereoBagWriter(const std::string& path,
                           const std::optional<core::StereoCalibration>& calibration = std::nullopt);
  ~StereoBagWriter();
  /// left and right (CV_8UC1) as mono8 images with header stamp and bag time `stamp`,
  /// and their camera_info when the writer has a calibration; colour (CV_8UC3, at most
  /// two: cameras 02, 03) as bgr8 on kColourImageTopics.
  void write(const cv::Mat& left, const cv::Mat& right, const ros::Time& stamp,
             const std::vector<cv::Mat>& colour = {});
  /// Flushes and closes the bag; throws core::IoError on failure.
  void close();

 private:
  struct Bag;
  std::string path_;
  std::unique_ptr<Bag> bag_;
};

/// Writes left and right (CV_8UC1) as sensor_msgs/Image mono8, frame ids
/// camera_gray_left / camera_gray_right, `frames` times (a static scene), frame k
/// with header stamp and bag time first_stamp + k * period_s, the same in both
/// images; colour (CV_8UC3, at most two: cameras 02, 03) beside them as bgr8 on
/// kColourImageTopics. Throws core::IoError naming the file on failure.
void writeStereoBag(const std::string& path, const cv::Mat& left, const cv::Mat& right,
                    const ros::Time& first_stamp, int frames = 1, double period_s = 0.1,
                    const std::vector<cv::Mat>& colour = {});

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
