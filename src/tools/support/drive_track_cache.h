#pragma once
/// refine_calibration's front-end cache: each training drive's tracks under the
/// reference calibration, computed once (images rectified, sequence_tracker.h) and kept
/// in CACHE/tracks/KEY.tracks (track_file.h), KEY the hash of the reference
/// calibration's file, the drive's image paths and the front end's options.
#include <string>

#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/odometry/odometry_front_end.h"
#include "refinement_drives.h"

namespace oneshot_calib::tools {

/// The track file of the drive (made now unless cached); reference_text is the
/// reference calibration's file content. Throws core::IoError.
std::string cachedDriveTracks(const DriveSource& drive, const core::StereoCalibration& reference,
                              const std::string& reference_text, const core::OdometryFrontEndOptions& options,
                              const std::string& cache_dir);

}  // namespace oneshot_calib::tools
