#include "oneshot_calib/simulation/street_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/simulation/sensor_model.h"
#include "oneshot_calib/simulation/street_materials.h"

namespace oneshot_calib::core {
namespace {

constexpr int kTilePx = 16;
constexpr double kNearM = 0.05;  ///< near clipping plane of the object culling [m]

/// An object prepared for one frame: the camera origin in its local frame (boxes: turned
/// by -yaw about its centre; cylinders: relative to the axis) and its projected bounds.
struct FrameObject {
  const StreetObject* object = nullptr;
  Eigen::Vector3d origin_local;
  double cos_yaw = 1.0, sin_yaw = 0.0;
  double x_lo, x_hi, y_lo, y_hi;  ///< bounds of the clipped projection, normalised coordinates
};

/// The eight corners of the object's bounding box in the world frame.
void boundingCorners(const StreetObject& o, Eigen::Vector3d corners[8]) {
  const double c = o.shape == StreetShape::kBox ? std::cos(o.yaw_rad) : 1.0;
  const double s = o.shape == StreetShape::kBox ? std::sin(o.yaw_rad) : 0.0;
  for (int k = 0; k < 8; ++k) {
    const double x = (k & 1 ? 1 : -1) * o.half_size_m.x(), y = (k & 2 ? 1 : -1) * o.half_size_m.y();
    const double z = (k & 4 ? 1 : -1) * o.half_size_m.z();
    corners[k] = o.centre_m + Eigen::Vector3d(c * x - s * y, s * x + c * y, z);
  }
}

/// Bounds of the projection of the box's part in front of the near plane (the clipped
/// polytope's vertices: corners in front, and edges' crossings of the near plane); false
/// if nothing is in front.
bool projectedBounds(const Eigen::Vector3d corners_camera[8], FrameObject* f) {
  f->x_lo = f->y_lo = std::numeric_limits<double>::infinity();
  f->x_hi = f->y_hi = -f->x_lo;
  bool any = false;
  const auto include = [&](const Eigen::Vector3d& X) {
    f->x_lo = std::min(f->x_lo, X.x() / X.z());
    f->x_hi = std::max(f->x_hi, X.x() / X.z());
    f->y_lo = std::min(f->y_lo, X.y() / X.z());
    f->y_hi = std::max(f->y_hi, X.y() / X.z());
    any = true;
  };
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d& a = corners_camera[k];
    if (a.z() >= kNearM) include(a);
    for (const int bit : {1, 2, 4}) {
      if (k & bit) continue;
      const Eigen::Vector3d& b = corners_camera[k | bit];
      if ((a.z() >= kNearM) != (b.z() >= kNearM)) include(a + (kNearM - a.z()) / (b.z() - a.z()) * (b - a));
    }
  }
  return any;
}

/// Ray parameter t in (0, t_best) of the ray's first hit of the object, and the face hit.
bool intersect(const FrameObject& f, const Eigen::Vector3d& d_world, double t_best, double* t, int* face) {
  const StreetObject& o = *f.object;
  const Eigen::Vector3d& p = f.origin_local;
  if (o.shape == StreetShape::kBox) {
    const Eigen::Vector3d d(f.cos_yaw * d_world.x() + f.sin_yaw * d_world.y(),
                            -f.sin_yaw * d_world.x() + f.cos_yaw * d_world.y(), d_world.z());
    double t_near = -std::numeric_limits<double>::infinity(), t_far = t_best;
    int near_face = 0;
    for (int a = 0; a < 3; ++a) {
      const double h = o.half_size_m[a];
      if (d[a] == 0.0) {
        if (std::abs(p[a]) > h) return false;
        continue;
      }
      const double t_minus = (-h - p[a]) / d[a], t_plus = (h - p[a]) / d[a];
      const double t_in = std::min(t_minus, t_plus), t_out = std::max(t_minus, t_plus);
      if (t_in > t_near) {
        t_near = t_in;
        near_face = a < 2 ? 2 * a + (d[a] > 0.0 ? 0 : 1) : (d[a] > 0.0 ? kFaceBottom : kFaceTop);
      }
      t_far = std::min(t_far, t_out);
      if (t_near > t_far) return false;
    }
    if (!(t_near > 0.0) || t_near >= t_best) return false;
    *t = t_near;
    *face = near_face;
    return true;
  }
  const double r = o.half_size_m.x(), hz = o.half_size_m.z();
  bool hit = false;
  const double a = d_world.x() * d_world.x() + d_world.y() * d_world.y();
  const double b = p.x() * d_world.x() + p.y() * d_world.y();
  const double c = p.x() * p.x() + p.y() * p.y() - r * r;
  const double discriminant = b * b - a * c;
  if (a > 0.0 && c > 0.0 && discriminant >= 0.0) {
    const double ts = (-b - std::sqrt(discriminant)) / a;
    if (ts > 0.0 && ts < t_best && std::abs(p.z() + ts * d_world.z()) <= hz) {
      t_best = *t = ts;
      *face = kFaceMinusX;
      hit = true;
    }
  }
  if (d_world.z() != 0.0)
    for (const double cap : {-hz, hz}) {
      const double tc = (cap - p.z()) / d_world.z();
      if (!(tc > 0.0) || tc >= t_best) continue;
      const double x = p.x() + tc * d_world.x(), y = p.y() + tc * d_world.y();
      if (x * x + y * y > r * r) continue;
      t_best = *t = tc;
      *face = cap > 0.0 ? kFaceTop : kFaceBottom;
      hit = true;
    }
  return hit;
}

/// Surface coordinates and world normal of a hit.
SurfacePoint surfaceAt(const FrameObject& f, const Eigen::Vector3d& d_world, double t, int face,
                       Eigen::Vector3d* normal_world) {
  const StreetObject& o = *f.object;
  SurfacePoint sp;
  sp.face = face;
  const Eigen::Vector3d& h = o.half_size_m;
  if (o.shape == StreetShape::kBox) {
    const Eigen::Vector3d d(f.cos_yaw * d_world.x() + f.sin_yaw * d_world.y(),
                            -f.sin_yaw * d_world.x() + f.cos_yaw * d_world.y(), d_world.z());
    const Eigen::Vector3d q = f.origin_local + t * d;
    const Eigen::Vector3d x_axis(f.cos_yaw, f.sin_yaw, 0.0), y_axis(-f.sin_yaw, f.cos_yaw, 0.0);
    if (face == kFaceMinusX || face == kFacePlusX) {
      sp.uv_m = {q.y() + h.y(), q.z() + h.z()};
      *normal_world = face == kFacePlusX ? x_axis : Eigen::Vector3d(-x_axis);
    } else if (face == kFaceMinusY || face == kFacePlusY) {
      sp.uv_m = {q.x() + h.x(), q.z() + h.z()};
      *normal_world = face == kFacePlusY ? y_axis : Eigen::Vector3d(-y_axis);
    } else {
      sp.uv_m = {q.x() + h.x(), q.y() + h.y()};
      *normal_world = Eigen::Vector3d(0.0, 0.0, face == kFaceTop ? 1.0 : -1.0);
    }
    return sp;
  }
  const Eigen::Vector3d q = f.origin_local + t * d_world;
  if (face == kFaceMinusX) {
    sp.uv_m = {(std::atan2(q.y(), q.x()) + M_PI) * h.x(), q.z() + h.z()};
    *normal_world = Eigen::Vector3d(q.x(), q.y(), 0.0) / h.x();
  } else {
    sp.uv_m = {q.x() + h.x(), q.y() + h.y()};
    *normal_world = Eigen::Vector3d(0.0, 0.0, face == kFaceTop ? 1.0 : -1.0);
  }
  return sp;
}

}  // namespace

StreetRenderer::StreetRenderer(const CameraModel& camera, const StreetRenderOptions& options)
    : camera_(camera), options_(options) {
  const StreetRenderOptions& o = options;
  if (o.supersampling < 1 || o.supersampling > 16 || !(o.blur_sigma_px >= 0.0) || !(o.noise_sigma >= 0.0) ||
      !(o.gain > 0.0) || !std::isfinite(o.gain) || !(o.max_distance_m > 0.0))
    throw InvalidInputError("StreetRenderOptions: need supersampling in [1, 16], blur_sigma_px >= 0, "
                            "noise_sigma >= 0, finite gain > 0 and max_distance_m > 0");
  if (camera.width_px <= 0 || camera.height_px <= 0) throw InvalidInputError("StreetRenderer: camera without image size");
  const std::vector<Eigen::Vector2d> offsets = subSampleOffsets(o.supersampling);
  samples_per_pixel_ = static_cast<int>(offsets.size());
  const int w = camera.width_px, h = camera.height_px;
  rays_.resize(static_cast<size_t>(w) * h * samples_per_pixel_ * 2);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v)
      for (int u = 0; u < w; ++u) {
        float* ray = &rays_[(static_cast<size_t>(v) * w + u) * samples_per_pixel_ * 2];
        for (const Eigen::Vector2d& offset : offsets) {
          Eigen::Vector3d xyz;
          const bool ok = camera.backProject({u + offset.x(), v + offset.y()}, &xyz);
          *ray++ = ok ? static_cast<float>(xyz.x()) : std::numeric_limits<float>::quiet_NaN();
          *ray++ = ok ? static_cast<float>(xyz.y()) : std::numeric_limits<float>::quiet_NaN();
        }
      }
  });
  tile_cols_ = (w + kTilePx - 1) / kTilePx;
  tile_rows_ = (h + kTilePx - 1) / kTilePx;
  tiles_.assign(static_cast<size_t>(tile_cols_) * tile_rows_,
                {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                 std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()});
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      TileBounds& t = tiles_[static_cast<size_t>(v / kTilePx) * tile_cols_ + u / kTilePx];
      const float* ray = &rays_[(static_cast<size_t>(v) * w + u) * samples_per_pixel_ * 2];
      for (int k = 0; k < samples_per_pixel_; ++k, ray += 2) {
        if (std::isnan(ray[0])) continue;
        t.x_lo = std::min(t.x_lo, ray[0]);
        t.x_hi = std::max(t.x_hi, ray[0]);
        t.y_lo = std::min(t.y_lo, ray[1]);
        t.y_hi = std::max(t.y_hi, ray[1]);
      }
    }
}

cv::Mat1f StreetRenderer::radiance(const StreetWorld& world, const Eigen::Isometry3d& T_world_camera) const {
  const Eigen::Matrix3d R_wc = T_world_camera.linear();
  const Eigen::Vector3d origin = T_world_camera.translation();
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  const double max_distance_m = options_.max_distance_m;
  // Objects in range and in front, then per tile those whose projection overlaps it.
  std::vector<FrameObject> frame_objects;
  for (const StreetObject& o : world.objects) {
    if ((o.centre_m.head<2>() - origin.head<2>()).norm() > max_distance_m + o.footprintRadius_m()) continue;
    Eigen::Vector3d corners[8];
    boundingCorners(o, corners);
    for (Eigen::Vector3d& c : corners) c = T_camera_world * c;
    FrameObject f;
    f.object = &o;
    if (!projectedBounds(corners, &f)) continue;
    const Eigen::Vector3d p = origin - o.centre_m;
    f.cos_yaw = o.shape == StreetShape::kBox ? std::cos(o.yaw_rad) : 1.0;
    f.sin_yaw = o.shape == StreetShape::kBox ? std::sin(o.yaw_rad) : 0.0;
    f.origin_local = {f.cos_yaw * p.x() + f.sin_yaw * p.y(), -f.sin_yaw * p.x() + f.cos_yaw * p.y(), p.z()};
    frame_objects.push_back(f);
  }
  std::vector<std::vector<const FrameObject*>> tile_objects(tiles_.size());
  for (size_t i = 0; i < tiles_.size(); ++i)
    for (const FrameObject& f : frame_objects)
      if (f.x_hi >= tiles_[i].x_lo && f.x_lo <= tiles_[i].x_hi && f.y_hi >= tiles_[i].y_lo && f.y_lo <= tiles_[i].y_hi)
        tile_objects[i].push_back(&f);

  const int w = camera_.width_px, h = camera_.height_px;
  const double pixel_rad = 1.0 / camera_.fx;
  const Terrain::RayOrigin ray_origin = world.terrain.rayOrigin(origin);
  cv::Mat1f out(h, w);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      float* row = out.ptr<float>(v);
      for (int u = 0; u < w; ++u) {
        const std::vector<const FrameObject*>& candidates =
            tile_objects[static_cast<size_t>(v / kTilePx) * tile_cols_ + u / kTilePx];
        const float* ray = &rays_[(static_cast<size_t>(v) * w + u) * samples_per_pixel_ * 2];
        double sum = 0.0;
        for (int k = 0; k < samples_per_pixel_; ++k, ray += 2) {
          if (std::isnan(ray[0])) continue;
          const Eigen::Vector3d d = R_wc * Eigen::Vector3d(ray[0], ray[1], 1.0);
          double t_best = max_distance_m, t = 0.0;
          const FrameObject* nearest = nullptr;
          int face = 0, hit_face = 0;
          Eigen::Vector2d g;
          const bool ground = world.terrain.intersect(ray_origin, d, max_distance_m, &t, &g);
          if (ground) t_best = t;
          for (const FrameObject* f : candidates)
            if (intersect(*f, d, t_best, &t, &face)) {
              t_best = t;
              nearest = f;
              hit_face = face;
            }
          const double range_m = t_best * d.norm();
          if (nearest != nullptr) {
            Eigen::Vector3d normal;
            const SurfacePoint sp = surfaceAt(*nearest, d, t_best, hit_face, &normal);
            const double cosine = std::max(0.15, std::abs(normal.dot(d)) / d.norm());
            sum += sunShading(normal) * objectGrey(*nearest->object, sp, range_m * pixel_rad / cosine);
          } else if (ground) {
            const Eigen::Vector3d X = origin + t_best * d;
            const Eigen::Vector3d normal = Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
            const double cosine = std::max(0.15, std::abs(normal.dot(d)) / d.norm());
            sum += sunShading(normal) * groundGrey(world, X, range_m * pixel_rad / cosine);
          } else {
            sum += skyGrey(d, world.texture_seed);
          }
        }
        row[u] = static_cast<float>(sum / samples_per_pixel_);
      }
    }
  });
  return out;
}

cv::Mat StreetRenderer::render(const StreetWorld& world, const Eigen::Isometry3d& T_world_camera,
                               std::uint64_t noise_stream) const {
  return exposeRadiance(radiance(world, T_world_camera), options_.blur_sigma_px, options_.gain, options_.noise_sigma,
                        DeterministicRng::deriveSeed(options_.seed, noise_stream));
}

}  // namespace oneshot_calib::core
