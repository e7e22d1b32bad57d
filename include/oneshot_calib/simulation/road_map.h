#pragma once
/// Road coordinates of the ground around the street's centre line, tabulated once on a
/// grid so that ground textures (lane markings, kerbs, paving) follow the curved road:
/// s, the arc length of the nearest centre-line sample, and d, the signed lateral
/// offset (> 0 right of the direction of travel) [m].
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/simulation/road_path.h"

namespace oneshot_calib::core {

class RoadMap {
 public:
  /// Tabulates cells of cell_m within half_width_m of the path.
  explicit RoadMap(const RoadPath& path, double half_width_m = 40.0, double cell_m = 0.5);

  /// (s, d) at a world point, bilinear between the four nearest cells; false beyond
  /// half_width_m of the path or where the nearest part of the path jumps between the
  /// cells (half-way between two parts of the road).
  bool roadCoordinates(const Eigen::Vector2d& xy_m, double* s_m, double* d_m) const;

 private:
  Eigen::Vector2d origin_m_;  ///< centre of cell (0, 0)
  double cell_m_;
  int cols_ = 0, rows_ = 0;
  std::vector<float> s_m_, d_m_;  ///< row-major; NaN: no road within half_width_m
};

}  // namespace oneshot_calib::core
