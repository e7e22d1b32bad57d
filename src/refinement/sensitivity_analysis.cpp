#include "oneshot_calib/refinement/sensitivity_analysis.h"

#include <algorithm>
#include <cmath>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr const char* kBaselineName = "baseline_m";

/// "fx0" -> "left.fx"; InvalidInputError for what is no left intrinsic.
std::string leftParameterName(const std::string& name) {
  if (name.size() < 2 || name.back() != '0') throw InvalidInputError("cannot probe '" + name + "'");
  const std::vector<std::string> names = fixableIntrinsicNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InvalidInputError("cannot probe '" + name + "': not fx0 ... k30 or baseline_m");
  return "left." + name.substr(0, name.size() - 1);
}

/// `fixed` with the candidate's values fixed too.
FixedParameters withCandidate(FixedParameters fixed, const Candidate& candidate) {
  FixedParameters added;
  if (!parseOptionText(candidate.text(), &added))
    throw InvalidInputError("candidate " + candidate.text() + " names a parameter that cannot be fixed");
  for (int i = 0; i < kNumIntrinsics; ++i) {
    if (added.left.values[i]) fixed.left.values[i] = added.left.values[i];
    if (added.right.values[i]) fixed.right.values[i] = added.right.values[i];
  }
  if (added.baseline_m) fixed.baseline_m = added.baseline_m;
  return fixed;
}

/// What the solver minimises: the sum of the squared whitened residuals.
double cost(const CalibrationResult& result) {
  return result.residual_variance * (result.num_residuals - result.num_free_parameters);
}

}  // namespace

std::string probedName(SensitivityParameter parameter) {
  switch (parameter) {
    case SensitivityParameter::fx: return "fx0";
    case SensitivityParameter::cx: return "cx0";
    case SensitivityParameter::cy: return "cy0";
    case SensitivityParameter::baseline: return kBaselineName;
  }
  throw InvalidInputError("unknown sensitivity parameter");
}

std::vector<double> sensitivityGrid(const SensitivityOptions& options, double free_value) {
  const bool baseline = options.parameter == SensitivityParameter::baseline;
  const double scale = baseline ? 1e-3 : 1.0;  // mm -> m for the baseline
  const double lo = baseline ? options.offset_min_mm : options.offset_min_px;
  const double hi = baseline ? options.offset_max_mm : options.offset_max_px;
  const double step = baseline ? options.step_mm : options.step_px;
  if (!(step > 0.0)) throw InvalidInputError("the grid step must be positive, not " + std::to_string(step));
  if (!(lo <= hi))
    throw InvalidInputError("empty grid: offset_min " + std::to_string(lo) + " > offset_max " + std::to_string(hi));
  std::vector<double> values;
  const long count = static_cast<long>(std::floor((hi - lo) / step + 1e-9));
  for (long k = 0; k <= count; ++k) values.push_back(free_value + (lo + k * step) * scale);
  return values;
}

SensitivityAnalysis::SensitivityAnalysis(CalibrationProblem problem) : problem_(std::move(problem)) {
  if (!problem_.stereo) throw InvalidInputError("the sensitivity analysis needs a stereo problem");
  problem_.options.leave_one_board_out = false;
  problem_.options.board_sigmas = false;
  free_ = StereoCalibrator().calibrate(problem_);
}

double SensitivityAnalysis::freeValue(const std::string& name) const {
  if (name == kBaselineName) return free_.rig.t_right_left_m.norm();
  return free_.parameter(leftParameterName(name)).value;
}

double SensitivityAnalysis::freeSigma(const std::string& name) const {
  if (name != kBaselineName) return free_.parameter(leftParameterName(name)).sigma;
  const int tx = free_.parameterIndex("extrinsics.tx");
  const Eigen::Vector3d direction = free_.rig.t_right_left_m.normalized();
  return std::sqrt(std::max(0.0, direction.dot(free_.covariance.block<3, 3>(tx, tx) * direction)));
}

CandidateResult SensitivityAnalysis::evaluate(const Candidate& candidate, const CalibrationResult& start,
                                              CalibrationResult* solution) const {
  CalibrationProblem problem = problem_;
  problem.options.fixed = withCandidate(problem_.options.fixed, candidate);
  const CalibrationResult result = StereoCalibrator().calibrateFrom(problem, start);
  CandidateResult record;
  record.candidate = candidate;
  record.values = {{"rms_total_px", result.rms_total_px},
                   {"delta_rms_px", result.rms_total_px - free_.rms_total_px},
                   {"rms_left_px", result.rms_left_px},
                   {"rms_right_px", result.rms_right_px},
                   {"pitch_deg", result.parameter("extrinsics.ry").value * 180.0 / M_PI},
                   {kBaselineName, result.rig.t_right_left_m.norm()},
                   {"iterations", static_cast<double>(result.iterations)},
                   {"cost", cost(result)},
                   {"delta_cost", cost(result) - cost(free_)}};
  for (const ParameterEstimate& parameter : result.parameters)
    record.values.emplace_back(parameter.fullName(), parameter.value);
  record.evaluation_s = result.solve_time_s;
  if (solution) *solution = result;
  return record;
}

std::vector<CandidateResult> SensitivityAnalysis::curve(const std::string& name,
                                                        const std::vector<double>& values) const {
  if (name != kBaselineName) leftParameterName(name);
  std::vector<CandidateResult> points(values.size());
  if (values.empty()) return points;
  const double free_value = freeValue(name);
  size_t centre = 0;
  for (size_t i = 1; i < values.size(); ++i)
    if (std::abs(values[i] - free_value) < std::abs(values[centre] - free_value)) centre = i;
  const auto walk = [&](long from, long to, long direction, CalibrationResult start) {
    for (long i = from; i != to; i += direction) {
      const Candidate candidate{{{name, values[i]}}};
      try {
        points[i] = evaluate(candidate, start, &start);
      } catch (const CalibrationError& e) {
        points[i].candidate = candidate;
        points[i].error = e.what();
      }
    }
    return start;
  };
  const CalibrationResult centre_solution = walk(static_cast<long>(centre), static_cast<long>(centre) + 1, 1, free_);
  walk(static_cast<long>(centre) + 1, static_cast<long>(values.size()), 1, centre_solution);
  walk(static_cast<long>(centre) - 1, -1, -1, centre_solution);
  return points;
}

}  // namespace oneshot_calib::core
