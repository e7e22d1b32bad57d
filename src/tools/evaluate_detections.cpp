/// evaluate_detections GROUND_TRUTH.yaml LEFT.json [RIGHT.json]
///
/// Compares detect_boards' JSON for the left (and right) image of a synthetic scene
/// (synth_scene) with the scene's exact ground truth and prints, per camera, boards
/// found / present, partial boards (a consistent part of a missed board), false
/// boards, boards in the wrong corner order and the corner errors of the found boards;
/// then one line per missed, partial, false or reordered board.
#include <cstdio>
#include <string>
#include <vector>

#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("evaluate_detections GROUND_TRUTH.yaml LEFT.json [RIGHT.json]",
                         "Compares detect_boards --json output for the left (and right) image of a synth_scene scene\n"
                         "with its ground truth: boards found, partial, false, reordered; corner errors [px].");
  usage.positionals(2, 3);
  return usage;
}

void printCamera(const char* name, const core::GroundTruth& truth, core::CameraId camera, const core::ImageDetections& d) {
  const std::vector<core::Board> present = core::trueBoardsInImage(truth, camera);
  std::vector<int> scene_index;  // of each present board
  for (const core::Board& b : present) scene_index.push_back(b.id);
  const int partial = static_cast<int>(truth.scene.boards.size() - present.size());
  const core::DetectionEvaluation e = core::evaluateDetections(present, d.boards);
  int reordered = 0;
  for (const core::BoardMatch& m : e.matches) reordered += m.same_order ? 0 : 1;
  std::printf("%-6s %6zu/%-6zu %7zu %5zu %7d %7zu %8.4f %8.4f %8.4f %7.1f\n", name, e.matches.size(),
              present.size(), e.partial.size(), e.false_boards.size(), reordered, e.corners.count, e.corners.rms_px,
              e.corners.p95_px, e.corners.max_px, d.detect_ms);
  if (partial > 0) std::printf("  %s: %d true boards partly outside the image, not counted\n", name, partial);
  for (int t : e.missed) {
    const core::Board& b = present[t];
    const cv::Point2d c = b.centroid();
    std::printf("  %s: missed true board %d (%dx%d, %.1f px squares) at (%.0f, %.0f)\n", name, scene_index[t], b.rows,
                b.cols, core::meanSquareSizePx(truth.scene.rig, truth.scene.boards[scene_index[t]], camera), c.x, c.y);
  }
  for (const core::BoardMatch& m : e.partial) {
    const core::Board& b = d.boards[m.detected_index];
    std::printf("  %s: board %d (%dx%d) is part of true board %d%s, corner RMS %.4f px\n", name, b.id, b.rows, b.cols,
                scene_index[m.truth_index], m.same_order ? "" : " in another corner order",
                core::errorStats(m.corner_errors_px).rms_px);
  }
  for (int f : e.false_boards) {
    const core::Board& b = d.boards[f];
    const cv::Point2d c = b.centroid();
    std::printf("  %s: false board %d (%dx%d) at (%.0f, %.0f)\n", name, b.id, b.rows, b.cols, c.x, c.y);
  }
  for (const core::BoardMatch& m : e.matches) {
    if (m.same_order) continue;
    const core::Board& b = d.boards[m.detected_index];
    std::printf("  %s: board %d (%dx%d) matches true board %d only in another corner order\n", name, b.id, b.rows,
                b.cols, scene_index[m.truth_index]);
  }
}

int run(const tools::CommandLine& args) {
  const std::vector<std::string>& files = args.positionals();
  const core::GroundTruth truth = core::readGroundTruth(files[0]);
  std::vector<core::ImageDetections> detections;
  for (size_t i = 1; i < files.size(); ++i) detections.push_back(core::readDetectionsJson(files[i]));
  std::printf("detections vs ground truth %s (errors: distance to the exact corner [px])\n", files[0].c_str());
  std::printf("%-6s %13s %7s %5s %7s %7s %8s %8s %8s %7s\n", "camera", "found/present", "partial", "false",
              "reorder", "corners", "RMS", "p95", "max", "ms");
  for (size_t i = 0; i < detections.size(); ++i)
    printCamera(core::cameraName(core::kStereoCameras[i]), truth, core::kStereoCameras[i], detections[i]);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
