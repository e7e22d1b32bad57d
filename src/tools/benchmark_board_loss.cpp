/// Where the detector loses foreshortened boards (issue 8 item 4): rendered KITTI-like
/// scenes with strongly yawed boards, every true board's completeness by the square
/// size along its short axis, and for each board not found complete the stage its
/// corners are lost in: no corner candidate near the true corner (stages 2-4: edge
/// pixels, segments, junctions), the candidate dropped by the refiner (stage 6), two
/// true neighbours both kept but not linked (stage 4's links), or everything present
/// and linked but the grid cut down (stage 5).
///
/// benchmark_board_loss [--seeds N] [--first-seed N] [--conditions LIST] [--max-yaw DEG] [--min-square PX]
///                      [--NAME VALUE: detector options]
/// Prints (Markdown) the completeness per condition and short-axis square size, the
/// corner RMS of the complete boards per size, the losing stage of the incomplete boards, and the list of them, and
/// the list of the complete boards of 4-7 px short sides with their corner errors (to compare two detectors), and with
/// complete_grids the errors of the corners grid completion adds (those the detector without it does not return). Figures:
/// docs/benchmarks.md ("Foreshortened boards").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/corner_graph.h"
#include "oneshot_calib/detection/corner_refiner.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/detection/edge_pixels.h"
#include "oneshot_calib/detection/edge_segments.h"
#include "oneshot_calib/detection/image_gradients.h"
#include "oneshot_calib/evaluation/detection_evaluation.h"
#include "support/command_line.h"
#include "support/synthetic_frames.h"

using namespace oneshot_calib;

namespace {

/// A candidate stands for a true corner when it lies this close [px].
constexpr double kNearPx = 1.5;
/// Short-axis square sizes binned [px]: [4, 5), [5, 6), [6, 7), [7, inf); below 4 apart.
const std::vector<double> kBinEdges = {4.0, 5.0, 6.0, 7.0};

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "benchmark_board_loss [--seeds N] [--first-seed N] [--conditions LIST] [--max-yaw DEG] [--min-square PX]",
      "Completeness of strongly foreshortened boards on rendered scenes and the detector stage their\n"
      "corners are lost in (docs/benchmarks.md).");
  usage.option("seeds", "N", "number of scenes", "5")
      .option("first-seed", "N", "seed of the first scene", "1")
      .option("conditions", "LIST", "comma-separated subset of nominal,blurred,overexposed,rolled,blur1 (blur 1.0 px)",
              "nominal,overexposed,blurred")
      .option("max-yaw", "DEG", "largest |yaw| of a board (scene_layout's max_yaw_deg)", "60")
      .option("min-square", "PX", "smallest mean square of a board (scene_layout's min_square_px)", "4")
      .options("detector options", core::DetectorOptions());
  return usage;
}

/// Mean distance between neighbouring corners along the grid's columns and rows [px]:
/// (short, long).
std::pair<double, double> squareSizesPx(const core::Board& b) {
  double along_cols = 0.0, along_rows = 0.0;
  for (int r = 0; r < b.rows; ++r)
    for (int c = 0; c + 1 < b.cols; ++c) along_cols += cv::norm(b.corner(r, c + 1) - b.corner(r, c));
  for (int r = 0; r + 1 < b.rows; ++r)
    for (int c = 0; c < b.cols; ++c) along_rows += cv::norm(b.corner(r + 1, c) - b.corner(r, c));
  along_cols /= b.rows * (b.cols - 1);
  along_rows /= (b.rows - 1) * b.cols;
  return {std::min(along_cols, along_rows), std::max(along_cols, along_rows)};
}

/// The detector's stages 2-6 on one image: candidates, which the refiner dropped, links.
struct StageOutput {
  std::vector<core::EdgeSegment> segments;
  std::vector<core::CornerCandidate> candidates;
  std::vector<bool> dropped;
};

StageOutput runStages(const cv::Mat& image, const core::DetectorOptions& options) {
  const core::ImageGradients gradients = core::computeImageGradients(image, options.gaussian_sigma_px);
  const core::EdgePixels edges = core::extractEdgePixels(gradients, options.min_gradient);
  StageOutput out;
  out.segments = core::groupEdgeSegments(edges, options.min_segment_length_px);
  out.candidates = core::findCornerCandidates(out.segments, options);
  const core::CornerRefiner refiner(gradients, edges, out.segments, options);
  out.dropped.resize(out.candidates.size());
  for (size_t i = 0; i < out.candidates.size(); ++i) {
    core::RefinedCorner refined;
    out.dropped[i] = !refiner.refine(out.candidates[i], &refined);
  }
  core::linkCornerCandidates(&out.candidates, out.dropped, out.segments.size());
  return out;
}

/// How an incomplete board's corners fared in the stages.
struct BoardLoss {
  int no_candidate = 0;  ///< true corners without a candidate within kNearPx
  /// Of those, the corners lacking a segment end of some kind (H or V, ending or
  /// starting) within half the short square: lost in stages 2-3, not at the junctions.
  int no_segments = 0;
  int dropped = 0;       ///< candidates the refiner dropped
  int unlinked = 0;      ///< neighbouring true corners, both kept, not linked
  std::string stage() const {
    if (no_candidate > 0) return "candidates";
    if (dropped > 0) return "refiner";
    if (unlinked > 0) return "links";
    return "assembly";
  }
};

/// Whether segments end and start near the corner in both directions, H and V.
bool hasFourSegmentEnds(const cv::Point2d& corner, double radius_px, const std::vector<core::EdgeSegment>& segments) {
  bool found[2][2] = {{false, false}, {false, false}};  // [horizontal][starts here]
  for (const core::EdgeSegment& s : segments) {
    const int h = core::isHorizontal(s.edge_class) ? 1 : 0;
    found[h][1] = found[h][1] || cv::norm(s.start_px - corner) <= radius_px;
    found[h][0] = found[h][0] || cv::norm(s.end_px - corner) <= radius_px;
  }
  return found[0][0] && found[0][1] && found[1][0] && found[1][1];
}

bool linked(const core::CornerCandidate& a, int ia, const core::CornerCandidate& b, int ib) {
  return a.right_neighbour == ib || a.down_neighbour == ib || b.right_neighbour == ia || b.down_neighbour == ia;
}

BoardLoss analyseLoss(const core::Board& truth, double short_px, const StageOutput& stages) {
  BoardLoss loss;
  std::vector<int> at(truth.corners_px.size(), -1);  // kept candidate per true corner
  for (size_t k = 0; k < truth.corners_px.size(); ++k) {
    double best = kNearPx;
    for (size_t i = 0; i < stages.candidates.size(); ++i) {
      const double d = cv::norm(stages.candidates[i].position_px - truth.corners_px[k]);
      if (d < best) {
        best = d;
        at[k] = static_cast<int>(i);
      }
    }
    if (at[k] < 0) {
      ++loss.no_candidate;
      loss.no_segments += !hasFourSegmentEnds(truth.corners_px[k], 0.5 * short_px, stages.segments);
    } else if (stages.dropped[at[k]]) {
      ++loss.dropped;
      at[k] = -1;
    }
  }
  for (int r = 0; r < truth.rows; ++r) {
    for (int c = 0; c < truth.cols; ++c) {
      const int i = at[r * truth.cols + c];
      if (i < 0) continue;
      for (const int k : {c + 1 < truth.cols ? r * truth.cols + c + 1 : -1,
                          r + 1 < truth.rows ? (r + 1) * truth.cols + c : -1}) {
        if (k < 0 || at[k] < 0) continue;
        loss.unlinked += !linked(stages.candidates[i], i, stages.candidates[at[k]], at[k]);
      }
    }
  }
  return loss;
}

int binOf(double short_px) {
  int bin = -1;
  for (size_t b = 0; b < kBinEdges.size(); ++b)
    if (short_px >= kBinEdges[b]) bin = static_cast<int>(b);
  return bin;
}

std::string binName(int bin) {
  if (bin < 0) return "< 4 px";
  if (bin + 1 == static_cast<int>(kBinEdges.size())) return ">= 7 px";
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f-%.0f px", kBinEdges[bin], kBinEdges[bin + 1]);
  return text;
}

struct ConditionTally {
  std::map<int, std::pair<int, int>> complete_present;  ///< per bin
  std::map<int, std::vector<double>> corner_errors_px;  ///< per bin, the complete boards' corners
  std::map<std::string, int> stage_boards;              ///< incomplete boards (>= 4 px) by losing stage
  BoardLoss corners;                                    ///< corner counts summed over them
  int false_boards = 0;
  std::vector<std::string> incomplete;
  std::vector<std::string> complete_small;  ///< complete boards of 4-7 px short sides, with their errors
  /// Corners of complete boards (short side >= 4 px) that the detector without grid
  /// completion does not return at all: added by it (or moved by grid consistency beside
  /// an added one); their errors [px].
  std::vector<double> completion_errors_px;
};

/// Whether `p` is, to 1e-9 px, a corner of one of `boards`.
bool amongCorners(const cv::Point2d& p, const std::vector<core::Board>& boards) {
  for (const core::Board& b : boards)
    for (const cv::Point2d& q : b.corners_px)
      if (std::fabs(p.x - q.x) < 1e-9 && std::fabs(p.y - q.y) < 1e-9) return true;
  return false;
}

int run(const tools::CommandLine& args) {
  const int seeds = args.integer("seeds", 5, 1);
  const int first_seed = args.integer("first-seed", 1, 0);
  const std::vector<tools::ImagingCondition> conditions =
      tools::imagingConditions(args.has("conditions") ? args.value("conditions") : "nominal,overexposed,blurred");
  core::LayoutOptions layout;
  layout.max_yaw_deg = args.has("max-yaw") ? args.number("max-yaw", 60.0) : 60.0;
  layout.min_square_px = args.has("min-square") ? args.number("min-square", 4.0) : 4.0;
  if (!(layout.max_yaw_deg >= 0.0 && layout.max_yaw_deg < 90.0) || !(layout.min_square_px > 0.0))
    throw tools::UsageError("--max-yaw must be in [0, 90), --min-square positive");
  core::DetectorOptions options;
  args.apply(&options);
  const core::BoardDetector detector(options);
  core::DetectorOptions without_completion = options;
  without_completion.complete_grids = false;
  const core::BoardDetector baseline(without_completion);
  std::map<std::string, ConditionTally> tallies;
  for (const tools::ImagingCondition& condition : conditions) {
    ConditionTally& tally = tallies[condition.name];
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      std::vector<tools::SyntheticFrame> frames;
      try {
        frames = tools::renderStereoFrames(condition, seed, layout);
      } catch (const core::InvalidInputError& e) {
        std::printf("seed %d: no layout: %s\n", seed, e.what());
        continue;
      }
      for (const tools::SyntheticFrame& frame : frames) {
        const std::vector<core::Board> detected = detector.detect(frame.image);
        const core::DetectionEvaluation evaluation = core::evaluateDetections(frame.truth, detected);
        tally.false_boards += static_cast<int>(evaluation.false_boards.size());
        const StageOutput stages = runStages(frame.image, options);
        const std::vector<core::Board> detected_before =
            options.complete_grids ? baseline.detect(frame.image) : std::vector<core::Board>();
        for (size_t t = 0; t < frame.truth.size(); ++t) {
          const core::Board& truth = frame.truth[t];
          const auto [short_px, long_px] = squareSizesPx(truth);
          const int bin = binOf(short_px);
          const auto match = std::find_if(evaluation.matches.begin(), evaluation.matches.end(),
                                          [&](const core::BoardMatch& m) { return m.truth_index == static_cast<int>(t); });
          const bool complete = match != evaluation.matches.end();
          if (complete)
            tally.corner_errors_px[bin].insert(tally.corner_errors_px[bin].end(), match->corner_errors_px.begin(),
                                               match->corner_errors_px.end());
          if (complete && bin >= 0 && options.complete_grids)
            for (size_t k = 0; k < match->detected_corners.size(); ++k)
              if (!amongCorners(detected[match->detected_index].corners_px[match->detected_corners[k]], detected_before))
                tally.completion_errors_px.push_back(match->corner_errors_px[k]);
          if (complete && bin >= 0 && bin + 1 < static_cast<int>(kBinEdges.size())) {
            const core::ErrorStats stats = core::errorStats(match->corner_errors_px);
            char line[160];
            std::snprintf(line, sizeof(line), "%d/%s: %dx%d, squares %.1f x %.1f px, u %.0f: RMS %.4f px, max %.4f px", seed,
                          frame.camera == core::CameraId::kLeft ? "L" : "R", truth.rows, truth.cols, short_px, long_px,
                          truth.centroid().x, stats.rms_px, stats.max_px);
            tally.complete_small.push_back(line);
          }
          std::pair<int, int>& counts = tally.complete_present[bin];
          counts.first += complete;
          ++counts.second;
          if (complete || bin < 0) continue;
          const BoardLoss loss = analyseLoss(truth, short_px, stages);
          ++tally.stage_boards[loss.stage()];
          tally.corners.no_candidate += loss.no_candidate;
          tally.corners.no_segments += loss.no_segments;
          tally.corners.dropped += loss.dropped;
          tally.corners.unlinked += loss.unlinked;
          std::string parts;
          for (const core::BoardMatch& m : evaluation.partial)
            if (m.truth_index == static_cast<int>(t))
              parts += (parts.empty() ? "" : " ") + std::to_string(detected[m.detected_index].rows) + "x" +
                       std::to_string(detected[m.detected_index].cols);
          char line[256];
          std::snprintf(line, sizeof(line), "%d/%s: %dx%d, squares %.1f x %.1f px, u %.0f: %d no candidate (%d lacking a "
                        "segment), %d dropped, %d unlinked; found as: %s",
                        seed, frame.camera == core::CameraId::kLeft ? "L" : "R", truth.rows, truth.cols, short_px,
                        long_px, truth.centroid().x, loss.no_candidate, loss.no_segments, loss.dropped, loss.unlinked,
                        parts.empty() ? "-" : parts.c_str());
          tally.incomplete.push_back(line);
        }
      }
    }
  }
  std::printf("Rendered KITTI-like scenes, seeds %d-%d, boards yawed up to %.0f deg, mean squares >= %.1f px; "
              "a board is complete when found with its full grid.\n\n| condition |",
              first_seed, first_seed + seeds - 1, layout.max_yaw_deg, layout.min_square_px);
  for (int bin = -1; bin < static_cast<int>(kBinEdges.size()); ++bin) std::printf(" short side %s |", binName(bin).c_str());
  std::printf(" false boards |\n|---|");
  for (size_t i = 0; i <= kBinEdges.size() + 1; ++i) std::printf("---|");
  std::printf("\n");
  for (const tools::ImagingCondition& condition : conditions) {
    ConditionTally& tally = tallies[condition.name];
    std::printf("| %s |", condition.name.c_str());
    for (int bin = -1; bin < static_cast<int>(kBinEdges.size()); ++bin)
      std::printf(" %d / %d |", tally.complete_present[bin].first, tally.complete_present[bin].second);
    std::printf(" %d |\n", tally.false_boards);
  }
  std::printf("\nCorner RMS of the complete boards [px] (corners):\n\n| condition |");
  for (int bin = -1; bin < static_cast<int>(kBinEdges.size()); ++bin) std::printf(" short side %s |", binName(bin).c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i <= kBinEdges.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const tools::ImagingCondition& condition : conditions) {
    ConditionTally& tally = tallies[condition.name];
    std::printf("| %s |", condition.name.c_str());
    for (int bin = -1; bin < static_cast<int>(kBinEdges.size()); ++bin) {
      const core::ErrorStats stats = core::errorStats(tally.corner_errors_px[bin]);
      if (stats.count == 0) std::printf(" - |");
      else std::printf(" %.4f (%zu) |", stats.rms_px, stats.count);
    }
    std::printf("\n");
  }
  std::printf("\nIncomplete boards (short side >= 4 px) by the first stage that loses corners, and lost corners:\n\n"
              "| condition | candidates | refiner | links | assembly | corners without candidate (of them lacking a "
              "segment end) | dropped by the refiner | unlinked neighbour pairs |\n|---|---|---|---|---|---|---|---|\n");
  for (const tools::ImagingCondition& condition : conditions) {
    ConditionTally& tally = tallies[condition.name];
    std::printf("| %s | %d | %d | %d | %d | %d (%d) | %d | %d |\n", condition.name.c_str(),
                tally.stage_boards["candidates"], tally.stage_boards["refiner"], tally.stage_boards["links"],
                tally.stage_boards["assembly"], tally.corners.no_candidate, tally.corners.no_segments,
                tally.corners.dropped, tally.corners.unlinked);
  }
  if (options.complete_grids) {
    std::printf("\nCorners of complete boards (short side >= 4 px) that the detector without grid completion does "
                "not return (added by it, or moved by grid consistency beside added ones):\n\n"
                "| condition | corners | RMS [px] | max [px] |\n|---|---|---|---|\n");
    for (const tools::ImagingCondition& condition : conditions) {
      const core::ErrorStats stats = core::errorStats(tallies[condition.name].completion_errors_px);
      std::printf("| %s | %zu | %.4f | %.4f |\n", condition.name.c_str(), stats.count, stats.rms_px, stats.max_px);
    }
  }
  for (const tools::ImagingCondition& condition : conditions) {
    std::printf("\nIncomplete, %s (seed/camera: size, squares short x long, centroid u, losses; found as):\n",
                condition.name.c_str());
    for (const std::string& line : tallies[condition.name].incomplete) std::printf("- %s\n", line.c_str());
  }
  for (const tools::ImagingCondition& condition : conditions) {
    std::printf("\nComplete with short sides of 4-7 px, %s (seed/camera: size, squares short x long, centroid u; "
                "corner errors):\n", condition.name.c_str());
    for (const std::string& line : tallies[condition.name].complete_small) std::printf("- %s\n", line.c_str());
  }
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
