#pragma once
/// stereo_calibrator_node (nodelet: oneshot_calib/StereoCalibrator): stereo
/// calibration from the detectors' boards, or (~num_cameras 3 or 4) KITTI's cameras
/// 00..NN in one solve (MultiCameraCalibrator, docs/calibration.md "Four cameras").
///
/// Subscribes  left/boards, right/boards   (oneshot_calib/BoardDetections), paired with
///                                         message_filters: exact header stamp by default,
///                                         closest stamps with ~approximate_sync
///             cam_00/boards ... cam_NN/boards  instead, with ~num_cameras >= 3: one
///                                         message per camera grouped as the pair is
/// Publishes   left/camera_info, right/camera_info  (sensor_msgs/CameraInfo, latched:
///                                         K, D of the raw camera, R = R_rect, P = P_rect;
///                                         cam_NN/camera_info with ~num_cameras >= 3, every
///                                         camera rectified to camera 00's plane, as
///                                         KITTI's P_rect_0k)
///             board_markers               (visualization_msgs/MarkerArray, latched: each
///                                         board's estimated pose, in the left frame (camera
///                                         00's); each camera's frustum, name and lines of
///                                         sight to its boards, in its own frame, namespace
///                                         left, right or cam_NN: calibration_markers.h)
///             /tf_static                  the right camera frame (each camera's frame,
///                                         ~num_cameras >= 3) in the left camera frame
/// Services    ~calibrate                  (std_srvs/Trigger) starts a solve with every
///                                         frame so far and answers at once: the message
///                                         says whether it started or was queued, and the
///                                         outcome of the last finished solve
/// Calls       left/set_camera_info, right/set_camera_info  (sensor_msgs/SetCameraInfo,
///                                         cam_NN/set_camera_info with ~num_cameras >= 3;
///                                         only with ~commit_to_driver) after each solve
/// Parameters  ~<field>          one per field of core::CalibrationOptions and
///                                         core::CalibrationOutputOptions (their schemas;
///                                         e.g. ~square_m, ~fixed, ~size_rect_px)
///             ~boards           ""        path of a board catalogue (calibrate --boards):
///                                         each board's square by its grid; excludes
///                                         ~square_m; boards fitting no entry are left out
///                                         (throttled warning)
///             ~min_frames       1         solve by itself once this many frames came in
///                                         (0: only on ~calibrate)
///             ~max_frames       100       frames kept; beyond, the oldest is dropped
///                                         (throttled warning)
///             ~output_dir       ""        when set, calib_cam_to_cam.txt, left.yaml,
///                                         right.yaml and report.yaml are written there
///                                         (io/calibration_directory.h: DIR/latest, ...);
///                                         with ~num_cameras >= 3 calibrate --camera's files
///                                         (io/multi_camera_outputs.h)
///             ~left_frame_id    camera_gray_left
///             ~right_frame_id   camera_gray_right
///             ~color_left_frame_id   camera_color_left   (camera 02)
///             ~color_right_frame_id  camera_color_right  (camera 03)
///             ~num_cameras      2         2 to 4 (KITTI's 00..03)
///             ~approximate_sync false     pair by closest stamps instead of equal ones
///             ~queue_size       10        messages per side waiting for a partner
///             ~mono             false     calibrate the left camera alone from left/boards
///                                         (no right/boards, right/camera_info or tf), as
///                                         `calibrate --left` does
///             ~commit_to_driver false     send each camera's new camera_info to its
///                                         driver's set_camera_info service
/// Solves run in a worker thread with a one-slot queue (a request made while one runs
/// waits, replacing any request already waiting): callbacks and ~calibrate never
/// block on a solve. Malformed or unpaired messages: a throttled warning; a camera
/// without boards (~num_cameras >= 3) or whose image size changed: a throttled error,
/// the frame dropped; any other failure in a callback: a throttled error; the node
/// keeps running.
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/calibration/multi_camera_problem.h"
#include "oneshot_calib/calibration/multi_camera_result.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/ros/callback_guard.h"
#include "oneshot_calib/ros/one_slot_worker.h"
#include "oneshot_calib/ros/node_options.h"
#include "oneshot_calib/ros/camera_synchronizer.h"

namespace oneshot_calib {

class StereoCalibratorNode {
 public:
  /// nh: namespace of the topics and driver services; pnh: private namespace of
  /// parameters and service. Throws core::InvalidInputError for unusable parameters.
  StereoCalibratorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  using DetectionsPtr = oneshot_calib::BoardDetectionsConstPtr;

  /// Every private parameter: the options' schema fields and the node's own.
  void readParameters();

  /// One message per camera (~mono: the left camera's alone) of one stamp.
  void onGroup(const std::vector<DetectionsPtr>& msgs);
  void onUnpaired(const DetectionsPtr& msg, int camera);
  /// The frame of msgs, or nothing (a throttled warning or error says why).
  std::optional<core::MultiCameraFrame> frameFromMsgs(const std::vector<DetectionsPtr>& msgs);
  void addFrame(const std::vector<DetectionsPtr>& msgs);
  bool onCalibrate(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// Hands a solve with the frames so far to the worker; false if there is no frame.
  /// What happened as one line.
  bool requestSolve(std::string* message);
  /// In the worker: solves (one or two cameras: StereoCalibrator, more:
  /// MultiCameraCalibrator), writes the files (if ~output_dir is set), publishes, commits
  /// to the drivers (if ~commit_to_driver); the outcome in last_outcome_.
  void solve(const std::vector<core::MultiCameraFrame>& frames, const ros::Time& stamp);
  /// Camera 00's and 01's (or 00's alone) camera_info of a result, logs its summary;
  /// its outcome line (RMS, the files written if ~output_dir is set). Throws
  /// core::Error for a calibration the readers would reject.
  std::vector<sensor_msgs::CameraInfo> stereoInfos(const core::CalibrationResult& result, std::string* outcome);
  /// The same for an N-camera result (calibrate --camera's files).
  std::vector<sensor_msgs::CameraInfo> multiCameraInfos(const core::MultiCameraResult& result, std::string* outcome);
  /// The latched camera_info per camera, the markers and the static tf of every camera
  /// from camera 0 (X_k = R_k0 X_0 + t_k0).
  void publish(const std::vector<sensor_msgs::CameraInfo>& infos, const visualization_msgs::MarkerArray& markers,
               const std::vector<Eigen::Matrix3d>& R_cam_cam0, const std::vector<Eigen::Vector3d>& t_cam_cam0_m,
               const ros::Time& stamp);
  void commitToDriver(const std::string& camera, const sensor_msgs::CameraInfo& info);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  core::CalibrationOptions options_;
  core::CalibrationOutputOptions output_options_;
  core::BoardCatalogue boards_;  ///< of ~boards; empty: ~square_m for every board
  CalibratorNodeOptions node_options_;
  StereoSyncOptions sync_options_;

  CallbackGuard guard_{"stereo_calibrator"};
  std::mutex frames_mutex_;  ///< guards frames_, frames_received_, last_stamp_
  std::deque<core::MultiCameraFrame> frames_;
  size_t frames_received_ = 0;
  ros::Time last_stamp_;
  std::mutex outcome_mutex_;
  std::string last_outcome_;  ///< of the last finished solve

  std::vector<std::string> cameras_;   ///< per camera its namespace: left, right or cam_NN
  std::vector<std::string> frame_ids_;  ///< per camera
  std::vector<std::unique_ptr<message_filters::Subscriber<BoardDetections>>> board_subs_;
  std::unique_ptr<CameraSynchronizer<BoardDetections>> sync_;  ///< none with ~mono
  std::vector<ros::Publisher> info_pubs_;
  ros::Publisher markers_pub_;
  ros::ServiceServer calibrate_srv_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
  OneSlotWorker worker_;  ///< last: joined before the members its tasks use go
};

}  // namespace oneshot_calib
