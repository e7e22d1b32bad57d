#pragma once
/// Tracks matched in images rectified with a reference calibration, moved into the
/// images another (candidate) calibration would have rectified: every cached pixel
/// reference rectified -> raw -> candidate rectified, in both cameras (PointConverter),
/// as SOFT2 re-ran its odometry under new calibrations without matching again.
#include "oneshot_calib/geometry/point_converter.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

/// Whether a track set's header (rectified size, P_rect_00, P_rect_01) is that of
/// `rectification` (to 1e-9 relative).
bool tracksMatchRectification(const TrackSet& tracks, const StereoRectification& rectification);

class TrackConverter {
 public:
  /// Throws InvalidInputError if the two calibrations' raw sizes differ.
  TrackConverter(const StereoCalibration& reference, const StereoCalibration& candidate);

  /// The tracks in the candidate's rectification (header: its size and P_rect);
  /// observations with no image there are dropped. Throws InvalidInputError when the
  /// tracks were not made under the reference's rectification.
  TrackSet convert(const TrackSet& tracks) const;

 private:
  StereoRectification candidate_;
  StereoRectification reference_;
  PointConverter left_;
  PointConverter right_;
};

}  // namespace oneshot_calib::core
