#pragma once
/// A candidate of the refinement: one point of a grid search or of a sensitivity curve,
/// named parameter values, and the record a worker computes for it (docs/refinement.md).
#include <string>
#include <utility>
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"

namespace oneshot_calib::core {

/// Named parameter values, e.g. {{"fx0", 983.5}, {"baseline_m", 0.537}}; the names are
/// those of FixedParameters' text (calibration_options_schema.h), so that a candidate's
/// text is also the `fixed` option that holds its values.
struct Candidate {
  std::vector<std::pair<std::string, double>> values;

  /// "fx0=983.5,baseline_m=0.537": names in order, numbers as the shortest text that
  /// reads back as the same double.
  std::string text() const;
};

/// Parses Candidate::text(); throws InvalidInputError for anything else.
Candidate parseCandidate(const std::string& text);

/// `fixed` with the candidate's values held too (they win over fixed's own). Throws
/// InvalidInputError when the candidate names a parameter that cannot be fixed.
FixedParameters fixedWithCandidate(FixedParameters fixed, const Candidate& candidate);

/// What a worker computed for a candidate: named numbers in the worker's order, or
/// the reason the evaluation failed (e.g. a degenerate calibration at that point).
struct CandidateResult {
  Candidate candidate;
  std::vector<std::pair<std::string, double>> values;
  std::string error;          ///< empty when evaluated
  double evaluation_s = 0.0;  ///< wall time of the evaluation [s]

  bool failed() const { return !error.empty(); }
  /// The value called name; throws InvalidInputError if there is none.
  double value(const std::string& name) const;
};

/// The text of a result (the cache's file format): "candidate: TEXT", "inputs: HASH",
/// "evaluation_s: S", "error: TEXT" (if failed) and one "value NAME: NUMBER" per value.
std::string resultText(const CandidateResult& result, const std::string& inputs_hash);
/// Parses resultText; sets *inputs_hash. Throws InvalidInputError for malformed text.
CandidateResult parseResultText(const std::string& text, std::string* inputs_hash);

}  // namespace oneshot_calib::core
