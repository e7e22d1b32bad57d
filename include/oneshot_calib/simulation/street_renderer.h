#pragma once
/// Renders one camera's view of the synthetic street world: every pixel ray-cast with
/// N x N sub-samples (sensor_model.h's rank-1 lattice) through the camera's lens model
/// onto the terrain, the boxes and cylinders and the sky, then the sensor chain of
/// sensor_model.h (blur, gain, noise, 8 bits). The undistorted ray of every sub-sample
/// is computed once per camera; per frame only the objects whose clipped projection
/// overlaps a 16 x 16 px tile are tested for that tile's rays. Rows run in
/// cv::parallel_for_; the output does not depend on the number of threads.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/simulation/street_world.h"

namespace oneshot_calib::core {

struct StreetRenderOptions {
  int supersampling = 2;          ///< N: N x N sub-samples per pixel, in [1, 16]
  double blur_sigma_px = 0.7;     ///< Gaussian optical blur [px], 0 = none
  double noise_sigma = 1.5;       ///< Gaussian sensor noise [grey levels], after the gain
  double gain = 1.0;              ///< exposure gain (values clip at 255)
  double max_distance_m = 150.0;  ///< ground and objects beyond this depth are not drawn (sky) [m]
  std::uint64_t seed = 1;         ///< sensor noise
};

class StreetRenderer {
 public:
  /// Precomputes the camera's sub-sample rays; throws InvalidInputError on bad options
  /// or a camera without an image size.
  StreetRenderer(const CameraModel& camera, const StreetRenderOptions& options);

  /// The supersampled, noise-free radiance before blur [grey levels], CV_32FC1.
  cv::Mat1f radiance(const StreetWorld& world, const Eigen::Isometry3d& T_world_camera) const;
  /// The 8-bit image: radiance, blur, gain, noise from DeterministicRng::deriveSeed(seed,
  /// noise_stream) (give every view of a drive its own stream), clipping, rounding.
  cv::Mat render(const StreetWorld& world, const Eigen::Isometry3d& T_world_camera, std::uint64_t noise_stream) const;

  const CameraModel& camera() const { return camera_; }

 private:
  struct TileBounds {
    float x_lo, x_hi, y_lo, y_hi;  ///< extent of the tile's rays in normalised coordinates
  };
  CameraModel camera_;
  StreetRenderOptions options_;
  int samples_per_pixel_ = 1;
  std::vector<float> rays_;  ///< (x, y) of z = 1 rays, per pixel row-major, samples contiguous; NaN: none
  int tile_cols_ = 0, tile_rows_ = 0;
  std::vector<TileBounds> tiles_;
};

}  // namespace oneshot_calib::core
