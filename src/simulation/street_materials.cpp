#include "oneshot_calib/simulation/street_materials.h"

#include <algorithm>
#include <cmath>

#include "oneshot_calib/simulation/procedural_noise.h"

namespace oneshot_calib::core {
namespace {

/// t modulo period in [0, period).
double wrap(double t, double period) { return t - std::floor(t / period) * period; }
std::int64_t cellIndex(double t, double period) { return static_cast<std::int64_t>(std::floor(t / period)); }
std::uint32_t faceSeed(const StreetObject& o, int face) { return latticeHash(o.seed, face, 77u); }

double facadeGrey(const StreetObject& o, const SurfacePoint& p, double footprint_m) {
  const double u = p.uv_m.x(), v = p.uv_m.y();
  const std::uint32_t seed = faceSeed(o, p.face);
  const double wall = o.grey * (0.8 + 0.4 * fractalNoise(u, v, seed, 1.2, 4, footprint_m));
  if (p.face == kFaceTop || p.face == kFaceBottom) return 0.6 * wall;
  // Per building: floor height, window pitch and size.
  const double floor_m = 2.8 + 0.7 * latticeUnit(o.seed, 1, 5u), pitch_m = 1.8 + 1.4 * latticeUnit(o.seed, 2, 5u);
  const double win_w = pitch_m * (0.4 + 0.25 * latticeUnit(o.seed, 3, 5u)), win_h = floor_m * (0.4 + 0.2 * latticeUnit(o.seed, 4, 5u));
  const std::int64_t col = cellIndex(u, pitch_m), level = cellIndex(v - 0.3, floor_m);
  const double lu = wrap(u, pitch_m) - 0.5 * (pitch_m - win_w);
  const double in_floor = wrap(v - 0.3, floor_m);
  if (level > 0 && in_floor < 0.15) return 0.7 * wall;  // cornice between floors
  const double sill = level == 0 ? 0.5 : 0.32 * floor_m, height = level == 0 ? floor_m - 0.8 : win_h;
  const double lv = in_floor - sill;
  if (level < 0 || lu < 0.0 || lu >= win_w || lv < 0.0 || lv >= height) return wall;
  if (latticeUnit(col, level, seed) < 0.08) return wall;  // a bricked-up window
  constexpr double kFrame = 0.07;
  if (lu < kFrame || lu > win_w - kFrame || lv < kFrame || lv > height - kFrame || std::abs(lu - 0.5 * win_w) < 0.03)
    return 205.0;
  const double blind = latticeUnit(col, level, seed + 2u);
  if (blind < 0.5 && lv > height * (1.0 - 1.8 * blind)) return 140.0 + 70.0 * latticeUnit(col, level, seed + 3u);
  return 25.0 + 70.0 * latticeUnit(col, level, seed + 1u) + 20.0 * lv / height;
}

double carBodyGrey(const StreetObject& o, const SurfacePoint& p, double footprint_m) {
  const double paint = o.grey * (0.9 + 0.2 * fractalNoise(p.uv_m.x(), p.uv_m.y(), o.seed, 0.8, 3, footprint_m));
  const double u = p.uv_m.x(), above = p.uv_m.y() - 0.3;  // the box starts 0.3 m below the ground
  const double length = 2.0 * o.half_size_m.x(), width = 2.0 * o.half_size_m.y();
  if (p.face == kFaceTop || p.face == kFaceBottom) return paint;
  if (above < 0.18) return 35.0;  // sill and shadow under the car
  if (p.face == kFaceMinusY || p.face == kFacePlusY) {
    for (const double wheel_u : {0.8, length - 0.8}) {
      const double r = std::hypot(u - wheel_u, above - 0.33);
      if (r < 0.17) return 150.0;  // rim
      if (r < 0.33) return 28.0;   // tyre
      if (r < 0.38) return 40.0;   // wheel arch
    }
    if (std::abs(u - 0.47 * length) < 0.015 || std::abs(u - 0.72 * length) < 0.015) return 0.55 * paint;
    if (above > 0.7 && above < 0.74 && std::abs(u - 0.55 * length) < 0.1) return 0.4 * paint;  // handle
    return paint;
  }
  const double from_centre = std::abs(u - 0.5 * width);
  if (from_centre < 0.26 && above > 0.35 && above < 0.47) {  // number plate with seeded characters
    const double cu = u - 0.5 * width + 0.26, cv = above - 0.35;
    const bool stroke = latticeUnit(cellIndex(cu, 0.045), cellIndex(cv, 0.04), o.seed + 11u) < 0.45;
    return cu > 0.03 && cu < 0.49 && cv > 0.02 && cv < 0.10 && stroke ? 40.0 : 225.0;
  }
  if (from_centre > 0.5 * width - 0.38 && above > 0.6 && above < 0.76) return p.face == kFacePlusX ? 235.0 : 80.0;
  return paint;
}

double carCabinGrey(const StreetObject& o, const SurfacePoint& p) {
  const double u = p.uv_m.x(), v = p.uv_m.y();
  const double across = p.face == kFaceMinusY || p.face == kFacePlusY ? 2.0 * o.half_size_m.x() : 2.0 * o.half_size_m.y();
  if (p.face == kFaceTop || p.face == kFaceBottom) return 0.95 * o.grey;
  const bool pillar = (p.face == kFaceMinusY || p.face == kFacePlusY) && std::abs(u - 0.5 * across) < 0.06;
  if (v > 0.06 && v < 0.42 && u > 0.1 && u < across - 0.1 && !pillar)
    return 35.0 + 40.0 * latticeUnit(p.face, 0, o.seed) + 25.0 * v;
  return o.grey;
}

double signGrey(const StreetObject& o, const SurfacePoint& p) {
  if (p.face != kFaceMinusX && p.face != kFacePlusX) return 110.0;
  const double u = p.uv_m.x(), v = p.uv_m.y();
  const double w = 2.0 * o.half_size_m.y(), h = 2.0 * o.half_size_m.z();
  if (u < 0.05 || u > w - 0.05 || v < 0.05 || v > h - 0.05) return 35.0;
  const std::int64_t i = cellIndex((u - 0.05) / (w - 0.1), 0.25), j = cellIndex((v - 0.05) / (h - 0.1), 0.25);
  return latticeUnit(i, j, faceSeed(o, p.face)) < 0.4 ? 40.0 : o.grey;
}

double leavesGrey(const StreetObject& o, const SurfacePoint& p, double footprint_m) {
  const double n = fractalNoise(p.uv_m.x(), p.uv_m.y(), o.seed, 0.25, 3, footprint_m);
  return o.grey * (0.35 + 1.3 * std::clamp((n - 0.4) * 4.0, 0.0, 1.0));
}

double slabGrey(double along_m, double across_m, std::uint32_t seed, double footprint_m) {
  constexpr double kSlab = 0.5, kJoint = 0.015;
  const std::int64_t row = cellIndex(across_m, kSlab);
  const double shifted = along_m + (row % 2 != 0 ? 0.5 * kSlab : 0.0);
  const double a = wrap(shifted, kSlab), c = wrap(across_m, kSlab);
  if (a < kJoint || c < kJoint) return 60.0;
  return 100.0 + 70.0 * latticeUnit(cellIndex(shifted, kSlab), row, seed) +
         20.0 * (fractalNoise(along_m, across_m, seed + 1u, 0.2, 3, footprint_m) - 0.5);
}

double vergeGrey(const Eigen::Vector2d& xy, std::uint32_t seed, double footprint_m) {
  constexpr double kCell = 0.3;
  const std::int64_t i = cellIndex(xy.x(), kCell), j = cellIndex(xy.y(), kCell);
  if (latticeUnit(i, j, seed + 9u) < 0.08) {
    const Eigen::Vector2d centre((i + 0.5) * kCell, (j + 0.5) * kCell);
    if ((xy - centre).norm() < 0.06 + 0.06 * latticeUnit(i, j, seed + 10u)) return 165.0;  // stone
  }
  return 85.0 + 70.0 * (fractalNoise(xy.x(), xy.y(), seed + 8u, 1.0, 5, footprint_m) - 0.5);
}

double asphaltGrey(const Eigen::Vector2d& xy, double s, double d, const RoadLayout& l, std::uint32_t seed,
                   double footprint_m) {
  // Coarse stains and a fine grain of stones (cells of 4 cm), each flat across its octaves.
  double grey = 80.0 + 30.0 * (fractalNoise(xy.x(), xy.y(), seed + 1u, 1.6, 3, footprint_m) - 0.5) +
                40.0 * (fractalNoise(xy.x(), xy.y(), seed + 2u, 0.08, 2, footprint_m) - 0.5);
  // Repair patches: a rectangle in some 4 m x 2 m cells of the road.
  const std::int64_t cs = cellIndex(s, 4.0), cd = cellIndex(d, 2.0);
  const double h = latticeUnit(cs, cd, seed + 5u);
  if (h < 0.18) {
    const double s0 = 0.3 + 1.5 * latticeUnit(cs, cd, seed + 6u), s1 = s0 + 0.6 + 1.5 * latticeUnit(cs, cd, seed + 7u);
    const double d0 = 0.2 + 0.8 * latticeUnit(cs, cd, seed + 8u), d1 = d0 + 0.3 + 0.7 * latticeUnit(cs, cd, seed + 9u);
    const double ls = wrap(s, 4.0), ld = wrap(d, 2.0);
    if (ls >= s0 && ls < s1 && ld >= d0 && ld < d1) grey += h < 0.09 ? -25.0 : 22.0;
  }
  const double half = 0.5 * l.marking_width_m, ad = std::abs(d);
  const auto paint = [&] { return 200.0 - 50.0 * fractalNoise(xy.x(), xy.y(), seed + 12u, 0.5, 3, footprint_m); };
  const std::int64_t dash = cellIndex(s, l.dash_period_m);
  const double dash_start = 0.6 * (latticeUnit(dash, 0, seed + 13u) - 0.5);
  const double in_dash = wrap(s, l.dash_period_m) - dash_start;
  if (ad < half && in_dash >= 0.0 && in_dash < l.dash_m) return paint();
  if (std::abs(ad - l.lane_edge_m) < half) return paint();
  if (ad > l.lane_edge_m && ad < l.kerb_m && wrap(s, l.parking_bay_m) < l.marking_width_m) return paint();
  return grey;
}

}  // namespace

double groundGrey(const StreetWorld& world, const Eigen::Vector3d& X_world_m, double footprint_m) {
  const Eigen::Vector2d xy = X_world_m.head<2>();
  const RoadLayout& l = world.layout;
  const std::uint32_t seed = world.texture_seed;
  double s, d;
  if (!world.map.roadCoordinates(xy, &s, &d) || std::abs(d) >= l.sidewalk_end_m) return vergeGrey(xy, seed, footprint_m);
  const double ad = std::abs(d);
  const std::uint32_t side_seed = seed + (d > 0.0 ? 101u : 202u);
  if (ad >= l.sidewalk_m) return slabGrey(s, ad - l.sidewalk_m, side_seed, footprint_m);
  if (ad >= l.kerb_m) return wrap(s, 1.0) < 0.012 ? 70.0 : 145.0 + 45.0 * latticeUnit(cellIndex(s, 1.0), 0, side_seed);
  return asphaltGrey(xy, s, d, l, seed, footprint_m);
}

double objectGrey(const StreetObject& object, const SurfacePoint& point, double footprint_m) {
  switch (object.material) {
    case StreetMaterial::kFacade: return facadeGrey(object, point, footprint_m);
    case StreetMaterial::kCarBody: return carBodyGrey(object, point, footprint_m);
    case StreetMaterial::kCarCabin: return carCabinGrey(object, point);
    case StreetMaterial::kPole:
      return object.grey * (0.85 + 0.3 * fractalNoise(point.uv_m.x(), point.uv_m.y(), object.seed, 0.3, 3, footprint_m));
    case StreetMaterial::kSign: return signGrey(object, point);
    case StreetMaterial::kBark:
      return object.grey * (0.6 + 0.8 * fractalNoise(4.0 * point.uv_m.x(), 0.5 * point.uv_m.y(), object.seed, 0.4, 4,
                                                      footprint_m));
    case StreetMaterial::kLeaves: return leavesGrey(object, point, footprint_m);
    case StreetMaterial::kPlain: break;
  }
  return object.grey;
}

double skyGrey(const Eigen::Vector3d& direction_world, std::uint32_t seed) {
  const Eigen::Vector3d d = direction_world.normalized();
  if (d.z() <= 0.0) return 175.0;  // haze at and below the horizon
  // Clouds on a plane 1000 m up.
  const Eigen::Vector2d cloud = d.head<2>() / (d.z() + 0.05) * 1000.0;
  return std::clamp(175.0 + 50.0 * d.z() + 50.0 * (fractalNoise(cloud.x(), cloud.y(), seed + 30u, 900.0, 4, 1.0) - 0.5),
                    0.0, 255.0);
}

double sunShading(const Eigen::Vector3d& normal_world) {
  static const Eigen::Vector3d kSun = Eigen::Vector3d(0.5, -0.35, 0.8).normalized();
  return 0.6 + 0.45 * std::max(0.0, normal_world.dot(kSun));
}

}  // namespace oneshot_calib::core
