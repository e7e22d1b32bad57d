#pragma once
/// Test-node helpers of the odometry rostests: the odometry's outputs as they arrive,
/// and publishers of stereo pairs with their camera_info.
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <string>

namespace oneshot_calib::testing_support {

/// The latest path and odometry of stereo_odometry_node (topics path, odometry).
struct OdometryListener {
  explicit OdometryListener(ros::NodeHandle& nh)
      : path_sub(nh.subscribe<nav_msgs::Path>("path", 10, [this](const nav_msgs::PathConstPtr& msg) { path = msg; })),
        odometry_sub(nh.subscribe<nav_msgs::Odometry>(
            "odometry", 10, [this](const nav_msgs::OdometryConstPtr& msg) { odometry = msg; })) {}
  OdometryListener(const OdometryListener&) = delete;
  OdometryListener& operator=(const OdometryListener&) = delete;

  nav_msgs::PathConstPtr path;
  nav_msgs::OdometryConstPtr odometry;
  ros::Subscriber path_sub, odometry_sub;
};

/// Left and right images and camera_info (latched) on the given topics.
struct StereoPublishers {
  StereoPublishers(ros::NodeHandle& nh, const std::string& left_image, const std::string& right_image,
                   const std::string& left_info, const std::string& right_info)
      : left(nh.advertise<sensor_msgs::Image>(left_image, 10)),
        right(nh.advertise<sensor_msgs::Image>(right_image, 10)),
        left_info(nh.advertise<sensor_msgs::CameraInfo>(left_info, 1, true)),
        right_info(nh.advertise<sensor_msgs::CameraInfo>(right_info, 1, true)) {}

  /// Every topic has a subscriber.
  bool connected() const {
    return left.getNumSubscribers() > 0 && right.getNumSubscribers() > 0 && left_info.getNumSubscribers() > 0 &&
           right_info.getNumSubscribers() > 0;
  }

  ros::Publisher left, right, left_info, right_info;
};

}  // namespace oneshot_calib::testing_support
