// benchmark_corner_bias: issue 8's diagnostic of the detector's corner errors on
// rendered KITTI-like scenes. Per condition: the corner errors split into the part a
// per-board homography absorbs (a whole-board warp) and the rest, the warp part
// against shuffled errors of the same boards (white noise of the same RMS), also by the
// boards' mean square size (< 9, 9-14, >= 14 px); the predicted corner covariances
// against the errors (mean squared Mahalanobis distance, 2 when honest); and one-shot
// stereo calibrations of the same boards from the detected corners (weighted and
// unweighted), the exact corners, the exact corners plus only the warp part, and the
// exact corners plus the shuffled errors.
//
//   benchmark_corner_bias [--seeds N] [--first-seed N] [--conditions a,b,...] [--noise-free]
//                         [detector options]
//
// Prints markdown tables (docs/benchmarks.md, "Corner bias"). Exit codes: 0, 2 bad arguments.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/board_error_split.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "support/command_line.h"
#include "support/opencv_corner_baselines.h"
#include "support/synthetic_frames.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_corner_bias [--seeds N] [--first-seed N] [--conditions LIST] [--noise-free]",
                         "Issue 8's corner-bias diagnostic on rendered scenes: per-board warp part of the corner\n"
                         "errors, corner covariance honesty, calibration from detected against exact corners.");
  usage.option("seeds", "N", "number of scenes", "20")
      .option("first-seed", "N", "seed of the first scene", "11")
      .option("conditions", "LIST", "comma-separated standard conditions (support/synthetic_frames.h)", "nominal,blurred,overexposed")
      .flag("noise-free", "render without sensor noise (8-bit quantisation stays)")
      .option("supersampling", "N", "N x N samples per pixel of the renders", "8")
      .option("corners-csv", "FILE", "also write every matched corner: condition, seed, camera, mean square [px], "
              "predicted covariance (sxx, sxy, syy) [px^2], error (du, dv) [px], board (truth index), "
              "row, col, true position (u, v) [px]")
      .flag("per-seed", "also print each seed's calibration errors (fx, cx, cy of the worse camera) per variant")
      .options("detector options", core::DetectorOptions());
  return usage;
}

/// The ways the same boards are calibrated.
enum Variant { kDetected, kDetectedUnweighted, kExact, kExactPlusWarp, kExactPlusShuffled, kVariants };
const char* const kVariantNames[kVariants] = {"detected, weighted", "detected, unweighted", "exact",
                                              "exact + warp part", "exact + shuffled errors"};

/// One matched board in one camera, corners in the truth's order.
struct MatchedBoard {
  core::Board truth, detected;
  std::vector<cv::Point2d> warp_px, shuffled_px;  ///< warp part; errors shuffled among the board's corners
};

/// Errors of one calibration of one seed [px, mm]; worse camera of the two for fx, cx, cy.
struct CalibrationErrors {
  bool ok = false;
  double fx = 0.0, cx = 0.0, cy = 0.0, baseline_mm = 0.0;
  std::string failure;  ///< the calibrator's error when it failed
};

/// Bands of a board's mean square size [px] (the covariance model's tuning bands,
/// docs/detector.md): below 9, 9 to 14, 14 and above.
constexpr int kSquareBands = 3;
const char* const kSquareBandNames[kSquareBands] = {"< 9 px", "9-14 px", ">= 14 px"};
int squareBand(double square_px) { return square_px < 9.0 ? 0 : square_px < 14.0 ? 1 : 2; }

/// What one condition collected over the seeds.
struct Tally {
  std::FILE* csv = nullptr;  ///< --corners-csv, or none
  std::string condition;
  core::BoardErrorSplit split;
  core::BoardErrorSplit band_split[kSquareBands];  ///< the same pooled by the boards' mean square size
  double band_image_ss_px2[kSquareBands] = {};     ///< sum of squared image-pixel errors per band
  double sum_mahalanobis = 0.0;
  std::vector<double> predicted_sigma, actual_error;
  std::vector<CalibrationErrors> calibrations[kVariants];
  int failures[kVariants] = {};
};

/// The camera's matched boards, with their error split pooled into the tally. The
/// split is made in the camera's pinhole image (true distortion removed), where the
/// calibration's board model is a homography.
std::vector<MatchedBoard> matchBoards(const tools::SyntheticFrame& frame, const std::vector<core::Board>& detected,
                                      const core::CameraModel& camera, Tally* tally) {
  const core::DetectionEvaluation evaluation = core::evaluateDetections(frame.truth, detected);
  std::vector<MatchedBoard> boards;
  for (const core::BoardMatch& match : evaluation.matches) {
    MatchedBoard b;
    b.truth = frame.truth[static_cast<size_t>(match.truth_index)];
    const core::Board& found = detected[static_cast<size_t>(match.detected_index)];
    b.detected = b.truth;
    b.detected.covariances_px2.clear();
    const int band = squareBand(tools::meanCornerSpacingPx(b.truth));
    for (size_t k = 0; k < b.truth.corners_px.size(); ++k) {
      const size_t d = static_cast<size_t>(match.detected_corners[k]);
      b.detected.corners_px[k] = found.corners_px[d];
      b.detected.covariances_px2.push_back(found.covariances_px2[d]);
      const cv::Vec3d& s = found.covariances_px2[d];
      const cv::Point2d e = found.corners_px[d] - b.truth.corners_px[k];
      const double det = s[0] * s[2] - s[1] * s[1];
      tally->sum_mahalanobis += (s[2] * e.x * e.x - 2.0 * s[1] * e.x * e.y + s[0] * e.y * e.y) / det;
      tally->predicted_sigma.push_back(std::sqrt(0.5 * (s[0] + s[2])));
      tally->actual_error.push_back(std::hypot(e.x, e.y));
      tally->band_image_ss_px2[band] += e.dot(e);
      if (tally->csv != nullptr)
        std::fprintf(tally->csv, "%s,%llu,%d,%.3f,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%d,%.4f,%.4f\n",
                     tally->condition.c_str(), static_cast<unsigned long long>(frame.seed),
                     static_cast<int>(frame.camera), tools::meanCornerSpacingPx(b.truth), s[0], s[1], s[2], e.x, e.y,
                     match.truth_index, static_cast<int>(k) / b.truth.cols, static_cast<int>(k) % b.truth.cols,
                     b.truth.corners_px[k].x, b.truth.corners_px[k].y);
    }
    const std::uint64_t seed = core::DeterministicRng::deriveSeed(
        frame.seed, 1000 * static_cast<std::uint64_t>(frame.camera) + static_cast<std::uint64_t>(match.truth_index));
    core::BoardErrorSplit s =
        core::splitBoardErrorInPinhole(camera, b.truth.corners_px, b.detected.corners_px, 20, seed);
    b.warp_px = s.warp_px;
    // The errors shuffled among the board's corners: their distribution (and mean), no spatial order.
    core::DeterministicRng rng(seed);
    b.shuffled_px.resize(b.truth.corners_px.size());
    for (size_t k = 0; k < b.shuffled_px.size(); ++k) b.shuffled_px[k] = b.detected.corners_px[k] - b.truth.corners_px[k];
    for (size_t k = b.shuffled_px.size() - 1; k > 0; --k)
      std::swap(b.shuffled_px[k], b.shuffled_px[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(k)))]);
    tally->split.add(s);
    tally->band_split[band].add(s);
    boards.push_back(std::move(b));
  }
  return boards;
}

/// The boards a variant calibrates, ids by centroid u.
std::vector<core::Board> variantBoards(const std::vector<MatchedBoard>& matched, Variant variant) {
  std::vector<core::Board> boards;
  for (const MatchedBoard& m : matched) {
    core::Board b = variant == kDetected || variant == kDetectedUnweighted ? m.detected : m.truth;
    if (variant == kExact || variant == kExactPlusWarp || variant == kExactPlusShuffled) b.covariances_px2.clear();
    for (size_t k = 0; k < b.corners_px.size(); ++k) {
      if (variant == kExactPlusWarp) b.corners_px[k] += m.warp_px[k];
      if (variant == kExactPlusShuffled) b.corners_px[k] += m.shuffled_px[k];
    }
    boards.push_back(std::move(b));
  }
  std::sort(boards.begin(), boards.end(),
            [](const core::Board& a, const core::Board& b) { return a.centroid().x < b.centroid().x; });
  for (size_t i = 0; i < boards.size(); ++i) boards[i].id = static_cast<int>(i);
  return boards;
}

CalibrationErrors calibrate(const std::vector<MatchedBoard> matched[2], Variant variant, const cv::Size& size,
                            const core::StereoRig& truth, double square_m) {
  core::CalibrationProblem problem;
  problem.options.square_m = square_m;
  problem.options.use_corner_covariances = variant == kDetected;
  core::CalibrationFrame frame;
  frame.left_size_px = frame.right_size_px = size;
  frame.left = variantBoards(matched[0], variant);
  frame.right = variantBoards(matched[1], variant);
  problem.frames.push_back(frame);
  CalibrationErrors e;
  try {
    const core::StereoRig rig = core::StereoCalibrator().calibrate(problem).rig;
    e.fx = std::max(std::abs(rig.left.fx - truth.left.fx), std::abs(rig.right.fx - truth.right.fx));
    e.cx = std::max(std::abs(rig.left.cx - truth.left.cx), std::abs(rig.right.cx - truth.right.cx));
    e.cy = std::max(std::abs(rig.left.cy - truth.left.cy), std::abs(rig.right.cy - truth.right.cy));
    e.baseline_mm = 1e3 * std::abs(rig.t_right_left_m.norm() - truth.t_right_left_m.norm());
    e.ok = true;
  } catch (const core::Error& error) {
    e.failure = error.what();
  }
  return e;
}

double meanOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

/// 95th percentile (nearest rank).
double p95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::max(0.0, std::ceil(0.95 * static_cast<double>(v.size())) - 1.0))];
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

int run(const tools::CommandLine& args) {
  const int seeds = args.integer("seeds", 20, 1);
  const int first_seed = args.integer("first-seed", 11, 0);
  const bool noise_free = args.has("noise-free");
  const bool per_seed = args.has("per-seed");
  const std::vector<tools::ImagingCondition> conditions =
      tools::imagingConditions(args.valueOr("conditions", "nominal,blurred,overexposed"));
  core::DetectorOptions detector_options;
  args.apply(&detector_options);
  const core::BoardDetector detector(detector_options);
  const double square_m = core::LayoutOptions().square_m;
  std::vector<Tally> tallies(conditions.size());
  std::FILE* csv = nullptr;
  if (args.has("corners-csv")) {
    csv = std::fopen(args.value("corners-csv").c_str(), "w");
    if (csv == nullptr) throw core::IoError("cannot write " + args.value("corners-csv"));
    std::fprintf(csv, "condition,seed,camera,square_px,sxx,sxy,syy,du,dv,board,row,col,u,v\n");
  }
  for (size_t ci = 0; ci < conditions.size(); ++ci) {
    tallies[ci].csv = csv;
    tallies[ci].condition = conditions[ci].name;
  }
  for (size_t ci = 0; ci < conditions.size(); ++ci) {
    tools::ImagingCondition condition = conditions[ci];
    if (noise_free) condition.noise_sigma = 0.0;
    condition.supersampling = args.integer("supersampling", condition.supersampling, 1);
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      const std::vector<tools::SyntheticFrame> frames = tools::renderStereoFrames(condition, seed);
      const core::StereoRig& rig = frames[0].rig;
      std::vector<MatchedBoard> matched[2];
      for (int camera = 0; camera < 2; ++camera)
        matched[camera] = matchBoards(frames[camera], detector.detect(frames[camera].image),
                                      camera == 0 ? rig.left : rig.right, &tallies[ci]);
      for (int v = 0; v < kVariants; ++v) {
        const CalibrationErrors e =
            calibrate(matched, static_cast<Variant>(v), frames[0].image.size(), rig, square_m);
        if (e.ok)
          tallies[ci].calibrations[v].push_back(e);
        else
          ++tallies[ci].failures[v];
        if (per_seed)
          std::printf("seed %d %s, %s: fx %.2f cx %.2f cy %.2f baseline %.3f mm%s%s%s\n", seed,
                      condition.name.c_str(), kVariantNames[v], e.fx, e.cx, e.cy, e.baseline_mm,
                      e.ok ? "" : " (failed: ", e.failure.c_str(), e.ok ? "" : ")");
      }
    }
  }
  if (csv != nullptr) std::fclose(csv);
  std::printf("### Corner errors: seeds %d to %d, both cameras, %s\n\n", first_seed, first_seed + seeds - 1,
              noise_free ? "noise-free renders" : "with sensor noise");
  std::printf("Warp part: of each board's errors in the camera's pinhole image (true distortion removed), the part its least-squares homography (true -> detected) absorbs; "
              "white: white noise of the same RMS on the same corners (20 draws). Mahalanobis: mean of "
              "e^T S^-1 e with the detector's covariance S (2 when honest).\n\n");
  std::printf("| condition | corners | RMS, image [px] | RMS, pinhole [px] | warp part RMS [px] | of which board shift [px] | rest RMS [px] | "
              "white warp RMS [px] | warp / white (variance) | mean Mahalanobis^2 | corr(sigma, error) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (size_t ci = 0; ci < conditions.size(); ++ci) {
    const Tally& t = tallies[ci];
    double image_ms = 0.0;
    for (double e : t.actual_error) image_ms += e * e / static_cast<double>(std::max<size_t>(1, t.actual_error.size()));
    std::printf("| %s | %d | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f | %.1f | %.2f |\n",
                conditions[ci].name.c_str(), t.split.corners, std::sqrt(image_ms), std::sqrt(t.split.total_ms_px2), std::sqrt(t.split.warp_ms_px2),
                std::sqrt(t.split.shift_ms_px2),
                std::sqrt(t.split.rest_ms_px2), std::sqrt(t.split.white_warp_ms_px2), t.split.warpRatio(),
                t.split.corners > 0 ? t.sum_mahalanobis / t.split.corners : 0.0,
                correlation(t.predicted_sigma, t.actual_error));
  }
  std::printf("\n### Corner errors by the boards' mean square size\n\n");
  std::printf("| condition | mean square | corners | RMS, image [px] | warp part RMS [px] | white warp RMS [px] | "
              "warp / white (variance) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (size_t ci = 0; ci < conditions.size(); ++ci)
    for (int band = 0; band < kSquareBands; ++band) {
      const core::BoardErrorSplit& b = tallies[ci].band_split[band];
      const double rms = b.corners > 0 ? std::sqrt(tallies[ci].band_image_ss_px2[band] / b.corners) : 0.0;
      std::printf("| %s | %s | %d | %.4f | %.4f | %.4f | %.2f |\n", conditions[ci].name.c_str(),
                  kSquareBandNames[band], b.corners, rms, std::sqrt(b.warp_ms_px2), std::sqrt(b.white_warp_ms_px2),
                  b.warpRatio());
    }
  std::printf("\n### One-shot stereo calibration of the matched boards, seeds %d to %d\n\n", first_seed,
              first_seed + seeds - 1);
  std::printf("Absolute errors of the worse camera of the two; \"in bounds\": |fx| <= 1 px and |cx|, |cy| <= 1.5 px.\n\n");
  std::printf("| condition | corners | solved | mean fx [px] | p95 fx | mean cx | p95 cx | mean cy | p95 cy | "
              "max baseline [mm] | in bounds |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (size_t ci = 0; ci < conditions.size(); ++ci) {
    for (int v = 0; v < kVariants; ++v) {
      const std::vector<CalibrationErrors>& c = tallies[ci].calibrations[v];
      std::vector<double> fx, cx, cy;
      double max_baseline = 0.0;
      int in_bounds = 0;
      for (const CalibrationErrors& e : c) {
        fx.push_back(e.fx);
        cx.push_back(e.cx);
        cy.push_back(e.cy);
        max_baseline = std::max(max_baseline, e.baseline_mm);
        in_bounds += e.fx <= 1.0 && e.cx <= 1.5 && e.cy <= 1.5;
      }
      std::printf("| %s | %s | %zu of %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.3f | %d of %zu |\n",
                  conditions[ci].name.c_str(), kVariantNames[v], c.size(), c.size() + tallies[ci].failures[v],
                  meanOf(fx), p95(fx), meanOf(cx), p95(cx), meanOf(cy), p95(cy), max_baseline, in_bounds, c.size());
    }
  }
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
