#include "oneshot_calib/calibration/multi_camera_adjustment.h"

#include <string>

#include <ceres/ceres.h>

#include "oneshot_calib/calibration/reprojection_error.h"

namespace oneshot_calib::core {

MultiCameraAdjustment::MultiCameraAdjustment(const std::vector<MultiCameraTarget>& targets,
                                             const CalibrationOptions& options, bool weight_by_covariances,
                                             MultiCameraParameters* parameters, int left_out_target)
    : options_(options), parameters_(parameters), problem_(std::make_unique<ceres::Problem>()) {
  // Owned here until the problem takes it with the first residual.
  std::unique_ptr<ceres::LossFunction> loss_owner(makeRobustLoss(options));
  ceres::LossFunction* loss = loss_owner.get();
  for (size_t i = 0; i < targets.size(); ++i) {
    if (static_cast<int>(i) == left_out_target) continue;
    double* pose = parameters->board_poses[i].data();
    for (const MultiCameraObservation& view : targets[i].observations) {
      const int k = view.camera;
      for (size_t c = 0; c < view.points_m.size(); ++c) {
        const Eigen::Vector2d observed(view.board.corners_px[c].x, view.board.corners_px[c].y);
        const Eigen::Matrix2d whitening = cornerWhitening(view.board, c, weight_by_covariances);
        const Eigen::Vector3d X_board_m(view.points_m[c].x, view.points_m[c].y, view.points_m[c].z);
        const ceres::ResidualBlockId block =
            k == 0 ? problem_->AddResidualBlock(LeftReprojectionError::Create(observed, whitening, X_board_m), loss,
                                                parameters->intrinsics[0].data(), pose)
                   : problem_->AddResidualBlock(RightReprojectionError::Create(observed, whitening, X_board_m), loss,
                                                parameters->intrinsics[k].data(), pose, parameters->rotation[k].data(),
                                                parameters->direction[k].data(), parameters->baseline_m[k].data());
        loss_owner.release();
        origins_.push_back({block, "camera 0" + std::to_string(k), view.board.id, view.board.cols, static_cast<int>(c)});
      }
    }
    if (problem_->HasParameterBlock(pose)) board_blocks_.push_back(pose);
  }
  const FixedParameters& fixed = options.fixed;
  for (int k = 0; k < parameters->cameras(); ++k)
    holdFixedIntrinsics(problem_.get(), parameters->intrinsics[k].data(), fixed.camera(k));
  for (int k = 1; k < parameters->cameras(); ++k) {
    if (!problem_->HasParameterBlock(parameters->direction[k].data())) continue;
    problem_->SetManifold(parameters->direction[k].data(), new ceres::SphereManifold<3>());
    if (k != 1) continue;  // the fixed pose and baseline are camera 01's
    if (fixed.right_pose) {
      problem_->SetParameterBlockConstant(parameters->rotation[k].data());
      problem_->SetParameterBlockConstant(parameters->direction[k].data());
    }
    if (fixed.right_pose || fixed.baseline_m) problem_->SetParameterBlockConstant(parameters->baseline_m[k].data());
  }
}

MultiCameraAdjustment::~MultiCameraAdjustment() = default;

CalibrationSolveSummary MultiCameraAdjustment::solve() {
  return solveCalibrationProblem(problem_.get(), board_blocks_, options_, origins_);
}

Eigen::MatrixXd MultiCameraAdjustment::pairCovariance(int k) const {
  return covarianceOfBlocks(problem_.get(),
                            {parameters_->intrinsics[0].data(), parameters_->intrinsics[k].data(),
                             parameters_->rotation[k].data(), parameters_->direction[k].data(),
                             parameters_->baseline_m[k].data()},
                            options_.num_threads);
}

int MultiCameraAdjustment::numResiduals() const { return problem_->NumResiduals(); }

int MultiCameraAdjustment::numFreeParameters() const { return core::numFreeParameters(problem_.get()); }

double MultiCameraAdjustment::sumSquaredResiduals() const { return core::sumSquaredResiduals(problem_.get()); }

}  // namespace oneshot_calib::core
