#include "oneshot_calib/simulation/deterministic_rng.h"

#include <cmath>

namespace oneshot_calib::core {

DeterministicRng::DeterministicRng(std::uint64_t seed) : engine_(seed) {}

double DeterministicRng::unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double DeterministicRng::uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

int DeterministicRng::uniformInt(int lo, int hi) {
  const double span = static_cast<double>(hi) - static_cast<double>(lo) + 1.0;
  const int value = lo + static_cast<int>(std::floor(unit() * span));
  return value > hi ? hi : value;
}

bool DeterministicRng::bernoulli(double probability) { return unit() < probability; }

double DeterministicRng::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  const double u1 = 1.0 - unit();  // (0, 1]: log stays finite
  const double u2 = unit();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * M_PI * u2;
  spare_normal_ = radius * std::sin(angle);
  has_spare_normal_ = true;
  return radius * std::cos(angle);
}

std::uint64_t DeterministicRng::deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace oneshot_calib::core
