#include "oneshot_calib/refinement/grid_slice.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// The candidate's offsets from the centre in finest steps (grid values are centre + k x step).
std::array<long, 4> offsets(const CandidateResult& result, const CandidateResult& centre,
                            const std::array<double, 4>& steps) {
  std::array<long, 4> k;
  for (int d = 0; d < 4; ++d)
    k[d] = std::lround((result.candidate.values.at(d).second - centre.candidate.values.at(d).second) / steps[d]);
  return k;
}

}  // namespace

const GridSliceCell& GridSlice::cell(long first_steps, long second_steps) const {
  if (first_steps < min_steps[0] || first_steps > max_steps[0] || second_steps < min_steps[1] ||
      second_steps > max_steps[1])
    throw InvalidInputError("cell (" + std::to_string(first_steps) + ", " + std::to_string(second_steps) +
                            ") is outside the slice");
  const long width = max_steps[0] - min_steps[0] + 1;
  return cells[(second_steps - min_steps[1]) * width + (first_steps - min_steps[0])];
}

GridSlice gridSlice(const GridSearchOutcome& outcome, const std::array<double, 4>& steps, int x, int y,
                    SearchObjective objective) {
  if (x < 0 || x > 3 || y < 0 || y > 3 || x == y)
    throw InvalidInputError("a grid slice needs two distinct parameters among 0..3, not " + std::to_string(x) +
                            " and " + std::to_string(y));
  if (outcome.evaluated.empty()) throw InvalidInputError("a grid slice needs evaluated candidates");
  GridSlice slice;
  slice.parameters = {x, y};
  const std::array<int, 2> dims = {x, y};
  const std::array<long, 4> best = offsets(outcome.best, outcome.start, steps);
  slice.min_steps = {std::numeric_limits<long>::max(), std::numeric_limits<long>::max()};
  slice.max_steps = {std::numeric_limits<long>::min(), std::numeric_limits<long>::min()};
  std::vector<std::array<long, 4>> all;
  for (const CandidateResult& r : outcome.evaluated) {
    all.push_back(offsets(r, outcome.start, steps));
    for (int a = 0; a < 2; ++a) {
      slice.min_steps[a] = std::min(slice.min_steps[a], all.back()[dims[a]]);
      slice.max_steps[a] = std::max(slice.max_steps[a], all.back()[dims[a]]);
    }
  }
  for (int a = 0; a < 2; ++a) {
    slice.centre[a] = outcome.start.candidate.values.at(dims[a]).second;
    slice.steps[a] = steps[dims[a]];
    slice.best_steps[a] = best[dims[a]];
  }
  const long width = slice.max_steps[0] - slice.min_steps[0] + 1;
  const long height = slice.max_steps[1] - slice.min_steps[1] + 1;
  slice.cells.resize(width * height);
  for (long j = 0; j < height; ++j)
    for (long i = 0; i < width; ++i) {
      GridSliceCell& c = slice.cells[j * width + i];
      c.steps = {slice.min_steps[0] + i, slice.min_steps[1] + j};
      c.value = std::numeric_limits<double>::quiet_NaN();
    }
  for (size_t n = 0; n < all.size(); ++n) {
    const CandidateResult& r = outcome.evaluated[n];
    long distance = 0;
    for (int d = 0; d < 4; ++d)
      if (d != x && d != y) distance += std::labs(all[n][d] - best[d]);
    const double value = r.failed() ? std::numeric_limits<double>::quiet_NaN() : objectiveValue(r, objective);
    GridSliceCell& c = slice.cells[(all[n][y] - slice.min_steps[1]) * width + (all[n][x] - slice.min_steps[0])];
    const bool lower = std::isfinite(value) && !(value >= c.value);  // NaN in the cell loses
    if (!c.evaluated || distance < c.other_distance || (distance == c.other_distance && lower)) {
      c.evaluated = true;
      c.value = value;
      c.other_distance = distance;
      c.exact = distance == 0;
    }
  }
  return slice;
}

}  // namespace oneshot_calib::core
