#pragma once
/// stereo_rectifier_node (nodelet: oneshot_calib/StereoRectifier): rectifies the pairs
/// of left/image_raw and right/image_raw (paired with message_filters, exact stamp by
/// default) into two rectified cameras of their own, left/rect and right/rect, each
/// an image_transport camera: <side>/rect/image and <side>/rect/camera_info. That
/// camera_info describes the rectified image: its size, zero distortion, K = P's 3x3
/// block, R = I, P = P_rect, the images' stamps and frame ids. Images are only
/// subscribed while someone subscribes to an output; images and camera_info go out as
/// shared pointers (no copies to nodelets in the same manager).
///
/// Parameters (private):
///   ~calibration_file   calib_cam_to_cam.txt or "left.yaml,right.yaml"; if empty,
///                       the calibration comes from the latched left/camera_info and
///                       right/camera_info (as the calibrator publishes them) and is
///                       replaced whenever a different one arrives; camera_info with
///                       binning or an ROI is rejected (throttled error)
///   ~size_rect_px       size of the rectified images, WIDTHxHEIGHT [px]; 0x0 (default): the
///                       calibration's, i.e. a file's S_rect, a camera_info's image size
///                       (the raw size, as image_proc does). The calibrator's P_rect is
///                       made for its own ~size_rect_px (KITTI: 1242x375):
///                       give the rectifier the same
///   ~input_calibration  if set, the input images were rectified with this
///                       calibration (same formats) and are re-rectified through
///                       one composed map
///   ~interpolation      nearest | linear (default) | cubic | lanczos; also a
///                       dynamic_reconfigure parameter (cfg/StereoRectifier.cfg)
///   ~border_value       grey level of pixels with no source (default 0)
///   ~max_image_pixels   largest raw or rectified image [px] (default 2^26): a larger
///                       camera_info is dropped with a throttled error before any map
///                       is allocated, a larger ~size_rect_px ends the node at start;
///                       the last three are the core::RectifierOptions fields (their schema)
///   ~image_transport    transport of the input images (default raw)
///   ~approximate_sync   false: pair images of the same stamp; true: the closest stamps
///   ~queue_size         10: images per side waiting for a partner
///   ~row_lines_px       if > 0, also publish left/rect/image_lines and
///                       right/rect/image_lines: the rectified image as bgr8 with a
///                       horizontal line every row_lines_px rows, to judge row
///                       alignment by eye (default 0: not advertised)
/// Missing calibration, images of the wrong size or a Bayer encoding: a throttled
/// error naming the cause (both sizes); any other failure: a throttled error; the
/// node keeps running.
#include <cv_bridge/cv_bridge.h>
#include <dynamic_reconfigure/server.h>
#include <image_transport/image_transport.h>
#include <image_transport/subscriber_filter.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "oneshot_calib/StereoRectifierConfig.h"
#include "oneshot_calib/geometry/camera_rectifier.h"
#include "oneshot_calib/geometry/camera_id.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/ros/callback_guard.h"
#include "oneshot_calib/ros/node_options.h"
#include "oneshot_calib/ros/stereo_synchronizer.h"

namespace oneshot_calib {

class StereoRectifierNode {
 public:
  /// Throws core::Error if ~calibration_file, ~input_calibration or another parameter
  /// cannot be used.
  StereoRectifierNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  /// What rectifies one camera's images; replaced as a whole (under mutex_).
  struct Calibration {
    core::RectifiedCamera target;
    std::shared_ptr<const core::CameraRectifier> rectifier;
    sensor_msgs::CameraInfo rect_info;  ///< header filled per image
  };
  struct Camera {
    core::CameraId side = core::CameraId::kLeft;
    std::string name;  ///< "left" or "right", also the topic prefix
    image_transport::SubscriberFilter image_sub;
    ros::Subscriber info_sub;
    image_transport::CameraPublisher rect_pub;  ///< <name>/rect/image, <name>/rect/camera_info
    image_transport::Publisher lines_pub;       ///< only with ~row_lines_px > 0
    std::optional<sensor_msgs::CameraInfo> last_info;  ///< the calibration in use (topic mode)
    std::optional<Calibration> calibration;
  };

  /// Every private parameter (the RectifierOptions schema's fields and the node's own);
  /// reads ~input_calibration.
  void readParameters();
  void setUpCamera(Camera& camera, core::CameraId side);
  void updateSubscriptions();
  void onCameraInfo(Camera& camera, const sensor_msgs::CameraInfoConstPtr& msg);
  void onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right);
  void rectify(Camera& camera, const sensor_msgs::ImageConstPtr& msg);
  void publishRowLines(Camera& camera, const cv_bridge::CvImageConstPtr& rectified);
  void onReconfigure(const StereoRectifierConfig& config, uint32_t level);
  /// Builds the camera's rectifier for `target` at ~size_rect_px (if set),
  /// from ~input_calibration's rectified images if set. Locks mutex_.
  void setCalibration(Camera& camera, const core::RectifiedCamera& target);
  Calibration makeCalibration(const Camera& camera, const core::RectifiedCamera& target) const;

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  image_transport::ImageTransport transport_;
  image_transport::TransportHints hints_;
  core::RectifierOptions options_;
  RectifierNodeOptions node_options_;
  StereoSyncOptions sync_options_;
  std::optional<core::StereoCalibration> input_calibration_;
  CallbackGuard guard_{"stereo_rectifier"};
  mutable std::mutex mutex_;  ///< guards options_ and the cameras' calibration
  std::mutex subscription_mutex_;
  bool subscribed_ = false;
  Camera left_;
  Camera right_;
  std::unique_ptr<StereoSynchronizer<sensor_msgs::Image>> sync_;
  std::unique_ptr<dynamic_reconfigure::Server<StereoRectifierConfig>> reconfigure_;
};

}  // namespace oneshot_calib
