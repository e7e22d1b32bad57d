// benchmark_detector: accuracy, completeness and speed of core::BoardDetector on
// synthetic KITTI-like scenes rendered in memory, side by side with OpenCV's
// findChessboardCornersSB and cornerSubPix (both given each board's true size and a
// region around it), corner errors by image region, the speed ratio against one
// gradient pass, and the real KITTI frame: its boards and a one-shot mono calibration.
//
//   benchmark_detector [--seeds N] [--quick] [--conditions a,b,...] [--csv OUT.csv]
//                      [--kitti PATH] [--speed-only]
//   benchmark_detector --first-call IMAGE [--threads N]
//
// --speed-only: only the speed table (real frame and one synthetic frame, 1 and 2
// threads: first call, warm median, page faults, stages) and the speed targets. The
// first call is measured in a fresh process of this binary (--first-call), as a
// `detect_boards IMAGE` would make it.
//
// Prints markdown tables (docs/benchmarks.md). Exit codes: 0 every target met,
// 1 a target missed (or another failure), 2 bad arguments.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include "oneshot_calib/detection/process_malloc_policy.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/io/grey_image.h"
#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/errors.h"
#include "support/command_line.h"
#include "support/image_sources.h"
#include "support/one_shot_mono_calibration.h"
#include "support/opencv_corner_baselines.h"
#include "support/region_error_grid.h"
#include "support/synthetic_frames.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_detector [--seeds N] [--quick] [--conditions LIST] [--csv OUT.csv] [--kitti PATH] "
                         "[--speed-only]\n       benchmark_detector --first-call IMAGE [--threads N]",
                         "The detector benchmark (docs/benchmarks.md): ours against OpenCV on rendered scenes and the\n"
                         "real KITTI frame; markdown tables. Exit code 3: a target missed.");
  usage.option("seeds", "N", "scenes 1 to N per condition", "5")
      .flag("quick", "2 seeds instead of 5")
      .option("conditions", "LIST", "comma-separated subset of nominal,blurred,overexposed,rolled", "all")
      .option("csv", "OUT.csv", "also write the summary table as CSV")
      .option("kitti", "PATH", "the real frame", "../shared/data/kitti_garage_left.png beside the checkout")
      .flag("speed-only", "only the speed table (first call, warm, page faults, stages, 1 and 2 threads) and its targets")
      .option("first-call", "IMAGE",
              "only the first detection in IMAGE of this fresh process, one line of figures (what the speed table runs)")
      .option("threads", "N", "detector_threads of --first-call", "0: one per core");
  return usage;
}

constexpr int kDefaultSeeds = 5;
constexpr int kQuickSeeds = 2;
/// Regions handed to the OpenCV baselines: corners' bounding box plus this many squares.
constexpr double kRegionPadSquares = 2.0;
/// findChessboardCornersSB flags: the most accurate tried (adding CALIB_CB_EXHAUSTIVE gave
/// the same corners in more time, CALIB_CB_NORMALIZE_IMAGE or no flags worse ones).
constexpr int kSbFlags = cv::CALIB_CB_ACCURACY;
/// cornerSubPix: 9x9 window, started within this distance of the true corner.
constexpr int kSubPixHalfWindow = 4;
constexpr double kSubPixStartOffsetPx = 1.0;
/// A false board "lies on a true board" if its corners are this close to that board's [px].
constexpr double kOnBoardPx = 1.0;
constexpr int kSpeedRuns = 21;
constexpr double kTargetSpeedRatio = 10.0;  ///< synthetic frame, one thread, warm
/// Real frame (issue 9): warm with one and two threads, first call against warm.
constexpr double kTargetRealRatio1 = 6.0;
constexpr double kTargetRealRatio2 = 4.0;
constexpr double kTargetColdOverWarm = 2.0;
constexpr double kTargetKittiRmsPx = 0.10;
constexpr double kKittiSquareM = 0.1;

/// An imaging condition and its corner RMS target for our detector (0: none).
struct Condition {
  tools::ImagingCondition imaging;
  double target_rms_px;
};

/// Corner RMS targets of the standard conditions by name [px]; 0: none.
double targetRmsPx(const std::string& condition) {
  if (condition == "nominal") return 0.03;
  if (condition == "blurred") return 0.06;
  if (condition == "overexposed") return 0.04;
  return 0.0;
}

std::vector<Condition> withTargets(const std::vector<tools::ImagingCondition>& imaging) {
  std::vector<Condition> conditions;
  for (const tools::ImagingCondition& c : imaging) conditions.push_back({c, targetRmsPx(c.name)});
  return conditions;
}

/// KITTI's garage frame (../shared/data/README.md): board sizes as (short, long) side.
const std::vector<std::pair<int, int>> kKittiBoardSizes = {{7, 11}, {7, 11}, {5, 15}, {5, 7}, {5, 7}, {5, 7},
                                                           {5, 7},  {5, 7},  {5, 7},  {5, 7}, {5, 7}, {5, 7}};

/// CPU time of every thread of this process so far [ms]: unlike wall time, about
/// the same on a loaded machine (each thread is only charged while it runs).
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

template <typename F>
double elapsedMs(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

/// True if every corner of `detected` lies within kOnBoardPx of a corner of one true
/// board: a partial or wrongly sized grid of that board rather than clutter.
bool onTrueBoard(const core::Board& detected, const std::vector<core::Board>& truth) {
  return std::any_of(truth.begin(), truth.end(), [&](const core::Board& t) {
    return std::all_of(detected.corners_px.begin(), detected.corners_px.end(), [&](const cv::Point2d& d) {
      return std::any_of(t.corners_px.begin(), t.corners_px.end(),
                         [&](const cv::Point2d& c) { return cv::norm(d - c) <= kOnBoardPx; });
    });
  });
}

/// What one method achieved over the frames of one condition.
struct MethodTally {
  explicit MethodTally(std::string name) : method(std::move(name)) {}

  std::string method;
  int present = 0;
  int found = 0;
  int false_boards = 0;
  int other_order = 0;              ///< matched only in another of the grid's orders than the truth's
  int false_on_board = 0;           ///< false boards whose corners all lie on one true board's corners
  std::vector<std::string> missed;  ///< "seed/camera: rows x cols, square px" of each missed board
  std::vector<double> errors_px;
  std::vector<double> frame_ms;

  void add(const tools::SyntheticFrame& frame, const std::vector<core::Board>& detected,
           const core::DetectionEvaluation& evaluation, double ms) {
    present += static_cast<int>(frame.truth.size());
    found += static_cast<int>(evaluation.matches.size());
    false_boards += static_cast<int>(evaluation.false_boards.size());
    for (const core::BoardMatch& m : evaluation.matches) {
      other_order += m.same_order ? 0 : 1;
      errors_px.insert(errors_px.end(), m.corner_errors_px.begin(), m.corner_errors_px.end());
    }
    for (int d : evaluation.false_boards)
      false_on_board += onTrueBoard(detected[static_cast<size_t>(d)], frame.truth) ? 1 : 0;
    for (int t : evaluation.missed) {
      const core::Board& b = frame.truth[static_cast<size_t>(t)];
      char text[80];
      std::snprintf(text, sizeof text, "%llu/%s: %dx%d, %.1f px", static_cast<unsigned long long>(frame.seed),
                    frame.camera == core::CameraId::kLeft ? "L" : "R", b.rows, b.cols, tools::meanCornerSpacingPx(b));
      missed.emplace_back(text);
    }
    frame_ms.push_back(ms);
  }
};

struct ConditionResult {
  Condition condition;
  std::vector<MethodTally> methods;  ///< ours, SB, cornerSubPix
  tools::RegionErrorGrid regions;    ///< ours
};

ConditionResult runCondition(const Condition& condition, int seeds, const core::BoardDetector& detector) {
  const core::CameraModel& left = core::StereoRig::kitti_2011_09_26().left;
  ConditionResult result{condition,
                         {MethodTally("ours"), MethodTally("OpenCV SB"), MethodTally("OpenCV cornerSubPix")},
                         tools::RegionErrorGrid(cv::Size(left.width_px, left.height_px), {left.cx, left.cy})};
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const tools::SyntheticFrame& frame : tools::renderStereoFrames(condition.imaging, seed)) {
      std::vector<core::Board> ours;
      const double ours_ms = elapsedMs([&] { ours = detector.detect(frame.image); });
      const core::DetectionEvaluation ours_eval = core::evaluateDetections(frame.truth, ours);
      result.methods[0].add(frame, ours, ours_eval, ours_ms);
      result.regions.add(tools::matchedCornerErrors(frame.truth, ours, ours_eval));

      std::vector<core::Board> sb;
      const double sb_ms = elapsedMs([&] {
        for (const core::Board& truth : frame.truth) {
          core::Board found;
          const cv::Rect region = tools::paddedBoardRegion(truth, kRegionPadSquares, frame.image.size());
          if (tools::findChessboardSBInRegion(frame.image, truth.rows, truth.cols, region, kSbFlags, &found)) {
            sb.push_back(std::move(found));
          }
        }
      });
      result.methods[1].add(frame, sb, core::evaluateDetections(frame.truth, sb), sb_ms);

      core::DeterministicRng rng(core::DeterministicRng::deriveSeed(static_cast<std::uint64_t>(seed),
                                                                    100 + static_cast<std::uint64_t>(frame.camera)));
      std::vector<core::Board> starts, refined;
      for (const core::Board& truth : frame.truth)
        starts.push_back(tools::perturbCorners(truth, kSubPixStartOffsetPx, &rng));
      const double subpix_ms = elapsedMs([&] {
        for (const core::Board& start : starts) {
          refined.push_back(tools::refineWithCornerSubPix(frame.image, start, kSubPixHalfWindow));
        }
      });
      result.methods[2].add(frame, refined, core::evaluateDetections(frame.truth, refined), subpix_ms);
    }
  }
  return result;
}

std::string conditionLabel(const Condition& c) {
  char text[160];
  std::snprintf(text, sizeof text, "%s (blur %.1f, noise %.1f, gain %.1f, roll <= %.0f deg)", c.imaging.name.c_str(),
                c.imaging.blur_sigma_px, c.imaging.noise_sigma, c.imaging.gain, c.imaging.max_roll_deg);
  return text;
}

void printSummary(const std::vector<ConditionResult>& results, int seeds) {
  std::printf("### Synthetic scenes: seeds 1 to %d, left and right camera, per condition\n\n", seeds);
  std::printf(
      "| condition | method | boards found / present | false boards (on a true board) | other order | "
      "corner RMS [px] | p95 [px] | max [px] | ms/frame (median) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const ConditionResult& r : results) {
    for (const MethodTally& m : r.methods) {
      const core::ErrorStats s = core::errorStats(m.errors_px);
      std::printf("| %s | %s | %d / %d | %d (%d) | %d | %.4f | %.4f | %.4f | %.1f |\n",
                  conditionLabel(r.condition).c_str(), m.method.c_str(), m.found, m.present, m.false_boards,
                  m.false_on_board, m.other_order, s.rms_px, s.p95_px, s.max_px, median(m.frame_ms));
    }
  }
  std::printf(
      "\nSB: findChessboardCornersSB(CALIB_CB_ACCURACY) on the corners' bounding box "
      "padded by %.0f squares, true size, one call per board. cornerSubPix: winSize (%d, %d), started from "
      "the true corners moved by a seeded random offset of up to %.1f px. \"other order\": matched only in a "
      "flipped or transposed order of the truth's board-frame grid. \"on a true board\": every corner within %.0f px "
      "of one true board's corners (a partial or wrongly sized grid, not clutter).\n\n",
      kRegionPadSquares, kSubPixHalfWindow, kSubPixHalfWindow, kSubPixStartOffsetPx, kOnBoardPx);
  for (const ConditionResult& r : results) {
    const std::vector<std::string>& missed = r.methods[0].missed;
    if (missed.empty()) continue;
    std::printf("Missed by ours, %s (seed/camera: size, mean square):", r.condition.imaging.name.c_str());
    for (size_t i = 0; i < missed.size(); ++i) std::printf("%s %s", i == 0 ? "" : ";", missed[i].c_str());
    std::printf("\n\n");
  }
}

void printRegions(const ConditionResult& r) {
  std::printf("#### Ours by image region: %s\n\n", conditionLabel(r.condition).c_str());
  std::printf("Each cell: corner RMS [px]; mean error (du, dv) [px]; mean radial error (+ outward) [px]; corners.\n\n");
  std::printf("| | left | centre | right |\n| --- | --- | --- | --- |\n");
  const char* const rows[] = {"top", "middle", "bottom"};
  for (int row = 0; row < tools::RegionErrorGrid::kSize; ++row) {
    std::printf("| %s |", rows[row]);
    for (int col = 0; col < tools::RegionErrorGrid::kSize; ++col) {
      const tools::RegionErrorGrid::Cell c = r.regions.cell(row, col);
      std::printf(" %.4f; (%+.4f, %+.4f); %+.4f; %zu |", c.rms_px, c.mean_px.x, c.mean_px.y, c.mean_radial_px, c.count);
    }
    std::printf("\n");
  }
  std::printf("\n");
}

/// Page faults (minor and major) of this process so far.
long pageFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt + usage.ru_majflt;
}

/// CPU time of the calling thread so far [ms]: with two detector threads, the calling
/// thread does its share of every split step and all the serial work, so on an idle
/// machine the call's wall time is about this (plus any wait for the helper). Under load
/// it is no such bound: while the helper waits for a core, the calling thread takes more
/// of the items that the threads take in turn.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

using StageMs = double core::DetectorTimings::*;
using StageFaults = long core::DetectorTimings::*;
const StageMs kStageMs[] = {&core::DetectorTimings::gradients_ms,  &core::DetectorTimings::edge_pixels_ms,
                            &core::DetectorTimings::segments_ms,   &core::DetectorTimings::candidates_ms,
                            &core::DetectorTimings::refine_ms,     &core::DetectorTimings::boards_ms};
const StageFaults kStageFaults[] = {
    &core::DetectorTimings::gradients_faults,  &core::DetectorTimings::edge_pixels_faults,
    &core::DetectorTimings::segments_faults,   &core::DetectorTimings::candidates_faults,
    &core::DetectorTimings::refine_faults,     &core::DetectorTimings::boards_faults};

/// The first call of a fresh process, as `detect_boards IMAGE` makes it: the image read
/// from its file, a detector constructed, one detection.
struct FirstCall {
  double wall_ms = 0.0, cpu_ms = 0.0;  ///< CPU: all threads of the process during the call
  long faults = 0;
  core::DetectorTimings stages;
};

/// `--first-call IMAGE --threads N`: what the speed table runs in a fresh process of
/// this binary; prints one line of FirstCall's figures.
int runFirstCall(const std::string& path, int threads) {
  const cv::Mat image = core::toGrey(core::readImageFile(path));
  core::DetectorOptions options;
  options.detector_threads = threads;
  const core::BoardDetector detector(options);
  FirstCall call;
  const long faults = pageFaults();
  const double cpu = processCpuMs();
  call.wall_ms = elapsedMs([&] { detector.detect(image, &call.stages); });
  call.cpu_ms = processCpuMs() - cpu;
  call.faults = pageFaults() - faults;
  std::printf("first-call %.17g %.17g %ld", call.wall_ms, call.cpu_ms, call.faults);
  for (const StageMs ms : kStageMs) std::printf(" %.17g", call.stages.*ms);
  for (const StageFaults f : kStageFaults) std::printf(" %ld", call.stages.*f);
  std::printf("\n");
  return tools::kExitSuccess;
}

/// This binary's own path.
std::string selfPath() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw core::IoError("cannot find this program's path (/proc/self/exe): " + error.message());
  return self.string();
}

/// Runs `--first-call` in a fresh process of this binary and reads its line.
FirstCall measureFirstCall(const std::string& image_path, int threads) {
  const std::string command =
      "'" + selfPath() + "' --first-call '" + image_path + "' --threads " + std::to_string(threads);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw core::IoError("cannot run " + command);
  char line[1024] = {0};
  const bool read = std::fgets(line, sizeof line, pipe) != nullptr;
  const int status = pclose(pipe);
  std::istringstream in(read ? line : "");
  std::string tag;
  FirstCall call;
  in >> tag >> call.wall_ms >> call.cpu_ms >> call.faults;
  for (const StageMs ms : kStageMs) in >> call.stages.*ms;
  for (const StageFaults f : kStageFaults) in >> call.stages.*f;
  if (status != 0 || tag != "first-call" || !in) throw core::IoError("no first-call figures from: " + command);
  return call;
}

/// Speed of a detector with `threads` threads on one image: the first call of a fresh
/// process, then kSpeedRuns calls of one detector interleaved with the gradient pass
/// so that load hits both alike.
struct SpeedRow {
  std::string image;
  int threads = 1;
  FirstCall first;
  double warm_ms = 0.0, pass_ms = 0.0;
  double warm_cpu_ms = 0.0, pass_cpu_ms = 0.0;  ///< medians of the same calls' CPU time
  double warm_caller_cpu_ms = 0.0;              ///< median CPU time of the calling thread
  double warm_faults = 0.0;                     ///< per call
  core::DetectorTimings stages;                 ///< medians of the warm calls
  double ratio() const { return warm_ms / pass_ms; }
  double coldOverWarm() const { return first.wall_ms / warm_ms; }
};

SpeedRow measureSpeed(const std::string& name, const cv::Mat& image, const std::string& image_path, int threads) {
  SpeedRow row;
  row.image = name;
  row.threads = threads;
  row.first = measureFirstCall(image_path, threads);
  core::DetectorOptions options;
  options.detector_threads = threads;
  const core::BoardDetector detector(options);
  detector.detect(image);
  std::vector<double> pass_ms, detect_ms, pass_cpu_ms, detect_cpu_ms, caller_cpu_ms;
  std::vector<core::DetectorTimings> stages(kSpeedRuns);
  long warm_faults = 0;
  tools::GradientPassImages pass_images;
  tools::gradientPass(image, &pass_images);
  for (int i = 0; i < kSpeedRuns; ++i) {
    double cpu = processCpuMs();
    pass_ms.push_back(elapsedMs([&] { tools::gradientPass(image, &pass_images); }));
    pass_cpu_ms.push_back(processCpuMs() - cpu);
    const long faults = pageFaults();
    cpu = processCpuMs();
    const double caller_cpu = threadCpuMs();
    detect_ms.push_back(elapsedMs([&] { detector.detect(image, &stages[i]); }));
    caller_cpu_ms.push_back(threadCpuMs() - caller_cpu);
    detect_cpu_ms.push_back(processCpuMs() - cpu);
    warm_faults += pageFaults() - faults;
  }
  row.pass_ms = median(pass_ms);
  row.warm_ms = median(detect_ms);
  row.pass_cpu_ms = median(pass_cpu_ms);
  row.warm_cpu_ms = median(detect_cpu_ms);
  row.warm_caller_cpu_ms = median(caller_cpu_ms);
  row.warm_faults = static_cast<double>(warm_faults) / kSpeedRuns;
  for (const StageMs field : kStageMs) {
    std::vector<double> v;
    for (const core::DetectorTimings& t : stages) v.push_back(t.*field);
    row.stages.*field = median(v);
  }
  return row;
}

/// An image of the speed table: its name, pixels and a file holding them (for the
/// fresh process of the first call).
struct SpeedImage {
  std::string name;
  cv::Mat image;
  std::string path;
};

/// Speed on each image with 1 and 2 threads; printed as tables.
std::vector<SpeedRow> printSpeed(const std::vector<SpeedImage>& images) {
  std::vector<SpeedRow> rows;
  for (const SpeedImage& image : images)
    for (const int threads : {1, 2}) rows.push_back(measureSpeed(image.name, image.image, image.path, threads));
  std::printf(
      "### Speed (first call: a fresh process of this binary reads the image file, constructs a detector and "
      "detects once, as `detect_boards IMAGE` does; warm: one detector, the median of %d calls interleaved with the "
      "gradient pass: float conversion + GaussianBlur 5x5 + Sobel x, y + magnitude + phase, into images kept "
      "between passes)\n\n"
      "| image | threads | gradient pass | first call | faults | warm median | faults / call | warm / pass | "
      "first / warm | gradients | edge pixels | segments | candidates | refine | boards |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
      kSpeedRuns);
  const auto stage_ms = [](const core::DetectorTimings& t) {
    std::string text;
    for (const StageMs ms : kStageMs) text += (text.empty() ? "" : " | ") + cv::format("%.2f", t.*ms);
    return text;
  };
  const auto stage_faults = [](const core::DetectorTimings& t) {
    std::string text;
    for (const StageFaults f : kStageFaults) text += (text.empty() ? "" : " | ") + std::to_string(t.*f);
    return text;
  };
  for (const SpeedRow& r : rows)
    std::printf("| %s | %d | %.2f ms | %.2f ms | %ld | %.2f ms | %.1f | %.2f | %.2f | %s |\n", r.image.c_str(),
                r.threads, r.pass_ms, r.first.wall_ms, r.first.faults, r.warm_ms, r.warm_faults, r.ratio(),
                r.coldOverWarm(), stage_ms(r.stages).c_str());
  std::printf("\nCPU time (medians of the same warm calls; the first call's own), robust to other processes' load; "
              "\"calling thread\": its CPU time alone, about the wall time of a call on an idle machine (not under "
              "load: the calling thread then takes more of the items taken in turn):\n\n"
              "| image | threads | gradient pass CPU | warm CPU | warm CPU / pass CPU | calling thread | calling thread / "
              "pass CPU | first call CPU | first CPU / warm CPU |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const SpeedRow& r : rows)
    std::printf("| %s | %d | %.2f ms | %.2f ms | %.2f | %.2f ms | %.2f | %.2f ms | %.2f |\n", r.image.c_str(), r.threads,
                r.pass_cpu_ms, r.warm_cpu_ms, r.warm_cpu_ms / r.pass_cpu_ms, r.warm_caller_cpu_ms,
                r.warm_caller_cpu_ms / r.pass_cpu_ms, r.first.cpu_ms, r.first.cpu_ms / r.warm_cpu_ms);
  std::printf("\nFirst calls by stage [ms]:\n\n| image | threads | gradients | edge pixels | segments | candidates | "
              "refine | boards |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const SpeedRow& r : rows) std::printf("| %s | %d | %s |\n", r.image.c_str(), r.threads, stage_ms(r.first.stages).c_str());
  std::printf("\nFirst calls' page faults by stage:\n\n| image | threads | gradients | edge pixels | segments | "
              "candidates | refine | boards |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const SpeedRow& r : rows)
    std::printf("| %s | %d | %s |\n", r.image.c_str(), r.threads, stage_faults(r.first.stages).c_str());
  std::printf("\n");
  return rows;
}

void writeCsv(const std::string& path, const std::vector<ConditionResult>& results) {
  std::ofstream out(path);
  if (!out) throw core::IoError("cannot write " + path);
  out << "condition,blur_sigma_px,noise_sigma,gain,max_roll_deg,method,found,present,false_boards,other_order,"
         "rms_px,p95_px,max_px,median_ms_per_frame\n";
  for (const ConditionResult& r : results) {
    const tools::ImagingCondition& c = r.condition.imaging;
    for (const MethodTally& m : r.methods) {
      const core::ErrorStats s = core::errorStats(m.errors_px);
      out << c.name << ',' << c.blur_sigma_px << ',' << c.noise_sigma << ',' << c.gain << ',' << c.max_roll_deg << ','
          << m.method << ',' << m.found << ',' << m.present << ',' << m.false_boards << ',' << m.other_order << ','
          << s.rms_px << ',' << s.p95_px << ',' << s.max_px << ',' << median(m.frame_ms) << '\n';
    }
  }
  if (!out) throw core::IoError("cannot write " + path);
}

/// The shared data folder beside the checkout this file was compiled from.
std::string defaultKittiPath() {
  std::error_code error;
  const std::filesystem::path source = std::filesystem::canonical(__FILE__, error);
  const std::filesystem::path root =
      error ? std::filesystem::current_path() : source.parent_path().parent_path().parent_path();
  return (root / ".." / "shared" / "data" / "kitti_garage_left.png").lexically_normal().string();
}

bool kittiSizesAsExpected(const std::vector<core::Board>& boards) {
  std::vector<std::pair<int, int>> sizes;
  for (const core::Board& b : boards) sizes.emplace_back(std::min(b.rows, b.cols), std::max(b.rows, b.cols));
  std::vector<std::pair<int, int>> expected = kKittiBoardSizes;
  std::sort(sizes.begin(), sizes.end());
  std::sort(expected.begin(), expected.end());
  return sizes == expected;
}

std::string cameraText(const core::CameraModel& c) {
  char text[200];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f %.2f | %.4f %.4f %.5f %.5f %.4f", c.fx, c.fy, c.cx, c.cy, c.k1, c.k2,
                c.p1, c.p2, c.k3);
  return text;
}

/// Runs the real-frame part: whether every KITTI target is met, nothing if the frame is absent.
std::optional<bool> runKitti(const std::string& path, const core::BoardDetector& detector) {
  std::printf("### Real frame: %s\n\n", path.c_str());
  if (!std::filesystem::exists(path)) {
    std::printf("skipped: %s not found\n\n", path.c_str());
    return std::nullopt;
  }
  const cv::Mat grey = core::toGrey(core::readImageFile(path));
  std::vector<core::Board> ours;
  const double ms = elapsedMs([&] { ours = detector.detect(grey); });
  const bool sizes_ok = kittiSizesAsExpected(ours);
  std::printf(
      "Detected %zu boards in %.1f ms; sizes %s the README's (two 11x7, one 15x5, nine 7x5, any "
      "orientation).\n\n",
      ours.size(), ms, sizes_ok ? "match" : "do NOT match");

  std::vector<core::Board> sb;
  std::vector<int> sb_of_ours(ours.size(), -1);
  for (size_t i = 0; i < ours.size(); ++i) {
    core::Board found;
    const cv::Rect region = tools::paddedBoardRegion(ours[i], kRegionPadSquares, grey.size());
    if (tools::findChessboardSBInRegion(grey, ours[i].rows, ours[i].cols, region, kSbFlags, &found)) {
      sb_of_ours[i] = static_cast<int>(sb.size());
      sb.push_back(std::move(found));
    }
  }

  using Start = tools::MonoCalibrationStart;
  const core::CameraModel published = core::StereoRig::kitti_2011_09_26().left;
  core::CameraModel no_distortion = published;
  no_distortion.setD(cv::Matx<double, 1, 5>::zeros());
  const std::vector<std::pair<const char*, tools::MonoCalibrationOptions>> starts = {
      {"staged: KITTI's K_00 and k1 = 0, k1 alone, then all five", {kKittiSquareM, Start::kStagedGuess, no_distortion}},
      {"KITTI's K_00 and D_00, all five", {kKittiSquareM, Start::kGuess, published}},
      {"OpenCV's own (homographies, D = 0)", {kKittiSquareM, Start::kOpenCv, published}},
  };
  std::printf(
      "One-shot mono calibration: cv::calibrateCamera, 5-parameter radial-tangential model, every board its "
      "own pose, square %.1f m, three starts:\n\n",
      kKittiSquareM);
  std::printf("| corners | start | boards | RMS [px] | fx fy cx cy | k1 k2 p1 p2 k3 |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  std::vector<std::vector<double>> board_rms(2);
  double primary_rms = 0.0;
  for (size_t s = 0; s < starts.size(); ++s) {
    for (int source = 0; source < 2; ++source) {
      const std::vector<core::Board>& boards = source == 0 ? ours : sb;
      if (boards.empty()) continue;
      const char* const corners = source == 0 ? "ours" : "OpenCV SB";
      tools::MonoCalibrationResult r;
      try {
        r = tools::calibrateOneShotMono(boards, grey.size(), starts[s].second);
      } catch (const core::CalibrationError& e) {
        std::printf("| %s | %s | %zu | failed: %s | | |\n", corners, starts[s].first, boards.size(), e.what());
        if (s == 0 && source == 0) primary_rms = HUGE_VAL;
        continue;
      }
      std::printf("| %s | %s | %zu | %.4f | %s |\n", corners, starts[s].first, boards.size(), r.rms_px,
                  cameraText(r.camera).c_str());
      if (s == 0) board_rms[static_cast<size_t>(source)] = r.board_rms_px;
      if (s == 0 && source == 0) primary_rms = r.rms_px;
    }
  }
  std::printf(
      "\nSB was given our detections' sizes and their corners' bounding boxes padded by %.0f squares; it "
      "found %zu of %zu.\n\n",
      kRegionPadSquares, sb.size(), ours.size());
  std::printf(
      "Per-board RMS, staged start:\n\n| board | size (rows x cols) | centroid (u, v) | ours [px] | SB [px] |\n"
      "| --- | --- | --- | --- | --- |\n");
  for (size_t i = 0; i < ours.size(); ++i) {
    const cv::Point2d c = ours[i].centroid();
    char sb_text[32] = "not found";
    if (board_rms[0].empty()) break;
    if (sb_of_ours[i] >= 0 && !board_rms[1].empty()) {
      std::snprintf(sb_text, sizeof sb_text, "%.4f", board_rms[1][static_cast<size_t>(sb_of_ours[i])]);
    }
    std::printf("| %d | %d x %d | (%.0f, %.0f) | %.4f | %s |\n", ours[i].id, ours[i].rows, ours[i].cols, c.x, c.y,
                board_rms[0][i], sb_text);
  }
  std::printf("\n");
  return sizes_ok && !ours.empty() && primary_rms <= kTargetKittiRmsPx;
}

/// One "met / NOT met" line; returns `met`.
bool target(bool met, const std::string& what) {
  std::printf("- %s: %s\n", what.c_str(), met ? "met" : "NOT met");
  return met;
}

std::vector<Condition> selectConditions(const tools::CommandLine& args) {
  return withTargets(args.has("conditions") ? tools::imagingConditions(args.value("conditions"))
                                            : tools::standardImagingConditions());
}

int run(const tools::CommandLine& args) {
  const int seeds = static_cast<int>(args.number("seeds", args.has("quick") ? kQuickSeeds : kDefaultSeeds));
  if (seeds < 1) throw tools::UsageError("--seeds must be at least 1");
  if (args.has("first-call"))
    return runFirstCall(args.value("first-call"), static_cast<int>(args.number("threads", 0)));
  const std::vector<Condition> conditions = selectConditions(args);
  cv::setNumThreads(1);
  std::printf("benchmark_detector: OpenCV %s, cv::setNumThreads(1): %d thread(s); the detector refines corners in "
              "the threads its detector_threads says (speed table: 1 and 2, elsewhere one per core)\n\n",
              CV_VERSION, cv::getNumThreads());

  const std::string kitti_path = args.valueOr("kitti", defaultKittiPath());
  std::vector<SpeedImage> speed_images;
  const bool have_kitti = std::filesystem::exists(kitti_path);
  if (have_kitti)
    speed_images.push_back({"real KITTI frame", core::toGrey(core::readImageFile(kitti_path)), kitti_path});
  // The synthetic frame goes to a PNG (lossless) for the first call's fresh process.
  const std::string synthetic_path =
      (std::filesystem::temp_directory_path() / ("benchmark_detector_" + std::to_string(getpid()) + ".png")).string();
  speed_images.push_back({"synthetic (" + conditions.front().imaging.name + ", seed 1)",
                          tools::renderStereoFrames(conditions.front().imaging, 1).front().image, synthetic_path});
  tools::writeImageFile(synthetic_path, speed_images.back().image);
  std::vector<SpeedRow> speed;
  try {
    speed = printSpeed(speed_images);
  } catch (...) {
    std::filesystem::remove(synthetic_path);
    throw;
  }
  std::filesystem::remove(synthetic_path);
  const core::BoardDetector detector;
  std::vector<ConditionResult> results;
  if (!args.has("speed-only")) {
    for (const Condition& c : conditions) results.push_back(runCondition(c, seeds, detector));
    printSummary(results, seeds);
    for (const ConditionResult& r : results) printRegions(r);
  }
  const std::optional<bool> kitti_ok = args.has("speed-only") ? std::nullopt : runKitti(kitti_path, detector);
  if (args.has("csv")) writeCsv(args.value("csv"), results);

  std::printf("### Targets (ours)\n\n");
  bool all = true;
  for (const ConditionResult& r : results) {
    const MethodTally& ours = r.methods[0];
    const double rms = core::errorStats(ours.errors_px).rms_px;
    char text[200];
    std::snprintf(text, sizeof text, "%s: every board found, no false board (%d / %d, %d false)",
                  r.condition.imaging.name.c_str(), ours.found, ours.present, ours.false_boards);
    all = target(ours.found == ours.present && ours.false_boards == 0, text) && all;
    if (r.condition.target_rms_px > 0.0) {
      std::snprintf(text, sizeof text, "%s: corner RMS %.4f <= %.2f px", r.condition.imaging.name.c_str(), rms,
                    r.condition.target_rms_px);
      all = target(rms <= r.condition.target_rms_px, text) && all;
    }
  }
  for (const SpeedRow& r : speed) {
    const bool real = r.image == "real KITTI frame";
    const double ratio_target = !real ? kTargetSpeedRatio : r.threads == 1 ? kTargetRealRatio1 : kTargetRealRatio2;
    if (!real && r.threads != 1) continue;
    char text[160];
    std::snprintf(text, sizeof text, "%s, %d thread(s): warm / gradient pass %.2f <= %.0f", r.image.c_str(), r.threads,
                  r.ratio(), ratio_target);
    all = target(r.ratio() <= ratio_target, text) && all;
  }
  if (have_kitti) {
    char text[160];
    for (const SpeedRow& r : speed) {
      if (r.image != "real KITTI frame") continue;
      std::snprintf(text, sizeof text, "real KITTI frame, %d thread(s): first call of a fresh process / warm %.2f <= %.0f",
                    r.threads, r.coldOverWarm(), kTargetColdOverWarm);
      all = target(r.coldOverWarm() <= kTargetColdOverWarm, text) && all;
    }
  }
  const char* const kitti_target = "KITTI frame: 12 boards of the README's sizes, mono RMS <= 0.10 px (staged start)";
  if (kitti_ok) {
    all = target(*kitti_ok, kitti_target) && all;
  } else {
    std::printf("- %s: skipped (%s)\n", kitti_target, args.has("speed-only") ? "--speed-only" : "frame not found");
  }
  return all ? tools::kExitSuccess : tools::kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  core::applyProcessMallocPolicy();  // before the tool starts: detection/process_malloc_policy.h
  return tools::runTool(argc, argv, usage(), run);
}
