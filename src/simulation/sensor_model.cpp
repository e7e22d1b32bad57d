#include "oneshot_calib/simulation/sensor_model.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::core {

std::vector<Eigen::Vector2d> subSampleOffsets(int n) {
  std::vector<Eigen::Vector2d> offsets;
  const double n2 = static_cast<double>(n) * n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      offsets.emplace_back((i * n + j + 0.5) / n2 - 0.5, (j * n + i + 0.5) / n2 - 0.5);
  return offsets;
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
