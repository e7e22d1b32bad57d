#include "oneshot_calib/ros/stereo_calibrator_node.h"

#include <Eigen/Geometry>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/ros/board_conversions.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "oneshot_calib/ros/option_parameters.h"
#include "oneshot_calib/io/calibration_output_options_schema.h"

namespace oneshot_calib {
namespace {

constexpr double kWarnPeriodS = 5.0;

geometry_msgs::Quaternion toQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  geometry_msgs::Quaternion msg;
  msg.x = q.x();
  msg.y = q.y();
  msg.z = q.z();
  msg.w = q.w();
  return msg;
}

visualization_msgs::Marker marker(const std::string& frame_id, const ros::Time& stamp, const std::string& ns, int id,
                                  int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.color.a = 1.0;
  return m;
}

/// The core boards of one camera's detections; throws InvalidInputError for a malformed board.
std::vector<core::Board> boardsFromMsg(const BoardDetections& msg) {
  std::vector<core::Board> boards;
  for (const oneshot_calib::Board& board : msg.boards) boards.push_back(fromMsg(board));
  return boards;
}

}  // namespace

visualization_msgs::MarkerArray boardMarkers(const core::CalibrationResult& result, const std::string& frame_id,
                                             const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear = marker(frame_id, stamp, "", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  const double square = result.square_m;
  for (const core::BoardPoseEstimate& pose : result.board_poses) {
    const Eigen::Vector3d centre_b(0.5 * (pose.cols - 1) * square, 0.5 * (pose.rows - 1) * square, 0.0);
    const Eigen::Vector3d centre_0 = pose.R_0b * centre_b + pose.t_0b_m;
    visualization_msgs::Marker board = marker(frame_id, stamp, "boards", pose.target, visualization_msgs::Marker::CUBE);
    board.pose.position.x = centre_0.x();
    board.pose.position.y = centre_0.y();
    board.pose.position.z = centre_0.z();
    board.pose.orientation = toQuaternion(pose.R_0b);
    board.scale.x = (pose.cols + 1) * square;
    board.scale.y = (pose.rows + 1) * square;
    board.scale.z = 0.01;
    board.color.r = 0.9;
    board.color.g = 0.9;
    board.color.b = 0.9;
    board.color.a = 0.8;
    array.markers.push_back(board);

    visualization_msgs::Marker label =
        marker(frame_id, stamp, "labels", pose.target, visualization_msgs::Marker::TEXT_VIEW_FACING);
    label.pose.position = board.pose.position;
    label.pose.position.y -= 0.5 * board.scale.y + 0.1;
    label.pose.orientation.w = 1.0;
    label.scale.z = 0.15;
    label.color.g = 1.0;
    label.text = "board " + std::to_string(pose.target) + " (" + std::to_string(pose.rows) + "x" +
                 std::to_string(pose.cols) + ")";
    array.markers.push_back(label);
  }
  return array;
}

void StereoCalibratorNode::readParameters() {
  readOptionParameters(pnh_, &options_);
  readOptionParameters(pnh_, &output_options_);
  min_frames_ = pnh_.param("min_frames", min_frames_);
  output_dir_ = pnh_.param<std::string>("output_dir", "");
  left_frame_id_ = pnh_.param<std::string>("left_frame_id", "camera_gray_left");
  right_frame_id_ = pnh_.param<std::string>("right_frame_id", "camera_gray_right");
  const int pair_buffer = pnh_.param("pair_buffer", static_cast<int>(pair_buffer_));
  if (min_frames_ < 0) throw core::InvalidInputError("~min_frames must be >= 0");
  if (pair_buffer < 1) throw core::InvalidInputError("~pair_buffer must be >= 1");
  pair_buffer_ = static_cast<size_t>(pair_buffer);
}

StereoCalibratorNode::StereoCalibratorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh) {
  readParameters();

  left_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("left/camera_info", 1, true);
  right_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("right/camera_info", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("board_markers", 1, true);
  left_sub_ = nh_.subscribe<BoardDetections>("left/boards", 10,
                                             [this](const DetectionsPtr& msg) { onBoards(msg, true); });
  right_sub_ = nh_.subscribe<BoardDetections>("right/boards", 10,
                                              [this](const DetectionsPtr& msg) { onBoards(msg, false); });
  calibrate_srv_ = pnh_.advertiseService("calibrate", &StereoCalibratorNode::onCalibrate, this);
}

void StereoCalibratorNode::onBoards(const DetectionsPtr& msg, bool left) {
  std::map<ros::Time, DetectionsPtr>& mine = waiting_[left ? 0 : 1];
  std::map<ros::Time, DetectionsPtr>& other = waiting_[left ? 1 : 0];
  const auto partner = other.find(msg->header.stamp);
  if (partner != other.end()) {
    const DetectionsPtr other_msg = partner->second;
    other.erase(partner);
    addFrame(left ? msg : other_msg, left ? other_msg : msg);
    return;
  }
  mine[msg->header.stamp] = msg;
  while (mine.size() > pair_buffer_) {
    ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %s/boards at %.6f has no %s/boards of the same stamp; dropped",
                      left ? "left" : "right", mine.begin()->first.toSec(), left ? "right" : "left");
    mine.erase(mine.begin());
  }
}

void StereoCalibratorNode::addFrame(const DetectionsPtr& left, const DetectionsPtr& right) {
  core::CalibrationFrame frame;
  try {
    frame.left_size_px = cv::Size(static_cast<int>(left->image_width), static_cast<int>(left->image_height));
    frame.right_size_px = cv::Size(static_cast<int>(right->image_width), static_cast<int>(right->image_height));
    frame.left = boardsFromMsg(*left);
    frame.right = boardsFromMsg(*right);
  } catch (const core::Error& e) {
    ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: boards at %.6f dropped: %s", left->header.stamp.toSec(),
                      e.what());
    return;
  }
  frames_.push_back(frame);
  last_stamp_ = left->header.stamp;
  ROS_INFO("stereo_calibrator: frame %zu: %zu left, %zu right boards", frames_.size(), frame.left.size(),
           frame.right.size());
  if (min_frames_ > 0 && frames_.size() == static_cast<size_t>(min_frames_)) {
    std::string message;
    solve(&message);
  }
}

bool StereoCalibratorNode::onCalibrate(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  response.success = solve(&response.message);
  return true;
}

bool StereoCalibratorNode::solve(std::string* message) {
  if (frames_.empty()) {
    *message = "no frame with boards from both cameras yet";
    ROS_WARN("stereo_calibrator: %s", message->c_str());
    return false;
  }
  core::CalibrationProblem problem;
  problem.stereo = true;
  problem.frames = frames_;
  problem.options = options_;
  core::CalibrationResult result;
  core::CalibrationOutputs outputs;
  try {
    result = core::StereoCalibrator().calibrate(problem);
    outputs = core::makeCalibrationOutputs(result, output_options_);
  } catch (const core::Error& e) {
    *message = std::string("calibration failed: ") + e.what();
    ROS_ERROR("stereo_calibrator: %s", message->c_str());
    return false;
  }
  ROS_INFO("stereo_calibrator: %zu frame(s)\n%s", frames_.size(), core::calibrationSummary(result).c_str());
  char text[128];
  std::snprintf(text, sizeof(text), "rms %.4f px (left %.4f, right %.4f), %zu frame(s)", result.rms_total_px,
                result.rms_left_px, result.rms_right_px, frames_.size());
  *message = text;
  // Files first: whoever sees the camera_info finds them written.
  bool written = true;
  if (!output_dir_.empty()) {
    try {
      core::writeCalibrationOutputs(output_dir_, result, output_options_);
      *message += ", written to " + output_dir_;
    } catch (const core::Error& e) {
      *message += std::string(", but ") + e.what();
      ROS_ERROR("stereo_calibrator: %s", e.what());
      written = false;
    }
  }
  publish(result, outputs);
  return written;
}

void StereoCalibratorNode::publish(const core::CalibrationResult& result, const core::CalibrationOutputs& outputs) {
  sensor_msgs::CameraInfo left = toMsg(outputs.left);
  left.header.frame_id = left_frame_id_;
  left.header.stamp = last_stamp_;
  sensor_msgs::CameraInfo right = toMsg(*outputs.right);
  right.header.frame_id = right_frame_id_;
  right.header.stamp = last_stamp_;
  left_info_pub_.publish(left);
  right_info_pub_.publish(right);

  // X_1 = R_01 X_0 + T_01: the right camera's pose in the left frame is the inverse,
  // X_0 = R_01^T X_1 - R_01^T T_01.
  const Eigen::Matrix3d R_10 = result.rig.R_01.transpose();
  const Eigen::Vector3d t_10 = -R_10 * result.rig.T_01_m;
  geometry_msgs::TransformStamped transform;
  transform.header.stamp = last_stamp_;
  transform.header.frame_id = left_frame_id_;
  transform.child_frame_id = right_frame_id_;
  transform.transform.translation.x = t_10.x();
  transform.transform.translation.y = t_10.y();
  transform.transform.translation.z = t_10.z();
  transform.transform.rotation = toQuaternion(R_10);
  tf_broadcaster_.sendTransform(transform);

  markers_pub_.publish(boardMarkers(result, left_frame_id_, last_stamp_));
}

}  // namespace oneshot_calib
