// SensitivityAnalysis: minimum at the free solution, flatness of the weak parameters,
// the grid and bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/sensitivity_analysis.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

CalibrationProblem sceneProblem(bool weighted) {
  CalibrationProblem problem = synthetic::makeProblem(synthetic::makeKittiLikeScene(3, 0.05));
  problem.options.use_corner_covariances = weighted;
  return problem;
}

/// Index of the smallest value of `key` over the points.
size_t argmin(const std::vector<CandidateResult>& points, const std::string& key) {
  size_t best = 0;
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].value(key) < points[best].value(key)) best = i;
  return best;
}

/// Values free + k * step for k = -n .. n.
std::vector<double> around(double free_value, double step, int n) {
  std::vector<double> values;
  for (int k = -n; k <= n; ++k) values.push_back(free_value + k * step);
  return values;
}

}  // namespace

TEST(SensitivityAnalysis, TheMinimumLiesAtTheFreeSolution) {
  const SensitivityAnalysis analysis(sceneProblem(false));
  for (const std::string name : {"fx0", "cx0", "cy0", "baseline_m"}) {
    const double free_value = analysis.freeValue(name);
    const double step = name == "baseline_m" ? 0.002 : 2.0;
    const std::vector<CandidateResult> curve = analysis.curve(name, around(free_value, step, 4));
    for (const CandidateResult& p : curve) ASSERT_FALSE(p.failed()) << p.error;
    EXPECT_EQ(argmin(curve, "rms_total_px"), 4u) << name;
    EXPECT_EQ(argmin(curve, "cost"), 4u) << name;
    EXPECT_NEAR(curve[4].value("delta_rms_px"), 0.0, 1e-9) << name;
    EXPECT_GT(curve.front().value("delta_rms_px"), 0.0) << name;
    EXPECT_GT(curve.back().value("delta_rms_px"), 0.0) << name;
  }
}

TEST(SensitivityAnalysis, WithCornerCovariancesTheCostIsLeastAtTheFreeSolution) {
  const SensitivityAnalysis analysis(sceneProblem(true));
  const std::vector<CandidateResult> curve = analysis.curve("fx0", around(analysis.freeValue("fx0"), 2.0, 3));
  EXPECT_EQ(argmin(curve, "cost"), 3u);
  EXPECT_NEAR(curve[3].value("delta_cost"), 0.0, 1e-6);
}

TEST(SensitivityAnalysis, FlatnessOfTheWeakParameters) {
  // Each parameter changed so far that the image's top-left corner moves by 1 px (the
  // rest of the camera as solved), the cost's rise measured (docs/benchmarks.md): cx,
  // which the board poses compensate, is far flatter than k1; fx is not (k2 and k3
  // absorb much of a change of k1), but its curve is as flat as the paper's.
  const SensitivityAnalysis analysis(sceneProblem(true));
  const CameraModel camera = analysis.freeSolution().rig.left;
  Eigen::Vector3d ray;
  camera.backProject({0.0, 0.0}, &ray);
  std::map<std::string, double> rise;
  for (const std::string name : {"fx0", "cx0", "k10"}) {
    const double epsilon = name == "k10" ? 1e-6 : 1e-3;
    CameraModel moved = camera;
    double* field = name == "fx0" ? &moved.fx : name == "cx0" ? &moved.cx : &moved.k1;
    *field += epsilon;
    Eigen::Vector2d before, after;
    ASSERT_TRUE(camera.project(ray, &before));
    ASSERT_TRUE(moved.project(ray, &after));
    const double one_px = epsilon / (after - before).norm();
    const CandidateResult point = analysis.evaluate({{{name, analysis.freeValue(name) + one_px}}});
    rise[name] = point.value("delta_cost");
    EXPECT_GT(rise[name], 0.0) << name;
  }
  EXPECT_LT(rise["cx0"], rise["k10"] / 2.0) << rise["cx0"] << " " << rise["k10"];
  // The paper's figures: +-10 px of fx or cx change the RMS by at most 0.01 px, while
  // +-10 mm of baseline change it more than ten times as much.
  std::map<std::string, double> largest;
  for (const std::string name : {"fx0", "cx0", "baseline_m"}) {
    const double step = name == "baseline_m" ? 0.01 : 10.0;
    for (const double sign : {-1.0, 1.0}) {
      const CandidateResult p = analysis.evaluate({{{name, analysis.freeValue(name) + sign * step}}});
      largest[name] = std::max(largest[name], std::abs(p.value("delta_rms_px")));
    }
  }
  EXPECT_LT(largest["fx0"], 0.01);
  EXPECT_LT(largest["cx0"], 0.01);
  EXPECT_GT(largest["baseline_m"], 10.0 * std::max(largest["fx0"], largest["cx0"]));
}

TEST(SensitivityAnalysis, TheWarmStartedCurveEqualsSolvesFromTheFreeSolution) {
  const SensitivityAnalysis analysis(sceneProblem(true));
  const std::vector<double> values = around(analysis.freeValue("baseline_m"), 0.003, 2);
  const std::vector<CandidateResult> curve = analysis.curve("baseline_m", values);
  for (size_t i = 0; i < values.size(); ++i) {
    const CandidateResult single = analysis.evaluate({{{"baseline_m", values[i]}}});
    EXPECT_NEAR(curve[i].value("rms_total_px"), single.value("rms_total_px"), 1e-9);
    EXPECT_NEAR(curve[i].value("pitch_deg"), single.value("pitch_deg"), 1e-5);
    EXPECT_DOUBLE_EQ(curve[i].value("baseline_m"), values[i]);
  }
  // The baseline correlates with the relative pitch: it changes monotonically along the curve.
  const double first_slope = curve[1].value("pitch_deg") - curve[0].value("pitch_deg");
  for (size_t i = 1; i < curve.size(); ++i)
    EXPECT_GT((curve[i].value("pitch_deg") - curve[i - 1].value("pitch_deg")) * first_slope, 0.0);
}

TEST(SensitivityAnalysis, GridOfTheOptions) {
  SensitivityOptions options;
  EXPECT_EQ(sensitivityGrid(options, 980.0).size(), 21u);
  EXPECT_DOUBLE_EQ(sensitivityGrid(options, 980.0).front(), 970.0);
  EXPECT_DOUBLE_EQ(sensitivityGrid(options, 980.0).back(), 990.0);
  options.parameter = SensitivityParameter::baseline;
  options.offset_min_mm = 2.0;  // a grid without the free value is fine
  options.offset_max_mm = 4.0;
  const std::vector<double> baseline = sensitivityGrid(options, 0.54);
  ASSERT_EQ(baseline.size(), 3u);
  EXPECT_NEAR(baseline.front(), 0.542, 1e-12);
  EXPECT_NEAR(baseline.back(), 0.544, 1e-12);
  options.step_mm = 0.0;
  EXPECT_THROW(sensitivityGrid(options, 0.54), InvalidInputError);
  options.step_mm = 1.0;
  options.offset_min_mm = 5.0;
  EXPECT_THROW(sensitivityGrid(options, 0.54), InvalidInputError);
  EXPECT_EQ(probedName(SensitivityParameter::cy), "cy0");
}

TEST(SensitivityAnalysis, BadInputsAreRefused) {
  const SensitivityAnalysis analysis(sceneProblem(false));
  EXPECT_THROW(analysis.freeValue("fx1"), InvalidInputError);
  EXPECT_THROW(analysis.freeValue("focal"), InvalidInputError);
  EXPECT_THROW(analysis.evaluate({{{"zoom", 1.0}}}), InvalidInputError);
  EXPECT_THROW(analysis.curve("tx", {0.5}), InvalidInputError);
  EXPECT_THROW(SensitivityAnalysis(synthetic::makeProblem(synthetic::makeKittiLikeScene(3, 0.05), false)),
               InvalidInputError);
}
