#include "oneshot_calib/refinement/grid_search.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::core {
namespace {

/// A grid point as integer multiples of the finest steps: values are always computed
/// as centre + k * step, so that the same point of two levels is the same candidate.
using Offsets = std::array<long, 4>;

constexpr std::array<int, 3> kCoarseToFineSteps = {4, 2, 1};

/// Offsets of every combination of `lines` (one list of offsets per dimension in
/// `dims`), the other dimensions at `base`.
std::vector<Offsets> product(const Offsets& base, const std::vector<int>& dims,
                             const std::vector<std::vector<long>>& lines) {
  std::vector<Offsets> points = {base};
  for (size_t i = 0; i < dims.size(); ++i) {
    std::vector<Offsets> next;
    for (const Offsets& p : points)
      for (const long k : lines[i]) {
        Offsets q = p;
        q[dims[i]] = k;
        next.push_back(q);
      }
    points = next;
  }
  return points;
}

/// Multiples of `step` within [-limit, limit].
std::vector<long> multiples(long step, long limit) {
  std::vector<long> values;
  for (long k = -(limit / step); k <= limit / step; ++k) values.push_back(k * step);
  return values;
}

/// centre - step, centre, centre + step, those within [-limit, limit].
std::vector<long> around(long centre, long step, long limit) {
  std::vector<long> values;
  for (const long k : {centre - step, centre, centre + step})
    if (std::labs(k) <= limit) values.push_back(k);
  return values;
}

class Search {
 public:
  Search(const GridSearchOptions& options, const std::array<double, 4>& centre, const StageRunner& run_batch)
      : options_(options), centre_(centre), run_batch_(run_batch) {
    const long n_px = static_cast<long>(std::floor(options.range_px / options.step_px + 1e-9));
    const long n_mm = static_cast<long>(std::floor(options.baseline_range_mm / options.baseline_step_mm + 1e-9));
    limits_ = {n_px, n_px, n_px, n_mm};
    units_ = gridSteps(options);
  }

  GridSearchOutcome run() {
    const std::vector<int> intrinsics = {0, 1, 2}, baseline = {3};
    std::vector<std::pair<std::string, std::vector<int>>> stages = {{"intrinsics", intrinsics},
                                                                    {"baseline", baseline}};
    if (options_.baseline_first) std::swap(stages[0], stages[1]);
    const auto objective = [&](const std::vector<int>& dims) {
      return dims.size() == 1 ? options_.baseline_objective : options_.intrinsics_objective;
    };
    for (const auto& [name, dims] : stages) stage(name, dims, objective(dims));
    for (int pass = 2; pass <= options_.stage_passes; ++pass) {
      const Offsets before = best_;
      for (const auto& [name, dims] : stages) {
        std::vector<std::vector<long>> lines;
        for (const int d : dims) lines.push_back(around(best_[d], 1, limits_[d]));
        batch(name + "_pass" + std::to_string(pass), product(best_, dims, lines), objective(dims));
      }
      if (best_ == before) break;
    }
    const Candidate centre = candidate({0, 0, 0, 0});
    if (!results_.count(centre.text())) batch("start", {Offsets{0, 0, 0, 0}}, options_.intrinsics_objective);
    outcome_.start = results_.at(centre.text());
    outcome_.best = results_.at(candidate(best_).text());
    for (const std::string& text : order_) outcome_.evaluated.push_back(results_.at(text));
    return outcome_;
  }

 private:
  Candidate candidate(const Offsets& k) const {
    std::array<double, 4> values;
    for (int i = 0; i < 4; ++i) values[i] = centre_[i] + static_cast<double>(k[i]) * units_[i];
    return gridCandidate(values);
  }

  void stage(const std::string& name, const std::vector<int>& dims, SearchObjective objective) {
    switch (options_.search) {
      case SearchStrategy::full: {
        std::vector<std::vector<long>> lines;
        for (const int d : dims) lines.push_back(multiples(1, limits_[d]));
        batch(name + "_full", product(best_, dims, lines), objective);
        return;
      }
      case SearchStrategy::coarse_to_fine:
        for (size_t level = 0; level < kCoarseToFineSteps.size(); ++level) {
          const long step = kCoarseToFineSteps[level];
          std::vector<std::vector<long>> lines;
          for (const int d : dims)
            lines.push_back(level == 0 ? multiples(step, limits_[d]) : around(best_[d], step, limits_[d]));
          batch(name + "_step" + std::to_string(step), product(best_, dims, lines), objective);
        }
        return;
      case SearchStrategy::coordinate:
        for (int round = 1; round <= options_.max_coordinate_rounds; ++round) {
          const Offsets before = best_;
          for (const int d : dims)
            batch(name + "_round" + std::to_string(round) + "_" + gridParameterNames()[d],
                  product(best_, {d}, {multiples(1, limits_[d])}), objective);
          if (best_ == before) return;
        }
        return;
    }
  }

  /// Runs one batch and moves best_ to its best valid candidate: the least objective,
  /// those within tie_tolerance of it tied; ties go to the other objective, then to the
  /// candidate nearest the current best.
  void batch(const std::string& name, const std::vector<Offsets>& points, SearchObjective objective) {
    std::vector<Candidate> candidates;
    for (const Offsets& p : points) candidates.push_back(candidate(p));
    const std::vector<CandidateResult> results = run_batch_(name, candidates);
    if (results.size() != candidates.size())
      throw ExecutionError("batch " + name + ": " + std::to_string(results.size()) + " results for " +
                           std::to_string(candidates.size()) + " candidates");
    outcome_.batches.push_back(name);
    const SearchObjective other =
        objective == SearchObjective::r_err ? SearchObjective::t_err : SearchObjective::r_err;
    std::vector<size_t> valid;
    double least = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < results.size(); ++i) {
      const std::string text = candidates[i].text();
      if (!results_.count(text)) order_.push_back(text);
      results_[text] = results[i];
      if (results[i].failed() || !std::isfinite(objectiveValue(results[i], objective))) continue;
      valid.push_back(i);
      least = std::min(least, objectiveValue(results[i], objective));
    }
    const double tied_below = least + options_.tie_tolerance * std::fabs(least);
    double best_other = std::numeric_limits<double>::infinity(), best_value = best_other;
    long best_distance = 0;
    const Offsets previous = best_;
    bool found = false;
    for (const size_t i : valid) {
      const double value = objectiveValue(results[i], objective);
      if (value > tied_below) continue;
      const double second = objectiveValue(results[i], other);
      long distance = 0;
      for (int d = 0; d < 4; ++d) distance += std::labs(points[i][d] - previous[d]);
      const bool better = !found || second < best_other ||
                          (second == best_other && (value < best_value ||
                                                    (value == best_value && distance < best_distance)));
      if (better) {
        found = true;
        best_value = value;
        best_other = second;
        best_distance = distance;
        best_ = points[i];
      }
    }
    if (!found) {
      std::string first_error;
      for (const CandidateResult& r : results)
        if (r.failed()) {
          first_error = r.error;
          break;
        }
      throw ExecutionError("batch " + name + ": none of its " + std::to_string(results.size()) +
                           " candidates is valid" + (first_error.empty() ? "" : " (first error: " + first_error + ")"));
    }
  }

  const GridSearchOptions& options_;
  std::array<double, 4> centre_;
  const StageRunner& run_batch_;
  std::array<long, 4> limits_;
  std::array<double, 4> units_;
  Offsets best_ = {0, 0, 0, 0};
  std::map<std::string, CandidateResult> results_;
  std::vector<std::string> order_;
  GridSearchOutcome outcome_;
};

}  // namespace

const std::array<const char*, 4>& gridParameterNames() {
  static const std::array<const char*, 4> names = {"fx0", "cx0", "cy0", "baseline_m"};
  return names;
}

Candidate gridCandidate(const std::array<double, 4>& values) {
  Candidate candidate;
  for (int i = 0; i < 4; ++i) candidate.values.emplace_back(gridParameterNames()[i], values[i]);
  return candidate;
}

std::array<double, 4> gridSteps(const GridSearchOptions& options) {
  return {options.step_px, options.step_px, options.step_px, options.baseline_step_mm * 1e-3};
}

double objectiveValue(const CandidateResult& result, SearchObjective objective) {
  return result.value(objective == SearchObjective::r_err ? "r_err_deg_per_100m" : "t_err_pct");
}

GridSearch::GridSearch(const GridSearchOptions& options) : options_(options) {
  if (!(options.step_px > 0.0) || !(options.baseline_step_mm > 0.0))
    throw InvalidInputError("the grid steps must be positive, not " + optionText(options.step_px) + " px and " +
                            optionText(options.baseline_step_mm) + " mm");
  if (!(options.range_px >= 0.0) || !(options.baseline_range_mm >= 0.0))
    throw InvalidInputError("the grid ranges must not be negative");
  if (!(options.tie_tolerance >= 0.0)) throw InvalidInputError("tie_tolerance must not be negative");
  if (options.max_coordinate_rounds < 1) throw InvalidInputError("max_coordinate_rounds must be at least 1");
  if (options.stage_passes < 1) throw InvalidInputError("stage_passes must be at least 1");
}

GridSearchOutcome GridSearch::run(const std::array<double, 4>& centre, const StageRunner& run_batch) const {
  return Search(options_, centre, run_batch).run();
}

}  // namespace oneshot_calib::core
