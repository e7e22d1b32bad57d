#include "oneshot_calib/calibration/parameter_uncertainty.h"

#include <cmath>
#include <cstdio>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr int kTranslationRow = 2 * kNumIntrinsics;      // tx, ty, tz
constexpr int kRotationRow = 2 * kNumIntrinsics + 3;     // rx, ry, rz
constexpr int kRotationBlock = 2 * kNumIntrinsics;       // ambient rotation_right_left
constexpr int kDirectionBlock = 2 * kNumIntrinsics + 3;  // ambient direction_right_left
constexpr int kBaselineBlock = 2 * kNumIntrinsics + 6;   // ambient baseline

/// Whether reported parameter i is held fixed.
bool isFixed(int i, const CalibrationProblem& problem) {
  const FixedParameters& fixed = problem.options.fixed;
  if (i < kNumIntrinsics) return fixed.left.values[i].has_value();
  if (i < 2 * kNumIntrinsics) return fixed.right.values[i - kNumIntrinsics].has_value();
  return fixed.right_pose.has_value();
}

/// The sigma limit of a reported parameter by name; infinite if it has none.
double sigmaLimit(const std::string& name, const CalibrationOptions& options) {
  if (name == "fx" || name == "fy") return options.max_sigma_focal_px;
  if (name == "cx" || name == "cy") return options.max_sigma_principal_px;
  if (name == "tx" || name == "ty" || name == "tz") return options.max_sigma_translation_m;
  return INFINITY;
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

/// Flags weak parameters by their reported (the larger) sigma; clears earlier flags.
void flagWeakParameters(const CalibrationOptions& options, CalibrationResult* result) {
  std::vector<ParameterEstimate>& parameters = result->parameters;
  result->weakly_constrained.clear();
  for (size_t i = 0; i < parameters.size(); ++i) {
    ParameterEstimate& p = parameters[i];
    p.weak_reason.clear();
    p.weakly_constrained = false;
    if (p.fixed) continue;
    const double sigma = p.reportedSigma();
    const double relative = std::abs(p.value) > 0.0 ? sigma / std::abs(p.value) : INFINITY;
    int partner = -1;
    for (size_t j = 0; j < parameters.size(); ++j) {
      if (j == i || parameters[j].fixed) continue;
      const double c = std::abs(result->correlation(i, j));
      if (c > options.max_correlation && (partner < 0 || c > std::abs(result->correlation(i, partner))))
        partner = static_cast<int>(j);
    }
    const double limit = sigmaLimit(p.name, options);
    if (sigma > limit)
      p.weak_reason = "sigma " + formatNumber(sigma) + " exceeds " + formatNumber(limit);
    else if (relative > options.max_relative_sigma)
      p.weak_reason = "sigma is " + formatNumber(100.0 * relative) + "% of the value";
    else if (partner >= 0)
      p.weak_reason = "correlation " + formatNumber(result->correlation(i, partner)) + " with " +
                      parameters[partner].fullName();
    p.weakly_constrained = !p.weak_reason.empty();
    if (p.weakly_constrained) result->weakly_constrained.push_back(p.fullName());
  }
}

}  // namespace

Eigen::MatrixXd reportedParameterJacobian(const CalibrationParameters& parameters, bool stereo) {
  const int reported = reportedParameterCount(stereo);
  const int ambient = stereo ? kBaselineBlock + 1 : kNumIntrinsics;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(reported, ambient);
  const int intrinsics = stereo ? 2 * kNumIntrinsics : kNumIntrinsics;
  J.topLeftCorner(intrinsics, intrinsics).setIdentity();
  if (!stereo) return J;
  // t_right_left = baseline * direction; R_right_left's rotation vector is the block itself.
  J.block<3, 3>(kTranslationRow, kDirectionBlock) = parameters.baseline_m[0] * Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) J(kTranslationRow + i, kBaselineBlock) = parameters.direction_right_left[i];
  J.block<3, 3>(kRotationRow, kRotationBlock).setIdentity();
  return J;
}

void fillParameterUncertainty(const CalibrationParameters& parameters, const Eigen::MatrixXd& block_covariance,
                              double residual_variance, const CalibrationProblem& problem,
                              CalibrationResult* result) {
  const bool stereo = problem.stereo;
  const Eigen::MatrixXd J = reportedParameterJacobian(parameters, stereo);
  result->covariance = residual_variance * J * block_covariance * J.transpose();
  const Eigen::VectorXd values = reportedValues(parameters, stereo);
  const std::vector<std::string> groups = reportedParameterGroups(stereo);
  const std::vector<std::string> names = reportedParameterNames(stereo);
  const int n = static_cast<int>(values.size());
  result->parameters.clear();
  for (int i = 0; i < n; ++i) {
    ParameterEstimate p;
    p.group = groups[i];
    p.name = names[i];
    p.value = values[i];
    p.fixed = isFixed(i, problem);
    p.sigma = p.fixed ? 0.0 : std::sqrt(std::max(0.0, result->covariance(i, i)));
    result->parameters.push_back(p);
  }
  result->correlation = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double sigmas = result->parameters[i].sigma * result->parameters[j].sigma;
      if (sigmas > 0.0) result->correlation(i, j) = result->covariance(i, j) / sigmas;
    }
  }
  flagWeakParameters(problem.options, result);
}

void fillBoardSigmas(const BoardCovariance& board, const CalibrationProblem& problem, CalibrationResult* result) {
  const Eigen::Index n = static_cast<Eigen::Index>(result->parameters.size());
  if (board.covariance.rows() != n || board.covariance.cols() != n)
    throw InvalidInputError("a board-level covariance of size " + std::to_string(board.covariance.rows()) + " for " +
                            std::to_string(n) + " parameters");
  result->board_covariance = board.covariance;
  result->board_sigmas = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    ParameterEstimate& p = result->parameters[i];
    p.board_sigma = p.fixed ? 0.0 : std::sqrt(std::max(0.0, board.covariance(i, i)));
  }
  flagWeakParameters(problem.options, result);
}

}  // namespace oneshot_calib::core
