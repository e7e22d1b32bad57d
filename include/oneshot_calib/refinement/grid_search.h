#pragma once
/// The grid search of the left camera's fx, cx, cy and the baseline against odometry
/// error (issue 11, the paper's "Calibration parameters refinement"; docs/refinement.md).
/// Every candidate holds all four at grid values around a centre (the one-shot solution
/// or a given start), the rest of the rig re-solved by the evaluator. Stage 1 searches
/// fx, cx, cy with the baseline at the centre's, scored by one objective (default the
/// pooled r_err); stage 2 the baseline with stage 1's best held, scored by another
/// (default t_err). The strategy decides which grids a stage evaluates; each batch of
/// candidates is handed to a StageRunner (an executor over the cache), so a finer batch
/// reuses whatever a coarser one computed. The baseline and fx correlate (both scale
/// the odometry), so further passes polish each stage with the other's new best.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "oneshot_calib/refinement/candidate.h"

namespace oneshot_calib::core {

/// full: the whole product grid of fx, cx, cy (the paper's 21^3), then the whole
/// baseline line; coarse_to_fine: steps 4, 2, 1 (times the step) around the best of
/// the level before; coordinate: one parameter's line at a time, repeated until a round
/// changes nothing.
enum class SearchStrategy { coarse_to_fine, full, coordinate };
/// What a stage minimises: the pooled mean r_err [deg/100 m] or t_err [%]; ties (within
/// GridSearchOptions::tie_tolerance of the least) go to the other, then to the candidate
/// nearest the best so far.
enum class SearchObjective { r_err, t_err };

/// Options of the grid search (schema: grid_search_options_schema.h); the grids run
/// from centre - range to centre + range in steps of step.
struct GridSearchOptions {
  SearchStrategy search = SearchStrategy::coarse_to_fine;
  double range_px = 10.0;           ///< half width of the fx, cx, cy grids [px]
  double step_px = 1.0;             ///< finest step of the fx, cx, cy grids [px]
  double baseline_range_mm = 10.0;  ///< half width of the baseline grid [mm]
  double baseline_step_mm = 1.0;    ///< finest step of the baseline grid [mm]
  SearchObjective intrinsics_objective = SearchObjective::r_err;  ///< objective of the fx, cx, cy stage
  SearchObjective baseline_objective = SearchObjective::t_err;    ///< objective of the baseline stage
  bool baseline_first = false;      ///< search the baseline before fx, cx, cy
  /// Candidates of a batch whose objective is within this fraction of the batch's least
  /// (value <= least x (1 + tie_tolerance)) are tied, and the other objective chooses
  /// among them (then the candidate nearest the best so far); 0: exact ties only.
  double tie_tolerance = 0.01;
  int max_coordinate_rounds = 5;    ///< most rounds of the coordinate search
  /// Passes over both stages: after the first, each pass searches +-1 step around the
  /// best in each stage (the other stage's values held at their new best), until a
  /// pass changes nothing or this many passes ran; 1: the paper's single pass.
  int stage_passes = 20;
};

/// The names of a grid candidate's values, in order (FixedParameters' text).
const std::array<const char*, 4>& gridParameterNames();
/// The candidate holding fx0, cx0, cy0 and baseline_m at `values`.
Candidate gridCandidate(const std::array<double, 4>& values);
/// The finest grid steps of fx0, cx0, cy0 [px] and baseline_m [m]: grid values are
/// centre + k x step.
std::array<double, 4> gridSteps(const GridSearchOptions& options);
/// A result's objective value; throws InvalidInputError when it has none.
double objectiveValue(const CandidateResult& result, SearchObjective objective);

/// Evaluates one batch of candidates (its name says which stage and level) and returns
/// their results in the same order.
using StageRunner = std::function<std::vector<CandidateResult>(const std::string& name,
                                                               const std::vector<Candidate>& candidates)>;

struct GridSearchOutcome {
  CandidateResult start;                  ///< the centre candidate
  CandidateResult best;                   ///< the best after the last stage
  std::vector<CandidateResult> evaluated; ///< every distinct candidate, in the order first asked for
  std::vector<std::string> batches;       ///< the batches run, in order
};

class GridSearch {
 public:
  /// Throws InvalidInputError for a step that is not positive, a negative range or
  /// tie_tolerance, max_coordinate_rounds < 1 or stage_passes < 1.
  explicit GridSearch(const GridSearchOptions& options);

  /// Searches around centre = {fx0, cx0, cy0, baseline_m}. Throws ExecutionError naming
  /// the batch and its first error when a batch leaves no valid candidate (the results
  /// already computed stay wherever the runner keeps them).
  GridSearchOutcome run(const std::array<double, 4>& centre, const StageRunner& run_batch) const;

 private:
  GridSearchOptions options_;
};

}  // namespace oneshot_calib::core
