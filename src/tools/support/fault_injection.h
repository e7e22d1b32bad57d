#pragma once
/// The fault-injection points of the tools, set by environment variables (read here
/// only; docs/robustness.md, "Kill test"):
///   ONESHOT_CALIB_FAULT_AFTER_FILES=N  the process kills itself (SIGKILL) right after the
///                                     calibration writer made its N-th entry visible
///                                     (a file, the folder's rename, a link)
///   ONESHOT_CALIB_WRITE_DELAY_MS=D     the writer sleeps D ms after each entry, so that a
///                                     kill at a random moment lands inside the write
#include "oneshot_calib/io/calibration_directory.h"

namespace oneshot_calib::tools {

/// The hook those variables ask for (none when both are unset). Throws UsageError for a
/// value that is not an integer >= 1 (>= 0 for the delay).
core::CalibrationWriteHook calibrationWriteHookFromEnvironment();

}  // namespace oneshot_calib::tools
