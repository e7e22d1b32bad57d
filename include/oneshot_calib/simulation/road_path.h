#pragma once
/// The centre line of the synthetic street: a seeded planar curve (world x east,
/// y north [m]) of straights and turns of 90 degrees and more, with smooth cosine
/// ramps of the curvature, so heading and curvature are continuous. The path keeps
/// its distance from its own earlier parts (no crossings, no overlapping streets).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace oneshot_calib::core {

struct RoadPathOptions {
  std::uint64_t seed = 1;
  double length_m = 1200.0;        ///< total length of the centre line [m]
  double lead_in_m = 40.0;         ///< first straight, before the drive starts [m]
  double min_straight_m = 50.0;    ///< straights between turns [m]
  double max_straight_m = 170.0;
  double min_turn_deg = 90.0;      ///< turn angle [deg], left or right at random
  double max_turn_deg = 150.0;
  double min_radius_m = 25.0;      ///< turn radius [m]
  double max_radius_m = 45.0;
  double ramp_m = 12.0;            ///< cosine ramp of the curvature at each end of a turn [m]
  /// Distance kept from the path's earlier parts [m] (or half the distance along the
  /// path, whichever is smaller, so a turn may come near its own start).
  double min_self_distance_m = 55.0;
  double step_m = 0.1;             ///< integration and sampling step [m]
};

/// One sample of the centre line.
struct RoadSample {
  double s_m = 0.0;                         ///< arc length from the path's start [m]
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;                 ///< direction of travel, from +x towards +y
  double curvature_per_m = 0.0;             ///< > 0 turning left
};

class RoadPath {
 public:
  RoadPath(std::vector<RoadSample> samples, double step_m);

  /// The centre line at arc length s, linearly interpolated between samples and
  /// clamped to the path's ends.
  RoadSample at(double s_m) const;
  double length_m() const { return samples_.back().s_m; }
  double step_m() const { return step_m_; }
  const std::vector<RoadSample>& samples() const { return samples_; }

 private:
  std::vector<RoadSample> samples_;
  double step_m_;
};

/// Unit vector to the right of the direction of travel (the lateral offset d > 0 side).
Eigen::Vector2d rightNormal(double heading_rad);

/// A seeded path; throws InvalidInputError on bad options.
RoadPath makeRoadPath(const RoadPathOptions& options);

}  // namespace oneshot_calib::core
