// The synthetic street world: determinism, objects kept off the lanes on both sides
// at many depths, road coordinates, the terrain's ray intersection.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/simulation/drive_trajectory.h"
#include "oneshot_calib/simulation/street_world.h"

using namespace oneshot_calib::core;

namespace {

StreetWorld smallWorld(std::uint64_t seed) {
  StreetWorldOptions o;
  o.seed = seed;
  o.path.length_m = 500.0;
  return makeStreetWorld(o);
}

/// Footprint corners of an object (box corners, or four points of a cylinder's rim).
std::vector<Eigen::Vector2d> footprint(const StreetObject& o) {
  const Eigen::Vector2d c = o.centre_m.head<2>();
  const double r = o.half_size_m.x();
  if (o.shape == StreetShape::kCylinder) return {c + Eigen::Vector2d(r, 0), c - Eigen::Vector2d(r, 0),
                                                 c + Eigen::Vector2d(0, r), c - Eigen::Vector2d(0, r)};
  const Eigen::Vector2d along(std::cos(o.yaw_rad), std::sin(o.yaw_rad)), across(-along.y(), along.x());
  std::vector<Eigen::Vector2d> points;
  for (const double x : {-1.0, 1.0})
    for (const double y : {-1.0, 1.0}) points.push_back(c + x * r * along + y * o.half_size_m.y() * across);
  return points;
}

TEST(StreetWorld, TheSameSeedGivesTheSameWorldAndAnotherSeedAnother) {
  const StreetWorld a = smallWorld(3), b = smallWorld(3), c = smallWorld(4);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].centre_m, b.objects[i].centre_m);
    EXPECT_EQ(a.objects[i].seed, b.objects[i].seed);
  }
  EXPECT_NE(a.objects.size(), c.objects.size());
}

TEST(StreetWorld, ObjectsOfEveryKindStandBesideTheLanesOnBothSides) {
  const StreetWorld world = smallWorld(1);
  std::map<std::pair<StreetMaterial, int>, int> kinds;  // (material, side) -> count
  for (const StreetObject& o : world.objects) {
    double s, d;
    if (world.map.roadCoordinates(o.centre_m.head<2>(), &s, &d)) ++kinds[{o.material, d > 0.0 ? 1 : -1}];
    for (const Eigen::Vector2d& p : footprint(o))
      if (world.map.roadCoordinates(p, &s, &d)) {
        EXPECT_GE(std::abs(d), world.layout.lane_edge_m - 1e-6);
      }
    const bool on_ground = o.material == StreetMaterial::kFacade || o.material == StreetMaterial::kCarBody ||
                           o.material == StreetMaterial::kPole || o.material == StreetMaterial::kBark;
    if (on_ground) {  // reaching into the ground everywhere below them, at most 5 m
      const double bottom_m = o.centre_m.z() - o.half_size_m.z();
      EXPECT_LT(bottom_m, world.terrain.height_m(o.centre_m.head<2>()));
      EXPECT_GT(bottom_m, world.terrain.height_m(o.centre_m.head<2>()) - 5.0);
      for (const Eigen::Vector2d& p : footprint(o)) EXPECT_LT(bottom_m, world.terrain.height_m(p));
    }
  }
  for (const StreetMaterial m : {StreetMaterial::kFacade, StreetMaterial::kCarBody, StreetMaterial::kCarCabin,
                                 StreetMaterial::kPole, StreetMaterial::kSign, StreetMaterial::kBark,
                                 StreetMaterial::kLeaves})
    for (const int side : {-1, 1}) EXPECT_GT((kinds[{m, side}]), 0) << static_cast<int>(m) << " side " << side;
}

TEST(StreetWorld, TheFirstFramesSeeObjectsFrom5To60MetresAhead) {
  const StreetWorld world = smallWorld(1);
  DriveOptions drive;
  drive.start_s_m = 40.0;
  drive.length_m = 100.0;
  const std::vector<DriveFrame> frames = makeDriveTrajectory(world.path, world.terrain, drive);
  const CameraModel camera = StereoRig::kitti_2011_09_26().left;
  for (size_t k = 0; k < frames.size(); k += 25) {
    int near = 0, middle = 0, far = 0;
    for (const StreetObject& o : world.objects) {
      const Eigen::Vector3d X = frames[k].T_world_cam0.inverse() * o.centre_m;
      Eigen::Vector2d uv;
      if (!camera.project(X, &uv) || !camera.inImage(uv)) continue;
      if (X.z() >= 5.0 && X.z() < 15.0) ++near;
      if (X.z() >= 15.0 && X.z() < 30.0) ++middle;
      if (X.z() >= 30.0 && X.z() < 60.0) ++far;
    }
    EXPECT_GE(near, 2) << "frame " << k;
    EXPECT_GE(middle, 2) << "frame " << k;
    EXPECT_GE(far, 2) << "frame " << k;
  }
}

TEST(StreetWorld, RoadCoordinatesInvertTheCentreLineAndItsNormal) {
  const StreetWorld world = smallWorld(2);
  DeterministicRng rng(7);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const double s = rng.uniform(10.0, world.path.length_m() - 10.0), d = rng.uniform(-10.0, 10.0);  // road and sidewalks
    const RoadSample r = world.path.at(s);
    double s_map, d_map;
    if (!world.map.roadCoordinates(r.xy_m + d * rightNormal(r.heading_rad), &s_map, &d_map)) continue;
    ++checked;
    EXPECT_NEAR(s_map, s, 0.01) << "d " << d;
    EXPECT_NEAR(d_map, d, 0.005) << "s " << s;
  }
  EXPECT_GT(checked, 1900);
}

TEST(StreetWorld, RaysMeetTheTerrainOnItsSurface) {
  TerrainOptions o;
  o.amplitude_m = 3.0;
  o.wavelength_m = 200.0;
  const Terrain terrain(o);
  DeterministicRng rng(3);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d xy(rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0));
    const Terrain::RayOrigin origin = terrain.rayOrigin({xy.x(), xy.y(), terrain.height_m(xy) + 1.65});
    const Eigen::Vector3d d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-0.3, -0.02));
    double t;
    Eigen::Vector2d g;
    if (!terrain.intersect(origin, d, 150.0, &t, &g)) continue;
    ++hits;
    const Eigen::Vector3d X = origin.origin_m + t * d;
    EXPECT_NEAR(X.z(), terrain.height_m(X.head<2>()), 1e-6);
    EXPECT_LT((g - terrain.gradient(X.head<2>())).norm(), 1e-12);
  }
  EXPECT_GT(hits, 400);
  EXPECT_NEAR(terrain.maxSlope(), 3.0 * 2.0 * M_PI / 200.0 + 3.0 * 2.0 * M_PI / 140.0, 1e-12);
  EXPECT_LT(Terrain().maxSlope(), 0.06) << "gentle slopes by default";
}

TEST(StreetWorld, RejectsBadOptions) {
  StreetWorldOptions o;
  o.min_setback_m = 5.0;  // inside the sidewalk
  EXPECT_THROW(makeStreetWorld(o), InvalidInputError);
  TerrainOptions t;
  t.wavelength_m = 0.0;
  EXPECT_THROW(Terrain{t}, InvalidInputError);
}

}  // namespace
