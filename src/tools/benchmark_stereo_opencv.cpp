/// Stereo calibration on rendered synthetic scenes, side by side with OpenCV: our
/// detector + StereoCalibrator, OpenCV calibrateCamera + stereoCalibrate fed our
/// corners and pairs, and the same OpenCV solve fed cv::findChessboardCornersSB's
/// corners found on each true board's region (true board size given).
///
/// Usage: benchmark_stereo_opencv [--seeds N]
/// Prints (Markdown) per seed and method the errors of fx, cx, cy of both cameras and
/// of the baseline, the reprojection RMS, the vertical disparity RMS of the true
/// corners after rectification with the estimate, and for ours |error/sigma|; then
/// the mean |error| per method. Figures: docs/benchmarks.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/geometry/rectified_camera.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/geometry/stereo_rectification.h"
#include "oneshot_calib/evaluation/vertical_disparity.h"
#include "support/command_line.h"
#include "support/opencv_corner_baselines.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_stereo_opencv [--seeds N]",
                         "Ours against OpenCV stereoCalibrate fed our corners and SB's corners on rendered scenes.");
  usage.option("seeds", "N", "scenes 1 to N", "5");
  return usage;
}

/// Board correspondences in the form calibrateCamera and stereoCalibrate take.
struct OpenCvInput {
  std::vector<std::vector<cv::Point3f>> objects[2];  ///< per camera, every board it sees
  std::vector<std::vector<cv::Point2f>> images[2];
  std::vector<std::vector<cv::Point3f>> pair_objects;  ///< boards seen by both cameras
  std::vector<std::vector<cv::Point2f>> pair_images[2];
};

/// One method's estimate on one seed.
struct MethodRun {
  bool ok = false;
  std::string failure;
  core::StereoRig rig;
  double rms_px = 0.0;
  int boards[2] = {0, 0};  ///< boards used per camera
  int pairs = 0;
  Eigen::VectorXd sigmas;  ///< reported parameters' sigma; empty for OpenCV
};

std::vector<cv::Point2f> toFloat(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point2f> result;
  for (const cv::Point2d& p : points) result.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  return result;
}

std::vector<cv::Point3f> toFloat(const std::vector<cv::Point3d>& points) {
  std::vector<cv::Point3f> result;
  for (const cv::Point3d& p : points)
    result.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
  return result;
}

/// calibrateCamera per camera from fx = fy = 1000 px, the principal point at the
/// image centre and D = 0 (CALIB_USE_INTRINSIC_GUESS), then stereoCalibrate on the
/// pairs refining everything from there.
MethodRun runOpenCv(const OpenCvInput& input, const cv::Size& size_px) {
  MethodRun run;
  for (int camera = 0; camera < 2; ++camera) run.boards[camera] = static_cast<int>(input.objects[camera].size());
  run.pairs = static_cast<int>(input.pair_objects.size());
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200,
                                  std::numeric_limits<double>::epsilon());
  try {
    cv::Mat K[2], D[2];
    for (int camera = 0; camera < 2; ++camera) {
      K[camera] = (cv::Mat_<double>(3, 3) << 1000.0, 0.0, 0.5 * (size_px.width - 1), 0.0, 1000.0,
                   0.5 * (size_px.height - 1), 0.0, 0.0, 1.0);
      D[camera] = cv::Mat::zeros(1, 5, CV_64F);
      std::vector<cv::Mat> rvecs, tvecs;
      cv::calibrateCamera(input.objects[camera], input.images[camera], size_px, K[camera], D[camera], rvecs, tvecs,
                          cv::CALIB_USE_INTRINSIC_GUESS, criteria);
    }
    cv::Mat R, T, E, F;
    run.rms_px = cv::stereoCalibrate(input.pair_objects, input.pair_images[0], input.pair_images[1], K[0], D[0], K[1],
                                     D[1], size_px, R, T, E, F, cv::CALIB_USE_INTRINSIC_GUESS, criteria);
    for (int camera = 0; camera < 2; ++camera) {
      core::CameraModel& model = camera == 0 ? run.rig.left : run.rig.right;
      model.width_px = size_px.width;
      model.height_px = size_px.height;
      model.setK(cv::Matx33d(K[camera]));
      model.setD(cv::Matx<double, 1, 5>(D[camera].ptr<double>()));
    }
    for (int r = 0; r < 3; ++r) {
      run.rig.t_right_left_m[r] = T.at<double>(r);
      for (int c = 0; c < 3; ++c) run.rig.R_right_left(r, c) = R.at<double>(r, c);
    }
    run.ok = true;
  } catch (const cv::Exception& e) {
    run.failure = e.what();
  }
  return run;
}

/// Our detector on both images and our solver; *input gets the same corners and
/// pairs (those of the result's board poses seen in both cameras) for OpenCV.
MethodRun runOurs(const cv::Mat& left, const cv::Mat& right, double square_m, OpenCvInput* input) {
  core::CalibrationProblem problem;
  problem.options.square_m = square_m;
  core::CalibrationFrame frame;
  frame.left_size_px = left.size();
  frame.right_size_px = right.size();
  const core::BoardDetector detector;
  frame.left = detector.detect(left);
  frame.right = detector.detect(right);
  problem.frames.push_back(frame);
  MethodRun run;
  run.boards[0] = static_cast<int>(frame.left.size());
  run.boards[1] = static_cast<int>(frame.right.size());
  core::CalibrationResult result;
  try {
    result = core::StereoCalibrator().calibrate(problem);
  } catch (const core::Error& e) {
    run.failure = e.what();
    return run;
  }
  run.ok = true;
  run.rig = result.rig;
  run.rms_px = result.rms_total_px;
  run.sigmas.resize(result.parameters.size());
  for (size_t i = 0; i < result.parameters.size(); ++i) run.sigmas[i] = result.parameters[i].sigma;

  for (int camera = 0; camera < 2; ++camera) {
    for (const core::Board& board : camera == 0 ? frame.left : frame.right) {
      input->objects[camera].push_back(toFloat(core::boardPoints(board.rows, board.cols, square_m)));
      input->images[camera].push_back(toFloat(board.corners_px));
    }
  }
  // The result names the pairs; the matcher (the calibrator's default) gives the
  // quarter turns that make a right grid correspond to its left one.
  const core::BoardMatching matching = core::BoardMatcher(problem.options.matching).match(frame.left, frame.right);
  for (const core::BoardPoseEstimate& pose : result.board_poses) {
    if (pose.left_id < 0 || pose.right_id < 0) continue;
    int quarter_turns = 0;
    for (const core::BoardPair& pair : matching.pairs)
      if (frame.left[pair.left].id == pose.left_id && frame.right[pair.right].id == pose.right_id)
        quarter_turns = pair.quarter_turns;
    const core::Board& left_board = frame.left[pose.left_id];
    input->pair_objects.push_back(toFloat(core::boardPoints(left_board.rows, left_board.cols, square_m)));
    input->pair_images[0].push_back(toFloat(left_board.corners_px));
    input->pair_images[1].push_back(toFloat(core::rotateGrid(frame.right[pose.right_id], quarter_turns).corners_px));
    ++run.pairs;
  }
  return run;
}

/// SB's corners in the truth's board order: of the grid's symmetric re-orderings
/// (flips, and transposes for square grids read either way), the one closest to the
/// true corners; false if even that one is more than a third of a square off (RMS).
bool orderLikeTruth(const core::Board& found, const core::Board& truth, std::vector<cv::Point2d>* ordered) {
  const int rows = truth.rows, cols = truth.cols;
  double best = std::numeric_limits<double>::infinity();
  for (int transpose = 0; transpose < 2; ++transpose) {
    const int found_cols = transpose ? rows : cols;
    for (int flip_rows = 0; flip_rows < 2; ++flip_rows) {
      for (int flip_cols = 0; flip_cols < 2; ++flip_cols) {
        std::vector<cv::Point2d> candidate;
        double sum2 = 0.0;
        for (int r = 0; r < rows; ++r) {
          for (int c = 0; c < cols; ++c) {
            int fr = transpose ? c : r, fc = transpose ? r : c;
            if (flip_rows) fr = (transpose ? cols : rows) - 1 - fr;
            if (flip_cols) fc = found_cols - 1 - fc;
            const cv::Point2d& p = found.corners_px[fr * found_cols + fc];
            const cv::Point2d d = p - truth.corner(r, c);
            sum2 += d.dot(d);
            candidate.push_back(p);
          }
        }
        if (sum2 < best) {
          best = sum2;
          *ordered = candidate;
        }
      }
    }
  }
  return std::sqrt(best / (rows * cols)) < tools::meanCornerSpacingPx(truth) / 3.0;
}

/// cv::findChessboardCornersSB (CALIB_CB_ACCURACY) on each true board's region
/// (true corners' bounding box padded by 2 squares) in each camera, re-ordered like
/// the truth; the true board coordinates as object points.
OpenCvInput sbCorners(const core::GroundTruth& truth, const cv::Mat images[2]) {
  OpenCvInput input;
  for (size_t b = 0; b < truth.scene.boards.size(); ++b) {
    const core::BoardTarget& target = truth.scene.boards[b];
    std::vector<cv::Point3d> object;
    for (const Eigen::Vector3d& X : target.cornersBoard()) object.emplace_back(X.x(), X.y(), X.z());
    std::vector<cv::Point2d> found[2];
    for (int camera = 0; camera < 2; ++camera) {
      core::Board true_board;
      true_board.rows = target.rows;
      true_board.cols = target.cols;
      bool all_in_image = true;
      for (const core::ProjectedCorner& corner : truth.corners[b][camera]) {
        all_in_image = all_in_image && corner.in_image;
        true_board.corners_px.emplace_back(corner.uv_px.x(), corner.uv_px.y());
      }
      if (!all_in_image) continue;
      const cv::Rect region = tools::paddedBoardRegion(true_board, 2.0, images[camera].size());
      core::Board sb;
      if (!tools::findChessboardSBInRegion(images[camera], target.rows, target.cols, region, cv::CALIB_CB_ACCURACY,
                                           &sb))
        continue;
      if (!orderLikeTruth(sb, true_board, &found[camera])) continue;
      input.objects[camera].push_back(toFloat(object));
      input.images[camera].push_back(toFloat(found[camera]));
    }
    if (found[0].empty() || found[1].empty()) continue;
    input.pair_objects.push_back(toFloat(object));
    for (int camera = 0; camera < 2; ++camera) input.pair_images[camera].push_back(toFloat(found[camera]));
  }
  return input;
}

/// Errors of one estimate against the truth.
struct Errors {
  double values[9] = {};  ///< fx0, cx0, cy0, fx1, cx1, cy1 [px], baseline [mm], RMS [px], vertical disparity RMS [px]
  double max_abs_z = 0.0;  ///< ours: largest |error/sigma| over the reported parameters
  int within_3_sigma = 0;
  int reported = 0;
};
constexpr int kNumColumns = 9;
const char* const kColumns[kNumColumns] = {"fx0",           "cx0",         "cy0",
                                           "fx1",           "cx1",         "cy1 [px]",
                                           "baseline [mm]", "RMS [px]",    "vert. disparity RMS [px]"};

Errors evaluate(const MethodRun& run, const core::GroundTruth& truth) {
  const core::StereoRig& rig = truth.scene.rig;
  Errors e;
  e.values[0] = run.rig.left.fx - rig.left.fx;
  e.values[1] = run.rig.left.cx - rig.left.cx;
  e.values[2] = run.rig.left.cy - rig.left.cy;
  e.values[3] = run.rig.right.fx - rig.right.fx;
  e.values[4] = run.rig.right.cx - rig.right.cx;
  e.values[5] = run.rig.right.cy - rig.right.cy;
  e.values[6] = 1e3 * (run.rig.t_right_left_m.norm() - rig.t_right_left_m.norm());
  e.values[7] = run.rms_px;
  const core::StereoRectification rect = core::computeRectification(run.rig);
  const core::RectifiedCamera left(run.rig.left, rect.R_rect_00, rect.P_rect_00, rect.size_rect_px);
  const core::RectifiedCamera right(run.rig.right, rect.R_rect_01, rect.P_rect_01, rect.size_rect_px);
  e.values[8] = core::measureVerticalDisparity(truth, left, right).rms_px;
  if (run.sigmas.size() > 0) {
    const Eigen::VectorXd error = synthetic::reportedTruth(run.rig) - synthetic::reportedTruth(rig);
    for (int i = 0; i < error.size(); ++i) {
      if (run.sigmas[i] <= 0.0) continue;
      const double z = std::abs(error[i] / run.sigmas[i]);
      e.max_abs_z = std::max(e.max_abs_z, z);
      e.within_3_sigma += z <= 3.0;
      ++e.reported;
    }
  }
  return e;
}

int run(const tools::CommandLine& args) {
  const int seeds = static_cast<int>(args.number("seeds", 5));
  if (seeds < 1) throw tools::UsageError("--seeds must be at least 1");
  const char* const methods[3] = {"ours", "OpenCV, our corners", "OpenCV, SB corners"};
  core::LayoutOptions layout;
  core::RenderOptions render;
  render.blur_sigma_px = 0.7;
  render.noise_sigma = 1.5;
  render.supersampling = 8;
  std::printf("Rendered KITTI-like scenes (%d boards, square %.2f m), blur %.1f px, noise %.1f, %dx%d samples; "
              "errors are estimate - truth.\n\n",
              layout.board_count, layout.square_m, render.blur_sigma_px, render.noise_sigma, render.supersampling,
              render.supersampling);
  std::printf("| seed | method | boards L/R, pairs |");
  for (const char* column : kColumns) std::printf(" %s |", column);
  std::printf(" max abs(err/sigma) |\n|---|---|---|");
  for (int i = 0; i <= kNumColumns; ++i) std::printf("---|");
  std::printf("\n");

  double sum_abs[3][kNumColumns] = {};
  int solved[3] = {0, 0, 0}, within = 0, reported = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    layout.seed = static_cast<std::uint64_t>(seed);
    render.seed = static_cast<std::uint64_t>(seed);
    const core::Scene scene = core::makeKittiLikeScene(layout);
    const cv::Mat images[2] = {core::renderView(scene, core::CameraId::kLeft, render),
                               core::renderView(scene, core::CameraId::kRight, render)};
    const core::GroundTruth truth = core::makeGroundTruth(scene, render);
    OpenCvInput ours_input;
    const MethodRun runs[3] = {runOurs(images[0], images[1], layout.square_m, &ours_input),
                               runOpenCv(ours_input, images[0].size()),
                               runOpenCv(sbCorners(truth, images), images[0].size())};
    for (int m = 0; m < 3; ++m) {
      std::printf("| %d | %s | %d/%d, %d |", seed, methods[m], runs[m].boards[0], runs[m].boards[1], runs[m].pairs);
      if (!runs[m].ok) {
        std::printf(" failed: %s |\n", runs[m].failure.c_str());
        continue;
      }
      const Errors e = evaluate(runs[m], truth);
      ++solved[m];
      for (int i = 0; i < kNumColumns; ++i) {
        sum_abs[m][i] += std::abs(e.values[i]);
        std::printf(i >= 7 ? " %.4f |" : (i == 6 ? " %.3f |" : " %.2f |"), e.values[i]);
      }
      if (e.reported > 0) {
        std::printf(" %.2f |\n", e.max_abs_z);
        within += e.within_3_sigma;
        reported += e.reported;
      } else {
        std::printf(" - |\n");
      }
    }
  }

  std::printf("\nMean |error| over the solved seeds:\n\n| method | solved |");
  for (const char* column : kColumns) std::printf(" %s |", column);
  std::printf("\n|---|---|");
  for (int i = 0; i < kNumColumns; ++i) std::printf("---|");
  std::printf("\n");
  for (int m = 0; m < 3; ++m) {
    std::printf("| %s | %d of %d |", methods[m], solved[m], seeds);
    for (int i = 0; i < kNumColumns; ++i) {
      const double mean = solved[m] > 0 ? sum_abs[m][i] / solved[m] : 0.0;
      std::printf(i >= 7 ? " %.4f |" : (i == 6 ? " %.3f |" : " %.2f |"), mean);
    }
    std::printf("\n");
  }
  std::printf("\nOurs: %d of %d free parameter estimates (%.1f %%) have |error/sigma| <= 3.\n", within, reported,
              reported > 0 ? 100.0 * within / reported : 0.0);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
