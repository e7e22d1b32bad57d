#pragma once
/// The one-shot calibration's input as the tools take it (calibrate, sensitivity): an
/// image pair (--left [--right]), a KITTI raw drive (--kitti-raw), a rosbag (--bag
/// --left-topic [--right-topic]) or saved detections (--detections LEFT.json[,RIGHT.json],
/// detect_boards' JSON); images are converted to grey and their boards detected; and the
/// board catalogue (--boards FILE.yaml).
#include <optional>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/multi_camera_problem.h"
#include "oneshot_calib/detection/board_detector.h"
#include "command_line.h"

namespace oneshot_calib::tools {

/// Adds the options above (and the detector's options) to a tool's usage.
ToolUsage& addCalibrationInputOptions(ToolUsage& usage);

/// The frames of the chosen source; sets *stereo. Throws UsageError unless exactly one
/// source is given (and for topics without --bag), core::IoError for unreadable input.
/// Prints a warning on stderr for unpaired bag images.
std::vector<core::CalibrationFrame> readCalibrationFrames(const CommandLine& args, bool* stereo);

/// The frames of an input of more than two cameras: --camera NN=IMAGE for cameras
/// 00, 01, 02, ... (no gaps), or --kitti-raw with image_02/data (and image_03/data);
/// images converted to grey and detected. None for other inputs (readCalibrationFrames
/// reads them). Throws UsageError for a malformed or repeated --camera, a missing
/// camera 00 or a gap, core::IoError for unreadable images.
std::optional<std::vector<core::MultiCameraFrame>> readMultiCameraFrames(const CommandLine& args);

/// "1 frame(s): boards of camera 00: 12, 01: 12, 02: 11, 03: 12".
std::string multiCameraBoardCountLine(const std::vector<core::MultiCameraFrame>& frames);

/// The board catalogue of --boards (empty without it). Throws UsageError when --square_m
/// (--square) is given too, core::IoError for a bad file.
core::BoardCatalogue readBoardCatalogueOption(const CommandLine& args);

/// The number of left and right boards of the frames, as one line: "1 frame(s): 12 left boards, 12 right boards".
std::string boardCountLine(const std::vector<core::CalibrationFrame>& frames, bool stereo);

}  // namespace oneshot_calib::tools
