#pragma once
/// The ground of the synthetic street world: a smooth, seeded height field of two
/// long sinusoidal undulations (gentle slopes of a few percent), z up in the world
/// frame (x east, y north, z up; docs/synthetic_drives.md).
#include <cstdint>

#include <Eigen/Core>

namespace oneshot_calib::core {

struct TerrainOptions {
  double amplitude_m = 1.5;     ///< amplitude of each of the two undulations [m], 0 = flat (max slope 5.7 %)
  double wavelength_m = 400.0;  ///< wavelength of the first undulation [m]; the second is 0.7 times it
  std::uint64_t seed = 1;       ///< directions and phases of the undulations
};

class Terrain {
 public:
  explicit Terrain(const TerrainOptions& options = TerrainOptions());

  /// Ground height at (x, y) [m].
  double height_m(const Eigen::Vector2d& xy_m) const;
  /// Gradient (dh/dx, dh/dy) at (x, y) (unitless slope).
  Eigen::Vector2d gradient(const Eigen::Vector2d& xy_m) const;
  /// Largest slope anywhere (unitless).
  double maxSlope() const;
  /// The origin of rays, with the ground's tangent plane below it (rays from one origin
  /// share it).
  struct RayOrigin {
    Eigen::Vector3d origin_m;
    double ground_m = 0.0;                             ///< height of the ground below
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< its slope
  };
  RayOrigin rayOrigin(const Eigen::Vector3d& origin_m) const;
  /// First intersection of the ray origin + t direction (t > 0, t <= t_max; direction
  /// need not be unit) with the ground, by Newton's method from the tangent plane
  /// below the origin, |residual| < 1e-7 m, and the gradient there; false if there is
  /// none or it does not converge (grazing rays near the horizon). The origin must be
  /// above the ground.
  bool intersect(const RayOrigin& origin, const Eigen::Vector3d& direction, double t_max, double* t,
                 Eigen::Vector2d* gradient_at_hit) const;

 private:
  struct Wave {
    Eigen::Vector2d k;  ///< wave vector [rad/m]
    double phase = 0.0;
    double amplitude_m = 0.0;
  };
  Wave waves_[2];
};

}  // namespace oneshot_calib::core
