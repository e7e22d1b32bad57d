#pragma once
/// A calibrated stereo rig and its rectification, whatever it was read from (a KITTI
/// calib_cam_to_cam.txt, a camera_info YAML pair) or computed by (the calibrator).
#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/geometry/stereo_rectification.h"

namespace oneshot_calib::core {

struct StereoCalibration {
  StereoRig rig;                      ///< both cameras' raw models and the right camera's pose
  StereoRectification rectification;  ///< S_rect, R_rect, P_rect of both cameras
};

}  // namespace oneshot_calib::core
