#include "oneshot_calib/calibration/mono_consistency_check.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

namespace {

/// The mono problem of one camera of `stereo` (the right camera's boards, size and fixes
/// in the left camera's place for CameraId::kRight).
CalibrationProblem monoProblem(const CalibrationProblem& stereo, CameraId camera) {
  CalibrationProblem mono = stereo;
  mono.stereo = false;
  mono.options.board_sigmas = false;
  mono.options.leave_one_board_out = false;
  if (camera == CameraId::kRight) mono.options.fixed.left = stereo.options.fixed.right;
  for (CalibrationFrame& frame : mono.frames) {
    if (camera == CameraId::kRight) {
      frame.left = frame.right;
      frame.left_size_px = frame.right_size_px;
    }
    frame.right.clear();
    frame.matching.reset();
  }
  return mono;
}

}  // namespace

std::optional<double> monoRmsPx(const CalibrationProblem& problem, CameraId camera) {
  try {
    return StereoCalibrator().calibrate(monoProblem(problem, camera)).rms_left_px;
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::optional<double> largerMonoRmsPx(const CalibrationProblem& problem) {
  const std::optional<double> left = monoRmsPx(problem, CameraId::kLeft);
  const std::optional<double> right = left ? monoRmsPx(problem, CameraId::kRight) : std::nullopt;
  if (!right) return std::nullopt;
  return std::max(*left, *right);
}

bool fitsLikeMono(double stereo_rms_px, double mono_rms_px) {
  return stereo_rms_px <= kStereoOverMonoRmsRatio * mono_rms_px;
}

std::string mispairingWarning(double stereo_rms_px, double mono_rms_px) {
  char text[320];
  std::snprintf(text, sizeof text,
                "the stereo solve fits its corners at %.3f px RMS, each camera alone at most %.3f px: some left "
                "and right boards are probably paired with the wrong corners (two views of different parts of "
                "one board?); the estimates are not to be trusted",
                stereo_rms_px, mono_rms_px);
  return text;
}

}  // namespace oneshot_calib::core
