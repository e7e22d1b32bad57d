#pragma once
/// Procedural textures of the synthetic street world, as grey levels before the gain:
/// functions of world or surface coordinates only, so a surface point looks the same
/// from every frame, with seeded variation per object, window, slab or patch (no
/// repeated patterns) and sharp-edged details with corners (windows, frames, slabs,
/// markings, wheels, signs, leaves) for feature trackers. Noise octaves finer than the
/// pixel footprint fade to their mean; the edges are anti-aliased by supersampling.
#include <cstdint>

#include <Eigen/Core>

#include "oneshot_calib/simulation/street_world.h"

namespace oneshot_calib::core {

/// Faces of an object: boxes 0/1 the -x/+x ends, 2/3 the -y/+y sides, 4 the top,
/// 5 the bottom (local axes); cylinders 0 the side, 4 the top, 5 the bottom.
enum StreetFace : int { kFaceMinusX = 0, kFacePlusX = 1, kFaceMinusY = 2, kFacePlusY = 3, kFaceTop = 4, kFaceBottom = 5 };

/// A point on an object's surface: face and surface coordinates [m]: on a box's sides
/// u runs along the face's horizontal edge from its corner and v up from the bottom;
/// on a cylinder's side u is the arc length (angle times radius) and v the height; on
/// tops and bottoms (u, v) are the horizontal offsets from the corner (box) or from the
/// axis plus the radius (cylinder).
struct SurfacePoint {
  int face = kFaceTop;
  Eigen::Vector2d uv_m = Eigen::Vector2d::Zero();
};

/// The ground at a world point: road, markings, kerbs, sidewalk and verge.
double groundGrey(const StreetWorld& world, const Eigen::Vector3d& X_world_m, double footprint_m);
/// An object's surface, before shading.
double objectGrey(const StreetObject& object, const SurfacePoint& point, double footprint_m);
/// The sky in a world direction (need not be unit).
double skyGrey(const Eigen::Vector3d& direction_world, std::uint32_t seed);
/// Diffuse light factor of a surface with the given world normal (fixed sun).
double sunShading(const Eigen::Vector3d& normal_world);

}  // namespace oneshot_calib::core
