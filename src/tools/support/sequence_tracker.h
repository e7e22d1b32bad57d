#pragma once
/// The odometry front end over a whole sequence, as the tools run it: every frame read,
/// rectified with the reference calibration when the images are raw, tracked; a
/// progress bar on stderr.
#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "oneshot_calib/odometry/odometry_front_end.h"
#include "oneshot_calib/odometry/track_file.h"
#include "stereo_frame_source.h"

namespace oneshot_calib::tools {

struct SequenceTiming {
  double read_ms = 0.0;           ///< reading and decoding the images, all frames, wall time [ms]
  double front_end_ms = 0.0;      ///< rectification and front end, all frames, wall time [ms]
  double front_end_cpu_ms = 0.0;  ///< the same in CPU time of the process (all threads) [ms]
  double rectification_cpu_ms = 0.0;     ///< of that, the rectification (CPU, all frames) [ms]
  core::OdometryFrontEndTimings stages;  ///< and the front end's stages (CPU, all frames)
};

/// The track set of the sequence, its header the reference rectification (its size, or
/// the images' when that is 0x0). `rectifier` null: the images are already rectified.
core::TrackSet trackSequence(StereoFrameSource& source, const core::StereoRectifier* rectifier,
                             const core::StereoRectification& reference, const core::OdometryFrontEndOptions& options,
                             bool progress, SequenceTiming* timing);

}  // namespace oneshot_calib::tools
