#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/devkit_files.h"
#include "oneshot_calib/odometry/odometry_metric.h"
#include "support/temp_dir.h"

using namespace oneshot_calib::core;
namespace fs = std::filesystem;

namespace {

const fs::path kOdometryData = fs::path(ONESHOT_SHARED_DATA_DIR) / "odometry";

std::vector<std::string> lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> result;
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

/// A straight drive along z at 1 m per frame, turning about y by `yaw_rad_per_frame`.
PoseSequence drive(int frames, double step_m, double yaw_rad_per_frame = 0.0) {
  PoseSequence poses;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
  step.block<3, 3>(0, 0) = Eigen::AngleAxisd(yaw_rad_per_frame, Eigen::Vector3d::UnitY()).toRotationMatrix();
  step(2, 3) = step_m;
  for (int i = 0; i < frames; ++i) {
    poses.push_back(pose);
    pose = pose * step;
  }
  return poses;
}

using DevkitEquality = oneshot_calib::test::TempDirTest;

// Our errors/NN.txt and plot_error files equal the devkit's shipped ones, line for line.
TEST_F(DevkitEquality, ErrorFilesEqualTheDevkitsOnEveryPublishedTrajectory) {
  if (!fs::is_directory(kOdometryData / "orbslam2_stereo")) {
    GTEST_SKIP() << "no reference data at " << kOdometryData << " (../shared/data/odometry)";
  }
  int sequences = 0;
  for (int sequence = 0; sequence <= 10; ++sequence) {
    char name[8];
    std::snprintf(name, sizeof(name), "%02d", sequence);
    const fs::path result = kOdometryData / "orbslam2_stereo/results" / (std::string(name) + ".txt");
    if (!fs::exists(result)) continue;
    ++sequences;
    const PoseSequence truth = readPoseFile((kOdometryData / "poses" / (std::string(name) + ".txt")).string());
    const std::vector<SegmentError> errors = sequenceErrors(truth, readPoseFile(result.string()));
    const fs::path ours = dir_ / (std::string(name) + ".txt");
    writeSegmentErrors(ours.string(), errors);
    const std::vector<std::string> expected = lines(kOdometryData / "orbslam2_stereo/devkit_errors" / ours.filename());
    const std::vector<std::string> actual = lines(ours);
    ASSERT_EQ(actual.size(), expected.size()) << "sequence " << name;
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(actual[i], expected[i]) << "sequence " << name << " line " << i + 1;
    writeBinnedErrors(dir_.string(), name, errors);
    for (const char* kind : {"tl", "rl", "ts", "rs"}) {
      const std::string file = std::string(name) + "_" + kind + ".txt";
      EXPECT_EQ(lines(dir_ / file), lines(kOdometryData / "orbslam2_stereo/devkit_plot_error" / file)) << file;
    }
  }
  EXPECT_GE(sequences, 6);
}

TEST(OdometryMetric, PerfectEstimateHasZeroErrorAndTheDevkitsSegments) {
  const PoseSequence truth = drive(1000, 1.0, 0.002);
  const std::vector<SegmentError> errors = sequenceErrors(truth, truth);
  // Starts 0, 10, ..., each length with an end frame: distance > start + length.
  int expected = 0;
  for (int first = 0; first < 1000; first += 10)
    for (const float length_m : kSegmentLengths_m) expected += first + length_m < 999 ? 1 : 0;
  EXPECT_EQ(static_cast<int>(errors.size()), expected);
  for (const SegmentError& error : errors) {
    EXPECT_NEAR(error.t_err, 0.0f, 1e-6f);
    EXPECT_NEAR(error.r_err_rad_per_m, 0.0f, 1e-6f);
    EXPECT_GT(error.last_frame, error.first_frame + error.length_m - 1);
  }
  EXPECT_EQ(errors.front().first_frame, 0);
  EXPECT_FLOAT_EQ(errors.front().length_m, 100.0f);
  EXPECT_EQ(errors.front().last_frame, 101);  // distance 101 m is the first beyond 100 m
  EXPECT_NEAR(errors.front().speed_m_per_s, 100.0 / (0.1 * 102), 1e-4);
}

TEST(OdometryMetric, ScaleErrorGivesItsRatioAsTranslationErrorAndNoRotationError) {
  const PoseSequence truth = drive(900, 1.0);
  const PoseSequence estimate = drive(900, 1.02);
  const std::vector<SegmentError> errors = sequenceErrors(truth, estimate);
  ASSERT_FALSE(errors.empty());
  for (const SegmentError& error : errors) {
    // The estimate overshoots by 2 % of the true segment's travel (length + 1 frame).
    const double travelled_m = error.last_frame - error.first_frame;
    EXPECT_NEAR(error.t_err, 0.02 * travelled_m / error.length_m, 1e-5);
    EXPECT_NEAR(error.r_err_rad_per_m, 0.0f, 1e-7f);
  }
  const MeanError mean = meanError(errors);
  EXPECT_NEAR(mean.t_err_percent(), 2.0, 0.05);
  EXPECT_EQ(mean.segments, static_cast<int>(errors.size()));
}

TEST(OdometryMetric, HeadingErrorShowsAsRotationError) {
  const PoseSequence truth = drive(900, 1.0, 0.0);
  const PoseSequence estimate = drive(900, 1.0, 1e-4);  // 1e-4 rad of heading drift per frame (1 m)
  const std::vector<SegmentError> errors = sequenceErrors(truth, estimate);
  for (const SegmentError& error : errors) {
    // The devkit's float acos of an angle near 0 is good to ~1e-5 rad.
    EXPECT_NEAR(error.r_err_rad_per_m, 1e-4 * (error.last_frame - error.first_frame) / error.length_m, 1e-7);
  }
  const MeanError mean = meanError(errors);
  EXPECT_NEAR(mean.r_err_deg_per_100m(), mean.r_err_rad_per_m * 180.0 / M_PI * 100.0, 1e-9);
  EXPECT_GT(mean.r_err_deg_per_100m(), 0.57);
}

TEST(OdometryMetric, DifferentPoseCountsAreAnError) {
  EXPECT_THROW(sequenceErrors(drive(300, 1.0), drive(299, 1.0)), InvalidInputError);
  EXPECT_THROW(sequenceErrors({}, {}), InvalidInputError);
}

TEST(OdometryMetric, BinsNeedThreeSegments) {
  std::vector<SegmentError> errors(2);
  errors[0].length_m = errors[1].length_m = 100.0f;
  errors[0].speed_m_per_s = errors[1].speed_m_per_s = 10.0f;
  EXPECT_TRUE(errorsByLength(errors).empty());
  errors.push_back(errors[0]);
  errors[2].t_err = 0.03f;
  ASSERT_EQ(errorsByLength(errors).size(), 1u);
  EXPECT_FLOAT_EQ(errorsByLength(errors)[0].t_err, 0.01f);
  // 10 m/s lies within 2 m/s of the bins 10 only (8 and 12 are exactly 2 away).
  ASSERT_EQ(errorsBySpeed(errors).size(), 1u);
  EXPECT_FLOAT_EQ(errorsBySpeed(errors)[0].bin, 10.0f);
}

using PoseFiles = oneshot_calib::test::TempDirTest;

TEST_F(PoseFiles, RoundTrip) {
  const PoseSequence poses = drive(20, 0.7, 0.01);
  const std::string path = (dir_ / "poses.txt").string();
  writePoseFile(path, poses);
  const PoseSequence read = readPoseFile(path);
  ASSERT_EQ(read.size(), poses.size());
  // "%e" keeps 7 significant digits.
  for (size_t i = 0; i < poses.size(); ++i) {
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(read[i](k), poses[i](k), 1e-6 * std::max(1.0, std::abs(poses[i](k))));
  }
}

TEST_F(PoseFiles, SubnormalAndOverflowingNumbers) {
  // Its own "%e" output of a subnormal number is read back; 1e999 is not finite.
  PoseSequence poses(1, Eigen::Matrix4d::Identity());
  poses[0](0, 3) = 5e-320;
  const std::string path = (dir_ / "tiny.txt").string();
  writePoseFile(path, poses);
  EXPECT_NEAR(readPoseFile(path)[0](0, 3), 5e-320, 1e-322);
  std::ofstream(path) << "1 0 0 1e999 0 1 0 0 0 0 1 0\n";
  EXPECT_THROW(readPoseFile(path), IoError);
}

TEST_F(PoseFiles, BadLinesAreErrorsNamingFileAndLine) {
  const std::string identity = "1 0 0 0 0 1 0 0 0 0 1 0";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1 0 0 0 0 1 0 0 0 0 1", "expected 12 numbers, found 11"},
      {identity + " 5", "more than 12 numbers"},
      {"1 0 0 nan 0 1 0 0 0 0 1 0", "number 4 is not finite"},
      {"1 0 0 0 0 1 0 0 0 0 1 x", "'x' is not a number"},
      {"1 0 0 12abc 0 1 0 0 0 0 1 0", "'12abc' is not a number"},
      {"1 0 0 0x1p3 0 1 0 0 0 0 1 0", "'0x1p3' is not a number"},  // strtod read hex floats
  };
  for (const auto& [line, message] : cases) {
    const std::string path = (dir_ / "bad.txt").string();
    std::ofstream(path) << identity << "\n" << identity << "\n" << line << "\n";
    try {
      readPoseFile(path);
      ADD_FAILURE() << "accepted: " << line;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(readPoseFile((dir_ / "missing.txt").string()), IoError);
  std::ofstream((dir_ / "empty.txt").string());
  EXPECT_THROW(readPoseFile((dir_ / "empty.txt").string()), IoError);
}

}  // namespace
