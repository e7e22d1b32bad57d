#pragma once
/// ROS node around core::BoardDetector (standalone: board_detector_node; nodelet:
/// oneshot_calib/BoardDetector).
///
/// Subscribes  image            (sensor_msgs/Image through image_transport; the private
///                               parameter ~image_transport picks the transport, default raw)
/// Publishes   boards           (oneshot_calib/BoardDetections, header copied from the image;
///                               published as a shared pointer: no copy to nodelets
///                               in the same manager)
///             image_annotated  (sensor_msgs/Image bgr8, only while someone subscribes)
/// Parameters  ~<field>         one per core::DetectorOptions field, same name and default
///                              (config/detector.yaml lists them with units); all of them
///                              dynamic_reconfigure parameters too (cfg/BoardDetector.cfg):
///                              a new set swaps the detector between two images
///
/// Images it cannot use (unsupported encoding, empty, inconsistent sizes) and detector
/// errors are dropped with a throttled warning naming the problem.
#include <memory>
#include <mutex>

#include <dynamic_reconfigure/server.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include "oneshot_calib/BoardDetectorConfig.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/ros/callback_guard.h"

namespace oneshot_calib {

/// The detector options from the private parameters; fields without a parameter keep
/// the struct's defaults. Throws core::InvalidInputError for a value out of range.
core::DetectorOptions detectorOptionsFromParams(const ros::NodeHandle& pnh);
/// The detector options of a dynamic_reconfigure set. Throws core::InvalidInputError
/// if cfg/BoardDetector.cfg lacks a field of core::DetectorOptions.
core::DetectorOptions detectorOptionsFromConfig(const BoardDetectorConfig& config);

class BoardDetectorNode {
 public:
  /// nh: namespace of the topics; pnh: private namespace of the parameters.
  /// Throws core::InvalidInputError if the detector rejects the options.
  BoardDetectorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  void onImage(const sensor_msgs::ImageConstPtr& msg);
  void detect(const sensor_msgs::ImageConstPtr& msg);
  void onReconfigure(const BoardDetectorConfig& config, uint32_t level);
  std::shared_ptr<const core::BoardDetector> detector() const;

  CallbackGuard guard_{"board_detector"};
  mutable std::mutex detector_mutex_;
  std::shared_ptr<const core::BoardDetector> detector_;  ///< swapped by onReconfigure
  image_transport::ImageTransport transport_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher annotated_pub_;
  ros::Publisher boards_pub_;
  dynamic_reconfigure::Server<BoardDetectorConfig> reconfigure_;
};

}  // namespace oneshot_calib
