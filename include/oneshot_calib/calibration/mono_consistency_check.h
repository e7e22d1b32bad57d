#pragma once
/// A check of a stereo solve against each camera's own solve of the same boards.
///
/// Each camera alone fits its boards as well as the stereo solve can (the rig only adds
/// constraints that hold when every pair shows the same corners), so a stereo RMS far
/// above both mono RMS values means that some pair is not the same corners: two views
/// of different parts of one board, of the same size, that the matcher paired (a board
/// found partially in both images, e.g. under blur). Nothing else in the result shows it:
/// every board's RMS rises alike, so none is an outlier against the typical board
/// (docs/benchmarks.md, "Board matcher", session 6).
#include <optional>
#include <string>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

/// The stereo RMS above this times the larger mono RMS is flagged.
constexpr double kStereoOverMonoRmsRatio = 2.0;

/// Solves one camera of the stereo `problem` alone (no board sigmas, no leave-one-out)
/// and returns its RMS [px]; nullopt when it cannot be solved alone.
std::optional<double> monoRmsPx(const CalibrationProblem& problem, CameraId camera);

/// Solves each camera of the stereo `problem` alone (no board sigmas, no leave-one-out)
/// and returns the larger of the two RMS values [px]; nullopt when a camera cannot be
/// solved alone (e.g. too few boards: nothing to compare with).
std::optional<double> largerMonoRmsPx(const CalibrationProblem& problem);

/// Whether a stereo RMS is within kStereoOverMonoRmsRatio times the mono RMS.
bool fitsLikeMono(double stereo_rms_px, double mono_rms_px);

/// The warning for a stereo solve that does not.
std::string mispairingWarning(double stereo_rms_px, double mono_rms_px);

}  // namespace oneshot_calib::core
