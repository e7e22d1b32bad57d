#include "oneshot_calib/calibration/calibration_result.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

std::string leftOutText(const LeftOutBoard& board) {
  return std::string(cameraName(board.camera)) + " board " + std::to_string(board.board_id) + " of frame " +
         std::to_string(board.frame) + " (" + std::to_string(board.rows) + "x" + std::to_string(board.cols) +
         "): " + board.reason;
}

int CalibrationResult::parameterIndex(const std::string& full_name) const {
  for (size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].fullName() == full_name) return static_cast<int>(i);
  throw InvalidInputError("the calibration result has no parameter '" + full_name + "'");
}

const ParameterEstimate& CalibrationResult::parameter(const std::string& full_name) const {
  return parameters[parameterIndex(full_name)];
}

}  // namespace oneshot_calib::core
