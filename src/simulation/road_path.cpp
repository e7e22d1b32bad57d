#include "oneshot_calib/simulation/road_path.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {
namespace {

void validate(const RoadPathOptions& o) {
  const bool ok = o.length_m > o.lead_in_m && o.lead_in_m >= 0.0 && o.min_straight_m > 0.0 &&
                  o.max_straight_m >= o.min_straight_m && o.min_turn_deg > 0.0 && o.max_turn_deg >= o.min_turn_deg &&
                  o.min_radius_m > 0.0 && o.max_radius_m >= o.min_radius_m && o.ramp_m >= 0.0 &&
                  o.min_self_distance_m >= 0.0 && o.step_m > 0.0;
  if (!ok) throw InvalidInputError("RoadPathOptions: need positive lengths, radii, angles and step, min <= max");
}

/// Curvature along one piece of the path, as a function of the arc length within it.
using CurvatureProfile = std::function<double(double)>;

/// Appends `length_m` of path with the given curvature profile (midpoint integration).
void appendPiece(std::vector<RoadSample>* samples, double step_m, double length_m, const CurvatureProfile& kappa) {
  const int steps = std::max(1, static_cast<int>(std::lround(length_m / step_m)));
  for (int k = 0; k < steps; ++k) {
    const RoadSample& last = samples->back();
    const double mid = kappa((k + 0.5) * step_m);
    const double heading_mid = last.heading_rad + 0.5 * mid * step_m;
    RoadSample next;
    next.s_m = last.s_m + step_m;
    next.heading_rad = last.heading_rad + mid * step_m;
    next.xy_m = last.xy_m + step_m * Eigen::Vector2d(std::cos(heading_mid), std::sin(heading_mid));
    next.curvature_per_m = kappa((k + 1) * step_m);
    samples->push_back(next);
  }
}

/// A turn of `angle_rad` (> 0 left) at radius_m with cosine ramps of ramp_m; its length.
double turnLength(double angle_rad, double radius_m, double ramp_m) { return std::abs(angle_rad) * radius_m + ramp_m; }
CurvatureProfile turnProfile(double angle_rad, double radius_m, double ramp_m) {
  const double kappa_max = std::copysign(1.0 / radius_m, angle_rad);
  const double length_m = turnLength(angle_rad, radius_m, ramp_m);
  return [=](double s) {
    if (ramp_m > 0.0 && s < ramp_m) return kappa_max * 0.5 * (1.0 - std::cos(M_PI * s / ramp_m));
    if (ramp_m > 0.0 && s > length_m - ramp_m) return kappa_max * 0.5 * (1.0 - std::cos(M_PI * (length_m - s) / ramp_m));
    return kappa_max;
  };
}

/// How well samples from `first_new` on keep away from the earlier path: the smallest
/// ratio distance / required distance over samples 2 m apart (>= 1: acceptable).
double clearanceRatio(const std::vector<RoadSample>& samples, size_t first_new, double step_m, double min_distance_m) {
  const size_t stride = std::max<size_t>(1, static_cast<size_t>(std::lround(2.0 / step_m)));
  double ratio = std::numeric_limits<double>::infinity();
  for (size_t n = first_new; n < samples.size(); n += stride)
    for (size_t o = 0; o < first_new; o += stride) {
      const double required = std::min(min_distance_m, 0.5 * (samples[n].s_m - samples[o].s_m));
      if (required <= 0.0) continue;
      ratio = std::min(ratio, (samples[n].xy_m - samples[o].xy_m).norm() / required);
    }
  return ratio;
}

}  // namespace

RoadPath::RoadPath(std::vector<RoadSample> samples, double step_m) : samples_(std::move(samples)), step_m_(step_m) {
  if (samples_.size() < 2 || !(step_m_ > 0.0)) throw InvalidInputError("RoadPath: needs two samples and a positive step");
}

RoadSample RoadPath::at(double s_m) const {
  const double position = std::clamp(s_m / step_m_, 0.0, static_cast<double>(samples_.size() - 1));
  const size_t k = std::min(static_cast<size_t>(position), samples_.size() - 2);
  const double w = position - static_cast<double>(k);
  const RoadSample &a = samples_[k], &b = samples_[k + 1];
  RoadSample r;
  r.s_m = a.s_m + w * (b.s_m - a.s_m);
  r.xy_m = a.xy_m + w * (b.xy_m - a.xy_m);
  r.heading_rad = a.heading_rad + w * (b.heading_rad - a.heading_rad);
  r.curvature_per_m = a.curvature_per_m + w * (b.curvature_per_m - a.curvature_per_m);
  return r;
}

Eigen::Vector2d rightNormal(double heading_rad) { return {std::sin(heading_rad), -std::cos(heading_rad)}; }

RoadPath makeRoadPath(const RoadPathOptions& o) {
  validate(o);
  DeterministicRng rng(DeterministicRng::deriveSeed(o.seed, 21));
  const CurvatureProfile straight = [](double) { return 0.0; };
  std::vector<RoadSample> samples(1);
  appendPiece(&samples, o.step_m, o.lead_in_m + rng.uniform(o.min_straight_m, o.max_straight_m), straight);
  // Pieces (a turn and the straight after it) are added while they keep the path's
  // distance from itself: of up to 40 random candidates the first that does; if none
  // does, the last piece is taken back (up to 100 times), else the closest is kept.
  std::vector<size_t> piece_starts;
  int backtracks = 0;
  while (samples.back().s_m < o.length_m) {
    std::vector<RoadSample> best;
    double best_ratio = -1.0;
    for (int attempt = 0; attempt < 40 && best_ratio < 1.0; ++attempt) {
      const double angle_rad = (rng.bernoulli(0.5) ? 1.0 : -1.0) * rng.uniform(o.min_turn_deg, o.max_turn_deg) * M_PI / 180.0;
      const double radius_m = rng.uniform(o.min_radius_m, o.max_radius_m);
      const double straight_m = rng.uniform(o.min_straight_m, o.max_straight_m);
      std::vector<RoadSample> candidate = samples;
      appendPiece(&candidate, o.step_m, turnLength(angle_rad, radius_m, o.ramp_m),
                  turnProfile(angle_rad, radius_m, o.ramp_m));
      appendPiece(&candidate, o.step_m, straight_m, straight);
      const double ratio = clearanceRatio(candidate, samples.size(), o.step_m, o.min_self_distance_m);
      if (ratio > best_ratio) {
        best_ratio = ratio;
        best = std::move(candidate);
      }
    }
    if (best_ratio < 1.0 && !piece_starts.empty() && backtracks < 100) {
      ++backtracks;
      samples.resize(piece_starts.back());
      piece_starts.pop_back();
      continue;
    }
    piece_starts.push_back(samples.size());
    samples = std::move(best);
  }
  return RoadPath(std::move(samples), o.step_m);
}

}  // namespace oneshot_calib::core
