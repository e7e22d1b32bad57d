#pragma once
/// stereo_odometry_node (nodelet: oneshot_calib/StereoOdometry): the built-in stereo
/// visual odometry (docs/odometry.md) on live rectified pairs, as stereo_rectifier_node
/// publishes them: left/rect/image and right/rect/image (paired with message_filters,
/// exact stamp by default) with left/rect/camera_info and right/rect/camera_info (the
/// latest of each; their P give fx, fy, cx, cy and baseline = -P_right[0,3] / fx).
/// Each pair goes through the odometry front end and the back end's frame-to-frame
/// step (odometry/incremental_odometry.h). The poses are those of the left camera in
/// ~odom_frame, which is the left camera's frame (x right, y down, z forward) at the
/// first pair. A camera_info with another P starts the odometry again at the identity.
///
/// Publishes:
///   odometry  nav_msgs/Odometry: header ~odom_frame and the pair's stamp, child the
///             left image's frame_id, the pose (twist and covariances zero)
///   path      nav_msgs/Path (latched): every pose so far
///   tf        ~odom_frame -> the left image's frame_id
///
/// Parameters (private):
///   the fields of core::OdometryFrontEndOptions and core::OdometryBackEndOptions
///   (their schemas, docs/options.md), e.g. ~fast_threshold, ~min_inliers
///   ~odom_frame         frame of the poses (default "odom")
///   ~image_transport    transport of the input images (default raw)
///   ~approximate_sync   false: pair images of the same stamp; true: the closest stamps
///   ~queue_size         10: images per side waiting for a partner
/// A pair before both camera_info: the latest such pair waits for them (a rectifier's
/// camera_info travels beside its images, so its first pair may arrive first), older
/// ones are dropped with a throttled error. A pair of another size than the odometry's
/// first: a throttled error, the pair is dropped; any other failure: a throttled error;
/// the node keeps running.
#include <image_transport/image_transport.h>
#include <image_transport/subscriber_filter.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <optional>
#include <string>

#include "oneshot_calib/odometry/incremental_odometry.h"
#include "oneshot_calib/odometry/odometry_front_end.h"
#include "oneshot_calib/ros/callback_guard.h"
#include "oneshot_calib/ros/node_options.h"
#include "oneshot_calib/ros/stereo_synchronizer.h"

namespace oneshot_calib {

class StereoOdometryNode {
 public:
  /// Throws core::Error if a parameter cannot be used.
  StereoOdometryNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  /// Every private parameter (the two option schemas' fields and the node's own).
  void readParameters();
  void onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right);
  /// The pair that came before the camera_info, once both camera_info are there.
  void processWaitingPair();
  /// Starts the odometry again if the camera_info's P differ from the ones in use.
  void useCamera(const sensor_msgs::CameraInfo& left, const sensor_msgs::CameraInfo& right);
  void publish(const std_msgs::Header& header, const Eigen::Isometry3d& T_odom_left);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  image_transport::ImageTransport transport_;
  image_transport::TransportHints hints_;
  core::OdometryFrontEndOptions front_end_options_;
  core::OdometryBackEndOptions back_end_options_;
  StereoSyncOptions sync_options_;
  OdometryNodeOptions node_options_;
  CallbackGuard guard_{"stereo_odometry"};
  image_transport::SubscriberFilter left_sub_;
  image_transport::SubscriberFilter right_sub_;
  ros::Subscriber left_info_sub_;
  ros::Subscriber right_info_sub_;
  sensor_msgs::CameraInfoConstPtr left_info_;
  sensor_msgs::CameraInfoConstPtr right_info_;
  sensor_msgs::ImageConstPtr waiting_left_, waiting_right_;  ///< a pair waiting for camera_info
  std::unique_ptr<StereoSynchronizer<sensor_msgs::Image>> sync_;
  ros::Publisher odometry_pub_;
  ros::Publisher path_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  /// The odometry of the current camera (callbacks are single-threaded: ros::spin or
  /// the nodelet's queue).
  boost::array<double, 12> P_left_{}, P_right_{};
  std::optional<core::OdometryFrontEnd> front_end_;
  std::optional<core::IncrementalOdometry> odometry_;
  nav_msgs::Path path_;
};

}  // namespace oneshot_calib
