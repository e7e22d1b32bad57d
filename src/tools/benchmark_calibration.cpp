/// Benchmark of the stereo calibration on synthetic KITTI-like corners, side by side
/// with OpenCV's calibrateCamera + stereoCalibrate fed the same corners and pairs.
///
/// benchmark_calibration [--seeds N] [--first-seed N] [--noise PX] [--square M] [--mixed]
/// Prints per seed the errors of fx, cx, cy of both cameras and of the baseline,
/// the largest |error / sigma|, the RMS and the time of both solvers, then per
/// parameter the RMS error over the seeds and the RMS of error / sigma.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/io/option_schema.h"
#include "support/command_line.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

struct Arguments {
  int seeds = 10;
  int first_seed = 1;
  bool mixed = false;  ///< squares 0.05-0.12 m by grid (synthetic::mixedSquareCatalogue())
  double noise_px = 0.03;
  double square_m = 0.06;
};

tools::ToolUsage usage() {
  const Arguments defaults;
  tools::ToolUsage usage("benchmark_calibration [--seeds N] [--first-seed N] [--noise PX] [--square M] [--mixed]",
                         "The stereo calibration on synthetic KITTI-like corners against OpenCV's calibrateCamera +\n"
                         "stereoCalibrate fed the same corners (docs/benchmarks.md).");
  usage.option("seeds", "N", "number of scenes", std::to_string(defaults.seeds))
      .option("first-seed", "N", "seed of the first scene", std::to_string(defaults.first_seed))
      .flag("mixed", "boards of three squares (0.05, 0.08, 0.12 m by grid) calibrated with their catalogue")
      .option("noise", "PX", "corner noise sigma [px]", core::optionText(defaults.noise_px))
      .option("square", "M", "square size [m]", core::optionText(defaults.square_m));
  return usage;
}

Arguments parseArguments(const tools::CommandLine& command_line) {
  Arguments args;
  args.seeds = command_line.integer("seeds", args.seeds, 1);
  args.first_seed = command_line.integer("first-seed", args.first_seed, 0);
  args.mixed = command_line.has("mixed");
  args.noise_px = command_line.number("noise", args.noise_px);
  args.square_m = command_line.number("square", args.square_m);
  if (args.noise_px < 0.0 || args.square_m <= 0.0) throw tools::UsageError("--noise must be >= 0, --square > 0");
  return args;
}

struct SolverRun {
  Eigen::VectorXd values;  ///< reported parameters (calibration_parameters.h's order)
  Eigen::VectorXd sigmas;  ///< empty for OpenCV
  double rms_px = 0.0;
  double time_s = 0.0;  ///< wall time
  double cpu_s = 0.0;   ///< process CPU time (less sensitive to a loaded machine)
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double cpuSecondsSince(std::clock_t start) { return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC; }

SolverRun runOurs(const CalibrationProblem& problem) {
  const std::clock_t cpu_start = std::clock();
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  SolverRun run;
  run.cpu_s = cpuSecondsSince(cpu_start);
  run.values.resize(result.parameters.size());
  run.sigmas.resize(result.parameters.size());
  for (size_t i = 0; i < result.parameters.size(); ++i) {
    run.values[i] = result.parameters[i].value;
    run.sigmas[i] = result.parameters[i].sigma;
  }
  run.rms_px = result.rms_total_px;
  run.time_s = result.solve_time_s;
  return run;
}

std::vector<cv::Point2f> toFloat(const Board& board) {
  std::vector<cv::Point2f> points;
  for (const cv::Point2d& c : board.corners_px) points.emplace_back(static_cast<float>(c.x), static_cast<float>(c.y));
  return points;
}

/// The board's points with its square: the catalogue's, or square_m without one.
std::vector<cv::Point3f> objectPoints(const Board& board, const BoardCatalogue& catalogue, double square_m) {
  if (!catalogue.empty()) square_m = catalogue.assign(board.rows, board.cols).square_m;
  std::vector<cv::Point3f> points;
  for (const cv::Point3d& p : boardPoints(board.rows, board.cols, square_m))
    points.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
  return points;
}

/// calibrateCamera on each camera's boards, then stereoCalibrate on the pairs,
/// refining everything from there (CALIB_USE_INTRINSIC_GUESS).
SolverRun runOpenCv(const CalibrationFrame& frame, const BoardCatalogue& catalogue, double square_m) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const cv::Size size = frame.left_size_px;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12);
  cv::Mat K[2], D[2];
  for (int camera = 0; camera < 2; ++camera) {
    std::vector<std::vector<cv::Point3f>> objects;
    std::vector<std::vector<cv::Point2f>> images;
    for (const Board& b : camera == 0 ? frame.left : frame.right) {
      objects.push_back(objectPoints(b, catalogue, square_m));
      images.push_back(toFloat(b));
    }
    std::vector<cv::Mat> rvecs, tvecs;
    cv::calibrateCamera(objects, images, size, K[camera], D[camera], rvecs, tvecs, 0, criteria);
  }
  std::vector<double> squares_m;
  for (const Board& b : frame.left) squares_m.push_back(catalogue.empty() ? square_m : catalogue.assign(b.rows, b.cols).square_m);
  const BoardMatching matching = BoardMatcher().match(frame.left, frame.right, squares_m);
  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> left, right;
  for (const BoardPair& pair : matching.pairs) {
    objects.push_back(objectPoints(frame.left[pair.left], catalogue, square_m));
    left.push_back(toFloat(frame.left[pair.left]));
    right.push_back(toFloat(rotateGrid(frame.right[pair.right], pair.quarter_turns)));
  }
  cv::Mat R, T, E, F;
  SolverRun run;
  run.rms_px = cv::stereoCalibrate(objects, left, right, K[0], D[0], K[1], D[1], size, R, T, E, F,
                                   cv::CALIB_USE_INTRINSIC_GUESS, criteria);
  run.time_s = secondsSince(start);
  run.cpu_s = cpuSecondsSince(cpu_start);
  StereoRig rig;
  for (int camera = 0; camera < 2; ++camera) {
    CameraModel& model = camera == 0 ? rig.left : rig.right;
    model.setK(cv::Matx33d(K[camera]));
    model.setD(cv::Matx<double, 1, 5>(D[camera].ptr<double>()));
  }
  for (int r = 0; r < 3; ++r) {
    rig.t_right_left_m[r] = T.at<double>(r);
    for (int c = 0; c < 3; ++c) rig.R_right_left(r, c) = R.at<double>(r, c);
  }
  run.values = synthetic::reportedTruth(rig);
  return run;
}

int run(const tools::CommandLine& command_line) {
  const Arguments args = parseArguments(command_line);
  const std::vector<std::string> names = reportedParameterNames(true);
  const std::vector<std::string> groups = reportedParameterGroups(true);
  const int n = static_cast<int>(names.size());
  const int fx0 = 0, cx0 = 2, cy0 = 3, fx1 = 9, cx1 = 11, cy1 = 12, tx = 18;
  Eigen::VectorXd sum_error2 = Eigen::VectorXd::Zero(n), sum_cv_error2 = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd sum_z2 = Eigen::VectorXd::Zero(n);
  int within = 0;
  double max_time = 0.0, sum_time = 0.0, sum_cpu = 0.0;
  if (args.mixed)
    std::printf("synthetic KITTI-like scene, 12 boards, noise %.3f px, squares 0.05 / 0.08 / 0.12 m by grid\n",
                args.noise_px);
  else
    std::printf("synthetic KITTI-like scene, 12 boards, noise %.3f px, square %.3f m\n", args.noise_px, args.square_m);
  std::printf("%-4s %-7s %8s %8s %8s %8s %8s %8s %9s %9s %8s %8s %8s\n", "seed", "solver", "fx0[px]", "cx0[px]",
              "cy0[px]", "fx1[px]", "cx1[px]", "cy1[px]", "base[mm]", "max|e/s|", "rms[px]", "time[s]", "cpu[s]");
  for (int seed = args.first_seed; seed < args.first_seed + args.seeds; ++seed) {
    synthetic::SyntheticSceneOptions options;
    options.seed = static_cast<unsigned>(seed);
    options.noise_px = args.noise_px;
    options.square_m = args.square_m;
    const synthetic::SyntheticScene scene =
        args.mixed ? synthetic::makeMixedSquareScene(options) : synthetic::makeKittiLikeScene(options);
    const BoardCatalogue catalogue = args.mixed ? synthetic::mixedSquareCatalogue() : BoardCatalogue();
    const Eigen::VectorXd truth = synthetic::reportedTruth(scene.rig);
    const double true_baseline = scene.rig.t_right_left_m.norm();
    CalibrationProblem problem = synthetic::makeProblem(scene);
    problem.boards = catalogue;
    const SolverRun ours = runOurs(problem);
    const SolverRun opencv = runOpenCv(scene.frame, catalogue, args.square_m);
    for (const SolverRun* run : {&ours, &opencv}) {
      const Eigen::VectorXd error = run->values - truth;
      const double baseline_mm = 1e3 * (run->values.segment<3>(tx).norm() - true_baseline);
      double max_z = 0.0;
      if (run->sigmas.size() > 0) {
        const Eigen::VectorXd z = error.cwiseQuotient(run->sigmas);
        max_z = z.cwiseAbs().maxCoeff();
        sum_z2 += z.cwiseProduct(z);
        for (int i = 0; i < n; ++i) within += std::abs(z[i]) <= 3.0;
        sum_error2 += error.cwiseProduct(error);
      } else {
        sum_cv_error2 += error.cwiseProduct(error);
      }
      const std::string z_text = run->sigmas.size() > 0 ? std::to_string(max_z).substr(0, 5) : "-";
      std::printf("%-4d %-7s %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %9.3f %9s %8.4f %8.3f %8.3f\n", seed,
                  run == &ours ? "ours" : "opencv", error[fx0], error[cx0], error[cy0], error[fx1], error[cx1],
                  error[cy1], baseline_mm, z_text.c_str(), run->rms_px, run->time_s, run->cpu_s);
    }
    max_time = std::max(max_time, ours.time_s);
    sum_time += ours.time_s;
    sum_cpu += ours.cpu_s;
  }
  std::printf("\nper parameter over %d seeds: RMS error (ours, opencv) and RMS of error/sigma (ours)\n", args.seeds);
  std::printf("%-14s %12s %12s %8s\n", "parameter", "ours", "opencv", "e/s");
  for (int i = 0; i < n; ++i)
    std::printf("%-14s %12.4g %12.4g %8.2f\n", (groups[i] + "." + names[i]).c_str(),
                std::sqrt(sum_error2[i] / args.seeds), std::sqrt(sum_cv_error2[i] / args.seeds),
                std::sqrt(sum_z2[i] / args.seeds));
  std::printf("\n|error/sigma| <= 3: %.1f %% of %d; solve time mean %.3f s, max %.3f s, CPU mean %.3f s\n",
              100.0 * within / (n * args.seeds), n * args.seeds, sum_time / args.seeds, max_time,
              sum_cpu / args.seeds);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
