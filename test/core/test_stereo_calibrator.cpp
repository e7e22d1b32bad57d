#include <gtest/gtest.h>

#include <cstdio>

#include "oneshot_calib/core/errors.h"
#include "oneshot_calib/core/stereo_calibrator.h"
#include "synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

TEST(StereoCalibrator, Explore) {
  synthetic::SyntheticSceneOptions so;
  so.noise_px = 0.03;
  const synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(so);
  printf("left %zu right %zu\n", scene.frame.left.size(), scene.frame.right.size());
  for (size_t i = 0; i < scene.boards.size(); ++i) printf("board %zu: L%d R%d\n", i, scene.left_of_board[i], scene.right_of_board[i]);
  CalibrationProblem problem = synthetic::makeProblem(scene);
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  const Eigen::VectorXd truth = [&] {
    Eigen::VectorXd t(24);
    const auto& r = scene.rig;
    const double v[] = {r.left.fx, r.left.fy, r.left.cx, r.left.cy, r.left.k1, r.left.k2, r.left.p1, r.left.p2, r.left.k3,
                        r.right.fx, r.right.fy, r.right.cx, r.right.cy, r.right.k1, r.right.k2, r.right.p1, r.right.p2, r.right.k3};
    for (int i = 0; i < 18; ++i) t[i] = v[i];
    for (int i = 0; i < 3; ++i) t[18 + i] = r.T_01_m[i];
    Eigen::AngleAxisd aa(r.R_01);
    Eigen::Vector3d rv = aa.angle() * aa.axis();
    for (int i = 0; i < 3; ++i) t[21 + i] = rv[i];
    return t;
  }();
  for (size_t i = 0; i < result.parameters.size(); ++i) {
    const auto& p = result.parameters[i];
    printf("%-14s %14.8g  sigma %10.3g  err %10.3g  err/sigma %6.2f %s\n", p.fullName().c_str(), p.value, p.sigma,
           p.value - truth[i], (p.value - truth[i]) / p.sigma, p.weak_reason.c_str());
  }
  printf("rms %g %g %g  s2 %g iters %d time %g\n", result.rms_left_px, result.rms_right_px, result.rms_total_px,
         result.residual_variance, result.iterations, result.solve_time_s);
  for (const auto& w : result.warnings) printf("warning: %s\n", w.c_str());
}

TEST(StereoCalibrator, Seeds) {
  int total = 0, within = 0;
  double worst_time = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    synthetic::SyntheticSceneOptions so;
    so.seed = seed;
    so.noise_px = seed % 2 ? 0.02 : 0.05;
    const synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(so);
    const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
    const auto& r = scene.rig;
    const double v[] = {r.left.fx, r.left.fy, r.left.cx, r.left.cy, r.left.k1, r.left.k2, r.left.p1, r.left.p2, r.left.k3,
                        r.right.fx, r.right.fy, r.right.cx, r.right.cy, r.right.k1, r.right.k2, r.right.p1, r.right.p2, r.right.k3};
    Eigen::AngleAxisd aa(r.R_01);
    Eigen::Vector3d rv = aa.angle() * aa.axis();
    double worst = 0; std::string wn;
    for (int i = 0; i < 24; ++i) {
      double t = i < 18 ? v[i] : (i < 21 ? r.T_01_m[i - 18] : rv[i - 21]);
      double z = (result.parameters[i].value - t) / result.parameters[i].sigma;
      ++total; within += std::abs(z) < 3;
      if (std::abs(z) > std::abs(worst)) { worst = z; wn = result.parameters[i].fullName(); }
    }
    worst_time = std::max(worst_time, result.solve_time_s);
    printf("seed %u L%zu R%zu worst %s %.2f s2 %.3f it %d t %.3f\n", seed, scene.frame.left.size(), scene.frame.right.size(), wn.c_str(), worst, result.residual_variance, result.iterations, result.solve_time_s);
  }
  printf("within 3 sigma: %d / %d, worst time %.3f\n", within, total, worst_time);
}

TEST(StereoCalibrator, NoiseFree) {
  synthetic::SyntheticSceneOptions so;
  so.noise_px = 0;
  const synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(so);
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  const auto& r = scene.rig;
  printf("fx err %g cx err %g k1 err %g k3 err %g tx err %g rms %g it %d\n", result.parameters[0].value - r.left.fx,
  result.parameters[2].value - r.left.cx, result.parameters[4].value - r.left.k1, result.parameters[8].value - r.left.k3,
  result.parameters[18].value - r.T_01_m[0], result.rms_total_px, result.iterations);
}

TEST(StereoCalibrator, Mono) {
  synthetic::SyntheticSceneOptions so;
  const synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(so);
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(scene, false));
  for (const auto& p : result.parameters) printf("%s %g +- %g %s\n", p.fullName().c_str(), p.value, p.sigma, p.weak_reason.c_str());
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
