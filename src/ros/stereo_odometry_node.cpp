#include "oneshot_calib/ros/stereo_odometry_node.h"

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/ros/node_options_schema.h"
#include "oneshot_calib/ros/option_parameters.h"

namespace oneshot_calib {
namespace {

Eigen::Matrix<double, 3, 4> projection(const sensor_msgs::CameraInfo& info) {
  Eigen::Matrix<double, 3, 4> P;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) P(r, c) = info.P[static_cast<size_t>(4 * r + c)];
  }
  return P;
}

geometry_msgs::Pose poseMsg(const Eigen::Isometry3d& T) {
  geometry_msgs::Pose pose;
  pose.position.x = T.translation().x();
  pose.position.y = T.translation().y();
  pose.position.z = T.translation().z();
  const Eigen::Quaterniond q(T.rotation());
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

}  // namespace

void StereoOdometryNode::readParameters() {
  readOptionParameters(private_nh_, &front_end_options_);
  readOptionParameters(private_nh_, &back_end_options_);
  core::checkOptions(front_end_options_);
  core::checkOptions(back_end_options_);
  readOptionParameters(private_nh_, &node_options_);
  readOptionParameters(private_nh_, &sync_options_);
  if (node_options_.odom_frame.empty()) throw core::InvalidInputError("~odom_frame must not be empty");
}

StereoOdometryNode::StereoOdometryNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), transport_(nh), hints_("raw", ros::TransportHints(), private_nh) {
  readParameters();
  sync_ = std::make_unique<StereoSynchronizer<sensor_msgs::Image>>(
      left_sub_, right_sub_, sync_options_,
      [this](const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right) {
        guard_.run("images", [&] { onPair(left, right); });
      },
      [](const sensor_msgs::ImageConstPtr& msg, core::CameraId camera) {
        ROS_WARN_THROTTLE(5.0, "stereo_odometry: %s image at %.6f has no %s image of the same stamp; dropped",
                          core::cameraName(camera), msg->header.stamp.toSec(),
                          core::cameraName(core::otherCamera(camera)));
      });
  odometry_pub_ = nh_.advertise<nav_msgs::Odometry>("odometry", 10);
  path_pub_ = nh_.advertise<nav_msgs::Path>("path", 1, true);
  left_info_sub_ = nh_.subscribe<sensor_msgs::CameraInfo>(
      "left/rect/camera_info", 1, [this](const sensor_msgs::CameraInfoConstPtr& msg) {
        guard_.run("camera_info", [&] {
          left_info_ = msg;
          processWaitingPair();
        });
      });
  right_info_sub_ = nh_.subscribe<sensor_msgs::CameraInfo>(
      "right/rect/camera_info", 1, [this](const sensor_msgs::CameraInfoConstPtr& msg) {
        guard_.run("camera_info", [&] {
          right_info_ = msg;
          processWaitingPair();
        });
      });
  const auto queue = static_cast<uint32_t>(sync_options_.queue_size);
  left_sub_.subscribe(transport_, "left/rect/image", queue, hints_);
  right_sub_.subscribe(transport_, "right/rect/image", queue, hints_);
}

void StereoOdometryNode::useCamera(const sensor_msgs::CameraInfo& left, const sensor_msgs::CameraInfo& right) {
  if (odometry_ && left.P == P_left_ && right.P == P_right_) return;
  const core::RectifiedStereoCamera camera =
      core::RectifiedStereoCamera::fromProjections(projection(left), projection(right));
  odometry_.emplace(camera, back_end_options_);
  front_end_.emplace(front_end_options_);
  P_left_ = left.P;
  P_right_ = right.P;
  path_.poses.clear();
  ROS_INFO("stereo_odometry: camera fx %.2f px, cx %.2f px, cy %.2f px, baseline %.4f m; odometry starts", camera.fx_px,
           camera.cx_px, camera.cy_px, camera.baseline_m);
}

void StereoOdometryNode::processWaitingPair() {
  if (!waiting_left_ || !left_info_ || !right_info_) return;
  const sensor_msgs::ImageConstPtr left = waiting_left_, right = waiting_right_;
  waiting_left_.reset();
  waiting_right_.reset();
  onPair(left, right);
}

void StereoOdometryNode::onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right) {
  if (!left_info_ || !right_info_) {
    // A rectifier's camera_info travels beside its images: the first pair may come first.
    if (waiting_left_) {
      ROS_ERROR_THROTTLE(5.0, "stereo_odometry: no camera_info yet on %s and %s; pair at %.6f dropped",
                         left_info_sub_.getTopic().c_str(), right_info_sub_.getTopic().c_str(),
                         waiting_left_->header.stamp.toSec());
    }
    waiting_left_ = left;
    waiting_right_ = right;
    return;
  }
  useCamera(*left_info_, *right_info_);
  cv_bridge::CvImageConstPtr left_image, right_image;
  try {
    left_image = cv_bridge::toCvShare(left, sensor_msgs::image_encodings::MONO8);
    right_image = cv_bridge::toCvShare(right, sensor_msgs::image_encodings::MONO8);
  } catch (const cv_bridge::Exception& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_odometry: image: %s", e.what());
    return;
  }
  core::TrackedFrame frame;
  try {
    frame = front_end_->process(left_image->image, right_image->image);
  } catch (const core::InvalidInputError& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_odometry: %s", e.what());
    return;
  }
  const core::OdometryStep step = odometry_->add(frame);
  if (odometry_->frames() > 1 && !step.valid) {
    ROS_WARN_THROTTLE(5.0, "stereo_odometry: %d inliers at %.6f; the previous motion is kept", step.inliers,
                      left->header.stamp.toSec());
  }
  publish(left->header, step.T_0_k);
}

void StereoOdometryNode::publish(const std_msgs::Header& header, const Eigen::Isometry3d& T_odom_left) {
  const geometry_msgs::Pose pose = poseMsg(T_odom_left);
  nav_msgs::Odometry odometry;
  odometry.header.stamp = header.stamp;
  odometry.header.frame_id = node_options_.odom_frame;
  odometry.child_frame_id = header.frame_id;
  odometry.pose.pose = pose;
  odometry_pub_.publish(odometry);

  geometry_msgs::PoseStamped stamped;
  stamped.header = odometry.header;
  stamped.pose = pose;
  path_.header = odometry.header;
  path_.poses.push_back(stamped);
  path_pub_.publish(path_);

  geometry_msgs::TransformStamped transform;
  transform.header = odometry.header;
  transform.child_frame_id = header.frame_id;
  transform.transform.translation.x = pose.position.x;
  transform.transform.translation.y = pose.position.y;
  transform.transform.translation.z = pose.position.z;
  transform.transform.rotation = pose.orientation;
  tf_broadcaster_.sendTransform(transform);
}

}  // namespace oneshot_calib
