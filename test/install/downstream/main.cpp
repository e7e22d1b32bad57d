// Uses the core (camera model), the calibration's Ceres residuals and the simulation
// library through the installed package's exports; prints one projected pixel.
#include <cstdio>

#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

int main() {
  const oneshot_calib::core::StereoRig rig = oneshot_calib::core::StereoRig::kitti_2011_09_26();
  oneshot_calib::core::DeterministicRng rng(7);
  const double depth_m = rng.uniform(4.0, 6.0);
  Eigen::Vector2d uv_px;
  if (!rig.left.project(Eigen::Vector3d(0.5, 0.2, depth_m), &uv_px)) return 1;
  std::printf("%.3f %.3f\n", uv_px.x(), uv_px.y());
  return 0;
}
