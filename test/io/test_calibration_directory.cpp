// The output folder of calibrations (calibration_directory.h): latest / previous,
// fixed links, pruning, adoption of the flat layout, failures and kills at every point
// of a write (fork + the write hook), a full disk (tmpfs, when it can be mounted).
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "support/calibration_set.h"
#include "support/temp_dir.h"
#include "support/text_file.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;
namespace fs = std::filesystem;

namespace {

/// Two different stereo calibrations (seeds 1 and 2), solved once.
const CalibrationResult& calibration(int index) {
  static const CalibrationResult results[2] = {
      StereoCalibrator().calibrate(synthetic::makeProblem(synthetic::makeKittiLikeScene(1, 0.03), true)),
      StereoCalibrator().calibrate(synthetic::makeProblem(synthetic::makeKittiLikeScene(2, 0.03), true))};
  return results[index];
}

/// Writes set `tag` (1 or 2: calibration 0 or 1).
PublishedCalibration writeSet(const fs::path& dir, int tag, const CalibrationWriteHook& hook = {}) {
  return writeCalibrationOutputs(dir.string(), calibration((tag - 1) % 2), test::taggedOutputOptions(tag), hook);
}

int shownTag(const fs::path& dir) {
  std::string why;
  const int tag = test::shownCalibrationTag(dir, &why);
  EXPECT_GT(tag, 0) << why;
  return tag;
}

/// The names in DIR/calibrations/, sorted.
std::vector<std::string> folders(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir / "calibrations")) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The number of entries a write makes visible (counted with the hook).
int entriesOfAWrite(const fs::path& dir, int tag) {
  int entries = 0;
  writeSet(dir, tag, [&](int made) { entries = made; });
  return entries;
}

class CalibrationDirectory : public test::TempDirTest {};

}  // namespace

TEST_F(CalibrationDirectory, LatestPreviousAndFixedLinksShowOneCalibration) {
  const PublishedCalibration first = writeSet(dir_, 1);
  EXPECT_EQ(shownTag(dir_), 1);
  EXPECT_FALSE(fs::exists(dir_ / "previous"));
  ASSERT_EQ(first.paths.size(), 4u);
  EXPECT_EQ(first.paths[1], (dir_ / "left.yaml").string());
  EXPECT_EQ(fs::read_symlink(dir_ / "left.yaml"), "latest/left.yaml");
  EXPECT_EQ(fs::read_symlink(dir_ / "latest"), fs::path("calibrations") / fs::path(first.folder).filename());

  const PublishedCalibration second = writeSet(dir_, 2);
  EXPECT_EQ(shownTag(dir_), 2);
  EXPECT_EQ(fs::read_symlink(dir_ / "previous"), fs::path("calibrations") / fs::path(first.folder).filename());
  EXPECT_EQ(fs::read_symlink(dir_ / "latest"), fs::path("calibrations") / fs::path(second.folder).filename());
  std::string why;
  EXPECT_EQ(test::shownCalibrationTag(dir_ / "previous", &why), 1) << why;
}

TEST_F(CalibrationDirectory, KeepsTheNewestFoldersOnly) {
  for (int i = 0; i < kKeptCalibrations + 3; ++i) writeSet(dir_, 1 + i % 2);
  const std::vector<std::string> kept = folders(dir_);
  EXPECT_EQ(kept.size(), static_cast<size_t>(kKeptCalibrations)) << ::testing::PrintToString(kept);
  EXPECT_EQ(shownTag(dir_), 1 + (kKeptCalibrations + 2) % 2);
  EXPECT_TRUE(fs::is_directory(dir_ / "previous"));
}

TEST_F(CalibrationDirectory, FilesOfTheFlatLayoutBecomeThePreviousCalibration) {
  writeSet(dir_ / "old", 1);
  for (const char* name : {"calib_cam_to_cam.txt", "left.yaml", "right.yaml", "report.yaml"}) {
    fs::copy_file(dir_ / "old" / name, dir_ / name);  // regular files, as before the folders
  }
  writeSet(dir_, 2);
  EXPECT_EQ(shownTag(dir_), 2);
  std::string why;
  EXPECT_EQ(test::shownCalibrationTag(dir_ / "previous", &why), 1) << why;
  EXPECT_TRUE(fs::is_symlink(dir_ / "calib_cam_to_cam.txt"));
}

TEST_F(CalibrationDirectory, MonoAfterStereoShowsNoStereoFiles) {
  writeSet(dir_, 1);
  synthetic::SyntheticSceneOptions options;
  options.stereo = false;
  const PublishedCalibration mono = writeCalibrationOutputs(
      dir_.string(), StereoCalibrator().calibrate(synthetic::makeProblem(synthetic::makeKittiLikeScene(options), false)));
  EXPECT_EQ(mono.paths.size(), 2u);
  EXPECT_FALSE(fs::exists(dir_ / "calib_cam_to_cam.txt"));  // a link into latest, which has none
  EXPECT_FALSE(fs::exists(dir_ / "right.yaml"));
  EXPECT_EQ(readCameraInfoYaml((dir_ / "left.yaml").string()).camera_name, "camera_gray_left");
}

TEST_F(CalibrationDirectory, AFailingFileLeavesThePreviousCalibrationAndNoLeftovers) {
  writeSet(dir_, 1);
  const std::vector<CalibrationFile> files = {
      {"left.yaml", [](const std::string& path) { std::ofstream(path) << "image_width: 1\n"; }},
      {"right.yaml", [](const std::string& path) { throw IoError(path + ": write error (No space left on device)"); }}};
  EXPECT_THROW(publishCalibration(dir_.string(), files), IoError);
  EXPECT_EQ(shownTag(dir_), 1);
  EXPECT_EQ(folders(dir_).size(), 1u);
}

TEST_F(CalibrationDirectory, AFolderUnderARegularFileIsAnIoErrorNamingIt) {
  std::ofstream(dir_ / "file") << "x";
  try {
    writeSet(dir_ / "file" / "out", 1);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "file").string()), std::string::npos) << e.what();
  }
}

// The writer killed (SIGKILL) right after each of its entries, in a child process: the
// folder always shows one complete calibration, the old one or the new one, and the
// next write succeeds and clears what the killed one left.
TEST_F(CalibrationDirectory, KilledAfterEveryEntryShowsTheOldOrTheNewCalibration) {
  const fs::path counted = dir_ / "counted";
  writeSet(counted, 1);
  const int entries = entriesOfAWrite(counted, 2);
  ASSERT_GE(entries, 7);  // 4 files, the folder, previous, latest
  int kills = 0;
  for (const bool from_flat : {false, true}) {
    for (int kill_after = 1; kill_after <= entries + (from_flat ? 10 : 0); ++kill_after) {
      const fs::path dir = dir_ / ("kill_" + std::to_string(from_flat) + "_" + std::to_string(kill_after));
      writeSet(from_flat ? dir / "flat" : dir, 1);
      if (from_flat) {
        for (const char* name : {"calib_cam_to_cam.txt", "left.yaml", "right.yaml", "report.yaml"}) {
          fs::copy_file(dir / "flat" / name, dir / name);
        }
      }
      const pid_t child = fork();
      ASSERT_GE(child, 0);
      if (child == 0) {
        writeSet(dir, 2, [&](int made) {
          if (made == kill_after) raise(SIGKILL);
        });
        _exit(0);
      }
      int status = 0;
      ASSERT_EQ(waitpid(child, &status, 0), child);
      const bool killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
      kills += killed;
      std::string why;
      const int tag = test::shownCalibrationTag(dir, &why);
      EXPECT_TRUE(tag == 1 || tag == 2) << "killed after " << kill_after << ": " << why;
      if (!killed) {
        EXPECT_EQ(tag, 2) << "finished, kill_after " << kill_after;
      }
      writeSet(dir, 3);
      EXPECT_EQ(shownTag(dir), 3);
      for (const fs::directory_entry& entry : fs::directory_iterator(dir / "calibrations")) {
        EXPECT_EQ(entry.path().extension(), "") << entry.path();
      }
    }
  }
  EXPECT_EQ(kills, 2 * entries + 10) << "every kill point reached, from the flat layout 10 more";
}

// A full disk: a 256 KiB tmpfs (needs root; skipped otherwise) filled up after the first
// calibration. The second write fails with IoError, the first stays the latest.
TEST_F(CalibrationDirectory, AFullDiskLeavesThePreviousCalibration) {
  const fs::path mounted = dir_ / "tmpfs";
  fs::create_directories(mounted);
  if (mount("tmpfs", mounted.c_str(), "tmpfs", 0, "size=256k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs (" << std::strerror(errno) << "): needs root";
  }
  struct Unmount {
    const fs::path& path;
    ~Unmount() { umount(path.c_str()); }
  } unmount{mounted};
  writeSet(mounted, 1);
  {
    std::ofstream filler(mounted / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 100 && filler; ++i) filler << block << std::flush;
  }
  try {
    writeSet(mounted, 2);
    ADD_FAILURE() << "no IoError on a full disk";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  EXPECT_EQ(shownTag(mounted), 1);
  fs::remove(mounted / "filler");
  writeSet(mounted, 2);
  EXPECT_EQ(shownTag(mounted), 2);
}
