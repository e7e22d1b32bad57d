#pragma once
/// Seeded procedural texture primitives for the synthetic street world: integer
/// lattice hashes and value noise, pure functions of the coordinates and a seed, so a
/// surface point looks the same from every viewpoint. Octaves finer than the pixel's
/// footprint fade to their mean (texture anti-aliasing before supersampling).
#include <cmath>
#include <cstdint>

namespace oneshot_calib::core {

// The three small primitives are inline: the renderer calls them for every sub-sample
// of every textured surface, and out of line (a shared library's exported functions)
// each call went through the PLT.

/// A well-mixed 32-bit hash of two lattice coordinates and a seed.
inline std::uint32_t latticeHash(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^ (static_cast<std::uint64_t>(seed) << 17);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h);
}

/// latticeHash mapped to [0, 1).
inline double latticeUnit(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  return latticeHash(x, y, seed) * (1.0 / 4294967296.0);
}

/// Value noise in [0, 1]: hashed values at the integer lattice, smoothstep-interpolated.
inline double valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0 - 2.0 * tx);
  ty = ty * ty * (3.0 - 2.0 * ty);
  const double a = latticeUnit(ix, iy, seed), b = latticeUnit(ix + 1, iy, seed);
  const double c = latticeUnit(ix, iy + 1, seed), d = latticeUnit(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) * (1.0 - ty) + (c + (d - c) * tx) * ty;
}

/// Sum of `octaves` value-noise octaves, the first with cells of cell_m, each next with
/// half the cell and half the amplitude, normalised to [0, 1] (mean 0.5). An octave
/// whose cell is smaller than twice footprint_m (the pixel's size on the surface [m])
/// fades to its mean 0.5, fully at one footprint.
double fractalNoise(double x_m, double y_m, std::uint32_t seed, double cell_m, int octaves, double footprint_m);

}  // namespace oneshot_calib::core
