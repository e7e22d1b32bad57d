#pragma once
/// Pixel coordinates of one camera between its raw image, its image rectified
/// with calibration A and its image rectified with calibration B (the paper's
/// coordinate converter: features tracked in KITTI's rectified odometry images,
/// which were rectified with the default calibration A, moved into the images a
/// new calibration B would have produced). The raw image is the physical one,
/// shared by both calibrations.
#include <Eigen/Core>

#include "oneshot_calib/geometry/rectified_camera.h"

namespace oneshot_calib::core {

enum class PixelSpace { kRaw, kRectifiedA, kRectifiedB };

class PointConverter {
 public:
  /// With only A, kRectifiedB is the same space as kRectifiedA.
  explicit PointConverter(const RectifiedCamera& a);
  /// Throws InvalidInputError if A's and B's raw sizes differ.
  PointConverter(const RectifiedCamera& a, const RectifiedCamera& b);

  /// False if the point has no image in the target space (undistortion fails,
  /// ray behind a camera); same-space conversions return the input.
  bool convert(const Eigen::Vector2d& uv_px, PixelSpace from, PixelSpace to, Eigen::Vector2d* uv_out_px) const;

 private:
  const RectifiedCamera& camera(PixelSpace space) const { return space == PixelSpace::kRectifiedA ? a_ : b_; }

  RectifiedCamera a_;
  RectifiedCamera b_;
};

}  // namespace oneshot_calib::core
