#pragma once
/// stereo_calibrator_node: stereo calibration from the detectors' boards.
///
/// Subscribes  left/boards, right/boards   (oneshot_calib/BoardDetections), paired by
///                                         exact header stamp; each side keeps the last
///                                         ~pair_buffer messages waiting for a partner
/// Publishes   left/camera_info, right/camera_info  (sensor_msgs/CameraInfo, latched:
///                                         K, D of the raw camera, R = R_rect, P = P_rect)
///             board_markers               (visualization_msgs/MarkerArray, latched: each
///                                         board's estimated pose, in the left frame)
///             /tf_static                  right camera frame in the left camera frame
/// Services    ~calibrate                  (std_srvs/Trigger) solves with every frame so far
/// Parameters  ~<field>          one per field of core::CalibrationOptions and
///                                         core::CalibrationOutputOptions (their schemas;
///                                         e.g. ~square_m, ~fixed, ~size_rect_px)
///             ~min_frames       1         solve by itself once this many frames are in
///                                         (0: only on ~calibrate)
///             ~output_dir       ""        when set, calib_cam_to_cam.txt, left.yaml,
///                                         right.yaml and report.yaml are written there
///             ~left_frame_id    camera_gray_left
///             ~right_frame_id   camera_gray_right
///             ~pair_buffer      10        messages per side waiting for a partner
/// Malformed or unpaired messages: a throttled warning; the node keeps running.
#include <map>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"

namespace oneshot_calib {

/// The markers of a result's board poses: a flat cube per board (its outer size
/// including one square of margin each side) and its label, in frame_id.
visualization_msgs::MarkerArray boardMarkers(const core::CalibrationResult& result, const std::string& frame_id,
                                             const ros::Time& stamp);

class StereoCalibratorNode {
 public:
  /// nh: namespace of the topics; pnh: private namespace of parameters and service.
  /// Throws core::InvalidInputError for unusable parameters.
  StereoCalibratorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  using DetectionsPtr = oneshot_calib::BoardDetectionsConstPtr;

  /// Every private parameter: the options' schema fields and the node's own.
  void readParameters();

  void onBoards(const DetectionsPtr& msg, bool left);
  void addFrame(const DetectionsPtr& left, const DetectionsPtr& right);
  bool onCalibrate(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// Solves with all frames, writes the files (if ~output_dir is set), then publishes;
  /// false if the calibration or the writing failed, the outcome as one line.
  bool solve(std::string* message);
  void publish(const core::CalibrationResult& result, const core::CalibrationOutputs& outputs);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  core::CalibrationOptions options_;
  core::CalibrationOutputOptions output_options_;
  int min_frames_ = 1;
  size_t pair_buffer_ = 10;
  std::string output_dir_;
  std::string left_frame_id_;
  std::string right_frame_id_;

  std::map<ros::Time, DetectionsPtr> waiting_[2];  ///< [0] left, [1] right
  std::vector<core::CalibrationFrame> frames_;
  ros::Time last_stamp_;

  ros::Subscriber left_sub_;
  ros::Subscriber right_sub_;
  ros::Publisher left_info_pub_;
  ros::Publisher right_info_pub_;
  ros::Publisher markers_pub_;
  ros::ServiceServer calibrate_srv_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
};

}  // namespace oneshot_calib
