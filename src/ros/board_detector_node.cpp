#include "oneshot_calib/ros/board_detector_node.h"

#include <chrono>
#include <exception>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/core/board_drawing.h"
#include "oneshot_calib/ros/board_conversions.h"
#include "oneshot_calib/ros/grey_image.h"

namespace oneshot_calib {

core::DetectorOptions detectorOptionsFromParams(const ros::NodeHandle& pnh) {
  core::DetectorOptions o;
  pnh.param("gaussian_sigma_px", o.gaussian_sigma_px, o.gaussian_sigma_px);
  pnh.param("min_gradient", o.min_gradient, o.min_gradient);
  pnh.param("min_segment_length_px", o.min_segment_length_px, o.min_segment_length_px);
  pnh.param("max_segment_length_ratio", o.max_segment_length_ratio, o.max_segment_length_ratio);
  pnh.param("max_end_gap_ratio", o.max_end_gap_ratio, o.max_end_gap_ratio);
  pnh.param("max_collinear_angle_deg", o.max_collinear_angle_deg, o.max_collinear_angle_deg);
  pnh.param("corner_exclusion_px", o.corner_exclusion_px, o.corner_exclusion_px);
  pnh.param("ransac_iterations", o.ransac_iterations, o.ransac_iterations);
  pnh.param("ransac_inlier_px", o.ransac_inlier_px, o.ransac_inlier_px);
  pnh.param("max_gradient_angle_deg", o.max_gradient_angle_deg, o.max_gradient_angle_deg);
  pnh.param("fit_curvature", o.fit_curvature, o.fit_curvature);
  pnh.param("curvature_min_points", o.curvature_min_points, o.curvature_min_points);
  pnh.param("min_rows", o.min_rows, o.min_rows);
  pnh.param("min_cols", o.min_cols, o.min_cols);
  return o;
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
