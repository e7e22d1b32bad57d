// benchmark_odometry: accuracy and speed of the stereo visual odometry (docs/odometry.md).
// Synthetic tracks with exact truth: the KITTI metric under the true calibration and
// under mis-set ones (left fx, cx, cy, baseline), our back end beside an OpenCV baseline
// (cv::solvePnPRansac on the same features), back-end time a frame. With --drive (a
// synth_drive folder): the front end on its images, the same table, and for each
// candidate calibration the back end on the reference's cached tracks against a full
// run (images rectified with the candidate, front end, back end).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/odometry_metric.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/odometry/track_converter.h"
#include "oneshot_calib/simulation/synthetic_tracks.h"
#include "support/command_line.h"
#include "support/cpu_time.h"
#include "support/opencv_odometry_baseline.h"
#include "support/sequence_tracker.h"

namespace fs = std::filesystem;
using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_odometry [--frames N] [--seed S] [--drive DIR] [--drive-frames N] "
                         "[--NAME VALUE ...]",
                         "Accuracy (KITTI metric) and speed of the stereo odometry under the true and mis-set\n"
                         "calibrations, against an OpenCV baseline; with --drive also on rendered images and the\n"
                         "cached back end against full runs. Single thread (cv::setNumThreads(1)).");
  usage.option("frames", "N", "frames of the synthetic tracks", "500")
      .option("seed", "S", "seed of the synthetic tracks", "1")
      .option("drive", "DIR",
              "a synth_drive folder (image_00/data, image_01/data, poses.txt, true_calib_cam_to_cam.txt)")
      .option("drive-frames", "N", "use the drive's first N frames", "all")
      .option("candidates", "I,J,...",
              "with --drive, only these rows of the drive's table (0 the truth, in the table's order; e.g. to\n"
              "split it over processes)",
              "all")
      .options("front end options", core::OdometryFrontEndOptions())
      .options("back end options", core::OdometryBackEndOptions());
  return usage;
}

struct Candidate {
  std::string name;
  core::StereoCalibration calibration;
};

/// The truth and calibrations mis-set as the paper's grid search would try them; with
/// `reproduction` also candidates 10 px off, for the cache-against-full comparison.
std::vector<Candidate> candidates(const core::StereoCalibration& truth, bool reproduction) {
  std::vector<Candidate> list = {{"true", truth}};
  const auto add = [&](const std::string& name, auto&& change) {
    Candidate c{name, truth};
    change(c.calibration.rig);
    core::RectificationOptions options;
    options.size_rect_px = truth.rectification.size_rect_px;
    c.calibration.rectification = core::computeRectification(c.calibration.rig, options);
    list.push_back(c);
  };
  add("left fx +8 px", [](core::StereoRig& rig) { rig.left.fx += 8.0; });
  add("left cx -6 px", [](core::StereoRig& rig) { rig.left.cx -= 6.0; });
  add("left cy +4 px", [](core::StereoRig& rig) { rig.left.cy += 4.0; });
  add("baseline +3 mm", [](core::StereoRig& rig) { rig.t_right_left_m.x() -= 0.003; });
  add("all four together", [](core::StereoRig& rig) {
    rig.left.fx += 8.0;
    rig.left.cx -= 6.0;
    rig.left.cy += 4.0;
    rig.t_right_left_m.x() -= 0.003;
  });
  if (reproduction) {
    add("left fx -10 px", [](core::StereoRig& rig) { rig.left.fx -= 10.0; });
    add("left cx +10 px", [](core::StereoRig& rig) { rig.left.cx += 10.0; });
    add("right cy -10 px", [](core::StereoRig& rig) { rig.right.cy -= 10.0; });
  }
  return list;
}

struct Errors {
  double t_percent = 0.0, r_deg_per_100m = 0.0;
};

Errors errorsOf(const core::PoseSequence& truth, const core::PoseSequence& estimate) {
  const core::MeanError mean = core::meanError(core::sequenceErrors(truth, estimate));
  return {mean.t_err_percent(), mean.r_err_deg_per_100m()};
}

double featuresPerFrame(const core::TrackSet& tracks) {
  double sum = 0.0;
  for (const core::TrackedFrame& frame : tracks.frames) sum += static_cast<double>(frame.size());
  return sum / std::max<size_t>(1, tracks.frames.size());
}

/// The back end on the reference tracks converted to the candidate (the truth too: the
/// conversion's cost and its round-off are part of every cached run).
struct CachedRun {
  core::TrackSet tracks;
  core::OdometryResult result;
  double convert_ms = 0.0, back_end_ms = 0.0;  ///< CPU time a frame
};

CachedRun cachedRun(const core::TrackSet& reference_tracks, const core::StereoCalibration& reference,
                    const Candidate& candidate, const core::OdometryBackEndOptions& options) {
  CachedRun run;
  const double frames = static_cast<double>(std::max<size_t>(1, reference_tracks.frames.size()));
  double start = tools::processCpuMs();
  run.tracks = core::TrackConverter(reference, candidate.calibration).convert(reference_tracks);
  run.convert_ms = (tools::processCpuMs() - start) / frames;
  start = tools::processCpuMs();
  run.result = core::OdometryBackEnd(options).run(run.tracks);
  run.back_end_ms = (tools::processCpuMs() - start) / frames;
  return run;
}

void syntheticTable(int frames, std::uint64_t seed, const core::OdometryBackEndOptions& back_options) {
  core::StereoCalibration truth;
  truth.rig = core::StereoRig::kitti_2011_09_26();
  truth.rectification = core::computeRectification(truth.rig);
  core::SyntheticTrackOptions options;
  options.frames = frames;
  options.seed = seed;
  const core::SyntheticTracks drive = core::makeSyntheticTracks(truth, options);
  std::printf("## Synthetic tracks: %d frames, %.0f features a frame, noise %.1f px, %.0f %% outliers\n\n", frames,
              featuresPerFrame(drive.tracks), options.noise_px, 100.0 * options.outlier_fraction);
  std::printf("| calibration | t_err [%%] | r_err [deg/100m] | OpenCV t_err [%%] | OpenCV r_err [deg/100m] | "
              "conversion [ms/frame] | back end [ms/frame] |\n|---|---|---|---|---|---|---|\n");
  for (const Candidate& candidate : candidates(truth, false)) {
    const CachedRun run = cachedRun(drive.tracks, truth, candidate, back_options);
    const Errors ours = errorsOf(drive.truth, run.result.poses);
    const Errors opencv = errorsOf(drive.truth, tools::opencvOdometry(run.tracks));
    std::printf("| %s | %.3f | %.4f | %.3f | %.4f | %.3f | %.3f |\n", candidate.name.c_str(), ours.t_percent,
                ours.r_deg_per_100m, opencv.t_percent, opencv.r_deg_per_100m, run.convert_ms, run.back_end_ms);
  }
  std::printf("\n");
}

/// Relative difference of a cached run's error from the full run's [%].
double differencePercent(double cached, double full) {
  return full > 0.0 ? 100.0 * std::abs(cached - full) / full : 0.0;
}

/// The rows of --candidates (`text`: indices of the drive table's rows), all when empty.
std::vector<bool> selectedRows(const std::string& text, size_t rows) {
  if (text.empty()) return std::vector<bool>(rows, true);
  std::vector<bool> selected(rows, false);
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    const long row = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || row < 0 || row >= static_cast<long>(rows)) {
      throw tools::UsageError("--candidates: '" + item + "' is no row index 0.." + std::to_string(rows - 1));
    }
    selected[static_cast<size_t>(row)] = true;
  }
  return selected;
}

void driveTables(const fs::path& dir, int max_frames, const std::string& rows_text,
                 const core::OdometryFrontEndOptions& front_options, const core::OdometryBackEndOptions& back_options) {
  const core::StereoCalibration truth = core::readKittiCalibration((dir / "true_calib_cam_to_cam.txt").string()).stereo;
  core::PoseSequence ground_truth = core::readPoseFile((dir / "poses.txt").string());
  std::vector<tools::ImagePairPaths> files = tools::numberedFramePairs((dir / "image_00" / "data").string(),
                                                                       (dir / "image_01" / "data").string());
  if (max_frames > 0 && static_cast<int>(files.size()) > max_frames) files.resize(static_cast<size_t>(max_frames));
  ground_truth.resize(std::min(ground_truth.size(), files.size()));
  if (ground_truth.size() != files.size()) {
    throw core::IoError((dir / "poses.txt").string() + ": fewer poses than frames");
  }
  const auto track = [&](const core::StereoCalibration& calibration, tools::SequenceTiming* timing) {
    tools::StereoFrameSource source(files);
    const core::StereoRectifier rectifier(calibration);
    return tools::trackSequence(source, &rectifier, calibration.rectification, front_options, true, timing);
  };
  tools::SequenceTiming timing;
  const core::TrackSet reference = track(truth, &timing);
  const double frames = static_cast<double>(files.size());
  std::printf("## Drive %s: %zu frames, %.0f features a frame\n\n", dir.string().c_str(), files.size(),
              featuresPerFrame(reference));
  std::printf("front end (rectification + features): %.2f ms a frame CPU, %.2f ms wall; reading images %.2f ms\n",
              timing.front_end_cpu_ms / frames, timing.front_end_ms / frames, timing.read_ms / frames);
  std::printf("of which CPU a frame: rectification %.2f ms, tracking (pyramid + KLT) %.2f ms, new corners %.2f ms, "
              "stereo matching %.2f ms\n\n",
              timing.rectification_cpu_ms / frames, timing.stages.tracking_ms / frames,
              timing.stages.detection_ms / frames, timing.stages.matching_ms / frames);
  std::printf("| calibration | full t_err [%%] | full r_err [deg/100m] | cached t_err [%%] | cached r_err "
              "[deg/100m] | t diff [%%] | r diff [%%] | OpenCV t_err [%%] | OpenCV r_err [deg/100m] | conversion + "
              "back end [ms/frame] |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  const std::vector<Candidate> list = candidates(truth, true);
  const std::vector<bool> rows = selectedRows(rows_text, list.size());
  for (size_t row = 0; row < list.size(); ++row) {
    if (!rows[row]) continue;
    const Candidate& candidate = list[row];
    const CachedRun cached = cachedRun(reference, truth, candidate, back_options);
    tools::SequenceTiming full_timing;
    const core::TrackSet full_tracks =
        candidate.name == "true" ? reference : track(candidate.calibration, &full_timing);
    const Errors full = errorsOf(ground_truth, core::OdometryBackEnd(back_options).run(full_tracks).poses);
    const Errors fast = errorsOf(ground_truth, cached.result.poses);
    const Errors opencv = errorsOf(ground_truth, tools::opencvOdometry(cached.tracks));
    std::printf("| %s | %.3f | %.4f | %.3f | %.4f | %.1f | %.1f | %.3f | %.4f | %.3f |\n", candidate.name.c_str(),
                full.t_percent, full.r_deg_per_100m, fast.t_percent, fast.r_deg_per_100m,
                differencePercent(fast.t_percent, full.t_percent),
                differencePercent(fast.r_deg_per_100m, full.r_deg_per_100m), opencv.t_percent, opencv.r_deg_per_100m,
                cached.convert_ms + cached.back_end_ms);
    std::fflush(stdout);
  }
  std::printf("\n");
}

int run(const tools::CommandLine& args) {
  cv::setNumThreads(1);
  core::OdometryFrontEndOptions front_options;
  core::OdometryBackEndOptions back_options;
  args.apply(&front_options);
  args.apply(&back_options);
  syntheticTable(args.integer("frames", 500, 20), static_cast<std::uint64_t>(args.integer("seed", 1, 0)), back_options);
  std::fflush(stdout);
  if (args.has("drive")) {
    driveTables(args.value("drive"), args.integer("drive-frames", 0, 2), args.valueOr("candidates", ""),
                front_options, back_options);
  }
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
