#include "oneshot_calib/simulation/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/simulation/sensor_model.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

void validate(const RenderOptions& o) {
  const bool ok = o.supersampling >= 1 && o.supersampling <= 64 && o.blur_sigma_px >= 0.0 &&
                  o.noise_sigma >= 0.0 && o.gain > 0.0 && std::isfinite(o.gain) &&
                  std::isfinite(o.black_level) && std::isfinite(o.white_level);
  if (!ok)
    throw InvalidInputError(
        "RenderOptions: need supersampling in [1, 64], blur_sigma_px >= 0, noise_sigma >= 0, "
        "finite gain > 0 and finite levels");
}

/// A board in the rendered camera's frame, ready for ray intersection. The board
/// maps to the camera by X = A (x, y, 0) + origin, where A need not be exactly a
/// rotation (KITTI's 7-digit R_01 is orthonormal to about 1e-7 only): the plane's
/// normal is a0 x a1 and board coordinates come from the dual basis of (a0, a1), so
/// the render agrees exactly with X_right = R_right_left X_left + t_right_left.
struct BoardRaster {
  Eigen::Vector3d origin;          ///< board origin in the camera frame [m]
  Eigen::Vector3d normal;          ///< a0 x a1
  double normal_dot_origin = 0.0;
  Eigen::Vector3d x_dual, y_dual;  ///< x = x_dual . (X - origin), y = y_dual . (X - origin)
  double square_m = 0.0;
  int rows = 0, cols = 0;
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;  ///< extent with margin [m]
  cv::Rect box;  ///< pixels whose sub-samples may hit the board
};

std::vector<BoardRaster> rasterBoards(const Scene& scene, CameraId camera) {
  const CameraModel& model = rigCamera(scene.rig, camera);
  const cv::Rect image(0, 0, model.width_px, model.height_px);
  std::vector<BoardRaster> rasters;
  for (const BoardTarget& board : scene.boards) {
    if (board.rows < 1 || board.cols < 1 || !(board.square_m > 0.0) || !(board.margin_squares >= 0.0))
      throw InvalidInputError("renderView: a board needs rows, cols >= 1, square_m > 0, margin_squares >= 0");
    BoardRaster r;
    const Eigen::Isometry3d T = T_cam_board(scene.rig, board, camera);
    const Eigen::Vector3d a0 = T.linear().col(0), a1 = T.linear().col(1);
    r.origin = T.translation();
    r.normal = a0.cross(a1);
    r.normal_dot_origin = r.normal.dot(r.origin);
    r.x_dual = a1.cross(r.normal) / r.normal.squaredNorm();
    r.y_dual = r.normal.cross(a0) / r.normal.squaredNorm();
    r.square_m = board.square_m;
    r.rows = board.rows;
    r.cols = board.cols;
    r.x_lo = -(1.0 + board.margin_squares) * board.square_m;
    r.y_lo = r.x_lo;
    r.x_hi = (board.cols + board.margin_squares) * board.square_m;
    r.y_hi = (board.rows + board.margin_squares) * board.square_m;
    cv::Rect2d box_px;
    if (projectedOutlineBox(scene.rig, board, camera, &box_px)) {
      // 2 px beyond the outline covers the sub-samples and the outline's bending between points.
      const int u0 = static_cast<int>(std::floor(box_px.x)) - 2;
      const int v0 = static_cast<int>(std::floor(box_px.y)) - 2;
      const int u1 = static_cast<int>(std::ceil(box_px.x + box_px.width)) + 2;
      const int v1 = static_cast<int>(std::ceil(box_px.y + box_px.height)) + 2;
      r.box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1) & image;
    } else {
      r.box = image;  // partly behind the camera or beyond the distortion's fold: test every pixel
    }
    if (!r.box.empty()) rasters.push_back(r);
  }
  return rasters;
}

/// Inverts the camera's distortion for the sub-samples of one pixel: the pixel
/// centre's exact back-projection (continued from the left neighbour's when there
/// is one, else from scratch), then for each sample a Newton iteration with the
/// centre's Jacobian, run until the distortion residual is below kTolerance
/// (normalised coordinates; about 1e-9 px).
class PixelUndistorter {
 public:
  static constexpr double kTolerance = 1e-12;

  explicit PixelUndistorter(const CameraModel& camera) : camera_(camera) {}

  /// Moves to pixel (u, v); from_neighbour: the previous call was for (u - 1, v) and succeeded.
  bool setPixel(double u, double v, bool from_neighbour) {
    Eigen::Vector2d centre;
    if (!(from_neighbour && undistort(u, v, &centre))) {
      Eigen::Vector3d ray;
      if (!camera_.backProject({u, v}, &ray)) return false;
      centre = ray.head<2>();
    }
    centre_ = centre;
    centre_distorted_ = normalised(u, v);
    constexpr double h = 1e-6;
    Eigen::Matrix2d J;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d step = Eigen::Vector2d::Unit(k) * h;
      J.col(k) = (camera_.distortNormalized(centre_ + step) - camera_.distortNormalized(centre_ - step)) /
                 (2.0 * h);
    }
    J_inv_ = J.inverse();
    return J_inv_.allFinite();
  }

  /// Undistorted normalised coordinates of the pixel position (u, v) near the centre.
  bool undistort(double u, double v, Eigen::Vector2d* xy) const {
    const Eigen::Vector2d target = normalised(u, v);
    Eigen::Vector2d p = centre_ + J_inv_ * (target - centre_distorted_);
    for (int iter = 0; iter < 8; ++iter) {
      const Eigen::Vector2d residual = camera_.distortNormalized(p) - target;
      if (residual.cwiseAbs().maxCoeff() < kTolerance) {
        *xy = p;
        return true;
      }
      p -= J_inv_ * residual;
    }
    return false;
  }

 private:
  Eigen::Vector2d normalised(double u, double v) const {
    return {(u - camera_.cx) / camera_.fx, (v - camera_.cy) / camera_.fy};
  }

  const CameraModel& camera_;
  Eigen::Vector2d centre_, centre_distorted_;
  Eigen::Matrix2d J_inv_;
};

/// Where a point of the board plane lies: its column band ix and row band iy
/// (0..cols / 0..rows: checker squares; -1, cols+1 / -1, rows+1: margin;
/// -2, cols+2 / -2, rows+2: outside the board) and its distance to the edges of
/// both bands [m]. Every band is an interval, so every cell (ix, iy) is convex.
struct Cell {
  int ix = 0, iy = 0;
  double clearance_x_m = 0.0, clearance_y_m = 0.0;
};

int band(double t, double square_m, double lo, double hi, int n, double* clearance) {
  if (t < lo) {
    *clearance = lo - t;
    return -2;
  }
  if (t >= hi) {
    *clearance = t - hi;
    return n + 2;
  }
  if (t < -square_m) {
    *clearance = std::min(t - lo, -square_m - t);
    return -1;
  }
  if (t >= n * square_m) {
    *clearance = std::min(t - n * square_m, hi - t);
    return n + 1;
  }
  // t / square_m + 1 >= 0 here, so truncation is floor.
  const int k = std::min(static_cast<int>(t / square_m + 1.0), n);
  *clearance = std::min(t - (k - 1) * square_m, k * square_m - t);
  return k;
}

Cell cellOf(const BoardRaster& b, double x, double y) {
  Cell c;
  c.ix = band(x, b.square_m, b.x_lo, b.x_hi, b.cols, &c.clearance_x_m);
  c.iy = band(y, b.square_m, b.y_lo, b.y_hi, b.rows, &c.clearance_y_m);
  return c;
}

bool outsideBand(int index, int n) { return index == -2 || index == n + 2; }
bool outside(const BoardRaster& b, const Cell& c) {
  return outsideBand(c.ix, b.cols) || outsideBand(c.iy, b.rows);
}

double cellGrey(const BoardRaster& b, const Cell& c, const RenderOptions& o) {
  const bool checker = c.ix >= 0 && c.ix <= b.cols && c.iy >= 0 && c.iy <= b.rows;
  return checker && (c.ix + c.iy) % 2 == 0 ? o.black_level : o.white_level;
}

/// Intersection of the ray (x, y, 1) with the board plane at positive depth, in board coordinates.
bool intersectPlane(const BoardRaster& b, const Eigen::Vector3d& ray, double* depth, Eigen::Vector2d* xy_m) {
  const double denominator = b.normal.dot(ray);
  if (denominator == 0.0) return false;
  *depth = b.normal_dot_origin / denominator;
  if (!(*depth > 0.0)) return false;
  const Eigen::Vector3d q = *depth * ray - b.origin;
  *xy_m = {b.x_dual.dot(q), b.y_dual.dot(q)};
  return true;
}

/// Colour of the nearest board hit by the ray (x, y, 1); false if it hits none.
bool shadeRay(const Eigen::Vector3d& ray, const std::vector<const BoardRaster*>& boards,
              const RenderOptions& o, double* grey) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const BoardRaster* b : boards) {
    double depth;
    Eigen::Vector2d xy;
    if (!intersectPlane(*b, ray, &depth, &xy) || depth >= nearest) continue;
    const Cell cell = cellOf(*b, xy.x(), xy.y());
    if (outside(*b, cell)) continue;
    nearest = depth;
    *grey = cellGrey(*b, cell, o);
  }
  return nearest < std::numeric_limits<double>::infinity();
}

/// Decides a pixel that only one board can reach from its four corners: if all
/// four lie in one cell of the board (or beyond one side of its outline), at least
/// 1/100 px clear of the cell's edges, the whole pixel does (the pixel's footprint
/// on the board is convex up to the bending of lines by the distortion: at most
/// 5e-4 px across a pixel for KITTI's lens). Sets *grey, or *background if the
/// pixel misses the board.
bool uniformPixel(const BoardRaster& b, const PixelUndistorter& undistorter, double u, double v,
                  const RenderOptions& o, double* grey, bool* background) {
  constexpr double kCorner[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  Cell cells[4];
  Eigen::Vector2d hits[4];
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector2d xy;
    double depth;
    if (!undistorter.undistort(u + kCorner[k][0], v + kCorner[k][1], &xy) ||
        !intersectPlane(b, {xy.x(), xy.y(), 1.0}, &depth, &hits[k]))
      return false;
    cells[k] = cellOf(b, hits[k].x(), hits[k].y());
  }
  const double clearance_m = 0.01 * std::max((hits[0] - hits[2]).norm(), (hits[1] - hits[3]).norm());
  const auto all = [&](auto predicate) {
    return std::all_of(std::begin(cells), std::end(cells), predicate);
  };
  for (const int side : {-2, b.cols + 2})
    if (all([&](const Cell& c) { return c.ix == side && c.clearance_x_m >= clearance_m; }))
      return *background = true;
  for (const int side : {-2, b.rows + 2})
    if (all([&](const Cell& c) { return c.iy == side && c.clearance_y_m >= clearance_m; }))
      return *background = true;
  const Cell& first = cells[0];
  if (outside(b, first) || !all([&](const Cell& c) {
        return c.ix == first.ix && c.iy == first.iy && c.clearance_x_m >= clearance_m &&
               c.clearance_y_m >= clearance_m;
      }))
    return false;
  *background = false;
  *grey = cellGrey(b, first, o);
  return true;
}

/// The noise-free image before blur, each pixel the mean of its sub-samples [grey
/// levels]; the sub-samples of every pixel not decided whole by uniformPixel into *resolved.
cv::Mat1f renderRadiance(const Scene& scene, CameraId camera, const RenderOptions& o, SubSampledRows* resolved) {
  const CameraModel& model = rigCamera(scene.rig, camera);
  const std::vector<BoardRaster> rasters = rasterBoards(scene, camera);
  const std::vector<Eigen::Vector2d> offsets = subSampleOffsets(o.supersampling);
  cv::Mat1f radiance = renderBackground(scene, camera, o.background,
                                        DeterministicRng::deriveSeed(o.seed, 1));
  resolved->n = o.supersampling;
  resolved->u.assign(static_cast<size_t>(model.height_px), {});
  resolved->samples.assign(static_cast<size_t>(model.height_px), {});
  cv::parallel_for_(cv::Range(0, model.height_px), [&](const cv::Range& rows) {
    PixelUndistorter undistorter(model);
    std::vector<const BoardRaster*> row_boards, candidates;
    for (int v = rows.start; v < rows.end; ++v) {
      float* out = radiance.ptr<float>(v);
      row_boards.clear();
      for (const BoardRaster& r : rasters)
        if (v >= r.box.y && v < r.box.y + r.box.height) row_boards.push_back(&r);
      bool neighbour_set = false;
      for (int u = 0; u < model.width_px; ++u) {
        candidates.clear();
        for (const BoardRaster* r : row_boards)
          if (u >= r->box.x && u < r->box.x + r->box.width) candidates.push_back(r);
        const bool from_neighbour = neighbour_set;
        neighbour_set = !candidates.empty() && undistorter.setPixel(u, v, from_neighbour);
        if (!neighbour_set) continue;
        double grey = 0.0;
        bool background = false;
        if (candidates.size() == 1 &&
            uniformPixel(*candidates.front(), undistorter, u, v, o, &grey, &background)) {
          if (!background) out[u] = static_cast<float>(grey);
          continue;
        }
        double sum = 0.0;
        const float background_grey = out[u];
        resolved->u[static_cast<size_t>(v)].push_back(u);
        std::vector<float>& samples = resolved->samples[static_cast<size_t>(v)];
        for (const Eigen::Vector2d& offset : offsets) {
          Eigen::Vector2d xy;
          const bool hit = undistorter.undistort(u + offset.x(), v + offset.y(), &xy) &&
                           shadeRay({xy.x(), xy.y(), 1.0}, candidates, o, &grey);
          samples.push_back(hit ? static_cast<float>(grey) : background_grey);
          sum += hit ? grey : background_grey;
        }
        out[u] = static_cast<float>(sum / offsets.size());
      }
    }
  });
  return radiance;
}

}  // namespace

cv::Mat renderView(const Scene& scene, CameraId camera, const RenderOptions& options) {
  validate(options);
  const CameraModel& model = rigCamera(scene.rig, camera);
  if (model.width_px <= 0 || model.height_px <= 0)
    throw InvalidInputError(std::string("renderView: camera ") + cameraName(camera) + " has no image size");
  SubSampledRows resolved;
  cv::Mat1f radiance = renderRadiance(scene, camera, options, &resolved);
  if (options.blur_sigma_px > 0.0) radiance = blurBeforePixelIntegration(radiance, resolved, options.blur_sigma_px);
  return exposeRadiance(radiance, 0.0, options.gain, options.noise_sigma,
                        DeterministicRng::deriveSeed(options.seed, 2 + static_cast<std::uint64_t>(camera)), options.quantise);
}

}  // namespace oneshot_calib::core
