#include "oneshot_calib/ros/board_detector_node.h"

#include <chrono>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include <boost/any.hpp>
#include <boost/make_shared.hpp>
#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/detection/board_drawing.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/board_conversions.h"
#include "oneshot_calib/ros/grey_image.h"
#include "oneshot_calib/ros/option_parameters.h"

namespace oneshot_calib {

core::DetectorOptions detectorOptionsFromParams(const ros::NodeHandle& pnh) {
  core::DetectorOptions options;
  readOptionParameters(pnh, &options);
  return options;
}

core::DetectorOptions detectorOptionsFromConfig(const BoardDetectorConfig& config) {
  std::map<std::string, boost::any> values;
  for (const BoardDetectorConfig::AbstractParamDescriptionConstPtr& param :
       BoardDetectorConfig::__getParamDescriptions__()) {
    param->getValue(config, values[param->name]);
  }
  core::DetectorOptions options;
  core::forEachOption(options, [&values](const core::OptionSpec& spec, auto& field) {
    const auto value = values.find(spec.name);
    if (value == values.end()) throw core::InvalidInputError(std::string("cfg/BoardDetector.cfg lacks ") + spec.name);
    field = boost::any_cast<std::decay_t<decltype(field)>>(value->second);
    core::checkOptionRange(spec, field);
  });
  return options;
}

BoardDetectorNode::BoardDetectorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : detector_(std::make_shared<const core::BoardDetector>(detectorOptionsFromParams(pnh))),
      transport_(nh),
      reconfigure_(pnh) {
  boards_pub_ = ros::NodeHandle(nh).advertise<oneshot_calib::BoardDetections>("boards", 10);
  annotated_pub_ = transport_.advertise("image_annotated", 1);
  reconfigure_.setCallback([this](const BoardDetectorConfig& config, uint32_t level) { onReconfigure(config, level); });
  image_sub_ = transport_.subscribe("image", 2, &BoardDetectorNode::onImage, this,
                                    image_transport::TransportHints("raw", ros::TransportHints(), pnh));
  ROS_INFO("board_detector: detecting boards in %s (transport %s)", image_sub_.getTopic().c_str(),
           image_sub_.getTransport().c_str());
}

std::shared_ptr<const core::BoardDetector> BoardDetectorNode::detector() const {
  const std::lock_guard<std::mutex> lock(detector_mutex_);
  return detector_;
}

void BoardDetectorNode::onReconfigure(const BoardDetectorConfig& config, uint32_t) {
  try {
    auto detector = std::make_shared<const core::BoardDetector>(detectorOptionsFromConfig(config));
    const std::lock_guard<std::mutex> lock(detector_mutex_);
    detector_ = std::move(detector);
  } catch (const std::exception& e) {
    ROS_ERROR("board_detector: reconfiguration rejected, the detector keeps its options: %s", e.what());
  }
}

void BoardDetectorNode::onImage(const sensor_msgs::ImageConstPtr& msg) {
  guard_.run("image", [&] { detect(msg); });
}

void BoardDetectorNode::detect(const sensor_msgs::ImageConstPtr& msg) {
  const std::shared_ptr<const core::BoardDetector> detector = this->detector();
  cv::Mat grey;
  std::vector<core::Board> boards;
  double detect_ms = 0.0;
  try {
    grey = toGrey(msg);
    const auto start = std::chrono::steady_clock::now();
    boards = detector->detect(grey);
    detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  } catch (const core::Error& e) {
    ROS_WARN_THROTTLE(5.0, "board_detector: dropped an image from %s (stamp %.6f): %s",
                      image_sub_.getTopic().c_str(), msg->header.stamp.toSec(), e.what());
    return;
  }
  const boost::shared_ptr<oneshot_calib::BoardDetections> detections =
      boost::make_shared<oneshot_calib::BoardDetections>();
  detections->header = msg->header;
  detections->image_width = msg->width;
  detections->image_height = msg->height;
  detections->detection_time_ms = detect_ms;
  detections->boards.reserve(boards.size());
  for (const core::Board& b : boards) detections->boards.push_back(toMsg(b));
  boards_pub_.publish(boost::shared_ptr<const oneshot_calib::BoardDetections>(detections));
  ROS_DEBUG("board_detector: %zu boards in %.1f ms", boards.size(), detect_ms);

  if (annotated_pub_.getNumSubscribers() > 0) {
    annotated_pub_.publish(
        cv_bridge::CvImage(msg->header, sensor_msgs::image_encodings::BGR8, core::drawBoards(grey, boards))
            .toImageMsg());
  }
}

}  // namespace oneshot_calib
