#include "oneshot_calib/calibration/bundle_adjustment.h"

#include <cmath>
#include <string>

#include <ceres/ceres.h>
#include <Eigen/Cholesky>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/reprojection_error.h"

namespace oneshot_calib::core {
ceres::LossFunction* makeRobustLoss(const CalibrationOptions& options) {
  switch (options.robust_loss) {
    case RobustLoss::huber:
      return new ceres::HuberLoss(options.robust_loss_scale);
    case RobustLoss::cauchy:
      return new ceres::CauchyLoss(options.robust_loss_scale);
    case RobustLoss::none:
      break;
  }
  return nullptr;
}

void holdFixedIntrinsics(ceres::Problem* problem, double* block, const CameraFixes& fixes) {
  if (!problem->HasParameterBlock(block)) return;
  std::vector<int> fixed;
  for (int i = 0; i < kNumIntrinsics; ++i)
    if (fixes.values[i]) fixed.push_back(i);
  if (static_cast<int>(fixed.size()) == kNumIntrinsics)
    problem->SetParameterBlockConstant(block);
  else if (!fixed.empty())
    problem->SetManifold(block, new ceres::SubsetManifold(kNumIntrinsics, fixed));
}

namespace {

/// The first corner whose residual cannot be evaluated at the current parameters (the
/// solver's start when it failed there), with the count of such corners; empty if none.
std::string unevaluableCorners(ceres::Problem* problem, const std::vector<ResidualOrigin>& origins) {
  const ResidualOrigin* first = nullptr;
  int count = 0;
  for (const ResidualOrigin& origin : origins) {
    double cost = 0.0, residuals[2];
    if (problem->EvaluateResidualBlock(origin.block, false, &cost, residuals, nullptr) &&
        std::isfinite(residuals[0]) && std::isfinite(residuals[1]))
      continue;
    if (count++ == 0) first = &origin;
  }
  if (first == nullptr) return "";
  return std::to_string(count) + " corner residuals cannot be evaluated at the solver's start (the corner's point "
         "is behind the camera, or a value is not finite), the first: corner " + std::to_string(first->corner) +
         " (row " + std::to_string(first->corner / first->board_cols) + ", col " +
         std::to_string(first->corner % first->board_cols) + ") of board " + std::to_string(first->board_id) +
         " in the " + first->camera + " camera";
}

}  // namespace

CalibrationSolveSummary solveCalibrationProblem(ceres::Problem* problem, const std::vector<double*>& board_blocks,
                                                const CalibrationOptions& calibration_options,
                                                const std::vector<ResidualOrigin>& origins) {
  ceres::Solver::Options options;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = board_blocks.size() <= 200 ? ceres::DENSE_SCHUR : ceres::SPARSE_SCHUR;
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  std::vector<double*> blocks;
  problem->GetParameterBlocks(&blocks);
  for (double* block : blocks) ordering->AddElementToGroup(block, 1);
  for (double* pose : board_blocks) ordering->AddElementToGroup(pose, 0);
  options.linear_solver_ordering = ordering;
  options.max_num_iterations = calibration_options.max_iterations;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  options.num_threads = calibration_options.num_threads;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost)) {
    const std::string corners = unevaluableCorners(problem, origins);
    throw CalibrationError("the solver failed: " + (corners.empty() ? summary.message : corners));
  }
  return {summary.num_successful_steps + summary.num_unsuccessful_steps, summary.termination_type == ceres::CONVERGENCE};
}

Eigen::MatrixXd covarianceOfBlocks(ceres::Problem* problem, const std::vector<const double*>& blocks,
                                   int num_threads) {
  int size = 0;
  for (const double* block : blocks) {
    if (!problem->HasParameterBlock(block))
      throw CalibrationError("a camera has no observations left: its parameters are not observable");
    size += problem->ParameterBlockSize(block);
  }
  // Sparse QR of the Jacobian: five times faster than a dense SVD on a one-shot
  // scene, and it detects a rank-deficient Jacobian.
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  options.num_threads = num_threads;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < blocks.size(); ++i)
    for (size_t j = i; j < blocks.size(); ++j) pairs.emplace_back(blocks[i], blocks[j]);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> matrix(size, size);
  if (!covariance.Compute(pairs, problem) || !covariance.GetCovarianceMatrix(blocks, matrix.data()))
    throw CalibrationError(
        "the covariance cannot be computed: the Jacobian is rank-deficient, some parameters are not observable "
        "from these boards (fix them, or add boards at other distances and tilts)");
  return matrix;
}

double sumSquaredResiduals(ceres::Problem* problem) {
  double cost = 0.0;
  problem->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  return 2.0 * cost;
}

int numFreeParameters(ceres::Problem* problem) {
  std::vector<double*> blocks;
  problem->GetParameterBlocks(&blocks);
  int count = 0;
  for (double* block : blocks)
    if (!problem->IsParameterBlockConstant(block)) count += problem->ParameterBlockTangentSize(block);
  return count;
}

double residualVariance(double sum_squared_residuals, int num_residuals, int num_free_parameters) {
  if (num_residuals <= num_free_parameters)
    throw CalibrationError("fewer residuals (" + std::to_string(num_residuals) + ") than free parameters (" +
                           std::to_string(num_free_parameters) + ")");
  return sum_squared_residuals / (num_residuals - num_free_parameters);
}

Eigen::Matrix2d whiteningMatrix(const cv::Vec3d& covariance_px2) {
  Eigen::Matrix2d S;
  S << covariance_px2[0], covariance_px2[1], covariance_px2[1], covariance_px2[2];
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (!S.allFinite() || llt.info() != Eigen::Success || S.determinant() <= 0.0)
    throw InvalidInputError("a corner covariance (" + std::to_string(covariance_px2[0]) + ", " +
                            std::to_string(covariance_px2[1]) + ", " + std::to_string(covariance_px2[2]) +
                            ") px^2 is not positive definite");
  return Eigen::Matrix2d(llt.matrixL()).inverse();
}

Eigen::Matrix2d cornerWhitening(const Board& board, size_t k, bool weighted) {
  return weighted ? whiteningMatrix(board.covariances_px2[k]) : Eigen::Matrix2d::Identity();
}

BundleAdjustment::BundleAdjustment(const std::vector<CalibrationTarget>& targets, const CalibrationOptions& options,
                                   bool stereo, bool weight_by_covariances, CalibrationParameters* parameters,
                                   int excluded_target)
    : options_(options), stereo_(stereo), parameters_(parameters), problem_(std::make_unique<ceres::Problem>()) {
  // Owned here until the problem takes it with the first residual.
  std::unique_ptr<ceres::LossFunction> loss_owner(makeRobustLoss(options));
  ceres::LossFunction* loss = loss_owner.get();
  for (size_t i = 0; i < targets.size(); ++i) {
    if (static_cast<int>(i) == excluded_target) continue;
    const CalibrationTarget& target = targets[i];
    double* pose = parameters->board_poses[i].data();
    if (target.seenLeft()) {
      const std::vector<cv::Point3d> points = observationPoints(target, CameraId::kLeft);
      for (size_t k = 0; k < points.size(); ++k) {
        const Eigen::Vector2d observed(target.left.corners_px[k].x, target.left.corners_px[k].y);
        const ceres::ResidualBlockId block = problem_->AddResidualBlock(
            LeftReprojectionError::Create(observed, cornerWhitening(target.left, k, weight_by_covariances),
                                          Eigen::Vector3d(points[k].x, points[k].y, points[k].z)),
            loss, parameters->left.data(), pose);
        loss_owner.release();
        origins_.push_back({block, cameraName(CameraId::kLeft), target.left.id, target.left.cols, static_cast<int>(k)});
      }
    }
    if (stereo && target.seenRight()) {
      const std::vector<cv::Point3d> points = observationPoints(target, CameraId::kRight);
      for (size_t k = 0; k < points.size(); ++k) {
        const Eigen::Vector2d observed(target.right.corners_px[k].x, target.right.corners_px[k].y);
        const ceres::ResidualBlockId block = problem_->AddResidualBlock(
            RightReprojectionError::Create(observed, cornerWhitening(target.right, k, weight_by_covariances),
                                           Eigen::Vector3d(points[k].x, points[k].y, points[k].z)),
            loss, parameters->right.data(), pose, parameters->rotation_right_left.data(),
            parameters->direction_right_left.data(), parameters->baseline_m.data());
        loss_owner.release();
        origins_.push_back(
            {block, cameraName(CameraId::kRight), target.right.id, target.right.cols, static_cast<int>(k)});
      }
    }
    if (problem_->HasParameterBlock(pose)) board_blocks_.push_back(pose);
  }
  configureParameterBlocks();
}

BundleAdjustment::~BundleAdjustment() = default;

void BundleAdjustment::configureParameterBlocks() {
  holdFixedIntrinsics(problem_.get(), parameters_->left.data(), options_.fixed.left);
  if (!stereo_) return;
  holdFixedIntrinsics(problem_.get(), parameters_->right.data(), options_.fixed.right);
  double* rotation = parameters_->rotation_right_left.data();
  double* direction = parameters_->direction_right_left.data();
  double* baseline = parameters_->baseline_m.data();
  if (!problem_->HasParameterBlock(rotation)) return;
  problem_->SetManifold(direction, new ceres::SphereManifold<3>());
  if (options_.fixed.right_pose) {
    problem_->SetParameterBlockConstant(rotation);
    problem_->SetParameterBlockConstant(direction);
  }
  if (options_.fixed.right_pose || options_.fixed.baseline_m) problem_->SetParameterBlockConstant(baseline);
}

BundleAdjustment::SolveSummary BundleAdjustment::solve() {
  return solveCalibrationProblem(problem_.get(), board_blocks_, options_, origins_);
}

Eigen::MatrixXd BundleAdjustment::blockCovariance() const {
  std::vector<const double*> blocks = {parameters_->left.data()};
  if (stereo_)
    blocks.insert(blocks.end(), {parameters_->right.data(), parameters_->rotation_right_left.data(),
                                 parameters_->direction_right_left.data(), parameters_->baseline_m.data()});
  return covarianceOfBlocks(problem_.get(), blocks, options_.num_threads);
}

int BundleAdjustment::numResiduals() const { return problem_->NumResiduals(); }

int BundleAdjustment::numFreeParameters() const { return core::numFreeParameters(problem_.get()); }

double BundleAdjustment::sumSquaredResiduals() const { return core::sumSquaredResiduals(problem_.get()); }

}  // namespace oneshot_calib::core
