#pragma once
/// The grid search's result files (docs/refinement.md): summary.yaml (the start and the
/// refined candidate, candidates evaluated, wall time) and candidates.csv (every
/// candidate: values, error, reprojection RMS, t_err and r_err pooled and per drive).
#include <string>
#include <vector>

#include "oneshot_calib/refinement/candidate.h"

namespace oneshot_calib::core {

/// summary.yaml's text: `start` and `refined`, each {fx, cx, cy, baseline_m, rms_px,
/// t_err_pct, r_err_deg_per_100m} of the result's values, `candidates_evaluated`, `wall_s`.
/// Throws InvalidInputError for a failed result or one without those values.
std::string gridSummaryYaml(const CandidateResult& start, const CandidateResult& refined, int candidates_evaluated,
                            double wall_s);

/// candidates.csv's text: a header line, then one line per result (failed ones with
/// their error and empty numbers). `drives` names the per-drive columns.
std::string gridCandidatesCsv(const std::vector<CandidateResult>& results, const std::vector<std::string>& drives);

}  // namespace oneshot_calib::core
