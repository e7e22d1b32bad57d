#include "oneshot_calib/ros/stereo_calibrator_node.h"

#include <Eigen/Geometry>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/SetCameraInfo.h>

#include <cstdio>
#include <utility>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/multi_camera_calibrator.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/ros/board_conversions.h"
#include "oneshot_calib/ros/calibration_markers.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "oneshot_calib/ros/node_options_schema.h"
#include "oneshot_calib/ros/option_parameters.h"
#include "oneshot_calib/io/board_catalogue_yaml.h"
#include "oneshot_calib/io/calibration_output_options_schema.h"
#include "oneshot_calib/io/multi_camera_outputs.h"

namespace oneshot_calib {
namespace {

constexpr double kWarnPeriodS = 5.0;

/// The core boards of one camera's detections; throws InvalidInputError for a malformed board.
std::vector<core::Board> boardsFromMsg(const BoardDetections& msg) {
  std::vector<core::Board> boards;
  for (const oneshot_calib::Board& board : msg.boards) boards.push_back(fromMsg(board));
  return boards;
}

/// The stereo (or mono) frame of cameras 0 and 1.
core::CalibrationFrame stereoFrame(const core::MultiCameraFrame& frame) {
  core::CalibrationFrame stereo;
  stereo.left_size_px = frame.sizes_px[0];
  stereo.left = frame.boards[0];
  if (frame.boards.size() > 1) {
    stereo.right_size_px = frame.sizes_px[1];
    stereo.right = frame.boards[1];
  }
  return stereo;
}

/// ", written to FOLDER" of write(), or ", but WHY" when it throws (also logged).
template <typename Write>
std::string writtenText(const Write& write) {
  try {
    return ", written to " + write().folder;
  } catch (const core::Error& e) {
    ROS_ERROR("stereo_calibrator: %s", e.what());
    return std::string(", but ") + e.what();
  }
}

std::string sizeText(const cv::Size& size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

}  // namespace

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
  if (node_options_.mono && node_options_.num_cameras != 2)
    throw core::InvalidInputError("~mono calibrates the left camera alone: it excludes ~num_cameras " +
                                  std::to_string(node_options_.num_cameras));
  const int cameras = node_options_.mono ? 1 : node_options_.num_cameras;
  const std::string frame_ids[] = {node_options_.left_frame_id, node_options_.right_frame_id,
                                   node_options_.color_left_frame_id, node_options_.color_right_frame_id};
  for (int k = 0; k < cameras; ++k) {
    cameras_.push_back(cameras > 2 ? "cam_" + core::kittiCameraNumber(k) : core::cameraName(static_cast<core::CameraId>(k)));
    frame_ids_.push_back(frame_ids[k]);
  }
}

StereoCalibratorNode::StereoCalibratorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh) {
  readParameters();

  for (const std::string& camera : cameras_)
    info_pubs_.push_back(nh_.advertise<sensor_msgs::CameraInfo>(camera + "/camera_info", 1, true));
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("board_markers", 1, true);
  for (size_t k = 0; k < cameras_.size(); ++k)
    board_subs_.push_back(std::make_unique<message_filters::Subscriber<BoardDetections>>());
  if (cameras_.size() == 1) {
    board_subs_.front()->registerCallback(
        boost::function<void(const DetectionsPtr&)>([this](const DetectionsPtr& msg) { onGroup({msg}); }));
  } else {
    sync_ = std::make_unique<CameraSynchronizer<BoardDetections>>(
        static_cast<int>(cameras_.size()), sync_options_,
        [this](const std::vector<DetectionsPtr>& msgs) { onGroup(msgs); },
        [this](const DetectionsPtr& msg, int camera) { onUnpaired(msg, camera); });
    for (size_t k = 0; k < cameras_.size(); ++k) sync_->connect(*board_subs_[k], static_cast<int>(k));
  }
  // Camera 0 last, as before: its partners are subscribed when its first message comes.
  const auto queue = static_cast<uint32_t>(sync_options_.queue_size);
  for (size_t k = cameras_.size(); k-- > 0;) board_subs_[k]->subscribe(nh_, cameras_[k] + "/boards", queue);
  calibrate_srv_ = pnh_.advertiseService("calibrate", &StereoCalibratorNode::onCalibrate, this);
}

void StereoCalibratorNode::onGroup(const std::vector<DetectionsPtr>& msgs) {
  guard_.run("boards", [&] { addFrame(msgs); });
}

void StereoCalibratorNode::onUnpaired(const DetectionsPtr& msg, int camera) {
  std::string others;
  for (size_t k = 0; k < cameras_.size(); ++k)
    if (static_cast<int>(k) != camera) others += (others.empty() ? "" : " or ") + cameras_[k] + "/boards";
  ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %s/boards at %.6f has no %s of the same stamp; dropped",
                    cameras_[camera].c_str(), msg->header.stamp.toSec(), others.c_str());
}

std::optional<core::MultiCameraFrame> StereoCalibratorNode::frameFromMsgs(const std::vector<DetectionsPtr>& msgs) {
  core::MultiCameraFrame frame;
  const double stamp_s = msgs.front()->header.stamp.toSec();
  try {
    for (const DetectionsPtr& msg : msgs) {
      frame.sizes_px.push_back(imageSizeFromMsg(*msg));
      frame.boards.push_back(boardsFromMsg(*msg));
    }
  } catch (const core::Error& e) {
    ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: boards at %.6f dropped: %s", stamp_s, e.what());
    return std::nullopt;
  }
  for (size_t k = 0; k < msgs.size(); ++k) {
    // The stereo calibrator takes a frame a camera saw no board in (mono, or boards
    // unpaired); the N-camera solve pairs every camera with camera 00 in each frame.
    if (cameras_.size() > 2 && frame.boards[k].empty()) {
      ROS_ERROR_THROTTLE(kWarnPeriodS, "stereo_calibrator: %s/boards at %.6f has no board: frame dropped",
                         cameras_[k].c_str(), stamp_s);
      return std::nullopt;
    }
    const std::lock_guard<std::mutex> lock(frames_mutex_);
    if (!frames_.empty() && frames_.front().sizes_px[k] != frame.sizes_px[k]) {
      ROS_ERROR_THROTTLE(kWarnPeriodS,
                         "stereo_calibrator: %s/boards at %.6f is of a %s px image, the frames kept of %s px: "
                         "frame dropped",
                         cameras_[k].c_str(), stamp_s, sizeText(frame.sizes_px[k]).c_str(),
                         sizeText(frames_.front().sizes_px[k]).c_str());
      return std::nullopt;
    }
  }
  return frame;
}

void StereoCalibratorNode::addFrame(const std::vector<DetectionsPtr>& msgs) {
  std::optional<core::MultiCameraFrame> frame = frameFromMsgs(msgs);
  if (!frame) return;
  size_t received = 0;
  {
    const std::lock_guard<std::mutex> lock(frames_mutex_);
    if (frames_.size() >= static_cast<size_t>(node_options_.max_frames)) {
      frames_.pop_front();
      ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %d frames kept (~max_frames): the oldest frame dropped",
                        node_options_.max_frames);
    }
    std::string counts;
    for (size_t k = 0; k < cameras_.size(); ++k)
      counts += (k ? ", " : "") + std::to_string(frame->boards[k].size()) + " " + cameras_[k];
    frames_.push_back(std::move(*frame));
    received = ++frames_received_;
    last_stamp_ = msgs.front()->header.stamp;
    ROS_INFO("stereo_calibrator: frame %zu (%zu kept): %s boards", received, frames_.size(), counts.c_str());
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
  std::vector<core::MultiCameraFrame> frames;
  ros::Time stamp;
  {
    const std::lock_guard<std::mutex> lock(frames_mutex_);
    frames.assign(frames_.begin(), frames_.end());
    stamp = last_stamp_;
  }
  if (frames.empty()) {
    *message = cameras_.size() > 2 ? "no frame with boards from every camera yet"
                                   : "no frame with boards from both cameras yet";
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

void StereoCalibratorNode::solve(const std::vector<core::MultiCameraFrame>& frames, const ros::Time& stamp) {
  std::string outcome;
  visualization_msgs::MarkerArray markers;
  std::vector<sensor_msgs::CameraInfo> infos;
  core::MultiCameraRig rig;  // of the cameras calibrated (00 alone with ~mono)
  try {
    if (cameras_.size() > 2) {
      core::MultiCameraProblem problem;
      problem.frames = frames;
      problem.options = options_;
      problem.boards = boards_;
      const core::MultiCameraResult result = core::MultiCameraCalibrator().calibrate(problem);
      infos = multiCameraInfos(result, &outcome);
      rig = result.rig;
      markers = calibrationMarkers(markedBoards(result), rig, cameras_, frame_ids_, stamp);
    } else {
      core::CalibrationProblem problem;
      problem.stereo = cameras_.size() == 2;
      for (const core::MultiCameraFrame& frame : frames) problem.frames.push_back(stereoFrame(frame));
      problem.options = options_;
      problem.boards = boards_;
      const core::CalibrationResult result = core::StereoCalibrator().calibrate(problem);
      infos = stereoInfos(result, &outcome);
      rig = core::MultiCameraRig::fromStereo(result.rig);
      rig.cameras.resize(cameras_.size());
      rig.R_cam_cam0.resize(cameras_.size());
      rig.t_cam_cam0_m.resize(cameras_.size());
      markers = calibrationMarkers(markedBoards(result), rig, cameras_, frame_ids_, stamp);
    }
  } catch (const core::Error& e) {
    outcome = std::string("calibration of ") + std::to_string(frames.size()) + " frame(s) failed: " + e.what();
    ROS_ERROR("stereo_calibrator: %s", outcome.c_str());
    const std::lock_guard<std::mutex> lock(outcome_mutex_);
    last_outcome_ = outcome;
    return;
  }
  outcome += ", " + std::to_string(frames.size()) + " frame(s)";
  {
    const std::lock_guard<std::mutex> lock(outcome_mutex_);
    last_outcome_ = outcome;
  }
  for (size_t k = 0; k < infos.size(); ++k) {
    infos[k].header.frame_id = frame_ids_[k];
    infos[k].header.stamp = stamp;
  }
  publish(infos, markers, rig.R_cam_cam0, rig.t_cam_cam0_m, stamp);
  if (node_options_.commit_to_driver)
    for (size_t k = 0; k < infos.size(); ++k) commitToDriver(cameras_[k], infos[k]);
}

std::vector<sensor_msgs::CameraInfo> StereoCalibratorNode::stereoInfos(const core::CalibrationResult& result,
                                                                       std::string* outcome) {
  const core::CalibrationOutputs outputs = core::makeCalibrationOutputs(result, output_options_);
  ROS_INFO("stereo_calibrator:\n%s", core::calibrationSummary(result).c_str());
  if (!result.left_out_boards.empty()) {
    ROS_WARN_THROTTLE(kWarnPeriodS, "stereo_calibrator: %zu detected board(s) left out (~boards), e.g. %s",
                      result.left_out_boards.size(), core::leftOutText(result.left_out_boards.front()).c_str());
  }
  char text[128];
  if (!outputs.right) {
    std::snprintf(text, sizeof(text), "rms %.4f px (left camera alone)", result.rms_total_px);
  } else {
    std::snprintf(text, sizeof(text), "rms %.4f px (left %.4f, right %.4f)", result.rms_total_px, result.rms_left_px,
                  result.rms_right_px);
  }
  *outcome = text;
  // Files first: whoever sees the camera_info finds them written.
  if (!node_options_.output_dir.empty())
    *outcome += writtenText([&] { return core::writeCalibrationOutputs(node_options_.output_dir, result, output_options_); });
  std::vector<sensor_msgs::CameraInfo> infos = {toMsg(outputs.left)};
  if (outputs.right) infos.push_back(toMsg(*outputs.right));
  return infos;
}

std::vector<sensor_msgs::CameraInfo> StereoCalibratorNode::multiCameraInfos(const core::MultiCameraResult& result,
                                                                            std::string* outcome) {
  const core::MultiCameraOutputs outputs = core::makeMultiCameraOutputs(result, output_options_);
  for (const std::string& warning : result.warnings) ROS_WARN("stereo_calibrator: %s", warning.c_str());
  *outcome = "rms";
  char text[64];
  for (size_t k = 0; k < result.rms_px.size(); ++k) {
    std::snprintf(text, sizeof(text), "%s %s %.4f", k ? "," : "", core::kittiCameraNumber(static_cast<int>(k)).c_str(),
                  result.rms_px[k]);
    *outcome += text;
  }
  *outcome += " px";
  ROS_INFO("stereo_calibrator: %zu cameras, %d board placements: %s", result.rms_px.size(), result.num_targets,
           outcome->c_str());
  if (!node_options_.output_dir.empty())
    *outcome += writtenText([&] { return core::writeMultiCameraOutputs(node_options_.output_dir, result, output_options_); });
  std::vector<sensor_msgs::CameraInfo> infos;
  for (const core::CameraInfoCalibration& camera : outputs.cameras) infos.push_back(toMsg(camera));
  return infos;
}

void StereoCalibratorNode::publish(const std::vector<sensor_msgs::CameraInfo>& infos,
                                   const visualization_msgs::MarkerArray& markers,
                                   const std::vector<Eigen::Matrix3d>& R_cam_cam0,
                                   const std::vector<Eigen::Vector3d>& t_cam_cam0_m, const ros::Time& stamp) {
  for (size_t k = 0; k < infos.size(); ++k) info_pubs_[k].publish(infos[k]);
  markers_pub_.publish(markers);
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (size_t k = 1; k < infos.size(); ++k) {
    // X_k = R_k0 X_0 + t_k0: camera k's pose in camera 0's frame is the inverse,
    // X_0 = R_k0^T X_k - R_k0^T t_k0.
    const Eigen::Matrix3d R_0k = R_cam_cam0[k].transpose();
    const Eigen::Vector3d t_0k_m = -R_0k * t_cam_cam0_m[k];
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = frame_ids_.front();
    transform.child_frame_id = frame_ids_[k];
    transform.transform.translation.x = t_0k_m.x();
    transform.transform.translation.y = t_0k_m.y();
    transform.transform.translation.z = t_0k_m.z();
    transform.transform.rotation = toQuaternion(R_0k);
    transforms.push_back(transform);
  }
  if (!transforms.empty()) tf_broadcaster_.sendTransform(transforms);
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
