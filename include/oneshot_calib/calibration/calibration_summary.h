#pragma once
/// A short human-readable summary of a calibration: every parameter with its sigma
/// (marked fixed or weak), the RMS per camera, outlier boards, weakly constrained
/// parameters and warnings. For tools and node logs; report.yaml is the full record.
#include <string>

#include "oneshot_calib/calibration/calibration_result.h"

namespace oneshot_calib::core {

/// Several lines, each ending in '\n'.
std::string calibrationSummary(const CalibrationResult& result);

}  // namespace oneshot_calib::core
