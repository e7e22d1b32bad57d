#include "oneshot_calib/ros/stereo_calibrator_node.h"

#include <Eigen/Geometry>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/SetCameraInfo.h>

#include <cstdio>
#include <utility>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/ros/board_conversions.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "oneshot_calib/ros/node_options_schema.h"
#include "oneshot_calib/ros/option_parameters.h"
#include "oneshot_calib/io/board_catalogue_yaml.h"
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
  for (const core::BoardPoseEstimate& pose : result.board_poses) {
    const double square = pose.square_m;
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
  readOptionParameters(pnh_, &node_options_);
  readOptionParameters(pnh_, &sync_options_);
  if (!node_options_.boards.empty()) {
    if (pnh_.hasParam("square_m"))
      throw core::InvalidInputError("give ~boards (a board catalogue) or ~square_m, not both");
    boards_ = core::readBoardCatalogue(node_options_.boards);
  }
  if (node_options_.min_frames > node_options_.max_frames)
    throw core::InvalidInputError("~min_frames must not exceed ~max_frames");
}

StereoCalibratorNode::StereoCalibratorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh) {
  readParameters();

  left_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("left/camera_info", 1, true);
  if (!node_options_.mono) right_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("right/camera_info", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("board_markers", 1, true);
  const auto queue = static_cast<uint32_t>(sync_options_.queue_size);
  if (node_options_.mono) {
    left_sub_.registerCallback(&StereoCalibratorNode::onMono, this);
  } else {
    sync_ = std::make_unique<StereoSynchronizer<BoardDetections>>(
        left_sub_, right_sub_, sync_options_,
        [this](const DetectionsPtr& left, const DetectionsPtr& right) { onPair(left, right); },
        [this](const DetectionsPtr& msg, core::CameraId camera) { onUnpaired(msg, camera); });
    right_sub_.subscribe(nh_, "right/boards", queue);
  }
  left_sub_.subscribe(nh_, "left/boards", queue);
  calibrate_srv_ = pnh_.advertiseService("calibrate", &StereoCalibratorNode::onCalibrate, this);
}

void StereoCalibratorNode::onPair(const DetectionsPtr& left, const DetectionsPtr& right) {
  guard_.run("boards", [&] { addFrame(left, right); });
}

void StereoCalibratorNode::onMono(const DetectionsPtr& left) {
  guard_.run("boards", [&] { addFrame(left, nullptr); });
}

void StereoCalibratorNode::onUnpaired(const DetectionsPtr& msg, core::CameraId camera) {
  ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %s/boards at %.6f has no %s/boards of the same stamp; dropped",
                    core::cameraName(camera), msg->header.stamp.toSec(),
                    core::cameraName(core::otherCamera(camera)));
}

void StereoCalibratorNode::addFrame(const DetectionsPtr& left, const DetectionsPtr& right) {
  core::CalibrationFrame frame;
  try {
    frame.left_size_px = imageSizeFromMsg(*left);
    frame.left = boardsFromMsg(*left);
    if (right) {
      frame.right_size_px = imageSizeFromMsg(*right);
      frame.right = boardsFromMsg(*right);
    }
  } catch (const core::Error& e) {
    ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: boards at %.6f dropped: %s", left->header.stamp.toSec(),
                      e.what());
    return;
  }
  size_t received = 0;
  {
    const std::lock_guard<std::mutex> lock(frames_mutex_);
    if (frames_.size() >= static_cast<size_t>(node_options_.max_frames)) {
      frames_.pop_front();
      ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %d frames kept (~max_frames): the oldest frame dropped",
                        node_options_.max_frames);
    }
    frames_.push_back(std::move(frame));
    received = ++frames_received_;
    last_stamp_ = left->header.stamp;
    ROS_INFO("stereo_calibrator: frame %zu (%zu kept): %zu left, %zu right boards", received, frames_.size(),
             frames_.back().left.size(), frames_.back().right.size());
  }
  if (node_options_.min_frames > 0 && received == static_cast<size_t>(node_options_.min_frames)) {
    std::string message;
    requestSolve(&message);
    ROS_INFO("stereo_calibrator: %s", message.c_str());
  }
}

bool StereoCalibratorNode::onCalibrate(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  response.success = requestSolve(&response.message);
  return true;
}

bool StereoCalibratorNode::requestSolve(std::string* message) {
  std::vector<core::CalibrationFrame> frames;
  ros::Time stamp;
  {
    const std::lock_guard<std::mutex> lock(frames_mutex_);
    frames.assign(frames_.begin(), frames_.end());
    stamp = last_stamp_;
  }
  if (frames.empty()) {
    *message = "no frame with boards from both cameras yet";
    ROS_WARN("stereo_calibrator: %s", message->c_str());
    return false;
  }
  const size_t count = frames.size();
  const OneSlotWorker::Submitted submitted = worker_.submit([this, frames = std::move(frames), stamp] {
    guard_.run("solve", [&] { solve(frames, stamp); });
  });
  *message = "solve of " + std::to_string(count) + " frame(s) ";
  switch (submitted) {
    case OneSlotWorker::Submitted::kStarted: *message += "started"; break;
    case OneSlotWorker::Submitted::kQueued: *message += "queued behind the running one"; break;
    case OneSlotWorker::Submitted::kReplacedQueued: *message += "queued, replacing the one waiting"; break;
  }
  const std::lock_guard<std::mutex> lock(outcome_mutex_);
  if (!last_outcome_.empty()) *message += "; last solve: " + last_outcome_;
  return true;
}

void StereoCalibratorNode::solve(const std::vector<core::CalibrationFrame>& frames, const ros::Time& stamp) {
  core::CalibrationProblem problem;
  problem.stereo = !node_options_.mono;
  problem.frames = frames;
  problem.options = options_;
  problem.boards = boards_;
  core::CalibrationResult result;
  core::CalibrationOutputs outputs;
  try {
    result = core::StereoCalibrator().calibrate(problem);
    outputs = core::makeCalibrationOutputs(result, output_options_);
  } catch (const core::Error& e) {
    const std::string outcome = std::string("calibration of ") + std::to_string(frames.size()) +
                                " frame(s) failed: " + e.what();
    ROS_ERROR("stereo_calibrator: %s", outcome.c_str());
    const std::lock_guard<std::mutex> lock(outcome_mutex_);
    last_outcome_ = outcome;
    return;
  }
  ROS_INFO("stereo_calibrator: %zu frame(s)\n%s", frames.size(), core::calibrationSummary(result).c_str());
  if (!result.left_out_boards.empty()) {
    ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %zu detected board(s) left out (~boards), e.g. %s",
                      result.left_out_boards.size(), core::leftOutText(result.left_out_boards.front()).c_str());
  }
  char text[128];
  if (node_options_.mono) {
    std::snprintf(text, sizeof(text), "rms %.4f px (left camera alone), %zu frame(s)", result.rms_total_px,
                  frames.size());
  } else {
    std::snprintf(text, sizeof(text), "rms %.4f px (left %.4f, right %.4f), %zu frame(s)", result.rms_total_px,
                  result.rms_left_px, result.rms_right_px, frames.size());
  }
  std::string outcome = text;
  // Files first: whoever sees the camera_info finds them written.
  if (!node_options_.output_dir.empty()) {
    try {
      outcome += ", written to " + core::writeCalibrationOutputs(node_options_.output_dir, result, output_options_).folder;
    } catch (const core::Error& e) {
      outcome += std::string(", but ") + e.what();
      ROS_ERROR("stereo_calibrator: %s", e.what());
    }
  }
  {
    const std::lock_guard<std::mutex> lock(outcome_mutex_);
    last_outcome_ = outcome;
  }
  sensor_msgs::CameraInfo left = toMsg(outputs.left);
  left.header.frame_id = node_options_.left_frame_id;
  left.header.stamp = stamp;
  std::optional<sensor_msgs::CameraInfo> right;
  if (outputs.right) {
    right = toMsg(*outputs.right);
    right->header.frame_id = node_options_.right_frame_id;
    right->header.stamp = stamp;
  }
  publish(result, left, right, stamp);
  if (node_options_.commit_to_driver) {
    commitToDriver("left", left);
    if (right) commitToDriver("right", *right);
  }
}

void StereoCalibratorNode::publish(const core::CalibrationResult& result, const sensor_msgs::CameraInfo& left,
                                   const std::optional<sensor_msgs::CameraInfo>& right, const ros::Time& stamp) {
  left_info_pub_.publish(left);
  markers_pub_.publish(boardMarkers(result, node_options_.left_frame_id, stamp));
  if (!right) return;
  right_info_pub_.publish(*right);

  // X_right = R_right_left X_left + t_right_left: the right camera's pose in the left frame is
  // the inverse, X_left = R_right_left^T X_right - R_right_left^T t_right_left.
  const Eigen::Matrix3d R_left_right = result.rig.R_right_left.transpose();
  const Eigen::Vector3d t_left_right_m = -R_left_right * result.rig.t_right_left_m;
  geometry_msgs::TransformStamped transform;
  transform.header.stamp = stamp;
  transform.header.frame_id = node_options_.left_frame_id;
  transform.child_frame_id = node_options_.right_frame_id;
  transform.transform.translation.x = t_left_right_m.x();
  transform.transform.translation.y = t_left_right_m.y();
  transform.transform.translation.z = t_left_right_m.z();
  transform.transform.rotation = toQuaternion(R_left_right);
  tf_broadcaster_.sendTransform(transform);
}

void StereoCalibratorNode::commitToDriver(const std::string& camera, const sensor_msgs::CameraInfo& info) {
  ros::ServiceClient client = nh_.serviceClient<sensor_msgs::SetCameraInfo>(camera + "/set_camera_info");
  sensor_msgs::SetCameraInfo commit;
  commit.request.camera_info = info;
  if (!client.call(commit)) {
    ROS_ERROR("stereo_calibrator: could not commit the %s calibration: no service %s", camera.c_str(),
              client.getService().c_str());
  } else if (!commit.response.success) {
    ROS_ERROR("stereo_calibrator: %s refused the %s calibration: %s", client.getService().c_str(), camera.c_str(),
              commit.response.status_message.c_str());
  } else {
    ROS_INFO("stereo_calibrator: %s calibration committed to %s", camera.c_str(), client.getService().c_str());
  }
}

}  // namespace oneshot_calib
