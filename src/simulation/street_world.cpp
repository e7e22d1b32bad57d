#include "oneshot_calib/simulation/street_world.h"

#include <algorithm>
#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {
namespace {

void validate(const StreetWorldOptions& o) {
  const bool ok = o.min_setback_m > o.layout.sidewalk_end_m && o.max_setback_m >= o.min_setback_m &&
                  o.min_tree_spacing_m > 0.0 && o.max_tree_spacing_m >= o.min_tree_spacing_m &&
                  o.min_pole_spacing_m > 0.0 && o.max_pole_spacing_m >= o.min_pole_spacing_m &&
                  o.layout.lane_edge_m > 0.0 && o.layout.kerb_m > o.layout.lane_edge_m &&
                  o.layout.sidewalk_m >= o.layout.kerb_m && o.layout.sidewalk_end_m > o.layout.sidewalk_m;
  if (!ok)
    throw InvalidInputError("StreetWorldOptions: need lane edge < kerb <= sidewalk < sidewalk end < setbacks "
                            "and positive spacings, min <= max");
}

/// Places objects along both sides of the road, checking each against the road map.
class Placer {
 public:
  Placer(const StreetWorld& world, std::uint64_t seed) : world_(world), rng_(seed) {}

  DeterministicRng& rng() { return rng_; }
  std::vector<StreetObject>& objects() { return objects_; }

  /// A box along the road at arc length s_m, side (+1 right, -1 left), its centre d_m
  /// from the centre line, length_m along the road, depth_m across, from the ground to
  /// height_m above it (plus base_m); kept if its whole footprint lies between |d|
  /// lo_m and hi_m on its side (or beyond the road map). Returns whether it was kept.
  bool addBox(double s_m, int side, double d_m, double length_m, double depth_m, double base_m, double height_m,
              StreetMaterial material, double grey, double lo_m, double hi_m) {
    const RoadSample r = world_.path.at(s_m);
    const Eigen::Vector2d xy = r.xy_m + side * d_m * rightNormal(r.heading_rad);
    const Eigen::Vector2d along(std::cos(r.heading_rad), std::sin(r.heading_rad)), across = -rightNormal(r.heading_rad);
    const int nu = std::max(2, static_cast<int>(std::ceil(length_m))), nv = std::max(2, static_cast<int>(std::ceil(depth_m)));
    double ground_m = world_.terrain.height_m(xy);
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) {
        if (i != 0 && i != nu && j != 0 && j != nv) continue;
        const Eigen::Vector2d p = xy + (i / double(nu) - 0.5) * length_m * along + (j / double(nv) - 0.5) * depth_m * across;
        double s, d;
        if (world_.map.roadCoordinates(p, &s, &d) && (side * d < lo_m || side * d > hi_m)) return false;
        ground_m = std::min(ground_m, world_.terrain.height_m(p));
      }
    StreetObject o;
    o.shape = StreetShape::kBox;
    const double bottom_m = ground_m + base_m - (base_m > 0.0 ? 0.0 : 0.3);
    const double top_m = world_.terrain.height_m(xy) + base_m + height_m;
    o.centre_m = {xy.x(), xy.y(), 0.5 * (bottom_m + top_m)};
    o.half_size_m = {0.5 * length_m, 0.5 * depth_m, 0.5 * (top_m - bottom_m)};
    o.yaw_rad = r.heading_rad;
    add(o, material, grey);
    return true;
  }

  /// A vertical cylinder at (s_m, side * d_m) from base_m to top_m above the ground; kept
  /// if the centre line nearest to it is this part of the road (not another street).
  bool addCylinder(double s_m, int side, double d_m, double radius_m, double base_m, double top_m,
                   StreetMaterial material, double grey) {
    const RoadSample r = world_.path.at(s_m);
    const Eigen::Vector2d xy = r.xy_m + side * d_m * rightNormal(r.heading_rad);
    double s, d;
    if (!world_.map.roadCoordinates(xy, &s, &d) || std::abs(s - s_m) > 1.0 || std::abs(side * d - d_m) > 0.5)
      return false;
    const double ground_m = world_.terrain.height_m(xy);
    const double bottom_m = ground_m + base_m - (base_m > 0.0 ? 0.0 : 0.3), top = ground_m + top_m;
    StreetObject o;
    o.shape = StreetShape::kCylinder;
    o.centre_m = {xy.x(), xy.y(), 0.5 * (bottom_m + top)};
    o.half_size_m = {radius_m, radius_m, 0.5 * (top - bottom_m)};
    add(o, material, grey);
    return true;
  }

 private:
  void add(StreetObject o, StreetMaterial material, double grey) {
    o.material = material;
    o.grey = grey;
    o.seed = static_cast<std::uint32_t>(DeterministicRng::deriveSeed(objects_.size(), 23));
    objects_.push_back(o);
  }

  const StreetWorld& world_;
  DeterministicRng rng_;
  std::vector<StreetObject> objects_;
};

void placeBuildings(Placer* p, const StreetWorldOptions& o, double length_m) {
  DeterministicRng& rng = p->rng();
  const double sidewalk = o.layout.sidewalk_end_m + 0.2;
  for (const int side : {1, -1}) {
    for (double s = 0.0; s < length_m;) {
      const double width = rng.uniform(8.0, 28.0), depth = rng.uniform(8.0, 14.0);
      const double setback = rng.uniform(o.min_setback_m, o.max_setback_m);
      p->addBox(s + 0.5 * width, side, setback + 0.5 * depth, width, depth, 0.0, rng.uniform(6.0, 18.0),
                StreetMaterial::kFacade, rng.uniform(90.0, 180.0), sidewalk, 1e9);
      s += width + (rng.bernoulli(o.building_gap_probability) ? rng.uniform(4.0, 15.0) : rng.uniform(0.0, 1.5));
    }
    for (double s = 0.0; s < length_m;) {
      const double width = rng.uniform(15.0, 40.0), depth = rng.uniform(10.0, 20.0);
      if (rng.bernoulli(o.back_row_probability))
        p->addBox(s + 0.5 * width, side, rng.uniform(25.0, 40.0) + 0.5 * depth, width, depth, 0.0,
                  rng.uniform(10.0, 25.0), StreetMaterial::kFacade, rng.uniform(90.0, 190.0), sidewalk, 1e9);
      s += width + rng.uniform(2.0, 10.0);
    }
  }
}

void placeStreetFurniture(Placer* p, const StreetWorldOptions& o, double length_m) {
  DeterministicRng& rng = p->rng();
  const RoadLayout& l = o.layout;
  for (const int side : {1, -1}) {
    for (double s = 0.0; s + 6.0 < length_m; s += 6.0) {
      if (!rng.bernoulli(o.parked_car_probability)) continue;
      const double length = rng.uniform(3.9, 4.8), width = rng.uniform(1.7, 1.9);
      const double d = 0.5 * (l.lane_edge_m + l.kerb_m) + rng.uniform(-0.1, 0.1);
      const double grey = rng.uniform(40.0, 220.0);
      if (p->addBox(s + 3.0, side, d, length, width, 0.0, 0.95, StreetMaterial::kCarBody, grey, l.lane_edge_m,
                    l.kerb_m))
        p->addBox(s + 3.0 - 0.05 * length, side, d, 0.55 * length, width - 0.12, 0.95, 0.5, StreetMaterial::kCarCabin,
                  grey, l.lane_edge_m, l.kerb_m);
    }
    for (double s = rng.uniform(0.0, o.max_pole_spacing_m); s < length_m;
         s += rng.uniform(o.min_pole_spacing_m, o.max_pole_spacing_m)) {
      const double height = rng.uniform(3.5, 7.0), d = l.sidewalk_m + 0.2;
      if (p->addCylinder(s, side, d, 0.07, 0.0, height, StreetMaterial::kPole, rng.uniform(110.0, 170.0)) &&
          rng.bernoulli(0.5))
        p->addBox(s - 0.1, side, d, 0.04, 0.7, height - 0.9, 0.7, StreetMaterial::kSign, rng.uniform(180.0, 230.0),
                  l.lane_edge_m, 1e9);
    }
    for (double s = rng.uniform(0.0, o.max_tree_spacing_m); s < length_m;
         s += rng.uniform(o.min_tree_spacing_m, o.max_tree_spacing_m)) {
      const double d = rng.uniform(l.sidewalk_m + 1.0, l.sidewalk_end_m - 0.8), trunk_m = rng.uniform(2.2, 3.2);
      if (p->addCylinder(s, side, d, rng.uniform(0.12, 0.25), 0.0, trunk_m, StreetMaterial::kBark,
                         rng.uniform(50.0, 80.0)))
        p->addCylinder(s, side, d, rng.uniform(1.2, 2.2), trunk_m - 0.3, trunk_m + rng.uniform(2.0, 4.0),
                       StreetMaterial::kLeaves, rng.uniform(60.0, 110.0));
    }
  }
}

}  // namespace

double StreetObject::footprintRadius_m() const {
  return shape == StreetShape::kCylinder ? half_size_m.x() : half_size_m.head<2>().norm();
}

StreetWorld::StreetWorld(Terrain terrain_in, RoadPath path_in, RoadLayout layout_in, std::vector<StreetObject> objects_in,
                         std::uint32_t texture_seed_in)
    : terrain(std::move(terrain_in)),
      path(std::move(path_in)),
      map(path),
      layout(layout_in),
      objects(std::move(objects_in)),
      texture_seed(texture_seed_in) {}

StreetWorld makeStreetWorld(const StreetWorldOptions& options) {
  validate(options);
  RoadPathOptions path_options = options.path;
  path_options.seed = options.seed;
  TerrainOptions terrain_options = options.terrain;
  terrain_options.seed = options.seed;
  StreetWorld world(Terrain(terrain_options), makeRoadPath(path_options), options.layout, {},
                    static_cast<std::uint32_t>(DeterministicRng::deriveSeed(options.seed, 24)));
  Placer placer(world, DeterministicRng::deriveSeed(options.seed, 25));
  placeBuildings(&placer, options, world.path.length_m());
  placeStreetFurniture(&placer, options, world.path.length_m());
  world.objects = std::move(placer.objects());
  return world;
}

}  // namespace oneshot_calib::core
