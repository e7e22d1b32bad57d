#pragma once
/// A calibration problem as files, for the refinement's workers (docs/refinement.md):
/// a folder with problem.yaml (`stereo`, `frames` and every CalibrationOptions field of
/// the schema, as a --config file writes them) and the detections of each frame and
/// camera (frame_NNN_left.json, frame_NNN_right.json, detection_json.h). Not written:
/// the board matcher's options (the defaults) and given matchings (recomputed).
#include <string>

#include "oneshot_calib/calibration/calibration_problem.h"

namespace oneshot_calib::core {

/// Writes the problem into `dir` (created); returns the hash of everything written
/// (the cache's inputs key). Throws IoError naming the file.
std::string writeCalibrationInputs(const std::string& dir, const CalibrationProblem& problem);

/// The hash writeCalibrationInputs returned, computed from the folder's files.
std::string calibrationInputsHash(const std::string& dir);

/// Reads the folder back. Throws IoError naming the file when it is missing or
/// malformed.
CalibrationProblem readCalibrationInputs(const std::string& dir);

}  // namespace oneshot_calib::core
