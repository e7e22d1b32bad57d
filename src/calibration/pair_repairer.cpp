#include "oneshot_calib/calibration/pair_repairer.h"

#include <cstdio>
#include <utility>

#include "oneshot_calib/calibration/calibration_diagnostics.h"
#include "oneshot_calib/calibration/mono_consistency_check.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Target `k` (seen by both cameras) as two boards, one per camera.
std::vector<CalibrationTarget> splitTarget(std::vector<CalibrationTarget> targets, size_t k) {
  CalibrationTarget right_only = targets[k];
  right_only.left_index = -1;
  right_only.left = Board();
  right_only.left_offset = GridOffset();
  CalibrationTarget& left_only = targets[k];
  left_only.right_index = -1;
  left_only.right = Board();
  left_only.right_offset = GridOffset();
  targets.push_back(std::move(right_only));
  return targets;
}

struct Trial {
  std::vector<CalibrationTarget> targets;
  CalibrationParameters parameters;
  double rms_px = 0.0;
};

/// The start solved from `targets`; nullopt when it cannot be (e.g. too few boards).
std::optional<Trial> solvedTrial(std::vector<CalibrationTarget> targets, const CalibrationProblem& problem,
                                 int* solves) {
  ++*solves;
  try {
    Trial trial;
    trial.parameters = solvedStartFrom(&targets, problem);
    trial.rms_px = cornerRmsPx(targets, trial.parameters, problem);
    trial.targets = std::move(targets);
    return trial;
  } catch (const Error&) {
    return std::nullopt;
  }
}

/// A pair split: its frame and its views' indices in the frame's boards.
struct SplitPair {
  int frame = 0;
  int left_index = -1;
  int right_index = -1;
};

/// The index of the single-camera target of one camera's board, -1 if none.
int singleTarget(const std::vector<CalibrationTarget>& targets, int frame, CameraId camera, int index) {
  for (size_t i = 0; i < targets.size(); ++i) {
    const CalibrationTarget& t = targets[i];
    const int seen = camera == CameraId::kLeft ? t.left_index : t.right_index;
    if (t.frame == frame && seen == index && t.seenLeft() != t.seenRight()) return static_cast<int>(i);
  }
  return -1;
}

/// The split's two views re-paired at the offset the split's rig places them at,
/// solved; nullopt when they are not placed or the re-paired solve fits worse than
/// kRePairedRmsRatio times the split.
std::optional<Trial> rePaired(const Trial& split, const SplitPair& pair, const CalibrationProblem& problem,
                              RepairStep* step, int* solves) {
  const int left = singleTarget(split.targets, pair.frame, CameraId::kLeft, pair.left_index);
  const int right = singleTarget(split.targets, pair.frame, CameraId::kRight, pair.right_index);
  if (left < 0 || right < 0) return std::nullopt;
  std::vector<CalibrationTarget> targets = split.targets;
  CalibrationParameters parameters = split.parameters;
  const std::optional<ViewPlacement> placement = pairShiftedView(&targets, &parameters, right, left);
  if (!placement) return std::nullopt;
  const GridOffset& left_offset = split.targets[left].left_offset;
  ViewPlacement relative = *placement;
  relative.offset = {placement->offset.rows - left_offset.rows, placement->offset.cols - left_offset.cols};
  std::optional<Trial> trial = solvedTrial(std::move(targets), problem, solves);
  if (!trial || trial->rms_px > kRePairedRmsRatio * split.rms_px) return std::nullopt;
  step->re_paired = relative;
  return trial;
}

}  // namespace

double cornerRmsPx(const std::vector<CalibrationTarget>& targets, const CalibrationParameters& parameters,
                   const CalibrationProblem& problem) {
  CalibrationResult residuals;
  fillResidualDiagnostics(targets, parameters, problem, &residuals);
  return residuals.rms_total_px;
}

std::optional<PairRepair> repairMispairedPairs(const std::vector<CalibrationTarget>& targets, double rms_px,
                                               double mono_rms_px, const CalibrationProblem& problem) {
  PairRepair repair;
  Trial current{targets, {}, rms_px};
  std::vector<SplitPair> split;  // per step
  for (int round = 0; round < kMaxRepairedPairs && !fitsLikeMono(current.rms_px, mono_rms_px); ++round) {
    std::optional<Trial> best;
    size_t best_k = 0;
    for (size_t k = 0; k < current.targets.size(); ++k) {
      if (!current.targets[k].seenLeft() || !current.targets[k].seenRight()) continue;
      std::optional<Trial> trial = solvedTrial(splitTarget(current.targets, k), problem, &repair.solves);
      if (trial && (!best || trial->rms_px < best->rms_px)) {
        best = std::move(trial);
        best_k = k;
      }
    }
    if (!best || best->rms_px >= current.rms_px) break;
    const CalibrationTarget& pair = current.targets[best_k];
    RepairStep step;
    step.frame = pair.frame;
    step.left_id = pair.left.id;
    step.right_id = pair.right.id;
    step.rms_before_px = current.rms_px;
    split.push_back({pair.frame, pair.left_index, pair.right_index});
    std::optional<Trial> re_paired = rePaired(*best, split.back(), problem, &step, &repair.solves);
    current = std::move(re_paired ? *re_paired : *best);
    step.rms_px = current.rms_px;
    repair.steps.push_back(step);
  }
  if (repair.steps.empty()) return std::nullopt;
  // A pair split while another bad pair still bent the rig may be placed now.
  for (size_t i = 0; i < repair.steps.size(); ++i) {
    if (repair.steps[i].re_paired) continue;
    std::optional<Trial> re_paired = rePaired(current, split[i], problem, &repair.steps[i], &repair.solves);
    if (!re_paired) continue;
    current = std::move(*re_paired);
    repair.steps[i].rms_px = current.rms_px;
  }
  repair.targets = std::move(current.targets);
  repair.parameters = std::move(current.parameters);
  repair.rms_px = current.rms_px;
  repair.fits = fitsLikeMono(repair.rms_px, mono_rms_px);
  return repair;
}

std::string repairWarning(const RepairStep& step, double mono_rms_px) {
  char what[160];
  if (step.re_paired)
    std::snprintf(what, sizeof what,
                  "re-paired, the right view at a grid offset (rows, columns) of (%d, %d) from the left view "
                  "and %d quarter turns from the matcher's pairing",
                  step.re_paired->offset.rows, step.re_paired->offset.cols, step.re_paired->turns);
  else
    std::snprintf(what, sizeof what, "solved as two boards, one per camera");
  char text[400];
  std::snprintf(text, sizeof text,
                "left board %d and right board %d (frame %d) show different corners (stereo RMS %.3f px, each "
                "camera alone at most %.3f px): %s (RMS %.3f px)",
                step.left_id, step.right_id, step.frame, step.rms_before_px, mono_rms_px, what, step.rms_px);
  return text;
}

}  // namespace oneshot_calib::core
