#include "oneshot_calib/simulation/procedural_noise.h"

#include <algorithm>

namespace oneshot_calib::core {

double fractalNoise(double x_m, double y_m, std::uint32_t seed, double cell_m, int octaves, double footprint_m) {
  double sum = 0.0, norm = 0.0, amplitude = 1.0;
  for (int k = 0; k < octaves; ++k, cell_m *= 0.5, amplitude *= 0.5) {
    norm += amplitude;
    const double weight = std::clamp(cell_m / footprint_m - 1.0, 0.0, 1.0);
    if (weight <= 0.0) {
      sum += 0.5 * amplitude;
      continue;
    }
    const double n = valueNoise(x_m / cell_m, y_m / cell_m, seed + static_cast<std::uint32_t>(k) * 7919u);
    sum += amplitude * (0.5 + weight * (n - 0.5));
  }
  return sum / norm;
}

}  // namespace oneshot_calib::core
