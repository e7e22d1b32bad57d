#pragma once
/// A seeded random number generator whose sequence is the same on every platform:
/// std::mt19937_64's output is fixed by the C++ standard, but the standard library's
/// distributions are not, so the distributions are implemented here.
#include <cstdint>
#include <random>

namespace oneshot_calib::core {

class DeterministicRng {
 public:
  explicit DeterministicRng(std::uint64_t seed);

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [lo, hi] (both inclusive); lo <= hi.
  int uniformInt(int lo, int hi);
  /// True with the given probability.
  bool bernoulli(double probability);
  /// Standard normal (Box-Muller).
  double normal();

  /// A well-mixed seed derived from a seed and a stream index (SplitMix64), so that
  /// independent parts of one scene (layout, clutter, noise per camera) get
  /// unrelated sequences from one user seed.
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

 private:
  double unit();  ///< uniform in [0, 1), 53 random bits
  std::mt19937_64 engine_;
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace oneshot_calib::core
