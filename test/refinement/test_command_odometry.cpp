// --odometry-command (CommandOdometry): the grid search scored by an external program
// (test/refinement/fake_odometry.cpp, whose drift vanishes at a known P0 fx) finds that
// best; a failing command is retried exactly once and recorded, the search goes on; a
// hanging one is killed at odometry_timeout_s; invalid poses are a failure naming the
// file; templates are checked; each candidate's images are rectified once and reused;
// the "grid" worker reads the command from the inputs folder.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/refinement/command_odometry.h"
#include "oneshot_calib/refinement/grid_inputs.h"
#include "oneshot_calib/refinement/grid_search.h"
#include "oneshot_calib/refinement/local_executor.h"
#include "oneshot_calib/refinement/stage_worker.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "support/temp_dir.h"
#include "support/text_file.h"

namespace fs = std::filesystem;
using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

constexpr int kFrames = 12;  ///< 10 m apart: 110 m, one KITTI segment of 100 m

StereoCalibration truth() {
  StereoCalibration calibration;
  calibration.rig = StereoRig::kitti_2011_09_26();
  calibration.rectification = computeRectification(calibration.rig);
  return calibration;
}

size_t lineCount(const fs::path& path) {
  std::ifstream in(path);
  size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

size_t completeFolders(const fs::path& dir) {
  size_t count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    count += entry.path().filename().string().rfind("tmp.", 0) != 0;
  return count;
}

class CommandOdometryTest : public test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    // A drive of raw images (a gradient: the fake program only counts them) and a
    // straight ground truth.
    const CameraModel& camera = truth().rig.left;
    cv::Mat image(camera.height_px, camera.width_px, CV_8UC1);
    for (int v = 0; v < image.rows; ++v)
      for (int u = 0; u < image.cols; ++u) image.at<unsigned char>(v, u) = static_cast<unsigned char>((u + 3 * v) % 256);
    PoseSequence poses;
    for (const char* side : {"left", "right"}) fs::create_directories(dir_ / "drive" / side);
    for (int k = 0; k < kFrames; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "%010d.png", k);
      for (const char* side : {"left", "right"}) {
        const std::string path = (dir_ / "drive" / side / name).string();
        cv::imwrite(path, image);
        (std::string(side) == "left" ? drive_.images.left : drive_.images.right).push_back(path);
      }
      Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
      pose(2, 3) = 10.0 * k;
      poses.push_back(pose);
    }
    drive_.name = "d";
    truth_path_ = (dir_ / "drive_poses.txt").string();
    writePoseFile(truth_path_, poses);
  }

  /// fake_odometry's template, best at P0 fx target_fx, runs counted in count.txt.
  std::string fakeTemplate(double target_fx, const std::string& extra = "") const {
    return shellQuoted(ONESHOT_FAKE_ODOMETRY) + " {calib_txt} {left_dir} {right_dir} " + shellQuoted(truth_path_) +
           " {poses_out} " + std::to_string(target_fx) + " --count " + shellQuoted(countPath().string()) + extra;
  }
  fs::path countPath() const { return dir_ / "count.txt"; }
  fs::path workDir() const { return dir_ / "work"; }

  OdometryCandidateEvaluator evaluator(const std::string& command_template, CommandOdometryOptions options = {}) const {
    const auto odometry = std::make_shared<const CommandOdometry>(OdometryCommand(command_template),
                                                                  std::vector<CommandDrive>{drive_},
                                                                  workDir().string(), options);
    return OdometryCandidateEvaluator(problem_, truth(), {{"d", readPoseFile(truth_path_)}}, odometry);
  }

  /// The rectified P0 fx of the candidate fx0 = one-shot + dfx (the rest at the one-shot's).
  static double rectifiedFx(const OdometryCandidateEvaluator& e, double dfx) {
    return e.rectified(e.solve(candidateAt(e, dfx)).rig).rectification.P_rect_00(0, 0);
  }
  static Candidate candidateAt(const OdometryCandidateEvaluator& e, double dfx) {
    const StereoRig& rig = e.oneShotSolution().rig;
    return gridCandidate({rig.left.fx + dfx, rig.left.cx, rig.left.cy, rig.t_right_left_m.norm()});
  }

  CalibrationProblem problem_ = synthetic::makeProblem(synthetic::makeKittiLikeScene(3, 0.05));
  CommandDrive drive_;
  std::string truth_path_;
};

}  // namespace

TEST_F(CommandOdometryTest, TheSearchFindsTheCommandsBestAndRecordsFailedCandidatesRetriedOnce) {
  // Calibrations to know the target's and the failure's P0 fx.
  const OdometryCandidateEvaluator probe = evaluator(fakeTemplate(0.0));
  const double target_fx = rectifiedFx(probe, 2.0);
  const double fail_below_fx = rectifiedFx(probe, -1.0);  // the candidate of fx0 = one-shot - 2 fails
  ASSERT_LT(rectifiedFx(probe, -2.0), fail_below_fx);
  ASSERT_GT(rectifiedFx(probe, 0.0), fail_below_fx);
  const OdometryCandidateEvaluator e =
      evaluator(fakeTemplate(target_fx, " --fail-below-fx " + std::to_string(fail_below_fx)));
  // One round of the coordinate search: the lines of fx, cx, cy (3 values each, the
  // best carried over: 7 candidates), one baseline.
  GridSearchOptions options;
  options.search = SearchStrategy::coordinate;
  options.range_px = 2.0;
  options.step_px = 2.0;
  options.baseline_range_mm = 0.0;
  options.max_coordinate_rounds = 1;
  options.stage_passes = 1;
  const CandidateCache cache((dir_ / "cache").string(), "command");
  LocalExecutor executor([&](const Candidate& c) { return e.evaluate(c); }, 2);
  const StereoRig& one_shot = e.oneShotSolution().rig;
  const GridSearchOutcome outcome =
      GridSearch(options).run({one_shot.left.fx, one_shot.left.cx, one_shot.left.cy, one_shot.t_right_left_m.norm()},
                              [&](const std::string& name, const std::vector<Candidate>& candidates) {
                                CandidateStage stage;
                                stage.name = name;
                                stage.worker = kGridWorker;
                                stage.candidates = candidates;
                                return executor.run(stage, cache, nullptr);
                              });
  ASSERT_EQ(outcome.evaluated.size(), 7u);
  EXPECT_DOUBLE_EQ(outcome.best.value("fx0"), one_shot.left.fx + 2.0);
  EXPECT_LT(outcome.best.value("r_err_deg_per_100m"), 1e-3);
  EXPECT_GT(outcome.start.value("r_err_deg_per_100m"), 0.05);
  EXPECT_DOUBLE_EQ(outcome.best.value("t_err_pct.d"), outcome.best.value("t_err_pct"));
  int failed = 0;
  for (const CandidateResult& r : outcome.evaluated) {
    EXPECT_EQ(r.failed(), r.candidate.values[0].second < one_shot.left.fx - 1.0) << r.candidate.text();
    if (!r.failed()) continue;
    ++failed;
    EXPECT_NE(r.error.find("failed 2 times"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("exit status 3"), std::string::npos) << r.error;
    const size_t log = r.error.find(", log ");
    ASSERT_NE(log, std::string::npos) << r.error;
    const std::string log_path = r.error.substr(log + 6, r.error.rfind(')') - log - 6);
    EXPECT_NE(test::slurp(log_path).find("fake_odometry: failing at fx"), std::string::npos) << log_path;
  }
  EXPECT_EQ(failed, 1);
  // One run per good candidate, two (the retry) per failing one.
  EXPECT_EQ(lineCount(countPath()), 6u + 2u * 1u);
  // Each candidate's images rectified once, into a folder of its own.
  EXPECT_EQ(completeFolders(workDir() / "rectified"), 7u);
}

TEST_F(CommandOdometryTest, ACandidatesRectifiedImagesAreMadeOnceAndReused) {
  const OdometryCandidateEvaluator e = evaluator(fakeTemplate(0.0));
  const Candidate candidate = candidateAt(e, 1.0);
  const CandidateResult first = e.evaluate(candidate);
  ASSERT_EQ(completeFolders(workDir() / "rectified"), 1u);
  const fs::path folder = fs::directory_iterator(workDir() / "rectified")->path();
  EXPECT_EQ(completeFolders(folder / "image_0"), static_cast<size_t>(kFrames));
  EXPECT_EQ(completeFolders(folder / "image_1"), static_cast<size_t>(kFrames));
  EXPECT_TRUE(fs::exists(folder / "image_0" / "000011.png"));
  const auto written = fs::last_write_time(folder / "image_0" / "000000.png");
  // A left-over temporary folder (a killed run's) is never taken for the images.
  fs::create_directories(workDir() / "rectified" / "tmp.partial.1");
  const CandidateResult second = evaluator(fakeTemplate(0.0)).evaluate(candidate);
  EXPECT_EQ(completeFolders(workDir() / "rectified"), 1u);
  EXPECT_EQ(fs::last_write_time(folder / "image_0" / "000000.png"), written);
  EXPECT_EQ(lineCount(countPath()), 2u);  // the command ran again, the rectification did not
  EXPECT_DOUBLE_EQ(second.value("r_err_deg_per_100m"), first.value("r_err_deg_per_100m"));
  EXPECT_TRUE(fs::exists(workDir() / "candidates"));
}

TEST_F(CommandOdometryTest, AHangingCommandIsKilledAtTheTimeoutAndRetriedOnce) {
  CommandOdometryOptions options;
  options.odometry_timeout_s = 1.0;
  const OdometryCandidateEvaluator e =
      evaluator("echo run >> " + shellQuoted(countPath().string()) + "; sleep 600; echo {poses_out}", options);
  try {
    e.evaluate(candidateAt(e, 0.0));
    FAIL() << "no error";
  } catch (const ExecutionError& error) {
    EXPECT_NE(std::string(error.what()).find("timed out after 1 s"), std::string::npos) << error.what();
  }
  EXPECT_EQ(lineCount(countPath()), 2u);
}

TEST_F(CommandOdometryTest, InvalidOrMissingPosesAreAFailureNamingTheFile) {
  const std::string count = shellQuoted(countPath().string());
  const OdometryCandidateEvaluator garbage = evaluator("echo run >> " + count + "; echo 1 2 3 > {poses_out}");
  try {
    garbage.evaluate(candidateAt(garbage, 0.0));
    FAIL() << "no error";
  } catch (const ExecutionError& error) {
    EXPECT_NE(std::string(error.what()).find("invalid poses"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("drive_000_poses.txt"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("exit status 0"), std::string::npos) << error.what();
  }
  EXPECT_EQ(lineCount(countPath()), 2u);
  const OdometryCandidateEvaluator none = evaluator("true {poses_out}");
  EXPECT_THROW(none.evaluate(candidateAt(none, 0.0)), ExecutionError);
}

TEST(OdometryCommand, TemplatesAreCheckedAndValuesShellQuoted) {
  try {
    OdometryCommand("viso2 {calib_txt} {left_dir} {right_dir}");
    FAIL() << "no error";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("lacks the placeholder {poses_out}"), std::string::npos) << e.what();
  }
  try {
    OdometryCommand("viso2 {calib} {poses_out}");
    FAIL() << "no error";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown placeholder {calib}"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OdometryCommand(" "), InvalidInputError);
  const OdometryCommand awk("awk '{print $1}' {sequence} > {poses_out}");
  EXPECT_EQ(awk.expand({{"sequence", "it's 05"}, {"poses_out", "/a b/p.txt"}}),
            "awk '{print $1}' 'it'\\''s 05' > '/a b/p.txt'");
  EXPECT_THROW(awk.expand({{"sequence", "05"}}), InvalidInputError);
}

TEST_F(CommandOdometryTest, TheGridWorkerReadsTheCommandFromTheInputsAndGivesTheSameNumbers) {
  KittiCalibration kitti;
  kitti.calib_time = "01-Jan-2000 00:00:00";
  kitti.stereo = truth();
  const std::string reference_path = (dir_ / "reference.txt").string();
  writeKittiCalibration(reference_path, kitti);
  GridInputs inputs;
  inputs.problem = problem_;
  inputs.reference_path = reference_path;
  inputs.drives = {{"d", "", truth_path_, drive_.images}};
  inputs.odometry_command = fakeTemplate(0.0);
  inputs.command_options.odometry_timeout_s = 60.0;
  inputs.work_dir = workDir().string();
  CandidateStage stage;
  stage.name = "grid_test";
  stage.worker = kGridWorker;
  stage.inputs_dir = (dir_ / "inputs").string();
  stage.inputs_hash = writeGridInputs(stage.inputs_dir, inputs);
  const GridInputs read = readGridInputs(stage.inputs_dir);
  EXPECT_EQ(read.odometry_command, inputs.odometry_command);
  EXPECT_DOUBLE_EQ(read.command_options.odometry_timeout_s, 60.0);
  EXPECT_EQ(read.drives.at(0).images.right, drive_.images.right);
  // Another template: other inputs, another cache key.
  inputs.odometry_command = fakeTemplate(1.0);
  EXPECT_NE(writeGridInputs((dir_ / "inputs2").string(), inputs), stage.inputs_hash);

  const auto direct = loadGridEvaluator(stage.inputs_dir);
  const Candidate candidate = candidateAt(*direct, 1.0);
  const CandidateResult from_worker = stageEvaluator(stage)(candidate);
  const CandidateResult in_memory = direct->evaluate(candidate);
  ASSERT_EQ(from_worker.values.size(), in_memory.values.size());
  for (size_t i = 0; i < in_memory.values.size(); ++i)
    EXPECT_DOUBLE_EQ(from_worker.values[i].second, in_memory.values[i].second) << in_memory.values[i].first;
  EXPECT_GT(in_memory.value("r_err_deg_per_100m"), 0.0);
}
