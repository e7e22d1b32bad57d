#pragma once
/// The nodes' own private parameters, those that are not options of a core struct
/// (DetectorOptions, CalibrationOptions, RectifierOptions, ...): plain structs with
/// one schema each (node_options_schema.h), read by readOptionParameters and
/// documented by the tables in README.md that test_node_options checks.
#include <string>

#include <opencv2/core.hpp>

namespace oneshot_calib {

/// How the two streams of a stereo node are paired (message_filters), as
/// stereo_image_proc does: exact time (the same header stamp) or approximate time.
struct StereoSyncOptions {
  bool approximate_sync = false;  ///< pair the closest stamps instead of equal ones
  int queue_size = 10;            ///< messages per side waiting for a partner [messages]
  double max_interval_s = 0.0;    ///< approximate time: largest stamp gap of a pair [s]; 0: no limit
};

/// stereo_calibrator_node's parameters besides CalibrationOptions and
/// CalibrationOutputOptions.
struct CalibratorNodeOptions {
  int min_frames = 1;         ///< solve by itself once this many frames came in; 0: only on ~calibrate
  int max_frames = 100;       ///< frames kept; a newer one drops the oldest
  std::string output_dir;     ///< where calibrations are written (calibrate --out's layout); "": nowhere
  std::string boards;         ///< board catalogue file (calibrate --boards); excludes ~square_m
  std::string left_frame_id = "camera_gray_left";
  std::string right_frame_id = "camera_gray_right";
  std::string color_left_frame_id = "camera_color_left";    ///< camera 02's, with num_cameras >= 3
  std::string color_right_frame_id = "camera_color_right";  ///< camera 03's, with num_cameras 4
  /// KITTI's cameras 00..num_cameras-1: 2 the stereo pair on left/boards, right/boards;
  /// 3 or 4 on cam_00/boards, cam_01/boards, ... solved together (MultiCameraCalibrator)
  int num_cameras = 2;
  bool commit_to_driver = false;  ///< call left/set_camera_info, right/set_camera_info after each solve
  bool mono = false;              ///< the left camera alone, from left/boards
};

/// stereo_rectifier_node's parameters besides RectifierOptions.
struct RectifierNodeOptions {
  std::string calibration_file;   ///< calib_cam_to_cam.txt or LEFT.yaml,RIGHT.yaml; "": the camera_info topics
  std::string input_calibration;  ///< the inputs were rectified with this calibration
  cv::Size size_rect_px{0, 0};    ///< rectified size [px]; 0x0: the calibration's
  int row_lines_px = 0;           ///< spacing of the lines of rect/image_lines [px]; 0: not advertised
};

/// stereo_odometry_node's parameters besides the odometry front- and back-end options.
struct OdometryNodeOptions {
  std::string odom_frame = "odom";  ///< frame of the poses
};

}  // namespace oneshot_calib
