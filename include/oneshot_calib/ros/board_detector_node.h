#pragma once
/// ROS node around core::BoardDetector.
///
/// Subscribes  image            (sensor_msgs/Image through image_transport; the private
///                               parameter ~image_transport picks the transport, default raw)
/// Publishes   boards           (oneshot_calib/BoardDetections, header copied from the image)
///             image_annotated  (sensor_msgs/Image bgr8, only while someone subscribes)
/// Parameters  ~<field>         one per core::DetectorOptions field, same name and default
///                              (config/detector.yaml lists them with units)
///
/// Images it cannot use (unsupported encoding, empty, inconsistent sizes) and detector
/// errors are dropped with a throttled warning naming the problem.
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include "oneshot_calib/detection/board_detector.h"

namespace oneshot_calib {

/// The detector options from the private parameters; fields without a parameter keep
/// the struct's defaults. Throws core::InvalidInputError for a value out of range.
core::DetectorOptions detectorOptionsFromParams(const ros::NodeHandle& pnh);

class BoardDetectorNode {
 public:
  /// nh: namespace of the topics; pnh: private namespace of the parameters.
  /// Throws core::InvalidInputError if the detector rejects the options.
  BoardDetectorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  void onImage(const sensor_msgs::ImageConstPtr& msg);

  core::BoardDetector detector_;
  image_transport::ImageTransport transport_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher annotated_pub_;
  ros::Publisher boards_pub_;
};

}  // namespace oneshot_calib
