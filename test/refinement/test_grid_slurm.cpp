// The grid search's candidates as Slurm job arrays (worker kind "grid", refine_worker)
// on a real single-node cluster (scripts/slurm_local_cluster.sh): the same results as the
// local executor's, with the builtin odometry and with an odometry command. Skipped with a message where Slurm cannot run or refine_worker is
// not built beside this test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/odometry/track_file.h"
#include "oneshot_calib/refinement/grid_inputs.h"
#include "oneshot_calib/refinement/grid_search.h"
#include "oneshot_calib/refinement/local_executor.h"
#include "oneshot_calib/refinement/odometry_command.h"
#include "oneshot_calib/refinement/slurm_executor.h"
#include "oneshot_calib/refinement/stage_worker.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "oneshot_calib/simulation/synthetic_tracks.h"
#include "support/temp_dir.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;
namespace fs = std::filesystem;

namespace {

class GridSlurm : public test::TempDirTest {
 protected:
  /// Grid inputs of a 110 m synthetic drive under a KITTI-like rig; sets stage_.
  void writeInputs() {
    KittiCalibration kitti;
    kitti.calib_time = "01-Jan-2000 00:00:00";
    kitti.stereo.rig = StereoRig::kitti_2011_09_26();
    kitti.stereo.rectification = computeRectification(kitti.stereo.rig);
    const std::string reference = (dir_ / "reference.txt").string();
    writeKittiCalibration(reference, kitti);
    SyntheticTrackOptions options;
    options.frames = 110;
    const SyntheticTracks tracks = makeSyntheticTracks(readKittiCalibration(reference).stereo, options);
    writeTrackFile((dir_ / "a.tracks").string(), tracks.tracks);
    writePoseFile((dir_ / "a_poses.txt").string(), tracks.truth);
    GridInputs inputs;
    inputs.problem = synthetic::makeProblem(synthetic::makeKittiLikeScene(3, 0.05));
    inputs.reference_path = reference;
    inputs.drives = {{"a", (dir_ / "a.tracks").string(), (dir_ / "a_poses.txt").string(), {}}};
    stage_.worker = kGridWorker;
    stage_.inputs_dir = (dir_ / "inputs").string();
    stage_.inputs_hash = writeGridInputs(stage_.inputs_dir, inputs);
    const StereoRig rig = kitti.stereo.rig;
    centre_ = {rig.left.fx + 2.0, rig.left.cx, rig.left.cy - 2.0, rig.t_right_left_m.norm()};
  }

  /// Grid inputs scored by --odometry-command (test/refinement/fake_odometry.cpp) on a
  /// 12-frame drive of raw images, 10 m apart; sets stage_.
  void writeCommandInputs() {
    KittiCalibration kitti;
    kitti.calib_time = "01-Jan-2000 00:00:00";
    kitti.stereo.rig = StereoRig::kitti_2011_09_26();
    kitti.stereo.rectification = computeRectification(kitti.stereo.rig);
    GridInputs inputs;
    inputs.reference_path = (dir_ / "reference.txt").string();
    writeKittiCalibration(inputs.reference_path, kitti);
    const CameraModel& camera = kitti.stereo.rig.left;
    cv::Mat image(camera.height_px, camera.width_px, CV_8UC1);
    cv::randu(image, 0, 255);
    GridDriveFiles drive{"d", "", (dir_ / "d_poses.txt").string(), {}};
    PoseSequence poses;
    fs::create_directories(dir_ / "images");
    for (int k = 0; k < 12; ++k) {
      for (auto* side : {&drive.images.left, &drive.images.right}) {
        side->push_back((dir_ / "images" / (std::to_string(k) + (side == &drive.images.left ? "_l.png" : "_r.png"))).string());
        cv::imwrite(side->back(), image);
      }
      poses.push_back(Eigen::Matrix4d::Identity());
      poses.back()(2, 3) = 10.0 * k;
    }
    writePoseFile(drive.ground_truth_path, poses);
    inputs.problem = synthetic::makeProblem(synthetic::makeKittiLikeScene(3, 0.05));
    inputs.drives = {drive};
    inputs.odometry_command = shellQuoted(ONESHOT_FAKE_ODOMETRY) + " {calib_txt} {left_dir} {right_dir} " +
                              shellQuoted(drive.ground_truth_path) + " {poses_out} 700";
    inputs.work_dir = (dir_ / "odometry").string();
    stage_.worker = kGridWorker;
    stage_.inputs_dir = (dir_ / "inputs").string();
    stage_.inputs_hash = writeGridInputs(stage_.inputs_dir, inputs);
    const StereoRig rig = kitti.stereo.rig;
    centre_ = {rig.left.fx, rig.left.cx, rig.left.cy, rig.t_right_left_m.norm()};
  }

  /// A search over fx, cx, cy +-2 px in 2 px (full: 27 candidates; coordinate, one
  /// round: 7), baseline fixed.
  GridSearchOutcome search(CandidateExecutor& executor, const std::string& cache_dir,
                           SearchStrategy strategy = SearchStrategy::full) const {
    GridSearchOptions options;
    options.search = strategy;
    options.max_coordinate_rounds = 1;
    options.range_px = 2.0;
    options.step_px = 2.0;
    options.baseline_range_mm = 0.0;
    options.stage_passes = 1;
    const CandidateCache cache(cache_dir, stage_.inputs_hash);
    return GridSearch(options).run(centre_, [&](const std::string& name, const std::vector<Candidate>& candidates) {
      CandidateStage batch = stage_;
      batch.name = "grid_" + name;
      batch.candidates = candidates;
      return executor.run(batch, cache, nullptr);
    });
  }

  /// The search through a local Slurm cluster (started and stopped here); "" or why it
  /// cannot run (*skip) or failed (the returned text).
  std::string searchOnSlurm(SearchStrategy strategy, GridSearchOutcome* outcome, std::string* skip) const {
    const fs::path worker = fs::canonical("/proc/self/exe").parent_path() / "refine_worker";
    if (!fs::exists(worker)) return *skip = worker.string() + " is not built (scripts/build.sh refine_worker)";
    if (std::system("command -v sbatch >/dev/null && command -v slurmctld >/dev/null && command -v munged >/dev/null") !=
        0)
      return *skip = "slurm-wlm or munge is not installed (apt-get install slurm-wlm munge)";
    const std::string state = (dir_ / "slurm").string();
    const std::string script = "scripts/slurm_local_cluster.sh";
    const std::string log = (dir_ / "slurm_start.txt").string();
    if (std::system((script + " start " + state + " >" + log + " 2>&1").c_str()) != 0) {
      std::system((script + " stop " + state + " >/dev/null 2>&1").c_str());
      std::ifstream in(log);
      std::stringstream text;
      text << in.rdbuf();
      return *skip = "the local Slurm cluster did not start: " + text.str();
    }
    setenv("SLURM_CONF", (state + "/slurm.conf").c_str(), 1);
    SlurmOptions slurm;
    slurm.candidates_per_task = 9;
    slurm.memory_mb = 500;
    slurm.poll_interval_s = 0.3;
    SlurmExecutor slurm_executor(slurm, {worker.string()});
    std::string failure;
    try {
      *outcome = search(slurm_executor, (dir_ / "slurm_cache").string(), strategy);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    std::system((script + " stop " + state + " >/dev/null 2>&1").c_str());
    unsetenv("SLURM_CONF");
    return failure;
  }

  CandidateStage stage_;
  std::array<double, 4> centre_{};
};

void expectSameOutcome(const GridSearchOutcome& local, const GridSearchOutcome& on_slurm) {
  ASSERT_EQ(local.evaluated.size(), on_slurm.evaluated.size());
  for (size_t i = 0; i < local.evaluated.size(); ++i) {
    EXPECT_EQ(local.evaluated[i].candidate.text(), on_slurm.evaluated[i].candidate.text());
    EXPECT_EQ(local.evaluated[i].values, on_slurm.evaluated[i].values) << local.evaluated[i].candidate.text();
    EXPECT_EQ(local.evaluated[i].error, on_slurm.evaluated[i].error);
  }
  EXPECT_EQ(local.best.candidate.text(), on_slurm.best.candidate.text());
}

}  // namespace

TEST_F(GridSlurm, ASlurmSearchGivesTheLocalExecutorsResults) {
  writeInputs();
  GridSearchOutcome on_slurm;
  std::string skip;
  const std::string failure = searchOnSlurm(SearchStrategy::full, &on_slurm, &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(failure, "");

  LocalExecutor local_executor(stageEvaluator(stage_), 2);
  const GridSearchOutcome local = search(local_executor, (dir_ / "local_cache").string());
  ASSERT_EQ(on_slurm.evaluated.size(), 27u);
  expectSameOutcome(local, on_slurm);
  // One array of 3 tasks.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "slurm_cache/slurm/logs"), fs::directory_iterator()), 3);
}

TEST_F(GridSlurm, ASlurmSearchWithAnOdometryCommandGivesTheLocalExecutorsResults) {
  writeCommandInputs();
  GridSearchOutcome on_slurm;
  std::string skip;
  const std::string failure = searchOnSlurm(SearchStrategy::coordinate, &on_slurm, &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_EQ(failure, "");
  ASSERT_EQ(on_slurm.evaluated.size(), 7u);
  for (const CandidateResult& r : on_slurm.evaluated) EXPECT_FALSE(r.failed()) << r.error;
  // The local run on the same inputs (its images found where the workers made them).
  LocalExecutor local_executor(stageEvaluator(stage_), 2);
  expectSameOutcome(search(local_executor, (dir_ / "local_cache").string(), SearchStrategy::coordinate), on_slurm);
}
