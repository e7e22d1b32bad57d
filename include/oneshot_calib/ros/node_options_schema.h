#pragma once
/// The schemas of the nodes' own parameters (node_options.h; io/option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/ros/node_options.h"

namespace oneshot_calib {

template <typename Options, typename Visitor>
core::IfOptionsOf<Options, StereoSyncOptions> forEachOption(Options& options, Visitor&& visit) {
  using core::OptionSpec;
  visit(OptionSpec{"approximate_sync", "", "pair the two inputs by the closest stamps instead of equal stamps"},
        options.approximate_sync);
  visit(OptionSpec{"queue_size", "messages", "messages per side waiting for a partner", 1.0, 10000.0},
        options.queue_size);
  visit(OptionSpec{"max_interval_s", "s",
                   "with approximate_sync: largest stamp difference of a pair, 0: no limit (a camera that stops "
                   "then pairs nothing instead of stale messages)",
                   0.0, 3600.0},
        options.max_interval_s);
}

template <typename Options, typename Visitor>
core::IfOptionsOf<Options, CalibratorNodeOptions> forEachOption(Options& options, Visitor&& visit) {
  using core::OptionSpec;
  visit(OptionSpec{"min_frames", "frames", "solve by itself once this many frames came in, 0: only on ~calibrate",
                   0.0, 100000.0},
        options.min_frames);
  visit(OptionSpec{"max_frames", "frames",
                   "frames kept; a newer one drops the oldest with a throttled warning (rosbag play --loop cannot "
                   "grow memory)",
                   1.0, 100000.0},
        options.max_frames);
  visit(OptionSpec{"output_dir", "",
                   "if set, each calibration is written there in calibrate --out's layout (calibrations/<id>/, "
                   "latest, previous, fixed links) before camera_info is published"},
        options.output_dir);
  visit(OptionSpec{"boards", "",
                   "board catalogue file (calibrate --boards): each board's square by its grid; excludes ~square_m"},
        options.boards);
  visit(OptionSpec{"left_frame_id", "", "frame of the left camera (camera 00)"}, options.left_frame_id);
  visit(OptionSpec{"right_frame_id", "", "frame of the right camera (camera 01)"}, options.right_frame_id);
  visit(OptionSpec{"color_left_frame_id", "", "frame of camera 02 (KITTI's left colour camera), num_cameras >= 3"},
        options.color_left_frame_id);
  visit(OptionSpec{"color_right_frame_id", "", "frame of camera 03 (KITTI's right colour camera), num_cameras 4"},
        options.color_right_frame_id);
  visit(OptionSpec{"num_cameras", "cameras",
                   "KITTI's cameras 00..num_cameras-1: 2 the stereo pair (left/boards, right/boards); 3 or 4 on "
                   "cam_00/boards, cam_01/boards, ... in one solve, camera_info on cam_NN/camera_info, tf from "
                   "camera 00 to each",
                   2.0, 4.0},
        options.num_cameras);
  visit(OptionSpec{"commit_to_driver", "", "call left/set_camera_info and right/set_camera_info after each solve"},
        options.commit_to_driver);
  visit(OptionSpec{"mono", "", "calibrate the left camera alone from left/boards: no right/boards, camera_info or tf"},
        options.mono);
}

template <typename Options, typename Visitor>
core::IfOptionsOf<Options, RectifierNodeOptions> forEachOption(Options& options, Visitor&& visit) {
  using core::OptionSpec;
  visit(OptionSpec{"calibration_file", "",
                   "calib_cam_to_cam.txt or LEFT.yaml,RIGHT.yaml, read at start (a bad file ends the node, exit code "
                   "2); empty: the camera_info topics"},
        options.calibration_file);
  visit(OptionSpec{"input_calibration", "",
                   "the inputs were rectified with this calibration: they are re-rectified through one composed map"},
        options.input_calibration);
  visit(OptionSpec{"size_rect_px", "px",
                   "rectified size WIDTHxHEIGHT, 0x0: the calibration's (a file's S_rect, a camera_info's image "
                   "size); give the calibrator's size_rect_px (the launch files do: 1242x375)",
                   0.0, 100000.0},
        options.size_rect_px);
  visit(OptionSpec{"row_lines_px", "px", "spacing of the lines of rect/image_lines, 0: not advertised", 0.0, 100000.0},
        options.row_lines_px);
}

template <typename Options, typename Visitor>
core::IfOptionsOf<Options, OdometryNodeOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(core::OptionSpec{"odom_frame", "", "frame of the poses (the left camera's frame at the first pair)"},
        options.odom_frame);
}

}  // namespace oneshot_calib
