// The nodelets of the package (nodelet_plugins.xml): each node class as a nodelet.
#include "oneshot_calib/ros/node_nodelet.h"

#include <pluginlib/class_list_macros.hpp>

#include "oneshot_calib/ros/board_detector_node.h"
#include "oneshot_calib/ros/stereo_calibrator_node.h"
#include "oneshot_calib/ros/stereo_odometry_node.h"
#include "oneshot_calib/ros/stereo_rectifier_node.h"

namespace oneshot_calib {

using BoardDetectorNodelet = NodeNodelet<BoardDetectorNode>;
using StereoCalibratorNodelet = NodeNodelet<StereoCalibratorNode>;
using StereoOdometryNodelet = NodeNodelet<StereoOdometryNode>;
using StereoRectifierNodelet = NodeNodelet<StereoRectifierNode>;

}  // namespace oneshot_calib

PLUGINLIB_EXPORT_CLASS(oneshot_calib::BoardDetectorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(oneshot_calib::StereoCalibratorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(oneshot_calib::StereoRectifierNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(oneshot_calib::StereoOdometryNodelet, nodelet::Nodelet)
