#include "oneshot_calib/simulation/procedural_noise.h"

#include <algorithm>
#include <cmath>

namespace oneshot_calib::core {

std::uint32_t latticeHash(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^ (static_cast<std::uint64_t>(seed) << 17);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h);
}

double latticeUnit(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  return latticeHash(x, y, seed) * (1.0 / 4294967296.0);
}

double valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0 - 2.0 * tx);
  ty = ty * ty * (3.0 - 2.0 * ty);
  const double a = latticeUnit(ix, iy, seed), b = latticeUnit(ix + 1, iy, seed);
  const double c = latticeUnit(ix, iy + 1, seed), d = latticeUnit(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) * (1.0 - ty) + (c + (d - c) * tx) * ty;
}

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
