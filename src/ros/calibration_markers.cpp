#include "oneshot_calib/ros/calibration_markers.h"

#include <map>
#include <utility>

#include <Eigen/Geometry>
#include <geometry_msgs/Point.h>

namespace oneshot_calib {
namespace {

geometry_msgs::Point toPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point msg;
  msg.x = p.x();
  msg.y = p.y();
  msg.z = p.z();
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
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0;
  return m;
}

/// A board's centre in camera 0's frame.
Eigen::Vector3d boardCentre(const core::BoardPoseEstimate& pose) {
  const Eigen::Vector3d centre_b(0.5 * (pose.cols - 1) * pose.square_m, 0.5 * (pose.rows - 1) * pose.square_m, 0.0);
  return pose.R_0b * centre_b + pose.t_0b_m;
}

/// A colour per camera, so that its frustum and lines of sight tell it apart.
std_msgs::ColorRGBA cameraColour(int k) {
  static const double kColours[][3] = {{1.0, 0.6, 0.1}, {0.2, 0.8, 1.0}, {1.0, 0.3, 0.6}, {0.5, 1.0, 0.3}};
  std_msgs::ColorRGBA colour;
  const double* c = kColours[k % 4];
  colour.r = static_cast<float>(c[0]);
  colour.g = static_cast<float>(c[1]);
  colour.b = static_cast<float>(c[2]);
  colour.a = 1.0F;
  return colour;
}

void addBoard(const core::BoardPoseEstimate& pose, int i, const std::string& frame_id, const ros::Time& stamp,
              visualization_msgs::MarkerArray* array) {
  const double square = pose.square_m;
  visualization_msgs::Marker board = marker(frame_id, stamp, "boards", i, visualization_msgs::Marker::CUBE);
  board.pose.position = toPoint(boardCentre(pose));
  board.pose.orientation = toQuaternion(pose.R_0b);
  board.scale.x = (pose.cols + 1) * square;
  board.scale.y = (pose.rows + 1) * square;
  board.scale.z = 0.01;
  board.color.r = 0.9;
  board.color.g = 0.9;
  board.color.b = 0.9;
  board.color.a = 0.8;
  array->markers.push_back(board);

  visualization_msgs::Marker label = marker(frame_id, stamp, "labels", i, visualization_msgs::Marker::TEXT_VIEW_FACING);
  label.pose.position = board.pose.position;
  label.pose.position.y -= 0.5 * board.scale.y + 0.1;
  label.scale.z = 0.15;
  label.color.g = 1.0;
  label.text = "board " + std::to_string(i) + " (" + std::to_string(pose.rows) + "x" + std::to_string(pose.cols) + ")";
  array->markers.push_back(label);
}

/// Camera k's frustum, name and lines of sight, in its own frame.
void addCamera(const MarkedBoards& boards, const core::MultiCameraRig& rig, int k, const std::string& name,
               const std::string& frame_id, const ros::Time& stamp, visualization_msgs::MarkerArray* array) {
  const core::CameraModel& camera = rig.cameras[k];
  visualization_msgs::Marker frustum = marker(frame_id, stamp, name, 0, visualization_msgs::Marker::LINE_LIST);
  frustum.scale.x = 0.01;
  frustum.color = cameraColour(k);
  const double w = camera.width_px, h = camera.height_px;
  const double corners_px[4][2] = {{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}};
  std::vector<Eigen::Vector3d> far;
  for (const auto& uv : corners_px)
    far.emplace_back(kFrustumDepthM * (uv[0] - camera.cx) / camera.fx, kFrustumDepthM * (uv[1] - camera.cy) / camera.fy,
                     kFrustumDepthM);
  for (size_t i = 0; i < far.size(); ++i) {
    frustum.points.push_back(toPoint(Eigen::Vector3d::Zero()));
    frustum.points.push_back(toPoint(far[i]));
    frustum.points.push_back(toPoint(far[i]));
    frustum.points.push_back(toPoint(far[(i + 1) % far.size()]));
  }
  array->markers.push_back(frustum);

  visualization_msgs::Marker label = marker(frame_id, stamp, name, 1, visualization_msgs::Marker::TEXT_VIEW_FACING);
  label.pose.position.y = -0.15 - 0.12 * k;  // above the camera, one line a camera: 00 and 02 are 6 cm apart
  label.scale.z = 0.12;
  label.color = cameraColour(k);
  label.text = name;
  array->markers.push_back(label);

  if (boards.seen_by[k].empty()) return;
  visualization_msgs::Marker sight = marker(frame_id, stamp, name, 2, visualization_msgs::Marker::LINE_LIST);
  sight.scale.x = 0.005;
  sight.color = cameraColour(k);
  sight.color.a = 0.5F;
  for (int i : boards.seen_by[k]) {
    sight.points.push_back(toPoint(Eigen::Vector3d::Zero()));
    sight.points.push_back(toPoint(rig.R_cam_cam0[k] * boardCentre(boards.poses[i]) + rig.t_cam_cam0_m[k]));
  }
  array->markers.push_back(sight);
}

}  // namespace

geometry_msgs::Quaternion toQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  geometry_msgs::Quaternion msg;
  msg.x = q.x();
  msg.y = q.y();
  msg.z = q.z();
  msg.w = q.w();
  return msg;
}

MarkedBoards markedBoards(const core::CalibrationResult& result) {
  MarkedBoards boards;
  boards.poses = result.board_poses;
  boards.seen_by.resize(result.stereo ? 2 : 1);
  for (size_t i = 0; i < boards.poses.size(); ++i) {
    if (boards.poses[i].left_id >= 0) boards.seen_by[0].push_back(static_cast<int>(i));
    if (result.stereo && boards.poses[i].right_id >= 0) boards.seen_by[1].push_back(static_cast<int>(i));
  }
  return boards;
}

MarkedBoards markedBoards(const core::MultiCameraResult& result) {
  MarkedBoards boards = markedBoards(result.pairs.front());
  std::map<std::pair<int, int>, int> of_camera0_board;  // (frame, camera 00's board id) -> placement
  for (size_t i = 0; i < boards.poses.size(); ++i)
    if (boards.poses[i].left_id >= 0)
      of_camera0_board[{boards.poses[i].frame, boards.poses[i].left_id}] = static_cast<int>(i);
  for (size_t k = 2; k <= result.pairs.size(); ++k) {
    std::vector<int>& seen = boards.seen_by.emplace_back();
    for (const core::BoardPoseEstimate& pose : result.pairs[k - 1].board_poses) {
      if (pose.right_id < 0) continue;
      const auto placement = of_camera0_board.find({pose.frame, pose.left_id});
      if (pose.left_id >= 0 && placement != of_camera0_board.end()) {
        seen.push_back(placement->second);
      } else {
        seen.push_back(static_cast<int>(boards.poses.size()));
        boards.poses.push_back(pose);
      }
    }
  }
  return boards;
}

visualization_msgs::MarkerArray calibrationMarkers(const MarkedBoards& boards, const core::MultiCameraRig& rig,
                                                   const std::vector<std::string>& names,
                                                   const std::vector<std::string>& frame_ids, const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear = marker(frame_ids.front(), stamp, "", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  for (size_t i = 0; i < boards.poses.size(); ++i)
    addBoard(boards.poses[i], static_cast<int>(i), frame_ids.front(), stamp, &array);
  for (int k = 0; k < rig.size(); ++k) addCamera(boards, rig, k, names[k], frame_ids[k], stamp, &array);
  return array;
}

}  // namespace oneshot_calib
