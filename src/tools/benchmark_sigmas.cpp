/// Coverage of the parameter sigmas on rendered KITTI-like scenes: for each seed and
/// imaging condition, our detector on both images, the stereo calibration, and every
/// reported parameter's error / sigma with the formal sigma, the board-level
/// (jackknife) sigma and the reported one (the larger), per parameter group.
///
/// benchmark_sigmas [--seeds N] [--first-seed N] [--conditions LIST]
/// Prints (Markdown) one row per seed and condition, then per condition and group the
/// share of |error / sigma| <= 3 and the largest |error / sigma| for each sigma.
/// Figures: docs/benchmarks.md ("Board-level sigmas").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "support/command_line.h"
#include "support/cpu_time.h"
#include "support/synthetic_frames.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_sigmas [--seeds N] [--first-seed N] [--conditions LIST]",
                         "Coverage of the formal and the board-level parameter sigmas on rendered scenes\n"
                         "(docs/benchmarks.md).");
  usage.option("seeds", "N", "number of scenes", "10")
      .option("first-seed", "N", "seed of the first scene", "1")
      .option("conditions", "LIST", "comma-separated subset of nominal,blurred,overexposed,rolled",
              "nominal,blurred,overexposed");
  return usage;
}

/// The parameter groups the coverage is counted in; "baseline" is |t_right_left|.
const std::vector<std::string> kGroups = {"fx", "cx", "cy", "k", "baseline", "rotation", "ty, tz"};

/// The group of a reported parameter by its name ("" for tx: the baseline stands for it).
std::string groupOf(const std::string& name) {
  if (name == "fx" || name == "fy") return "fx";
  if (name == "cx" || name == "cy") return name;
  if (name == "rx" || name == "ry" || name == "rz") return "rotation";
  if (name == "ty" || name == "tz") return "ty, tz";
  if (name == "tx") return "";
  return "k";
}

enum SigmaKind { kFormal = 0, kBoard, kReported, kNumKinds };
const char* const kKindNames[kNumKinds] = {"formal", "board", "reported"};

struct Tally {
  int within[kNumKinds] = {0, 0, 0};
  int count = 0;
  double max_z[kNumKinds] = {0.0, 0.0, 0.0};

  void add(double error, const double sigmas[kNumKinds]) {
    ++count;
    for (int k = 0; k < kNumKinds; ++k) {
      const double z = sigmas[k] > 0.0 ? std::abs(error / sigmas[k]) : INFINITY;
      within[k] += z <= 3.0;
      max_z[k] = std::max(max_z[k], z);
    }
  }
};

/// sqrt(d^T C d) for the translation block of a covariance, d the baseline direction.
double baselineSigma(const Eigen::MatrixXd& covariance, int tx, const Eigen::Vector3d& direction) {
  return std::sqrt(std::max(0.0, direction.dot(covariance.block<3, 3>(tx, tx) * direction)));
}

struct RunRow {
  double largest_z[kNumKinds] = {0.0, 0.0, 0.0};
  double cpu_s = 0.0;         ///< CPU time of calibrate() with board sigmas
  double formal_cpu_s = 0.0;  ///< the same without them
};

/// Adds one result's errors to the condition's tallies; returns the row's figures.
RunRow tallyResult(const core::CalibrationResult& result, const core::StereoRig& truth,
                   std::map<std::string, Tally>* tallies) {
  RunRow row;
  const Eigen::VectorXd error = synthetic::reportedTruth(result.rig) - synthetic::reportedTruth(truth);
  for (size_t i = 0; i < result.parameters.size(); ++i) {
    const core::ParameterEstimate& p = result.parameters[i];
    const std::string group = groupOf(p.name);
    if (p.fixed || group.empty()) continue;
    const double sigmas[kNumKinds] = {p.sigma, p.board_sigma, p.reportedSigma()};
    (*tallies)[group].add(error[static_cast<int>(i)], sigmas);
    for (int k = 0; k < kNumKinds; ++k)
      row.largest_z[k] = std::max(row.largest_z[k], std::abs(error[static_cast<int>(i)]) / sigmas[k]);
  }
  const int tx = result.parameterIndex("extrinsics.tx");
  const Eigen::Vector3d direction = result.rig.t_right_left_m.normalized();
  const double sigma_formal = baselineSigma(result.covariance, tx, direction);
  const double sigma_board = baselineSigma(result.board_covariance, tx, direction);
  const double sigmas[kNumKinds] = {sigma_formal, sigma_board, std::max(sigma_formal, sigma_board)};
  (*tallies)["baseline"].add(result.rig.t_right_left_m.norm() - truth.t_right_left_m.norm(), sigmas);
  return row;
}

int run(const tools::CommandLine& args) {
  const int seeds = args.integer("seeds", 10, 1);
  const int first_seed = args.integer("first-seed", 1, 0);
  const std::vector<tools::ImagingCondition> conditions =
      tools::imagingConditions(args.has("conditions") ? args.value("conditions") : "nominal,blurred,overexposed");
  const double square_m = core::LayoutOptions().square_m;
  std::printf("Rendered KITTI-like scenes (synth_scene's layouts), seeds %d-%d, square %.2f m; errors are estimate - "
              "truth.\n\n",
              first_seed, first_seed + seeds - 1, square_m);
  std::printf("| seed | condition | boards L/R | fx0 err [px] | fx0 sigma formal / board [px] | cx0 err [px] | cx0 sigma "
              "formal / board [px] | baseline err [mm] | max abs(err/sigma) formal / board / reported | calibrate CPU "
              "[s] formal / with board sigmas |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::map<std::string, std::map<std::string, Tally>> tallies;
  std::map<std::string, int> failures;
  double sum_time = 0.0, sum_formal_time = 0.0;
  int solved = 0;
  const core::BoardDetector detector;
  for (const tools::ImagingCondition& condition : conditions) {
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      const std::vector<tools::SyntheticFrame> frames = tools::renderStereoFrames(condition, seed);
      core::CalibrationProblem problem;
      problem.options.square_m = square_m;
      core::CalibrationFrame frame;
      frame.left_size_px = frames[0].image.size();
      frame.right_size_px = frames[1].image.size();
      frame.left = detector.detect(frames[0].image);
      frame.right = detector.detect(frames[1].image);
      problem.frames.push_back(frame);
      std::printf("| %d | %s | %zu/%zu |", seed, condition.name.c_str(), frame.left.size(), frame.right.size());
      core::CalibrationResult result;
      double cpu_ms[3] = {0.0, 0.0, 0.0};
      try {
        cpu_ms[0] = tools::processCpuMs();
        result = core::StereoCalibrator().calibrate(problem);
        cpu_ms[1] = tools::processCpuMs();
        problem.options.board_sigmas = false;
        core::StereoCalibrator().calibrate(problem);
        cpu_ms[2] = tools::processCpuMs();
      } catch (const core::Error& e) {
        ++failures[condition.name];
        std::printf(" failed: %s |\n", e.what());
        continue;
      }
      if (!result.board_sigmas) {
        ++failures[condition.name];
        std::printf(" no board sigmas |\n");
        continue;
      }
      RunRow row = tallyResult(result, frames[0].rig, &tallies[condition.name]);
      row.cpu_s = 1e-3 * (cpu_ms[1] - cpu_ms[0]);
      row.formal_cpu_s = 1e-3 * (cpu_ms[2] - cpu_ms[1]);
      sum_time += row.cpu_s;
      sum_formal_time += row.formal_cpu_s;
      ++solved;
      const core::ParameterEstimate& fx = result.parameter("left.fx");
      const core::ParameterEstimate& cx = result.parameter("left.cx");
      std::printf(" %.2f | %.2f / %.2f | %.2f | %.2f / %.2f | %.3f | %.2f / %.2f / %.2f | %.2f / %.2f |\n",
                  fx.value - frames[0].rig.left.fx, fx.sigma, fx.board_sigma, cx.value - frames[0].rig.left.cx,
                  cx.sigma, cx.board_sigma,
                  1e3 * (result.rig.t_right_left_m.norm() - frames[0].rig.t_right_left_m.norm()),
                  row.largest_z[kFormal], row.largest_z[kBoard], row.largest_z[kReported], row.formal_cpu_s,
                  row.cpu_s);
    }
  }
  std::printf("\nShare of |error / sigma| <= 3 (largest |error / sigma|) per group; each cell formal / board / "
              "reported.\n\n| condition | solved |");
  for (const std::string& group : kGroups) std::printf(" %s |", group.c_str());
  std::printf("\n|---|---|");
  for (size_t i = 0; i < kGroups.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const tools::ImagingCondition& condition : conditions) {
    std::printf("| %s | %d of %d |", condition.name.c_str(), seeds - failures[condition.name], seeds);
    for (const std::string& group : kGroups) {
      const Tally& t = tallies[condition.name][group];
      for (int k = 0; k < kNumKinds; ++k)
        std::printf("%s%.1f %% (%.1f)", k ? " / " : " ", t.count ? 100.0 * t.within[k] / t.count : 0.0, t.max_z[k]);
      std::printf(" |");
    }
    std::printf("\n");
  }
  std::printf("\nsigmas: %s / %s / %s; calibrate CPU time mean %.3f s without board sigmas, %.3f s with (%d solved runs)\n",
              kKindNames[kFormal], kKindNames[kBoard], kKindNames[kReported], solved ? sum_formal_time / solved : 0.0,
              solved ? sum_time / solved : 0.0, solved);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
