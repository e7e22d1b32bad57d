#include "oneshot_calib/simulation/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {

int subSampleGenerator(int m) {
  // The lattice's shortest vectors: overall, and among those within 30 deg of an axis.
  const double tan30 = std::tan(M_PI / 6.0);
  int best = 1;
  double best_axis = -1.0, best_overall = -1.0;
  for (int a = 1; a < m; ++a) {
    if (std::gcd(a, m) != 1) continue;
    double overall = 1e300, axis = 1e300;
    for (int k = 1; k < m; ++k) {
      const int y = static_cast<int>((static_cast<long long>(k) * a) % m);
      for (const int dx : {k, k - m})
        for (const int dy : {y, y - m}) {
          const double length = std::hypot(dx, dy);
          overall = std::min(overall, length);
          if (std::abs(dy) <= tan30 * std::abs(dx) || std::abs(dx) <= tan30 * std::abs(dy)) axis = std::min(axis, length);
        }
    }
    const bool spread = overall >= 0.7 * std::sqrt(static_cast<double>(m));
    const bool best_spread = best_overall >= 0.7 * std::sqrt(static_cast<double>(m));
    const bool better = spread != best_spread ? spread : spread ? axis > best_axis : overall > best_overall;
    if (better) {
      best = a;
      best_axis = axis;
      best_overall = overall;
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> subSampleOffsets(int n) {
  const int m = n * n;
  const int a = subSampleGenerator(m);
  std::vector<Eigen::Vector2d> offsets;
  for (int k = 0; k < m; ++k)
    offsets.emplace_back((k + 0.5) / m - 0.5, ((static_cast<long long>(k) * a) % m + 0.5) / m - 0.5);
  return offsets;
}

cv::Mat1f blurBeforePixelIntegration(const cv::Mat1f& pixel_means, const SubSampledRows& resolved, double sigma_px) {
  const int r = static_cast<int>(std::ceil(4.0 * sigma_px + 1.0));
  const int w = 2 * r + 1;
  const std::vector<Eigen::Vector2d> offsets = subSampleOffsets(resolved.n);
  const int count = static_cast<int>(offsets.size());
  // The Gaussian's integral over the pixel d away from a sample at offset o, per axis.
  const auto over_pixel = [&](double d) {
    const double scale = 1.0 / (std::sqrt(2.0) * sigma_px);
    return 0.5 * (std::erf((d + 0.5) * scale) - std::erf((d - 0.5) * scale));
  };
  Eigen::MatrixXd ku(count, w), kv(count, w);
  for (int s = 0; s < count; ++s)
    for (int k = 0; k < w; ++k) {
      ku(s, k) = over_pixel(k - r - offsets[s].x()) / count;
      kv(s, k) = over_pixel(k - r - offsets[s].y());
    }
  // Weights (dv + r, du + r) of a pixel whose samples all have its mean; filter2D
  // correlates, so the kernel is mirrored.
  const Eigen::MatrixXd uniform = kv.transpose() * ku;
  cv::Mat1f kernel(w, w);
  for (int i = 0; i < w; ++i)
    for (int j = 0; j < w; ++j) kernel(w - 1 - i, w - 1 - j) = static_cast<float>(uniform(i, j));
  cv::Mat1f means = pixel_means.clone();
  for (size_t v = 0; v < resolved.u.size(); ++v)
    for (const int u : resolved.u[v]) means(static_cast<int>(v), u) = 0.0f;
  cv::Mat1f out;
  cv::filter2D(means, out, CV_32F, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
  const auto reflect = [](int i, int size) { return i < 0 ? -i - 1 : i >= size ? 2 * size - 1 - i : i; };
  Eigen::MatrixXd weighted(count, w), spread(w, w);
  for (size_t v = 0; v < resolved.u.size(); ++v) {
    const std::vector<int>& row_u = resolved.u[v];
    for (size_t k = 0; k < row_u.size(); ++k) {
      const Eigen::Map<const Eigen::VectorXf> values(resolved.samples[v].data() + k * count, count);
      weighted = values.cast<double>().asDiagonal() * ku;
      spread.noalias() = kv.transpose() * weighted;
      for (int i = 0; i < w; ++i) {
        float* row = out.ptr<float>(reflect(static_cast<int>(v) + i - r, out.rows));
        for (int j = 0; j < w; ++j) row[reflect(row_u[k] + j - r, out.cols)] += static_cast<float>(spread(i, j));
      }
    }
  }
  return out;
}

cv::Mat exposeRadiance(cv::Mat1f radiance, double blur_sigma_px, double gain, double noise_sigma,
                       std::uint64_t noise_seed, bool quantise) {
  if (blur_sigma_px > 0.0) {
    const int half = static_cast<int>(std::ceil(4.0 * blur_sigma_px));
    cv::GaussianBlur(radiance, radiance, cv::Size(2 * half + 1, 2 * half + 1), blur_sigma_px, blur_sigma_px,
                     cv::BORDER_REFLECT);
  }
  DeterministicRng noise(noise_seed);
  cv::Mat out(radiance.size(), quantise ? CV_8UC1 : CV_32FC1);
  for (int v = 0; v < radiance.rows; ++v) {
    const float* in = radiance.ptr<float>(v);
    for (int u = 0; u < radiance.cols; ++u) {
      const double value = std::clamp(gain * in[u] + noise_sigma * noise.normal(), 0.0, 255.0);
      if (quantise)
        out.ptr<unsigned char>(v)[u] = static_cast<unsigned char>(std::lround(value));
      else
        out.ptr<float>(v)[u] = static_cast<float>(value);
    }
  }
  return out;
}

}  // namespace oneshot_calib::core
