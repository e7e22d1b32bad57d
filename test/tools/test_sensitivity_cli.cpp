// sensitivity: outputs, bad inputs, the local executor's resume after the driver is
// killed, and the Slurm executor on a real single-node cluster
// (scripts/slurm_local_cluster.sh; skipped with a message where Slurm cannot run).
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <algorithm>
#include <thread>

#include "oneshot_calib/refinement/candidate_cache.h"
#include "tool_run.h"

namespace fs = std::filesystem;

namespace {

using oneshot_calib::testing_support::slurp;
using oneshot_calib::testing_support::ToolRun;

/// One rendered scene and its detections, shared by the tests of this file.
class SensitivityCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  static void SetUpTestSuite() {
    std::string pattern = (fs::temp_directory_path() / "oneshot_calib_sensitivity_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    scene_ = pattern;
    const std::string tools = ONESHOT_TOOL_DIR;
    const std::string commands = tools + "/synth_scene --out " + scene_ + " --seed 2 >/dev/null && " + tools +
                                 "/detect_boards " + scene_ + "/left.png --json " + scene_ + "/left.json 2>/dev/null && " +
                                 tools + "/detect_boards " + scene_ + "/right.png --json " + scene_ +
                                 "/right.json 2>/dev/null";
    ASSERT_EQ(std::system(commands.c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(scene_); }

  static std::string inputs() {
    return "--detections " + scene_ + "/left.json," + scene_ + "/right.json --square 0.06";
  }
  /// The CSV without its evaluation_s column (the third), which differs between runs.
  static std::string csvWithoutTimes(const std::string& path) {
    std::istringstream lines(slurp(path));
    std::string kept;
    for (std::string line; std::getline(lines, line);) {
      const size_t second = line.find(',', line.find(',') + 1), third = line.find(',', second + 1);
      kept += line.substr(0, second) + line.substr(third) + "\n";
    }
    return kept;
  }
  /// The number of result files in the cache (finished candidates).
  static int resultCount(const std::string& cache) {
    int count = 0;
    if (!fs::exists(cache + "/results")) return 0;
    for (const fs::directory_entry& hash : fs::directory_iterator(cache + "/results"))
      for (const fs::directory_entry& file : fs::directory_iterator(hash))
        count += file.path().extension() == ".txt" && file.path().string().find(".tmp.") == std::string::npos;
    return count;
  }
  static int evaluationCount(const std::string& cache) {
    for (const fs::directory_entry& hash : fs::directory_iterator(cache + "/results"))
      return oneshot_calib::core::CandidateCache(cache, hash.path().filename().string()).evaluationCount();
    return 0;
  }

  static std::string scene_;
};
std::string SensitivityCli::scene_;

}  // namespace

TEST_F(SensitivityCli, WritesTheCurveAsCsvAndPng) {
  const ToolRun r = run("sensitivity", inputs() + " --parameter baseline --offset_min_mm -2 --offset_max_mm 2 --out " +
                                           path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("free solution: baseline_m ="), std::string::npos) << r.out;
  const std::string csv = slurp(path("out/sensitivity_baseline.csv"));
  EXPECT_EQ(csv.rfind("baseline_m,error,evaluation_s,rms_total_px,delta_rms_px,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_TRUE(fs::file_size(path("out/sensitivity_baseline.png")) > 1000);
}

TEST_F(SensitivityCli, BadInputsExitWith1) {
  const std::vector<std::string> bad = {
      "--parameter k9",                                     // unknown parameter
      "--parameter fx --step_px 0",                         // zero step
      "--parameter cx --offset_min_px 3 --offset_max_px 2",  // empty grid
      "--executor local",                                   // no cache
      "--executor cluster --cache " + path("cache"),
  };
  for (const std::string& args : bad) {
    const ToolRun r = run("sensitivity", inputs() + " " + args + " --out " + path("out"));
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
  }
  const ToolRun mono = run("sensitivity", "--detections " + scene_ + "/left.json --out " + path("out"));
  EXPECT_EQ(mono.exit_code, 1) << mono.err;
  // A grid beside the free value is fine.
  const ToolRun beside =
      run("sensitivity", inputs() + " --parameter cy --offset_min_px 3 --offset_max_px 4 --out " + path("beside"));
  EXPECT_EQ(beside.exit_code, 0) << beside.err;
}

TEST_F(SensitivityCli, AKilledLocalRunResumesWithoutRecomputing) {
  const std::string grid = inputs() + " --parameter fx --offset_min_px -6 --offset_max_px 6 --step_px 1";
  const std::string cache = path("cache");
  const std::string command = std::string(ONESHOT_TOOL_DIR) + "/sensitivity " + grid + " --executor local --jobs 1 " +
                              "--cache " + cache + " --out " + path("first") + " >/dev/null 2>&1 & echo $! > " +
                              path("pid");
  ASSERT_EQ(std::system(command.c_str()), 0);
  const pid_t pid = std::stoi(slurp(path("pid")));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (resultCount(cache) < 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGKILL);
  const int finished = resultCount(cache);
  ASSERT_GE(finished, 4);
  ASSERT_LT(finished, 13) << "the run ended before it could be killed";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));

  const ToolRun resumed = run("sensitivity", grid + " --executor local --jobs 2 --cache " + cache + " --out " +
                                                 path("resumed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("cached)"), std::string::npos) << resumed.err;
  EXPECT_EQ(resultCount(cache), 13);
  // Every candidate evaluated once; at most the one in flight when killed twice.
  EXPECT_LE(evaluationCount(cache), 14);
  const ToolRun fresh = run("sensitivity", grid + " --executor local --jobs 2 --cache " + path("fresh_cache") +
                                               " --out " + path("fresh"));
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_EQ(evaluationCount(path("fresh_cache")), 13);
  EXPECT_EQ(csvWithoutTimes(path("resumed/sensitivity_fx.csv")), csvWithoutTimes(path("fresh/sensitivity_fx.csv")));
}

TEST_F(SensitivityCli, SlurmExecutorGivesTheLocalExecutorsResultAndSurvivesADriverKill) {
  if (std::system("command -v sbatch >/dev/null && command -v slurmctld >/dev/null && command -v munged >/dev/null") != 0)
    GTEST_SKIP() << "slurm-wlm or munge is not installed (apt-get install slurm-wlm munge)";
  const std::string state = path("slurm");
  const std::string script = std::string(ONESHOT_SOURCE_DIR) + "/scripts/slurm_local_cluster.sh";
  const int started = std::system((script + " start " + state + " >" + path("slurm_start.txt") + " 2>&1").c_str());
  if (started != 0) {
    std::system((script + " stop " + state + " >/dev/null 2>&1").c_str());
    GTEST_SKIP() << "the local Slurm cluster did not start: " << slurp(path("slurm_start.txt"));
  }
  setenv("SLURM_CONF", (state + "/slurm.conf").c_str(), 1);
  const std::string grid = inputs() + " --parameter cx --offset_min_px -3 --offset_max_px 3 --step_px 1";
  const std::string slurm_args = grid + " --executor slurm --candidates_per_task 3 --memory_mb 500 " +
                                 "--poll_interval_s 0.3 --cache " + path("slurm_cache");
  // The driver killed once its array is submitted; the restarted driver waits for that
  // array instead of submitting another, and finds every candidate done.
  const std::string background = std::string(ONESHOT_TOOL_DIR) + "/sensitivity " + slurm_args + " --out " +
                                 path("killed") + " >/dev/null 2>&1 & echo $! > " + path("pid");
  ASSERT_EQ(std::system(background.c_str()), 0);
  const std::string job_file = path("slurm_cache/slurm/sensitivity_cx0.job");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(job_file) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(std::stoi(slurp(path("pid"))), SIGKILL);
  const ToolRun slurm = run("sensitivity", slurm_args + " --out " + path("slurm_out"));
  // Once more: everything is cached, nothing is submitted.
  const ToolRun again = run("sensitivity", slurm_args + " --out " + path("slurm_again"));
  std::system((script + " stop " + state + " >/dev/null 2>&1").c_str());
  unsetenv("SLURM_CONF");
  ASSERT_TRUE(fs::exists(job_file)) << "the array was never submitted";
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("7 cached"), std::string::npos) << again.err;
  const ToolRun local = run("sensitivity", grid + " --executor local --jobs 2 --cache " + path("local_cache") +
                                               " --out " + path("local_out"));
  ASSERT_EQ(local.exit_code, 0) << local.err;
  EXPECT_EQ(csvWithoutTimes(path("slurm_out/sensitivity_cx.csv")), csvWithoutTimes(path("local_out/sensitivity_cx.csv")));
  EXPECT_EQ(evaluationCount(path("slurm_cache")), 7);
  // One array of 3 tasks was ever submitted.
  EXPECT_EQ(std::distance(fs::directory_iterator(path("slurm_cache/slurm/logs")), fs::directory_iterator()), 3);
}
