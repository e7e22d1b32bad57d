// refine_calibration: the grid search of the left camera's fx, cx, cy and the baseline
// against odometry error (issue 11, the paper's refinement): each candidate holds the
// four at grid values around the one-shot solution (or --start), re-solves the rest of
// the rig and runs the odometry on every training drive (the cached-track back end, or
// --odometry-command: an external program on images rectified with the candidate).
// Candidates are cached in --cache (resumable), evaluated by threads or a Slurm job array.
// docs/refinement.md. No ROS master needed.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_output_options_schema.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/refinement/command_odometry_options_schema.h"
#include "oneshot_calib/refinement/grid_inputs.h"
#include "oneshot_calib/refinement/grid_search_options_schema.h"
#include "oneshot_calib/refinement/grid_search_report.h"
#include "oneshot_calib/refinement/grid_slice.h"
#include "oneshot_calib/refinement/slurm_options_schema.h"
#include "oneshot_calib/refinement/stage_worker.h"
#include "support/calibration_input.h"
#include "support/command_line.h"
#include "support/drive_track_cache.h"
#include "support/heat_map.h"
#include "support/image_sources.h"
#include "support/progress_bar.h"
#include "support/refinement_drives.h"
#include "support/stage_execution.h"

using namespace oneshot_calib;
namespace fs = std::filesystem;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "refine_calibration (--left L.png --right R.png | --kitti-raw CALIB_DRIVE | --bag BAG --left-topic T "
      "--right-topic T | --detections LEFT.json,RIGHT.json) (--square M | --boards FILE.yaml) (--drive DIR [--drive "
      "DIR ...] | --kitti-raw-root DIR --sequences 00,05 --gt-poses DIR) [--start CALIB] [--search "
      "coarse-to-fine|full|coordinate] [--range-px 10] [--step-px 1] [--baseline-range-mm 10] [--baseline-step-mm 1] "
      "[--odometry builtin | --odometry-command 'TEMPLATE'] [--executor local|slurm] [--jobs N] [--cache DIR] --out DIR",
      "Grid search of the left camera's fx, cx, cy and the baseline against the odometry error on training\n"
      "drives with ground truth: each candidate holds the four fixed, re-solves the rest of the rig from the\n"
      "one-shot input and runs the cached-track stereo odometry (or --odometry-command). Writes DIR/summary.yaml,\n"
      "DIR/candidates.csv, "
      "DIR/heatmap_fx_cx.png, DIR/heatmap_cx_cy.png, the refined calibration in DIR/refined/ and\n"
      "DIR/refined_calib.txt (KITTI odometry P0/P1); prints start against refined per drive.");
  tools::addCalibrationInputOptions(usage);
  tools::addRefinementDriveOptions(usage)
      .option("start", "CALIB",
              "centre the grid on this calibration's left fx, cx, cy and baseline (KITTI calib_cam_to_cam.txt or "
              "left.yaml,right.yaml) instead of the one-shot solution's; the tracks are made under the one-shot")
      .option("odometry", "builtin", "the odometry scoring each candidate: the cached-track back end", "builtin")
      .option("odometry-command", "TEMPLATE",
              "instead of --odometry builtin: an external odometry program run by /bin/sh per candidate and drive, "
              "placeholders {calib_txt} {calib_dir} {left_dir} {right_dir} {sequence} {poses_out} (required)")
      .option("out", "DIR", "output folder, created if missing (required)")
      .option("executor", "local|slurm", "threads of this machine, or one Slurm job array per batch", "local")
      .option("jobs", "N", "threads of --executor local", "1")
      .option("cache", "DIR", "candidate and front-end cache (shared by every node for slurm)", "DIR/cache")
      .alias("square", "square_m", "M")
      .alias("range-px", "range_px", "PX")
      .alias("step-px", "step_px", "PX")
      .alias("baseline-range-mm", "baseline_range_mm", "MM")
      .alias("baseline-step-mm", "baseline_step_mm", "MM")
      .options("grid search options", core::GridSearchOptions())
      .options("calibration options", core::CalibrationOptions())
      .options("output options", core::CalibrationOutputOptions())
      .options("odometry front end options", core::OdometryFrontEndOptions())
      .options("odometry back end options", core::OdometryBackEndOptions())
      .options("odometry command options (--odometry-command)", core::CommandOdometryOptions())
      .options("Slurm options (--executor slurm)", core::SlurmOptions());
  return usage;
}

/// The reference calibration written as a KITTI file in CACHE/references/ and read back,
/// so that the driver, the track headers and every worker use the same numbers.
std::string storedReference(const core::StereoCalibration& calibration, const std::string& cache) {
  const fs::path dir = fs::path(cache) / "references";
  const std::string temporary = (dir / ("tmp." + std::to_string(getpid()) + ".txt")).string();
  tools::makeDirectories(dir.string());
  core::KittiCalibration kitti;
  kitti.calib_time = "01-Jan-2000 00:00:00";
  kitti.stereo = calibration;
  core::writeKittiCalibration(temporary, kitti);
  const std::string text = core::readTextFile(temporary);
  std::error_code error;
  fs::remove(temporary, error);
  const std::string path = (dir / (core::contentHash(text) + ".txt")).string();
  if (!fs::exists(path)) core::writeTextFile(path, text);
  return path;
}

/// The heat map of the objective over the slice (gridSlice) of parameters x and y
/// (indices into gridParameterNames: fx0, cx0, cy0) through the best: every finest-grid
/// cell, the start framed white, the best red.
cv::Mat sliceHeatMap(const core::GridSearchOutcome& outcome, const core::GridSearchOptions& options, int x, int y,
                     core::SearchObjective objective) {
  const core::GridSlice slice = core::gridSlice(outcome, core::gridSteps(options), x, y, objective);
  std::vector<tools::HeatCell> cells;
  for (const core::GridSliceCell& c : slice.cells)
    cells.push_back({c.steps[0] * slice.steps[0], c.steps[1] * slice.steps[1], c.evaluated ? c.value : NAN,
                     c.evaluated && !c.exact});
  const char* names[] = {"left fx", "left cx", "left cy", "baseline"};
  const std::string objective_name = objective == core::SearchObjective::r_err ? "r_err" : "t_err";
  tools::HeatMapLabels labels;
  labels.plot = {objective_name + " over (" + names[x] + ", " + names[y] + "), the other two at the best's",
                 std::string(names[x]) + " - start [px] (absolute below)",
                 std::string(names[y]) + " - start [px] (absolute)"};
  labels.value_label = objective == core::SearchObjective::r_err ? "r_err [deg/100m]" : "t_err [%]";
  labels.origin = {slice.centre[0], slice.centre[1]};
  labels.legend = {"red: the refined best; white frame: the start; grey: not evaluated (or failed)",
                   "white dot: a coarser level's candidate, its other two values not the best's (the nearest evaluated)"};
  const std::vector<tools::HeatMark> marks = {
      {0.0, 0.0, cv::Scalar(255, 255, 255)},
      {slice.best_steps[0] * slice.steps[0], slice.best_steps[1] * slice.steps[1], cv::Scalar(0, 0, 255)}};
  return tools::drawHeatMap(cells, labels, {1000, 800}, marks);
}

void printTable(const core::CandidateResult& start, const core::CandidateResult& refined,
                const std::vector<std::string>& drives) {
  std::printf("\n| drive | start t_err [%%] | start r_err [deg/100m] | refined t_err [%%] | refined r_err "
              "[deg/100m] |\n|---|---|---|---|---|\n");
  for (const std::string& d : drives)
    std::printf("| %s | %.3f | %.4f | %.3f | %.4f |\n", d.c_str(), start.value("t_err_pct." + d),
                start.value("r_err_deg_per_100m." + d), refined.value("t_err_pct." + d),
                refined.value("r_err_deg_per_100m." + d));
  std::printf("| pooled | %.3f | %.4f | %.3f | %.4f |\n\n", start.value("t_err_pct"),
              start.value("r_err_deg_per_100m"), refined.value("t_err_pct"), refined.value("r_err_deg_per_100m"));
  std::printf("| | fx [px] | cx [px] | cy [px] | baseline [m] | RMS [px] |\n|---|---|---|---|---|---|\n");
  for (const auto* r : {&start, &refined})
    std::printf("| %s | %.4f | %.4f | %.4f | %.6f | %.5f |\n", r == &start ? "start" : "refined", r->value("fx0"),
                r->value("cx0"), r->value("cy0"), r->value("baseline_m"), r->value("rms_total_px"));
  std::printf("reprojection RMS change: %+.2f %%\n",
              100.0 * (refined.value("rms_total_px") / start.value("rms_total_px") - 1.0));
}

int run(const tools::CommandLine& args) {
  const auto started = std::chrono::steady_clock::now();
  const std::string out = args.value("out");
  const std::string executor = args.choice("executor", {"local", "slurm"}, "local");
  args.choice("odometry", {"builtin"}, "builtin");
  const std::string cache_dir = fs::absolute(args.valueOr("cache", (fs::path(out) / "cache").string())).string();
  core::GridInputs inputs;
  const bool command = args.has("odometry-command");
  if (command) {
    if (args.has("odometry")) throw tools::UsageError("give --odometry builtin or --odometry-command, not both");
    inputs.odometry_command = args.value("odometry-command");
    try {
      core::OdometryCommand{inputs.odometry_command};
    } catch (const core::InvalidInputError& e) {
      throw tools::UsageError(std::string("--odometry-command: ") + e.what());
    }
    args.apply(&inputs.command_options);
    inputs.work_dir = (fs::path(cache_dir) / "odometry").string();
  }
  core::CalibrationProblem problem;
  core::CalibrationOutputOptions output_options;
  core::GridSearchOptions search_options;
  core::OdometryFrontEndOptions front_end;
  args.apply(&problem.options);
  args.apply(&output_options);
  args.apply(&search_options);
  args.apply(&front_end);
  args.apply(&inputs.back_end);
  const core::GridSearch search = [&] {
    try {
      return core::GridSearch(search_options);
    } catch (const core::InvalidInputError& e) {
      throw tools::UsageError(e.what());
    }
  }();
  const std::vector<tools::DriveSource> drives = tools::readRefinementDrives(args);
  problem.boards = tools::readBoardCatalogueOption(args);
  problem.frames = tools::readCalibrationFrames(args, &problem.stereo);
  if (!problem.stereo) throw tools::UsageError("the grid search needs both cameras");
  std::printf("%s", tools::boardCountLine(problem.frames, problem.stereo).c_str());

  // The tracks' reference: the one-shot calibration (the builtin odometry);
  // the grid's centre: --start's values, or the one-shot's.
  core::StereoCalibration reference;
  reference.rig = core::StereoCalibrator().calibrate(problem).rig;
  reference.rectification =
      core::computeRectification(reference.rig, {output_options.size_rect_px, output_options.alpha});
  const core::StereoRig centre_rig =
      args.has("start") ? core::readStereoCalibration(args.value("start")).rig : reference.rig;
  inputs.reference_path = storedReference(reference, cache_dir);
  reference = core::readKittiCalibration(inputs.reference_path).stereo;
  const std::string reference_text = core::readTextFile(inputs.reference_path);
  std::vector<std::string> drive_names;
  for (const tools::DriveSource& drive : drives) {
    // An odometry command reads the raw images (rectified per candidate): no front end.
    core::GridDriveFiles files{drive.name, "", drive.ground_truth_path, {}};
    if (command) {
      for (const tools::ImagePairPaths& frame : drive.frames) {
        files.images.left.push_back(fs::absolute(frame.left).string());
        files.images.right.push_back(fs::absolute(frame.right).string());
      }
    } else {
      files.tracks_path = tools::cachedDriveTracks(drive, reference, reference_text, front_end, cache_dir);
    }
    inputs.drives.push_back(files);
    drive_names.push_back(drive.name);
  }
  inputs.problem = problem;

  core::CandidateStage stage;
  stage.worker = core::kGridWorker;
  tools::stageInputs(cache_dir, [&](const std::string& dir) { return core::writeGridInputs(dir, inputs); }, &stage);
  const auto evaluator = core::loadGridEvaluator(stage.inputs_dir);
  const core::CandidateCache cache(cache_dir, stage.inputs_hash);
  const auto run_executor = tools::makeExecutor(
      args, executor, [evaluator](const core::Candidate& candidate) { return evaluator->evaluate(candidate); });
  const std::array<double, 4> centre = {centre_rig.left.fx, centre_rig.left.cx, centre_rig.left.cy,
                                        centre_rig.t_right_left_m.norm()};
  std::printf("centre: fx %.4f, cx %.4f, cy %.4f px, baseline %.6f m; inputs %s\n", centre[0], centre[1], centre[2],
              centre[3], stage.inputs_hash.c_str());
  // Candidates whose result this run found in the cache (e.g. of an interrupted run).
  std::set<std::string> seen;
  int from_cache = 0;
  const core::GridSearchOutcome outcome =
      search.run(centre, [&](const std::string& name, const std::vector<core::Candidate>& candidates) {
        core::CandidateStage batch = stage;
        batch.name = "grid_" + name;
        batch.candidates = candidates;
        for (const core::Candidate& candidate : candidates)
          if (seen.insert(candidate.text()).second && cache.find(candidate)) ++from_cache;
        std::printf("batch %s: %zu candidates\n", name.c_str(), candidates.size());
        std::fflush(stdout);
        return run_executor->run(batch, cache, tools::printProgress);
      });

  tools::makeDirectories(out);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const int evaluated = static_cast<int>(outcome.evaluated.size());
  core::writeTextFile((fs::path(out) / "summary.yaml").string(),
                      core::gridSummaryYaml(outcome.start, outcome.best, evaluated, wall_s) +
                          "candidates_from_cache: " + std::to_string(from_cache) +
                          "\ncandidates_computed: " + std::to_string(evaluated - from_cache) + "\n");
  core::writeTextFile((fs::path(out) / "candidates.csv").string(),
                      core::gridCandidatesCsv(outcome.evaluated, drive_names));
  tools::writeImageFile((fs::path(out) / "heatmap_fx_cx.png").string(),
                        sliceHeatMap(outcome, search_options, 0, 1, search_options.intrinsics_objective));
  tools::writeImageFile((fs::path(out) / "heatmap_cx_cy.png").string(),
                        sliceHeatMap(outcome, search_options, 1, 2, search_options.intrinsics_objective));
  const core::CalibrationResult refined = evaluator->solve(outcome.best.candidate);
  const core::PublishedCalibration published =
      core::writeCalibrationOutputs((fs::path(out) / "refined").string(), refined, output_options);
  core::writeKittiOdometryCalibration((fs::path(out) / "refined_calib.txt").string(),
                                      evaluator->rectified(refined.rig).rectification);
  printTable(outcome.start, outcome.best, drive_names);
  std::printf("%d candidates in %zu batches, %.1f s; cache %s: %d evaluations recorded for inputs %s\n", evaluated,
              outcome.batches.size(), wall_s, cache.dir().c_str(), cache.evaluationCount(),
              stage.inputs_hash.c_str());
  for (const std::string& path : published.paths) std::printf("wrote %s\n", path.c_str());
  std::printf("wrote %s/summary.yaml, candidates.csv, heatmap_fx_cx.png, heatmap_cx_cy.png, refined_calib.txt\n",
              out.c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
