#pragma once
/// The synthetic street world of a drive (docs/synthetic_drives.md): terrain, the road
/// along a seeded path with its cross-section (lanes, parking strips, kerbs, sidewalks),
/// and textured objects beside it (building facades in two rows, parked cars, poles with
/// signs, trees) as boxes turned about the vertical and vertical cylinders. World frame:
/// x east, y north, z up [m]. Everything is a pure function of the seed.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/simulation/road_map.h"
#include "oneshot_calib/simulation/road_path.h"
#include "oneshot_calib/simulation/terrain.h"

namespace oneshot_calib::core {

/// The road's cross-section, as lateral offsets from the centre line [m] (both sides).
struct RoadLayout {
  double lane_edge_m = 3.5;      ///< two lanes, centre line at 0, edge lines here
  double kerb_m = 6.0;           ///< parking strip between the lane edge and the kerb
  double sidewalk_m = 6.25;      ///< kerb stones between kerb_m and sidewalk_m
  double sidewalk_end_m = 9.5;   ///< paved sidewalk up to here, then verge
  double marking_width_m = 0.12; ///< lane and parking markings
  double dash_m = 3.0;           ///< centre-line dashes of dash_m every dash_period_m
  double dash_period_m = 9.0;
  double parking_bay_m = 5.5;    ///< parking bay separators every parking_bay_m
};

enum class StreetShape { kBox, kCylinder };
enum class StreetMaterial { kFacade, kCarBody, kCarCabin, kPole, kSign, kBark, kLeaves, kPlain };

/// One object. A box is centre_m +- half_size_m in its own frame, turned by yaw_rad
/// about the vertical (its x axis along (cos yaw, sin yaw, 0)); a cylinder is vertical,
/// of radius half_size_m.x, from centre_m.z - half_size_m.z to centre_m.z + half_size_m.z.
struct StreetObject {
  StreetShape shape = StreetShape::kBox;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Ones();
  double yaw_rad = 0.0;
  StreetMaterial material = StreetMaterial::kPlain;
  std::uint32_t seed = 0;   ///< the object's texture variation
  double grey = 128.0;      ///< base grey level [grey levels, before gain]

  /// Radius of a vertical cylinder around the centre that holds the object [m].
  double footprintRadius_m() const;
};

struct StreetWorld {
  StreetWorld(Terrain terrain, RoadPath path, RoadLayout layout, std::vector<StreetObject> objects,
              std::uint32_t texture_seed);

  Terrain terrain;
  RoadPath path;
  RoadMap map;
  RoadLayout layout;
  std::vector<StreetObject> objects;
  std::uint32_t texture_seed;  ///< ground and sky textures
};

struct StreetWorldOptions {
  std::uint64_t seed = 1;
  RoadPathOptions path;                     ///< its seed is replaced by `seed`
  TerrainOptions terrain;                   ///< its seed is replaced by `seed`
  RoadLayout layout;
  double building_gap_probability = 0.3;    ///< a gap of 4-15 m after a facade (else 0-1.5 m)
  double min_setback_m = 10.0;              ///< front row facades from the centre line [m]
  double max_setback_m = 13.0;
  double back_row_probability = 0.6;        ///< per slot of the back row (front faces 25-40 m from the centre line)
  double parked_car_probability = 0.55;     ///< per 6 m parking slot
  double min_tree_spacing_m = 8.0;          ///< trees on the sidewalks [m]
  double max_tree_spacing_m = 25.0;
  double min_pole_spacing_m = 20.0;         ///< poles at the kerb, half with a sign [m]
  double max_pole_spacing_m = 40.0;
};

/// The seeded world; throws InvalidInputError on bad options.
StreetWorld makeStreetWorld(const StreetWorldOptions& options);

}  // namespace oneshot_calib::core
