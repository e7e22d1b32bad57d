#pragma once
/// Sensitivity of the one-shot calibration to a weakly constrained parameter (issue 11,
/// the paper's figures of RMS against fx, cx and the baseline): the parameter is held
/// at each value of a grid (CalibrationOptions::fixed), everything else re-solved, and
/// the reprojection RMS, its change against the free optimum, the relative pitch of the
/// cameras and every other parameter recorded. docs/refinement.md.
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/refinement/candidate.h"

namespace oneshot_calib::core {

/// The parameters the tool probes: the left camera's fx, cx, cy and the baseline.
enum class SensitivityParameter { fx, cx, cy, baseline };

/// Options of a sensitivity curve; the grid runs from the free value + offset_min to the
/// free value + offset_max in steps of step (px for fx, cx, cy; mm for the baseline).
struct SensitivityOptions {
  SensitivityParameter parameter = SensitivityParameter::fx;
  double offset_min_px = -10.0;
  double offset_max_px = 10.0;
  double step_px = 1.0;
  double offset_min_mm = -10.0;
  double offset_max_mm = 10.0;
  double step_mm = 1.0;
};

/// The name of the parameter as FixedParameters' text writes it: "fx0", "cx0", "cy0",
/// "baseline_m".
std::string probedName(SensitivityParameter parameter);
/// The grid's values (px, or m for the baseline) around free_value. Throws
/// InvalidInputError for a step that is not positive or an empty grid (offset_min >
/// offset_max); a grid that does not contain the free value is fine.
std::vector<double> sensitivityGrid(const SensitivityOptions& options, double free_value);

/// Names of the values of every point's result, in this order: "rms_total_px",
/// "delta_rms_px" (against the free optimum), "rms_left_px", "rms_right_px",
/// "pitch_deg" (ry, R_right_left's rotation about y), "baseline_m", "iterations", "cost"
/// (what the solver minimises: the sum of squared whitened residuals; the RMS is
/// unweighted, so with corner covariances its minimum can lie slightly off the free
/// solution, the cost's cannot), "delta_cost", then every reported parameter ("left.fx"
/// ... "extrinsics.rz").
class SensitivityAnalysis {
 public:
  /// Solves the problem with its own fixes (the free optimum). Throws as
  /// StereoCalibrator::calibrate; InvalidInputError for a mono problem.
  explicit SensitivityAnalysis(CalibrationProblem problem);

  const CalibrationResult& freeSolution() const { return free_; }
  /// Value and sigma in the free solution of a probed name ("fx0", ..., "k10", any
  /// left intrinsic, or "baseline_m"; the baseline's sigma from tx, ty, tz's
  /// covariance). Throws InvalidInputError for another name.
  double freeValue(const std::string& name) const;
  double freeSigma(const std::string& name) const;

  /// The candidate's values held fixed (names as probedName), everything else solved
  /// from `start`; `solution` (if not null) receives the solution. Throws
  /// CalibrationError when the problem is degenerate there, InvalidInputError for an
  /// unknown name.
  CandidateResult evaluate(const Candidate& candidate, const CalibrationResult& start,
                           CalibrationResult* solution = nullptr) const;
  /// evaluate from the free solution.
  CandidateResult evaluate(const Candidate& candidate) const { return evaluate(candidate, free_); }

  /// The curve of `name` over `values`, each point warm-started from its neighbour:
  /// outward from the value nearest the free one (which starts from the free solution).
  /// A point that fails has its error set and the next starts from the last solution.
  std::vector<CandidateResult> curve(const std::string& name, const std::vector<double>& values) const;

 private:
  CalibrationProblem problem_;
  CalibrationResult free_;
};

}  // namespace oneshot_calib::core
