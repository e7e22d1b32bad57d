/// The kill test of calibrate's output folder (docs/robustness.md, "Kill test"): calibrate
/// is killed with SIGKILL while it writes a new calibration over an old one, at fixed
/// points (ONESHOT_CALIB_FAULT_AFTER_FILES) and at random moments (ONESHOT_KILL_TRIALS
/// trials, default 3, seed ONESHOT_KILL_SEED, default 1; scripts/kill_test.sh runs many).
/// After each kill the folder shows one complete calibration, the old or the new one:
/// every file present, read by the project's readers, all of one set.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <thread>

#include "support/calibration_set.h"
#include "tool_run.h"

namespace fs = std::filesystem;
using oneshot_calib::testing_support::ToolRun;

namespace {

/// Entries a write makes visible in a folder of the new layout: 4 files, the folder's
/// rename, `previous`, `latest` (calibration_directory.h).
constexpr int kEntriesOfAWrite = 7;
/// ONESHOT_CALIB_WRITE_DELAY_MS of the random kills: the write then lasts about 7 x 20 ms.
constexpr int kWriteDelayMs = 20;

int environmentOr(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text == nullptr ? fallback : std::atoi(text);
}

class CalibrateKillCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    const ToolRun scene = run("synth_scene", "--out " + path("scene") + " --seed 2 --supersampling 2");
    ASSERT_EQ(scene.exit_code, 0) << scene.err;
  }

  /// calibrate's arguments writing set `tag` into out/; set 1 holds fx0 fixed at 990, so
  /// that its numbers differ from set 2's in every file.
  std::string arguments(int tag) const {
    const oneshot_calib::core::CalibrationOutputOptions tagged = oneshot_calib::test::taggedOutputOptions(tag);
    return "--left " + path("scene/left.png") + " --right " + path("scene/right.png") + " --square 0.06 --out " +
           path("out") + " --calib_time '" + tagged.calib_time + "' --left_camera_name " + tagged.left_camera_name +
           " --right_camera_name " + tagged.right_camera_name + (tag == 1 ? " --fix fx0 --fx0 990" : "");
  }

  int shownTag() const {
    std::string why;
    const int tag = oneshot_calib::test::shownCalibrationTag(path("out"), &why);
    EXPECT_GT(tag, 0) << why;
    return tag;
  }

  /// The calibration folders being written in out/calibrations/ (*.partial: also those a
  /// killed write left, until the next write removes them).
  std::set<std::string> partialFolders() const {
    std::set<std::string> names;
    std::error_code ignored;
    for (const fs::directory_entry& entry : fs::directory_iterator(path("out/calibrations"), ignored)) {
      if (entry.path().extension() == ".partial") names.insert(entry.path().filename().string());
    }
    return names;
  }

  /// Runs calibrate writing set `tag` and kills it `delay` after its write began (never with
  /// a negative delay); returns whether it was killed and sets *write_time to the time
  /// from the start of the write to the kill or the end.
  bool killDuringWrite(int tag, std::chrono::microseconds delay, std::chrono::microseconds* write_time) const {
    const std::set<std::string> left_over = partialFolders();
    const auto writing = [&] {
      for (const std::string& name : partialFolders()) {
        if (left_over.count(name) == 0) return true;
      }
      return false;
    };
    const pid_t child = fork();
    if (child == 0) {
      setenv("ONESHOT_CALIB_WRITE_DELAY_MS", std::to_string(kWriteDelayMs).c_str(), 1);
      const std::string command = std::string(ONESHOT_TOOL_DIR) + "/calibrate " + arguments(tag) + " > /dev/null";
      execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    while (!writing()) {
      if (waitpid(child, &status, WNOHANG) == child) return false;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    const auto start = std::chrono::steady_clock::now();
    if (delay.count() >= 0) {
      std::this_thread::sleep_for(delay);
      kill(child, SIGKILL);
    }
    waitpid(child, &status, 0);
    *write_time = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
    return WIFSIGNALED(status);
  }
};

}  // namespace

TEST_F(CalibrateKillCli, KilledAtFixedPointsTheFolderShowsTheOldOrTheNewCalibration) {
  ASSERT_EQ(run("calibrate", arguments(1)).exit_code, 0);
  ASSERT_EQ(shownTag(), 1);
  for (const int after : {5, kEntriesOfAWrite - 1, kEntriesOfAWrite}) {  // the folder, previous, latest
    const ToolRun r = run("calibrate", arguments(2), "", "ONESHOT_CALIB_FAULT_AFTER_FILES=" + std::to_string(after) + " ");
    // SIGKILL: no exit code of its own (-1), or the shell's 128 + 9.
    EXPECT_TRUE(r.exit_code == -1 || r.exit_code == 137) << "not killed after " << after << ": " << r.exit_code;
    EXPECT_EQ(shownTag(), after < kEntriesOfAWrite ? 1 : 2) << "killed after " << after << " entries";
  }
  // The last run (killed after its latest) removed what the earlier kills left.
  for (const fs::directory_entry& entry : fs::directory_iterator(path("out/calibrations"))) {
    EXPECT_NE(entry.path().extension(), ".partial") << "a killed write's folder left behind";
  }
}

TEST_F(CalibrateKillCli, KilledAtRandomMomentsOfTheWriteTheFolderShowsTheOldOrTheNewCalibration) {
  const int trials = environmentOr("ONESHOT_KILL_TRIALS", 3);
  const unsigned seed = static_cast<unsigned>(environmentOr("ONESHOT_KILL_SEED", 1));
  std::mt19937 rng(seed);
  // The kill moments: uniform over the write's measured time (fsync makes it longer than
  // the 7 x 20 ms of the delays), and a little beyond.
  ASSERT_EQ(run("calibrate", arguments(1)).exit_code, 0);
  std::chrono::microseconds write_time{0};
  ASSERT_FALSE(killDuringWrite(2, std::chrono::microseconds(-1), &write_time));
  std::uniform_int_distribution<long> delay_us(0, static_cast<long>(1.2 * write_time.count()));
  int old_shown = 0, new_shown = 0, finished = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const int old_tag = shownTag();  // each trial writes the other set over the one shown
    ASSERT_TRUE(old_tag == 1 || old_tag == 2);
    const int new_tag = 3 - old_tag;
    std::chrono::microseconds ignored{0};
    const bool killed = killDuringWrite(new_tag, std::chrono::microseconds(delay_us(rng)), &ignored);
    const int tag = shownTag();
    ASSERT_TRUE(tag == old_tag || tag == new_tag) << "trial " << trial;
    if (!killed) {
      EXPECT_EQ(tag, new_tag) << "trial " << trial << " finished";
      ++finished;
    } else {
      ++(tag == old_tag ? old_shown : new_shown);
    }
  }
  std::printf("kill test: %d trials (seed %u, write %.0f ms): killed showing the old calibration %d, killed showing "
              "the new one %d, finished before the kill %d; 0 incomplete or mixed\n",
              trials, seed, 1e-3 * write_time.count(), old_shown, new_shown, finished);
}
