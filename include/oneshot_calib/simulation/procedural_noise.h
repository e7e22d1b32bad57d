#pragma once
/// Seeded procedural texture primitives for the synthetic street world: integer
/// lattice hashes and value noise, pure functions of the coordinates and a seed, so a
/// surface point looks the same from every viewpoint. Octaves finer than the pixel's
/// footprint fade to their mean (texture anti-aliasing before supersampling).
#include <cstdint>

namespace oneshot_calib::core {

/// A well-mixed 32-bit hash of two lattice coordinates and a seed.
std::uint32_t latticeHash(std::int64_t x, std::int64_t y, std::uint32_t seed);
/// latticeHash mapped to [0, 1).
double latticeUnit(std::int64_t x, std::int64_t y, std::uint32_t seed);

/// Value noise in [0, 1]: hashed values at the integer lattice, smoothstep-interpolated.
double valueNoise(double x, double y, std::uint32_t seed);

/// Sum of `octaves` value-noise octaves, the first with cells of cell_m, each next with
/// half the cell and half the amplitude, normalised to [0, 1] (mean 0.5). An octave
/// whose cell is smaller than twice footprint_m (the pixel's size on the surface [m])
/// fades to its mean 0.5, fully at one footprint.
double fractalNoise(double x_m, double y_m, std::uint32_t seed, double cell_m, int octaves, double footprint_m);

}  // namespace oneshot_calib::core
