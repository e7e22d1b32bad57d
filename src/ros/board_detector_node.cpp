#include "oneshot_calib/ros/board_detector_node.h"

#include <chrono>
#include <exception>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/detection/board_drawing.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/ros/board_conversions.h"
#include "oneshot_calib/ros/grey_image.h"
#include "oneshot_calib/ros/option_parameters.h"

namespace oneshot_calib {

core::DetectorOptions detectorOptionsFromParams(const ros::NodeHandle& pnh) {
  core::DetectorOptions options;
  readOptionParameters(pnh, &options);
  return options;
}

BoardDetectorNode::BoardDetectorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : detector_(detectorOptionsFromParams(pnh)), transport_(nh) {
  boards_pub_ = ros::NodeHandle(nh).advertise<oneshot_calib::BoardDetections>("boards", 10);
  annotated_pub_ = transport_.advertise("image_annotated", 1);
  image_sub_ = transport_.subscribe("image", 2, &BoardDetectorNode::onImage, this,
                                    image_transport::TransportHints("raw", ros::TransportHints(), pnh));
  ROS_INFO("board_detector: detecting boards in %s (transport %s)", image_sub_.getTopic().c_str(),
           image_sub_.getTransport().c_str());
}

void BoardDetectorNode::onImage(const sensor_msgs::ImageConstPtr& msg) {
  try {
    const cv::Mat grey = toGrey(msg);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<core::Board> boards = detector_.detect(grey);
    const double detect_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    oneshot_calib::BoardDetections detections;
    detections.header = msg->header;
    detections.image_width = msg->width;
    detections.image_height = msg->height;
    detections.detection_time_ms = detect_ms;
    detections.boards.reserve(boards.size());
    for (const core::Board& b : boards) detections.boards.push_back(toMsg(b));
    boards_pub_.publish(detections);
    ROS_DEBUG("board_detector: %zu boards in %.1f ms", boards.size(), detect_ms);

    if (annotated_pub_.getNumSubscribers() > 0) {
      annotated_pub_.publish(
          cv_bridge::CvImage(msg->header, sensor_msgs::image_encodings::BGR8, core::drawBoards(grey, boards))
              .toImageMsg());
    }
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "board_detector: dropped an image from %s (stamp %.6f): %s",
                      image_sub_.getTopic().c_str(), msg->header.stamp.toSec(), e.what());
  }
}

}  // namespace oneshot_calib
