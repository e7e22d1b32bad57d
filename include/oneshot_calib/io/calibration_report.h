#pragma once
/// report.yaml of a calibration: every parameter with value and sigma, the RMS per
/// camera, per board, the weakly constrained parameters and the warnings.
///
///   parameters:
///     left:  {fx: {value: 984.2, sigma: 0.4, board_sigma: 0.9}, fy: ..., k3: ...}
///            (board_sigma when computed: CalibrationResult::board_sigmas)
///     right: {... same keys ...}
///     extrinsics: {tx: ..., ty: ..., tz: ..., rx: ..., ry: ..., rz: ...}
///   rms_px: {left: ..., right: ..., total: ...}
///   boards: [{id: 0, frame: 0, camera: left, rows: 5, cols: 7, rms_px: ...}, ...]
///   weakly_constrained: [left.k3, ...]
///   warnings: ["...", ...]
///   leave_one_board_out: [...]   (only when computed)
/// Mono results have no right or extrinsics entries. Plain YAML after a "%YAML 1.2"
/// directive, so that cv::FileStorage, yaml-cpp and PyYAML all read it.
#include <string>

#include "oneshot_calib/calibration/calibration_result.h"

namespace oneshot_calib::core {

/// The report as YAML text.
std::string calibrationReportYaml(const CalibrationResult& result);
/// Writes the report; throws IoError naming the file.
void writeCalibrationReport(const std::string& path, const CalibrationResult& result);

}  // namespace oneshot_calib::core
