/// refine_calibration killed mid-run (SIGKILL, once the cache holds some but not all
/// candidates) and restarted with the same arguments: the same summary and candidates
/// as an uninterrupted run, every candidate finished before the kill taken from the
/// cache (summary.yaml's candidates_from_cache), none recomputed (the cache's evaluation
/// markers); the odometry is --odometry-command with test/refinement/fake_odometry.cpp,
/// and the rectified images a killed run was writing are never trusted (every folder
/// that exists is complete). Also: a template without {poses_out} is an error at start.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>

#include "tool_run.h"

namespace fs = std::filesystem;
using oneshot_calib::testing_support::ToolRun;

namespace {

constexpr int kFrames = 12;       ///< 10 m apart: one KITTI segment of 100 m
constexpr int kCandidates = 7;    ///< one coordinate round: fx, cx, cy lines of 3, one baseline

size_t entries(const fs::path& dir, const std::string& extension = "") {
  size_t count = 0;
  std::error_code ignored;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ignored))
    count += entry.is_regular_file() && (extension.empty() || entry.path().extension() == extension);
  return count;
}

/// The file without the lines starting with one of `skip` (timings, cache counts).
std::string without(const std::string& path, const std::vector<std::string>& skip) {
  std::istringstream lines(oneshot_calib::testing_support::slurp(path));
  std::string kept;
  for (std::string line; std::getline(lines, line);) {
    bool drop = false;
    for (const std::string& s : skip) drop = drop || line.find(s) != std::string::npos;
    if (!drop) kept += line + "\n";
  }
  return kept;
}

/// candidates.csv without its evaluation_s column (the 6th).
std::string candidatesWithoutTimes(const std::string& path) {
  std::istringstream lines(oneshot_calib::testing_support::slurp(path));
  std::string kept;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    int column = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++column)
      if (column != 5) kept += cell + ",";
    kept += "\n";
  }
  return kept;
}

size_t lineCount(const std::string& path) {
  std::ifstream in(path);
  size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

int summaryNumber(const std::string& path, const std::string& key) {
  const std::string text = oneshot_calib::testing_support::slurp(path);
  const size_t at = text.find(key + ": ");
  return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + key.size() + 2);
}

class RefineKillCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    const ToolRun scene = run("synth_scene", "--out " + path("scene") + " --seed 2");
    ASSERT_EQ(scene.exit_code, 0) << scene.err;
    // The drive: raw images the fake odometry only counts, a straight ground truth.
    const cv::Mat image = cv::imread(path("scene/left.png"), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(image.empty());
    for (const char* camera : {"image_00", "image_01"}) fs::create_directories(path("drive") + "/" + camera + "/data");
    std::ofstream truth(path("drive/poses.txt"));
    for (int k = 0; k < kFrames; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "%010d.png", k);
      for (const char* camera : {"image_00", "image_01"})
        cv::imwrite(path("drive") + "/" + camera + "/data/" + name, image);
      truth << "1 0 0 0 0 1 0 0 0 0 1 " << 10.0 * k << "\n";
    }
  }

  /// The fake odometry's template (best at P0 fx 700: the smallest fx of the grid).
  std::string command() const {
    return std::string("'") + ONESHOT_FAKE_ODOMETRY + " {calib_txt} {left_dir} {right_dir} " + path("drive/poses.txt") +
           " {poses_out} 700 --count " + path("count.txt") + "'";
  }
  std::string arguments(const std::string& name) const {
    return "--left " + path("scene/left.png") + " --right " + path("scene/right.png") + " --square 0.06 --drive " +
           path("drive") + " --search coordinate --max_coordinate_rounds 1 --range-px 2 --step-px 2 --baseline-range-mm 0 " +
           "--stage_passes 1 --jobs 2 " +
           "--odometry-command " + command() + " --cache " + path(name + "_cache") + " --out " + path(name);
  }
  /// The cache's results folder (one inputs hash).
  fs::path resultsDir(const std::string& name) const {
    for (const fs::directory_entry& entry : fs::directory_iterator(path(name + "_cache") + "/results"))
      return entry.path();
    return {};
  }
};

}  // namespace

TEST_F(RefineKillCli, AKilledRunResumesWithTheSameResultAndRecomputesNoCandidate) {
  const ToolRun whole = run("refine_calibration", arguments("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(summaryNumber(path("whole/summary.yaml"), "candidates_evaluated"), kCandidates);
  EXPECT_EQ(summaryNumber(path("whole/summary.yaml"), "candidates_from_cache"), 0);
  EXPECT_EQ(summaryNumber(path("whole/summary.yaml"), "candidates_computed"), kCandidates);

  // The same run, killed once 2 or more (not all) candidates are in its cache.
  const pid_t child = fork();
  if (child == 0) {
    const std::string line = std::string(ONESHOT_TOOL_DIR) + "/refine_calibration " + arguments("killed") +
                             " > " + path("killed_out.txt") + " 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + line).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  size_t at_kill = 0;
  int status = 0;
  for (;;) {
    ASSERT_NE(waitpid(child, &status, WNOHANG), child) << "finished before the kill";
    const fs::path results = fs::exists(path("killed_cache/results")) ? resultsDir("killed") : fs::path();
    at_kill = results.empty() ? 0 : entries(results, ".txt");
    if (at_kill >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  at_kill = entries(resultsDir("killed"), ".txt");
  ASSERT_LT(at_kill, static_cast<size_t>(kCandidates));
  ASSERT_FALSE(fs::exists(path("killed/summary.yaml")));

  const ToolRun resumed = run("refine_calibration", arguments("killed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const std::vector<std::string> volatile_keys = {"wall_s", "candidates_from_cache", "candidates_computed"};
  EXPECT_EQ(without(path("killed/summary.yaml"), volatile_keys), without(path("whole/summary.yaml"), volatile_keys));
  EXPECT_EQ(candidatesWithoutTimes(path("killed/candidates.csv")), candidatesWithoutTimes(path("whole/candidates.csv")));
  const int from_cache = summaryNumber(path("killed/summary.yaml"), "candidates_from_cache");
  EXPECT_EQ(static_cast<size_t>(from_cache), at_kill);
  EXPECT_EQ(summaryNumber(path("killed/summary.yaml"), "candidates_computed"), kCandidates - from_cache);
  // Every candidate evaluated once, but those in flight at the kill (at most --jobs 2),
  // which may have left an evaluation marker without a result.
  const size_t markers = entries(resultsDir("killed") / "evaluations");
  EXPECT_GE(markers, static_cast<size_t>(kCandidates));
  EXPECT_LE(markers, static_cast<size_t>(kCandidates + 2));
  // Every rectified folder that exists is complete (a killed one stayed tmp.*).
  for (const fs::directory_entry& folder : fs::directory_iterator(path("killed_cache/odometry/rectified"))) {
    if (folder.path().filename().string().rfind("tmp.", 0) == 0) continue;
    EXPECT_EQ(entries(folder.path() / "image_0", ".png"), static_cast<size_t>(kFrames)) << folder.path();
    EXPECT_EQ(entries(folder.path() / "image_1", ".png"), static_cast<size_t>(kFrames)) << folder.path();
  }

  // A third run takes everything from the cache and runs no odometry.
  const size_t runs = lineCount(path("count.txt"));
  const ToolRun again = run("refine_calibration", arguments("killed"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(summaryNumber(path("killed/summary.yaml"), "candidates_from_cache"), kCandidates);
  EXPECT_EQ(lineCount(path("count.txt")), runs);
}

TEST_F(RefineKillCli, ATemplateWithoutPosesOutOrWithAnUnknownPlaceholderIsAnErrorAtStart) {
  const std::string base = "--left " + path("scene/left.png") + " --right " + path("scene/right.png") +
                           " --square 0.06 --drive " + path("drive") + " --out " + path("out");
  const ToolRun missing = run("refine_calibration", base + " --odometry-command 'viso2 {calib_txt} {left_dir}'");
  EXPECT_EQ(missing.exit_code, 1) << missing.err;
  EXPECT_NE(missing.err.find("lacks the placeholder {poses_out}"), std::string::npos) << missing.err;
  const ToolRun unknown = run("refine_calibration", base + " --odometry-command 'viso2 {calib} > {poses_out}'");
  EXPECT_EQ(unknown.exit_code, 1) << unknown.err;
  EXPECT_NE(unknown.err.find("unknown placeholder {calib}"), std::string::npos) << unknown.err;
  const ToolRun both =
      run("refine_calibration", base + " --odometry builtin --odometry-command 'v {poses_out}'");
  EXPECT_EQ(both.exit_code, 1) << both.err;
  EXPECT_FALSE(fs::exists(path("out/summary.yaml")));
}
