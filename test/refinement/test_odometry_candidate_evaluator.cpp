// OdometryCandidateEvaluator with the grid search: a mis-set rig recovered on synthetic
// tracks of a short drive and a KITTI-like one-shot scene of the same rig; the inputs as
// files (the "grid" worker kind) give the same numbers; bad inputs are clear errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/odometry/track_file.h"
#include "oneshot_calib/refinement/grid_inputs.h"
#include "oneshot_calib/refinement/grid_search.h"
#include "oneshot_calib/refinement/stage_worker.h"
#include "oneshot_calib/refinement/track_odometry.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "oneshot_calib/simulation/synthetic_tracks.h"
#include "support/temp_dir.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

StereoCalibration truth() {
  StereoCalibration calibration;
  calibration.rig = StereoRig::kitti_2011_09_26();
  calibration.rectification = computeRectification(calibration.rig);
  return calibration;
}

/// A 110 m drive under the true calibration: the reference the tracks are in.
SyntheticTracks drive(std::uint64_t seed) {
  SyntheticTrackOptions options;
  options.frames = 110;
  options.seed = seed;
  return makeSyntheticTracks(truth(), options);
}

CalibrationProblem sceneProblem() { return synthetic::makeProblem(synthetic::makeKittiLikeScene(3, 0.05)); }

/// The builtin odometry (TrackOdometry) on named drives' tracks under `reference`.
OdometryCandidateEvaluator builtinEvaluator(const StereoCalibration& reference,
                                            const std::vector<std::pair<std::string, SyntheticTracks>>& drives) {
  std::vector<RefinementDrive> truths;
  std::vector<TrackSet> tracks;
  for (const auto& [name, d] : drives) {
    truths.push_back({name, d.truth});
    tracks.push_back(d.tracks);
  }
  return OdometryCandidateEvaluator(sceneProblem(), reference, truths,
                                    std::make_shared<const TrackOdometry>(reference, tracks));
}

std::array<double, 4> trueValues() {
  const StereoRig rig = truth().rig;
  return {rig.left.fx, rig.left.cx, rig.left.cy, rig.t_right_left_m.norm()};
}

}  // namespace

TEST(OdometryCandidateEvaluator, TheGridSearchRecoversAMisSetRig) {
  const OdometryCandidateEvaluator evaluator = builtinEvaluator(truth(), {{"a", drive(4)}});
  const std::array<double, 4> t = trueValues();
  // Centre: fx +2, cx -2, cy +2 px, baseline +2 mm; a 3x3x3 grid of 2 px, baselines of 2 mm.
  const std::array<double, 4> centre = {t[0] + 2.0, t[1] - 2.0, t[2] + 2.0, t[3] + 0.002};
  GridSearchOptions options;
  options.search = SearchStrategy::full;
  options.range_px = 2.0;
  options.step_px = 2.0;
  options.baseline_range_mm = 2.0;
  options.baseline_step_mm = 2.0;
  const GridSearchOutcome outcome =
      GridSearch(options).run(centre, [&](const std::string&, const std::vector<Candidate>& candidates) {
        std::vector<CandidateResult> results;
        for (const Candidate& c : candidates) results.push_back(evaluator.evaluate(c));
        return results;
      });
  EXPECT_GE(outcome.evaluated.size(), 27u + 2u);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(outcome.best.value(gridParameterNames()[d]), t[d], 1.0) << d;
  EXPECT_NEAR(outcome.best.value("baseline_m"), t[3], 0.002);
  EXPECT_LT(outcome.best.value("r_err_deg_per_100m"), 0.5 * outcome.start.value("r_err_deg_per_100m"));
  EXPECT_LT(outcome.best.value("t_err_pct"), 0.7 * outcome.start.value("t_err_pct"));
  EXPECT_DOUBLE_EQ(outcome.best.value("t_err_pct.a"), outcome.best.value("t_err_pct"));
}

TEST(OdometryCandidateEvaluator, BadDrivesAreClearErrors) {
  SyntheticTracks short_truth = drive(1);
  short_truth.truth.pop_back();
  try {
    builtinEvaluator(truth(), {{"short", short_truth}});
    FAIL() << "no error";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("drive short: its ground truth has 109 poses for 110 frames"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(builtinEvaluator(truth(), {}), InvalidInputError);
  StereoCalibration other = truth();
  other.rig.left.fx += 5.0;
  other.rectification = computeRectification(other.rig);
  EXPECT_THROW(builtinEvaluator(other, {{"a", drive(1)}}), InvalidInputError);
}

class GridInputsTest : public test::TempDirTest {};

TEST_F(GridInputsTest, TheGridWorkerReadsTheInputsBackAndGivesTheSameNumbers) {
  // Files as the tool writes them: the reference as a KITTI file read back, the tracks
  // made under that.
  KittiCalibration kitti;
  kitti.calib_time = "01-Jan-2000 00:00:00";
  kitti.stereo = truth();
  const std::string reference_path = (dir_ / "reference.txt").string();
  writeKittiCalibration(reference_path, kitti);
  const StereoCalibration reference = readKittiCalibration(reference_path).stereo;
  SyntheticTrackOptions track_options;
  track_options.frames = 110;
  const SyntheticTracks tracks = makeSyntheticTracks(reference, track_options);
  writeTrackFile((dir_ / "a.tracks").string(), tracks.tracks);
  writePoseFile((dir_ / "a_poses.txt").string(), tracks.truth);
  GridInputs inputs;
  inputs.problem = sceneProblem();
  inputs.reference_path = reference_path;
  inputs.drives = {{"a", (dir_ / "a.tracks").string(), (dir_ / "a_poses.txt").string(), {}}};
  CandidateStage stage;
  stage.name = "grid_test";
  stage.worker = kGridWorker;
  stage.inputs_dir = (dir_ / "inputs").string();
  stage.inputs_hash = writeGridInputs(stage.inputs_dir, inputs);
  EXPECT_EQ(gridInputsHash(stage.inputs_dir), stage.inputs_hash);

  const std::array<double, 4> t = trueValues();
  const Candidate candidate = gridCandidate({t[0] + 1.0, t[1], t[2], t[3]});
  const CandidateResult from_files = stageEvaluator(stage)(candidate);
  // The problem as every worker reads it (detections JSON round the numbers).
  const OdometryCandidateEvaluator direct(
      readGridInputs(stage.inputs_dir).problem, reference, {{"a", readPoseFile((dir_ / "a_poses.txt").string())}},
      std::make_shared<const TrackOdometry>(reference,
                                            std::vector<TrackSet>{readTrackFile((dir_ / "a.tracks").string())}));
  const CandidateResult in_memory = direct.evaluate(candidate);
  ASSERT_EQ(from_files.values.size(), in_memory.values.size());
  for (size_t i = 0; i < in_memory.values.size(); ++i) {
    EXPECT_EQ(from_files.values[i].first, in_memory.values[i].first);
    EXPECT_DOUBLE_EQ(from_files.values[i].second, in_memory.values[i].second) << in_memory.values[i].first;
  }
  // Another hash: the worker refuses the inputs.
  stage.inputs_hash = "0000000000000000";
  EXPECT_THROW(stageEvaluator(stage), IoError);
}
