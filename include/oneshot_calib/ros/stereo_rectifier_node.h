#pragma once
/// stereo_rectifier_node: rectifies left/image_raw and right/image_raw into
/// left/image_rect and right/image_rect, with left/camera_info_rect and
/// right/camera_info_rect (rectified P, zero distortion, the images' stamps and
/// frame ids). Each camera is handled on its own; images are only subscribed
/// while someone subscribes to that camera's outputs.
///
/// Parameters (private):
///   ~calibration_file   calib_cam_to_cam.txt or "left.yaml,right.yaml"; if empty,
///                       the calibration comes from the latched left/camera_info and
///                       right/camera_info (as the calibrator publishes them) and is
///                       replaced whenever a different one arrives
///   ~input_calibration  if set, the input images were rectified with this
///                       calibration (same formats) and are re-rectified through
///                       one composed map
///   ~interpolation      nearest | linear (default) | cubic | lanczos
///   ~border_value       grey level of pixels with no source (default 0); both are
///                       the core::RectifierOptions fields (their schema)
///   ~image_transport    transport of the input images (default raw)
///   ~row_lines_px       if > 0, also publish left/image_rect_lines and
///                       right/image_rect_lines: the rectified image as bgr8 with a
///                       horizontal line every row_lines_px rows, to judge row
///                       alignment by eye (default 0: not advertised)
/// Missing calibration, images of the wrong size or a Bayer encoding: a throttled
/// error naming the cause (both sizes); the node keeps running.
#include <cv_bridge/cv_bridge.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <memory>
#include <optional>
#include <string>

#include "oneshot_calib/geometry/camera_rectifier.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/geometry/stereo_side.h"

namespace oneshot_calib {

class StereoRectifierNode {
 public:
  /// Throws core::Error if ~calibration_file or ~input_calibration cannot be used.
  StereoRectifierNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  struct Camera {
    core::StereoSide side = core::StereoSide::kLeft;
    std::string name;  ///< "left" or "right", also the topic prefix
    image_transport::Subscriber image_sub;
    ros::Subscriber info_sub;
    image_transport::Publisher image_pub;
    image_transport::Publisher lines_pub;  ///< only with ~row_lines_px > 0
    ros::Publisher info_pub;
    std::optional<sensor_msgs::CameraInfo> last_info;  ///< the calibration in use (topic mode)
    std::unique_ptr<core::CameraRectifier> rectifier;
    sensor_msgs::CameraInfo rect_info;  ///< header filled per image
  };

  /// Every private parameter (the RectifierOptions schema's fields and the node's own);
  /// reads ~input_calibration.
  void readParameters();
  void setUpCamera(Camera& camera, core::StereoSide side);
  void updateSubscription(Camera& camera);
  void onCameraInfo(Camera& camera, const sensor_msgs::CameraInfoConstPtr& msg);
  void onImage(Camera& camera, const sensor_msgs::ImageConstPtr& msg);
  void publishRowLines(Camera& camera, const cv_bridge::CvImageConstPtr& rectified);
  /// Builds the camera's rectifier for `target` (and ~input_calibration if set).
  void setCalibration(Camera& camera, const core::RectifiedCamera& target);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  image_transport::ImageTransport transport_;
  image_transport::TransportHints hints_;
  core::RectifierOptions options_;
  int row_lines_px_ = 0;
  std::string calibration_file_;
  std::optional<core::KittiCalibration> input_calibration_;
  Camera left_;
  Camera right_;
};

}  // namespace oneshot_calib
