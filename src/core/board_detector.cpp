#include "oneshot_calib/core/board_detector.h"

namespace oneshot_calib::core {

BoardDetector::BoardDetector(const DetectorOptions& options) : options_(options) {}

}  // namespace oneshot_calib::core
