#include "oneshot_calib/simulation/terrain.h"

#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {
namespace {

/// sin and cos of x (|x| < 1e6) to about 1e-15: reduction to [-pi/4, pi/4] by quadrant
/// (pi/2 split in two parts), then Taylor polynomials; about 4x faster than libm's.
void sinCos(double x, double* sine, double* cosine) {
  constexpr double kPiOver2Hi = 1.5707963267341256, kPiOver2Lo = 6.077100506506192e-11;
  const double n = std::nearbyint(x * (2.0 / M_PI));
  const double r = (x - n * kPiOver2Hi) - n * kPiOver2Lo, r2 = r * r;
  const double s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                   r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0)))))));
  const double c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                   r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0)))))));
  switch (static_cast<long long>(n) & 3) {
    case 0: *sine = s; *cosine = c; break;
    case 1: *sine = c; *cosine = -s; break;
    case 2: *sine = -s; *cosine = -c; break;
    default: *sine = -c; *cosine = s; break;
  }
}

}  // namespace

Terrain::Terrain(const TerrainOptions& options) {
  if (!(options.amplitude_m >= 0.0) || !(options.wavelength_m > 0.0))
    throw InvalidInputError("TerrainOptions: need amplitude_m >= 0 and wavelength_m > 0");
  DeterministicRng rng(DeterministicRng::deriveSeed(options.seed, 20));
  const double wavelengths_m[2] = {options.wavelength_m, 0.7 * options.wavelength_m};
  for (int i = 0; i < 2; ++i) {
    const double direction = rng.uniform(0.0, 2.0 * M_PI);
    waves_[i].k = 2.0 * M_PI / wavelengths_m[i] * Eigen::Vector2d(std::cos(direction), std::sin(direction));
    waves_[i].phase = rng.uniform(0.0, 2.0 * M_PI);
    waves_[i].amplitude_m = options.amplitude_m;
  }
}

double Terrain::height_m(const Eigen::Vector2d& xy_m) const {
  double h = 0.0, sine, cosine;
  for (const Wave& w : waves_) {
    sinCos(w.k.dot(xy_m) + w.phase, &sine, &cosine);
    h += w.amplitude_m * sine;
  }
  return h;
}

Eigen::Vector2d Terrain::gradient(const Eigen::Vector2d& xy_m) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  double sine, cosine;
  for (const Wave& w : waves_) {
    sinCos(w.k.dot(xy_m) + w.phase, &sine, &cosine);
    g += w.amplitude_m * cosine * w.k;
  }
  return g;
}

double Terrain::maxSlope() const {
  double slope = 0.0;
  for (const Wave& w : waves_) slope += w.amplitude_m * w.k.norm();
  return slope;
}

Terrain::RayOrigin Terrain::rayOrigin(const Eigen::Vector3d& origin_m) const {
  RayOrigin r;
  r.origin_m = origin_m;
  r.ground_m = height_m(origin_m.head<2>());
  r.gradient = gradient(origin_m.head<2>());
  return r;
}

bool Terrain::intersect(const RayOrigin& origin, const Eigen::Vector3d& direction, double t_max, double* t,
                        Eigen::Vector2d* gradient_at_hit) const {
  const Eigen::Vector2d o = origin.origin_m.head<2>(), d = direction.head<2>();
  const double plane_denominator = origin.gradient.dot(d) - direction.z();
  if (!(plane_denominator > 1e-9)) return false;
  double s = (origin.origin_m.z() - origin.ground_m) / plane_denominator;
  if (s > 2.0 * t_max) return false;
  for (int iter = 0; iter < 12; ++iter) {
    double h = 0.0;
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    const Eigen::Vector2d p = o + s * d;
    for (const Wave& w : waves_) {
      double sine, cosine;
      sinCos(w.k.dot(p) + w.phase, &sine, &cosine);
      h += w.amplitude_m * sine;
      g += w.amplitude_m * cosine * w.k;
    }
    const double f = origin.origin_m.z() + s * direction.z() - h;
    if (std::abs(f) < 1e-7) {
      *t = s;
      *gradient_at_hit = g;
      return s > 0.0 && s <= t_max;
    }
    const double df = direction.z() - g.dot(d);
    if (!(df < 0.0)) return false;
    s -= f / df;
  }
  return false;
}

}  // namespace oneshot_calib::core
