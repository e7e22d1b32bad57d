#pragma once
/// stereo_calibrator_node (nodelet: oneshot_calib/StereoCalibrator): stereo
/// calibration from the detectors' boards.
///
/// Subscribes  left/boards, right/boards   (oneshot_calib/BoardDetections), paired with
///                                         message_filters: exact header stamp by default,
///                                         closest stamps with ~approximate_sync
/// Publishes   left/camera_info, right/camera_info  (sensor_msgs/CameraInfo, latched:
///                                         K, D of the raw camera, R = R_rect, P = P_rect)
///             board_markers               (visualization_msgs/MarkerArray, latched: each
///                                         board's estimated pose, in the left frame)
///             /tf_static                  right camera frame in the left camera frame
/// Services    ~calibrate                  (std_srvs/Trigger) starts a solve with every
///                                         frame so far and answers at once: the message
///                                         says whether it started or was queued, and the
///                                         outcome of the last finished solve
/// Calls       left/set_camera_info, right/set_camera_info  (sensor_msgs/SetCameraInfo,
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
///                                         (io/calibration_directory.h: DIR/latest, ...)
///             ~left_frame_id    camera_gray_left
///             ~right_frame_id   camera_gray_right
///             ~approximate_sync false     pair by closest stamps instead of equal ones
///             ~queue_size       10        messages per side waiting for a partner
///             ~mono             false     calibrate the left camera alone from left/boards
///                                         (no right/boards, right/camera_info or tf), as
///                                         `calibrate --left` does
///             ~commit_to_driver false     send each camera's new camera_info to its
///                                         driver's set_camera_info service
/// Solves run in a worker thread with a one-slot queue (a request made while one runs
/// waits, replacing any request already waiting): callbacks and ~calibrate never
/// block on a solve. Malformed or unpaired messages: a throttled warning; any other
/// failure in a callback: a throttled error; the node keeps running.
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/ros/callback_guard.h"
#include "oneshot_calib/ros/one_slot_worker.h"
#include "oneshot_calib/ros/node_options.h"
#include "oneshot_calib/ros/stereo_synchronizer.h"

namespace oneshot_calib {

/// The markers of a result's board poses: a flat cube per board (its outer size
/// including one square of margin each side) and its label, in frame_id.
visualization_msgs::MarkerArray boardMarkers(const core::CalibrationResult& result, const std::string& frame_id,
                                             const ros::Time& stamp);

class StereoCalibratorNode {
 public:
  /// nh: namespace of the topics and driver services; pnh: private namespace of
  /// parameters and service. Throws core::InvalidInputError for unusable parameters.
  StereoCalibratorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  using DetectionsPtr = oneshot_calib::BoardDetectionsConstPtr;

  /// Every private parameter: the options' schema fields and the node's own.
  void readParameters();

  void onPair(const DetectionsPtr& left, const DetectionsPtr& right);
  /// ~mono: every left/boards message is a frame of its own.
  void onMono(const DetectionsPtr& left);
  void onUnpaired(const DetectionsPtr& msg, core::CameraId camera);
  void addFrame(const DetectionsPtr& left, const DetectionsPtr& right);
  bool onCalibrate(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// Hands a solve with the frames so far to the worker; false if there is no frame.
  /// What happened as one line.
  bool requestSolve(std::string* message);
  /// In the worker: solves, writes the files (if ~output_dir is set), publishes,
  /// commits to the drivers (if ~commit_to_driver); the outcome in last_outcome_.
  void solve(const std::vector<core::CalibrationFrame>& frames, const ros::Time& stamp);
  /// The latched camera_info, the markers and (stereo: right set) the static tf.
  void publish(const core::CalibrationResult& result, const sensor_msgs::CameraInfo& left,
               const std::optional<sensor_msgs::CameraInfo>& right, const ros::Time& stamp);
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
  std::deque<core::CalibrationFrame> frames_;
  size_t frames_received_ = 0;
  ros::Time last_stamp_;
  std::mutex outcome_mutex_;
  std::string last_outcome_;  ///< of the last finished solve

  message_filters::Subscriber<BoardDetections> left_sub_;
  message_filters::Subscriber<BoardDetections> right_sub_;
  std::unique_ptr<StereoSynchronizer<BoardDetections>> sync_;
  ros::Publisher left_info_pub_;
  ros::Publisher right_info_pub_;
  ros::Publisher markers_pub_;
  ros::ServiceServer calibrate_srv_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
  OneSlotWorker worker_;  ///< last: joined before the members its tasks use go
};

}  // namespace oneshot_calib
